"""Truthful ``~/status``: joint states outside the limits or rejected, and the trajectory
entry after a failed recovery."""

from __future__ import annotations

import json
import math
import time

import pytest

pytest.importorskip("rclpy")

from test_node import FRAME, Ros  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402

pytestmark = pytest.mark.ros

JOINTS = ["joint1", "joint2", "joint3"]


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


@pytest.fixture
def serving(ros):
    """A ranked node that has published a trajectory (changes re-plan at once)."""
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        yield node, client


def _publish_state(client, positions, names=JOINTS):
    from sensor_msgs.msg import JointState

    # built by hand: create_joint_state refuses the NaN some of these tests send
    client.joint_states.publish(JointState(name=list(names), position=[float(v) for v in positions]))


def test_joint_state_outside_the_limits_gets_a_warning_naming_the_joint(serving):
    _, client = serving
    n = len(client.statuses)
    _publish_state(client, [0.0, 2.9, 0.0])  # joint2 limits: [-2.6, 2.6]
    status = client.status_after(n, lambda s: s["joint_states"].level == "WARN")
    assert status is not None, client.status()
    entry = status["joint_states"]
    assert "joint2" in entry.message and json.loads(entry.values["joints"]) == ["joint2"]
    assert "outside" in status["world"].values["joint_states"]
    n = len(client.statuses)
    _publish_state(client, [0.0, 0.0, 0.0])
    status = client.status_after(n, lambda s: s["joint_states"].level == "OK")
    assert status is not None and status["world"].values["joint_states"] == "ok"


def test_rejected_joint_state_gets_an_error_naming_the_joint(serving):
    _, client = serving
    n = len(client.statuses)
    _publish_state(client, [0.0, math.nan, 0.0])
    status = client.status_after(n, lambda s: s["joint_states"].level == "ERROR")
    assert status is not None, client.status()
    assert "joint2" in status["joint_states"].message and "rejected" in status["joint_states"].message
    n = len(client.statuses)
    _publish_state(client, [0.0, 0.0], names=["joint1", "joint2"])  # joint3 missing
    status = client.status_after(n, lambda s: "joint3" in s["joint_states"].message)
    assert status is not None and status["joint_states"].level == "ERROR", client.status()["joint_states"]


def test_trajectory_entry_says_invalid_when_the_last_recovery_failed_for_the_current_state(serving):
    _, client = serving
    n_traj, n = len(client.trajectories), len(client.statuses)
    _publish_state(client, [0.0, 2.9, 0.0])
    assert client.status_after(n, lambda s: s["joint_states"].level == "WARN")
    n = len(client.statuses)
    far = mm.create_obstacle_markers([mm_sphere("far", (0.0, 3.0, 0.1))], FRAME)
    client.obstacles.publish(far)  # a change: the node re-plans from the joint state, and cannot
    status = client.status_after(n, lambda s: s["recovery"].level == "ERROR")
    assert status is not None, client.status()
    assert "outside" in status["recovery"].message
    traj = status["trajectory"]
    assert traj.level == "ERROR" and traj.message.startswith("invalid"), traj.message
    assert traj.values["valid"] == "false" and traj.values["path_valid"] == "true"
    assert len(client.trajectories) == n_traj, "nothing published for a state no plan starts from"
    n = len(client.statuses)
    _publish_state(client, [0.0, 0.0, 0.0])  # back inside: the next change plans again
    assert client.status_after(n, lambda s: s["joint_states"].level == "OK")
    client.obstacles.publish(mm.create_obstacle_deletions(["far"], FRAME))
    status = client.status_after(n, lambda s: s["trajectory"].level == "OK" and s["recovery"].level != "ERROR")
    assert status is not None, client.status()
    assert status["trajectory"].values["valid"] == "true"


def mm_sphere(name, xyz, r=0.04):
    from mpv_planner.model.world import Obstacle

    return Obstacle(name, "sphere", (r,), tuple(xyz))


def test_input_dropped_to_bound_memory_is_counted_logged_and_reported(serving):
    node, client = serving
    node.worker.max_queued = 1
    try:
        n = len(client.statuses)
        with node.session.lock:  # the worker cannot apply meanwhile: the queue fills
            for i in range(3):
                client.obstacles.publish(
                    mm.create_obstacle_markers([mm_sphere(f"drop{i}", (0.0, 3.0 + i, 0.1))], FRAME)
                )
            assert client.wait(lambda: node.session.dropped >= 1, 10.0), "a message beyond the bound is dropped"
        status = client.status_after(n, lambda s: "dropped" in s["input"].values)
        assert status is not None, client.status()
        assert status["input"].level == "ERROR" and "DROPPED" in status["input"].message
        assert int(status["input"].values["dropped"]) == node.session.dropped >= 1
    finally:
        node.worker.max_queued = 100_000


def test_node_loads_a_mesh_urdf_with_its_srdf_from_robot_description_parameters(tmp_path):
    """robot_description and robot_description_semantic of an example-robot-data robot load as a user's would."""
    from real_robots import require_example_robot_data

    from mpv_planner.model.uris import resolve_uri
    from mpv_planner.ros.params import load_configuration

    require_example_robot_data()
    urdf = resolve_uri("package://example-robot-data/robots/panda_description/urdf/panda.urdf")
    srdf = resolve_uri("package://example-robot-data/robots/panda_description/srdf/panda.srdf")
    cfg = load_configuration(
        {
            "robot_description": urdf.read_text(),
            "robot_description_semantic": srdf.read_text(),
            "package_paths": [str(tmp_path)],
            "planning_joints": ["arm"],
        }
    )
    assert cfg.robot.has_meshes
    assert len(cfg.cspace.joint_names) == 7
    assert cfg.robot.srdf is not None


def test_status_also_goes_to_diagnostics_named_after_the_node_with_the_robot_as_hardware_id(ros):
    from diagnostic_msgs.msg import DiagnosticArray

    with ros.session(robot="planar_3dof") as (node, client):
        got: list[tuple[float, DiagnosticArray]] = []
        fq = node.get_fully_qualified_name()

        def on_diagnostics(msg: DiagnosticArray) -> None:
            with client.cv:
                got.append((time.monotonic(), msg))
                client.cv.notify_all()

        # every node of this process publishes /diagnostics: this one's name is "mpv_planner";
        # the namespace of the test's node tells its status apart by the world entry
        sub = client.create_subscription(DiagnosticArray, mm.DIAGNOSTICS_TOPIC, on_diagnostics, mm.DIAGNOSTICS_QOS)
        try:
            status = client.status()
            mine = lambda m: any(s.message == status["world"].message for s in m.status)  # noqa: E731
            assert client.wait(lambda: sum(1 for _, m in got if mine(m)) >= 2, 10.0), "published once a second"
            times = [t for t, m in got if mine(m)]
            assert times[1] - times[0] > 0.5, "a periodic republication, not a burst"
            msg = next(m for _, m in got if mine(m))
            names = [s.name for s in msg.status]
            assert names == [f"{node.get_name()}: {name}" for name in status], (names, fq)
            assert {s.hardware_id for s in msg.status} == {"planar_3dof"}
            assert [s.message for s in msg.status] == [e.message for e in status.values()]
        finally:
            client.destroy_subscription(sub)
