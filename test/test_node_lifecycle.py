"""The managed node (``mpv_planner_node --managed``) driven over the lifecycle_msgs services
from a separate process, as a launch system or an operator drives it."""

from __future__ import annotations

import random
import threading
import time

import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402
from lifecycle_msgs.msg import Transition  # noqa: E402
from lifecycle_msgs.srv import ChangeState, GetState  # noqa: E402
from test_node import FRAME, sphere  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros_tools.soak_client import NodeProcess, SentWorld, SoakClient  # noqa: E402

pytestmark = [pytest.mark.ros, pytest.mark.slow, pytest.mark.ci]

NAME = "mpv_managed"


class Lifecycle:
    """``~/get_state`` and ``~/change_state`` of the managed node."""

    def __init__(self, client: SoakClient) -> None:
        self._get = client.create_client(GetState, f"/{NAME}/get_state")
        self._change = client.create_client(ChangeState, f"/{NAME}/change_state")

    @staticmethod
    def _call(srv, request, timeout: float = 120.0):
        assert srv.wait_for_service(timeout_sec=timeout), f"{srv.srv_name} not available"
        future = srv.call_async(request)
        done = threading.Event()
        future.add_done_callback(lambda _f: done.set())
        assert done.wait(timeout), f"{srv.srv_name} did not answer"
        return future.result()

    def state(self) -> str:
        return self._call(self._get, GetState.Request()).current_state.label

    def change(self, transition: int) -> bool:
        req = ChangeState.Request()
        req.transition = Transition(id=transition)
        return bool(self._call(self._change, req).success)


def test_lifecycle_transitions_configure_activate_deactivate_cleanup_and_shutdown(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(30, 200)
    sc = load_scenario("cluttered")
    model = SentWorld(sc.setup(), sc.settings.collision.resolution)
    params = {"scenario": "cluttered", "roadmap.samples": 400}
    node = NodeProcess(NAME, params, tmp_path / "node.log", {"ROS_DOMAIN_ID": str(domain)}, args=["--managed"])
    context = rclpy.Context()
    rclpy.init(context=context, args=[], domain_id=domain)
    executor = HandOffExecutor(num_threads=3, context=context)
    client = SoakClient(context, f"/{NAME}", model)
    life = Lifecycle(client)
    executor.add_node(client)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        node.start()
        assert life.state() == "unconfigured"
        assert not client._rank.wait_for_service(timeout_sec=1.0), "no ~/rank before activation"
        assert client.statuses == [], "nothing published unconfigured"

        assert life.change(Transition.TRANSITION_CONFIGURE), node.output()[-3000:]
        assert life.state() == "inactive"
        time.sleep(0.5)
        assert client.statuses == [] and not client._rank.wait_for_service(timeout_sec=0.5), "inactive: not live"

        assert life.change(Transition.TRANSITION_ACTIVATE)
        assert life.state() == "active"
        assert client.wait(lambda: client.statuses, 30.0), "activation publishes ~/status"
        assert client.call("rank")[0] and client.call("query")[0]
        assert client.wait(lambda: client.trajectories, 30.0)

        assert life.change(Transition.TRANSITION_DEACTIVATE)
        assert life.state() == "inactive"
        n = len(client.trajectories)
        client.send_obstacles(mm.create_obstacle_markers([sphere("life/a", (0.0, -0.95, 0.2))], FRAME))
        time.sleep(1.0)
        assert len(client.trajectories) == n, "inactive: input is not applied"

        assert life.change(Transition.TRANSITION_ACTIVATE)
        # re-activated: the latched message comes back from the publisher's history and is
        # applied once; the node served before, so it re-plans at once
        caught = client.wait(lambda: client.caught_up(0), 30.0)
        assert caught, node.output()[-3000:]
        assert client.applied(caught[1]) == {"obstacles": 1, "joint_faults": 0}
        msg = client.wait(lambda: next((m for _, m in client.trajectories[n:] if client.applied_of(m)), None), 30.0)
        assert msg is not None and model.check(msg, client.applied_of(msg)) == ""

        assert life.change(Transition.TRANSITION_DEACTIVATE)
        assert life.change(Transition.TRANSITION_CLEANUP)
        assert life.state() == "unconfigured"
        assert life.change(Transition.TRANSITION_UNCONFIGURED_SHUTDOWN)
        assert life.state() == "finalized"
    finally:
        executor.shutdown(timeout_sec=10.0)
        spinner.join(timeout=10.0)
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        code = node.stop()
    output = node.output()
    assert code == 0, output[-3000:]
    assert "Traceback" not in output, output[-3000:]


def test_configure_with_a_bad_scenario_fails_and_stays_unconfigured(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(30, 200)
    sc = load_scenario("cluttered")
    env = {"ROS_DOMAIN_ID": str(domain)}
    node = NodeProcess(NAME, {"scenario": "no_such_scenario"}, tmp_path / "node.log", env, args=["--managed"])
    context = rclpy.Context()
    rclpy.init(context=context, args=[], domain_id=domain)
    executor = HandOffExecutor(num_threads=3, context=context)
    client = SoakClient(context, f"/{NAME}", SentWorld(sc.setup(), sc.settings.collision.resolution))
    life = Lifecycle(client)
    executor.add_node(client)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        node.start()
        assert not life.change(Transition.TRANSITION_CONFIGURE)
        assert life.state() == "unconfigured"
    finally:
        executor.shutdown(timeout_sec=10.0)
        spinner.join(timeout=10.0)
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        node.stop()
    assert "no_such_scenario" in node.output()
