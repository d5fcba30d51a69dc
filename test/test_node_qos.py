"""Both kinds of input publisher heard, each message applied once; a best-effort one reported.

The node subscribes each input transient-local and volatile (:mod:`mpv_planner.ros.inputs`).
A latched publisher matches both subscriptions, a default (volatile) one only the second.
"""

from __future__ import annotations

import json
import random
import threading
import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from test_node import FRAME, Ros, sphere  # noqa: E402
from visualization_msgs.msg import MarkerArray  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.changes import LockJoint  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros.inputs import SampleFilter  # noqa: E402
from mpv_planner.ros_tools.soak_client import NodeProcess, SentWorld, SoakClient  # noqa: E402

pytestmark = pytest.mark.ros


def test_sample_filter_lets_the_first_copy_through_and_drops_the_second():
    f = SampleFilter(remember=3)
    a = {"source_timestamp": 10, "publication_sequence_number": 1}
    b = {"source_timestamp": 11, "publication_sequence_number": 2}
    assert f.first(a) and f.first(b)
    assert not f.first(dict(a)) and not f.first(b)
    assert f.duplicates == 2
    other_publisher = {"source_timestamp": 10, "publication_sequence_number": 7}
    assert f.first(other_publisher), "same time, another sequence number: another sample"
    assert f.first({"source_timestamp": 0}) and f.first({}), "a sample without identity always passes"


def test_sample_filter_forgets_the_oldest_beyond_its_bound():
    f = SampleFilter(remember=2)
    for ts in (1, 2, 3):
        assert f.first({"source_timestamp": ts, "publication_sequence_number": ts})
    assert f.first({"source_timestamp": 1, "publication_sequence_number": 1}), "forgotten: memory is bounded"
    assert not f.first({"source_timestamp": 3, "publication_sequence_number": 3})


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


def _applied(status: dict) -> dict:
    return json.loads(status["world"].values["applied"])


@pytest.mark.parametrize("kind", ["volatile", "latched"])
def test_each_message_of_either_kind_of_publisher_is_applied_exactly_once(ros, kind):
    qos = {"volatile": QoSProfile(depth=10), "latched": mm.INPUT_QOS}[kind]
    with ros.session() as (node, client):
        pub = client.create_publisher(MarkerArray, f"{client.target}/obstacles", qos)
        try:
            assert client.wait(lambda: pub.get_subscription_count() >= (2 if kind == "latched" else 1))
            for i in range(5):
                pub.publish(mm.create_obstacle_markers([sphere(f"q{i}", (1.6, 0.1 * i, 0.1))], FRAME))
            status = client.wait(lambda: client.statuses and _applied(client.statuses[-1]).get("obstacles") == 5)
            assert status, f"5 messages applied, got {_applied(client.status())}"
            time.sleep(0.5)  # a second copy would arrive meanwhile
            assert _applied(client.status())["obstacles"] == 5, "each message applied once"
            assert client.status()["world"].values["obstacle_count"] == "12"  # 7 of the scenario, 5 added
        finally:
            client.destroy_publisher(pub)


def test_best_effort_publisher_gives_a_qos_warning_naming_the_topic_and_the_policy(ros):
    with ros.session() as (node, client):
        assert client.status()["qos"].level == "OK"
        n = len(client.statuses)
        best_effort = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
        pub = client.create_publisher(MarkerArray, f"{client.target}/obstacles", best_effort)
        try:
            status = client.status_after(n, lambda s: s["qos"].level == "WARN")
            assert status is not None, "a WARN on ~/status"
            text = status["qos"].message
            assert f"{client.target}/obstacles" in text and "RELIABILITY" in text, text
        finally:
            client.destroy_publisher(pub)


def _drive(kind: str, tmp_path, domain: int) -> list[tuple[np.ndarray, dict]]:
    """A node process driven by a client with ``kind`` publishers; its trajectories (positions, applied)."""
    sc = load_scenario("cluttered")
    model = SentWorld(sc.setup(), sc.settings.collision.resolution)
    params = {"scenario": "cluttered", "roadmap.samples": 400}
    node = NodeProcess(f"mpv_{kind}", params, tmp_path / f"{kind}.log", {"ROS_DOMAIN_ID": str(domain)})
    context = rclpy.Context()
    rclpy.init(context=context, args=[], domain_id=domain)
    executor = HandOffExecutor(num_threads=3, context=context)
    client = SoakClient(context, f"/mpv_{kind}", model, qos=kind)
    executor.add_node(client)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    out = []
    try:
        node.start()
        assert client.call("rank")[0], node.output()[-3000:]
        assert client.call("query")[0]
        want = 2 if kind == "latched" else 1
        assert client.wait(lambda: client.obstacles_pub.get_subscription_count() >= want, 30.0)
        assert client.wait(lambda: client.faults_pub.get_subscription_count() >= want, 30.0)
        sends = [
            lambda: client.send_obstacles(mm.create_obstacle_markers([sphere("p/a", (0.0, -0.95, 0.2))], FRAME)),
            lambda: client.send_faults([LockJoint("joint3", 0.0)]),
            lambda: client.send_obstacles(mm.create_obstacle_markers([sphere("p/b", (0.6, 0.6, 0.1))], FRAME)),
        ]
        for send in sends:
            n = len(client.trajectories)
            send()
            assert client.wait(lambda: client.caught_up(0), 30.0), node.output()[-3000:]
            assert client.wait(lambda: len(client.trajectories) > n, 30.0), "a new trajectory"
        time.sleep(0.5)
        for _, msg in client.trajectories:
            applied = client.applied_of(msg)
            assert applied is not None
            out.append((mm.read_joint_trajectory(msg)[1], applied))
        last = client.statuses[-1][1]
        assert client.applied(last) == {"obstacles": 2, "joint_faults": 1}, "each message applied once"
    finally:
        executor.shutdown(timeout_sec=10.0)
        spinner.join(timeout=10.0)
        client.destroy_node()
        rclpy.try_shutdown(context=context)
        code = node.stop()
    assert code == 0, node.output()[-3000:]
    return out


@pytest.mark.slow
@pytest.mark.ci
def test_default_qos_client_and_latched_client_get_the_same_trajectories(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(30, 200)
    volatile = _drive("volatile", tmp_path, domain)
    latched = _drive("latched", tmp_path, domain + 1)
    assert len(volatile) == len(latched) == 4, (len(volatile), len(latched))
    for (qa, aa), (qb, ab) in zip(volatile, latched):
        assert aa == ab
        np.testing.assert_array_equal(qa, qb)
