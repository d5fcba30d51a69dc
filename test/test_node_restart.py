"""Restart: the node process is killed (SIGKILL) and started again; it loads its ranking
from ``roadmap.cache``, gets the world and the faults back from latched (transient-local)
publishers, and publishes a trajectory valid in that world."""

from __future__ import annotations

import random
import threading

import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.changes import LockJoint  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.model.world import Obstacle  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros_tools.soak_client import NodeProcess, SentWorld, SoakClient  # noqa: E402

pytestmark = [pytest.mark.ros, pytest.mark.slow, pytest.mark.ci]


def test_killed_node_restarts_from_its_cache_and_latched_inputs_with_a_valid_trajectory(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(30, 200)
    sc = load_scenario("cluttered")
    model = SentWorld(sc.setup(), sc.settings.collision.resolution)
    cache = tmp_path / "roadmap.npz"
    params = {"scenario": "cluttered", "roadmap.samples": 400, "roadmap.cache": str(cache)}
    node = NodeProcess("mpv_restart", params, tmp_path / "node.log", {"ROS_DOMAIN_ID": str(domain)})
    context = rclpy.Context()
    rclpy.init(context=context, args=[], domain_id=domain)
    executor = HandOffExecutor(num_threads=3, context=context)
    client = SoakClient(context, "/mpv_restart", model)
    executor.add_node(client)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        node.start()
        ok, data, _ = client.call("rank")
        assert ok and cache.exists(), f"{data}\n{node.output()[-3000:]}"
        assert client.call("query")[0]
        node.kill()  # a crash: nothing is cleaned up
        model.reset()
        client.new_publishers()
        n_traj, n_stat = len(client.trajectories), len(client.statuses)
        # latched inputs, published while no node runs: the new node gets them when it subscribes
        blocker = Obstacle("restart/blocker", "box", (0.1, 0.1, 0.4), (0.0, -0.95, 0.2))
        client.send_obstacles(mm.create_obstacle_markers([blocker], "base_link"))
        client.send_faults([LockJoint("joint3", 0.0)])
        node.start()

        def first_for_the_world():
            for t, msg in client.trajectories[n_traj:]:
                if client.applied_of(msg) == {"obstacles": 1, "joint_faults": 1}:
                    return t, msg
            return None

        found = client.wait(first_for_the_world, 120.0)
        assert found, f"no trajectory for the restored world\n{node.output()[-3000:]}"
        t, msg = found
        assert client.model.check(msg, {"obstacles": 1, "joint_faults": 1}) == ""
        assert list(msg.joint_names) == ["joint1", "joint2"], "joint3 is locked in the restored C-space"
        statuses = [s for _, s in client.statuses[n_stat:]]
        assert any(s["roadmap"].values.get("from_cache") == "true" for s in statuses), "ranking from the cache"
        print(f"restart: start -> first valid trajectory for the restored world {t - node.started:.2f} s")
        for _, m in client.trajectories[n_traj:]:  # every one, including any for the world before the inputs came
            applied = client.applied_of(m)
            assert applied is not None and client.model.check(m, applied) == ""
    finally:
        node.stop()
        executor.shutdown(timeout_sec=10.0)
        client.destroy_node()
        rclpy.try_shutdown(context=context)
