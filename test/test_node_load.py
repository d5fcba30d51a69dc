"""The node process under bursts of input over real topics: no accepted message is lost.
Slow: ten bursts of 500 messages at 100 Hz."""

from __future__ import annotations

import json
import math
import random
import threading

import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros_tools.soak import Soak, SoakSettings, _sphere  # noqa: E402
from mpv_planner.ros_tools.soak_client import NodeProcess, SentWorld, SoakClient  # noqa: E402

pytestmark = [pytest.mark.ros, pytest.mark.slow, pytest.mark.ci]

BURST, RATE, REPETITIONS = 500, 100.0, 10


@pytest.fixture
def node_and_client(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(30, 200)
    sc = load_scenario("cluttered")
    model = SentWorld(sc.setup(), sc.settings.collision.resolution)
    node = NodeProcess(
        "mpv_load",
        {"scenario": "cluttered", "roadmap.samples": 400},
        tmp_path / "node.log",
        {"ROS_DOMAIN_ID": str(domain)},
    )
    context = rclpy.Context()
    rclpy.init(context=context, args=[], domain_id=domain)
    executor = HandOffExecutor(num_threads=3, context=context)
    client = SoakClient(context, "/mpv_load", model)
    executor.add_node(client)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    node.start()
    try:
        yield node, client
    finally:
        code = node.stop()
        executor.shutdown(timeout_sec=10.0)
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        assert code == 0, node.output()[-3000:]


def test_bursts_of_500_distinct_adds_at_100_hz_all_end_in_the_world_every_time(node_and_client):
    import time

    import numpy as np

    node, client = node_and_client
    ok, data, _ = client.call("rank")
    assert ok, f"{data}\n{node.output()[-3000:]}"
    assert client.call("query")[0]
    rng = np.random.default_rng(7)
    for rep in range(REPETITIONS):
        names = [f"load/r{rep}_{i}" for i in range(BURST)]
        t0 = time.perf_counter()
        for i, name in enumerate(names):
            time.sleep(max(0.0, t0 + i / RATE - time.perf_counter()))
            client.send_obstacles(mm.create_obstacle_markers([_sphere(name, rng).obstacle], "base_link"))
        done = client.wait(lambda: client.caught_up(), 60.0)
        assert done, f"repetition {rep}: the node did not catch up\n{node.output()[-2000:]}"
        world = set(json.loads(done[1]["world"].values["obstacles"]))
        missing = sorted(set(names) - world)
        assert not missing, f"repetition {rep}: {len(missing)} of {BURST} adds missing: {missing[:10]}"
        assert client.applied(done[1])["obstacles"] == len(client.model.obstacles)
        client.send_obstacles(mm.create_obstacle_deletions(names, "base_link"))
        assert client.wait(lambda: client.caught_up(), 60.0)
    for _, msg in list(client.trajectories):
        applied = client.applied_of(msg)
        assert applied is not None, "every trajectory is described by a status"
        assert client.model.check(msg, applied) == "", "every published trajectory is valid in the world sent"


def test_soak_run_checks_every_trajectory_and_reports_every_phase(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    settings = SoakSettings(
        samples=400, burst=100, repeats=2, markers=2000, marker_rounds=2, flaps=20, qos_messages=5, timeout_s=60.0
    )
    report = Soak(settings, tmp_path, random.randint(30, 200)).run()
    phases = {"moves", "qos_latched", "qos_volatile", "adds#1", "adds#2", "markers", "flapping", "restart"}
    assert set(report.phases) == phases
    assert report.trajectories > 0 and report.invalid == [], report.invalid
    assert all(p["caught_up"] for p in report.phases.values()), report.phases
    assert report.phases["adds#1"]["all_in_world"] and report.phases["adds#2"]["all_in_world"]
    assert report.phases["restart"]["from_cache"]
    for kind in ("qos_latched", "qos_volatile"):
        assert len(report.phases[kind]["send_to_trajectory"]) == 5 and report.phases[kind]["applied_once"]
    markers = report.phases["markers"]
    assert markers["obstacles_at_query"] >= 2000
    assert len(markers["query"]) == 2 * settings.marker_queries and all(map(math.isfinite, markers["query"]))
    for key in ("receipt_to_applied", "publish_to_applied", "delete_to_trajectory"):
        assert len(markers[key]) == 2 and all(map(math.isfinite, markers[key])), (key, markers[key])
