"""The joints outside the planning group (a gripper's fingers) held where ``/joint_states`` measures them.

The planar arm planned over ``joint1`` and ``joint2`` holds ``joint3`` (its wrist) as a
gripper's finger is held: at its measured value when the node builds its C-space or
ranks, refused outside its limits, and moved as a change of the C-space when a later
state measures it beyond ``joint_states.held_tolerance``. Also: joints the URDF does
not have, and the ``collision.padding`` and ``collision.gate`` parameters.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

pytest.importorskip("rclpy")

from sensor_msgs.msg import JointState  # noqa: E402
from test_node import REPO, Ros, trajectory_arrays  # noqa: E402

from mpv_planner.collision.checker import CollisionChecker  # noqa: E402
from mpv_planner.model.cspace import ConfigurationSpace  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402

pytestmark = pytest.mark.ros

PLANNED = ["joint1", "joint2"]


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


@pytest.fixture(scope="module")
def wrist_held(tmp_path_factory) -> str:
    """The cluttered scenario planned over joint1 and joint2: the wrist (joint3) is held."""
    data = yaml.safe_load((REPO / "config" / "cluttered.yaml").read_text())
    data.update(planning_joints=PLANNED, goal={"joint1": data["goal"]["joint1"], "joint2": 0.0}, changes=[])
    path = tmp_path_factory.mktemp("held") / "wrist_held.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def _publish(client, **positions: float) -> None:
    client.joint_states.publish(JointState(name=list(positions), position=[float(v) for v in positions.values()]))


def _held(status: dict) -> dict:
    return json.loads(status["held"].values["values"])


def checker_at(wrist: float) -> CollisionChecker:
    """The cluttered world's checker with ``joint3`` held at ``wrist``, built apart from the node."""
    sc = load_scenario("cluttered")
    setup = sc.setup()
    cs = ConfigurationSpace.from_robot(setup.robot, PLANNED)
    cs.hold({"joint3": wrist})
    return CollisionChecker(setup.robot, setup.world, cs, sc.settings.collision)


def test_a_held_joint_published_before_ranking_is_held_there_along_every_returned_path(ros, wrist_held):
    with ros.session(scenario=wrist_held, joint_states__held_tolerance=0.1) as (node, client):
        assert _held(client.status()) == {"joint3": 0.0}, "the scenario's start value until a state comes"
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.4)
        status = client.status_after(n, lambda s: _held(s) == {"joint3": 0.4})
        assert status is not None, client.status()["held"]
        assert status["held"].level == "OK" and "joint3 = 0.4 (/joint_states)" in status["held"].message
        s = node.session
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.45)  # within the tolerance: not a change
        assert client.wait(lambda: s.joint_states.measured_held(s.planner.cspace) == {"joint3": 0.45})
        ok, rank = client.rank()
        assert ok and rank["held_joints"] == {"joint3": 0.45}, "a ranking takes the latest value"
        ok, data = client.query()
        assert ok and data["held_joints"] == {"joint3": 0.45} and data["joint_names"] == PLANNED, data
        planner = s.planner
        assert planner.checker.cspace.held_joints() == {"joint3": 0.45}
        chk = checker_at(0.45)
        paths = [*planner.ranked_configurations(), np.asarray(data["path"])]
        for path in paths:
            np.testing.assert_array_equal(planner.cspace.to_robot(path)[:, 2], 0.45)
            assert chk.path_valid(path), "valid with the wrist where /joint_states put it"
        names, q, _, _ = trajectory_arrays(client.wait(lambda: client.trajectories and client.trajectories[-1]))
        assert names == PLANNED and chk.path_valid(q)
        status = client.status()
        assert _held(status) == {"joint3": 0.45} and json.loads(status["held"].values["ranked"]) == {"joint3": 0.45}


def test_a_finger_published_with_the_arm_is_held_there_along_every_returned_path(ros):
    sc = load_scenario("panda_locked")  # planning joints: the SRDF group arm; the fingers are held
    setup = sc.setup()
    arm = list(setup.cspace.joint_names)
    with ros.session(scenario="panda_locked", roadmap__samples=200) as (node, client):
        assert _held(client.status()) == {"panda_finger_joint1": 0.0}
        n = len(client.statuses)
        # as a robot publishes it: the arm, the finger and its mimic twin in one message
        state = dict(zip(arm, setup.start), panda_finger_joint1=0.03, panda_finger_joint2=0.03)
        _publish(client, **state)
        status = client.status_after(n, lambda s: _held(s) == {"panda_finger_joint1": 0.03})
        assert status is not None, client.status()["held"]
        assert status["joint_states"].level == "OK", "the mimic finger is the robot's joint, not unknown"
        ok, rank = client.rank()
        assert ok and rank["held_joints"] == {"panda_finger_joint1": 0.03}, rank
        ok, data = client.query()
        assert ok and data["held_joints"] == {"panda_finger_joint1": 0.03} and data["joint_names"] == arm, data
        planner = node.session.planner
        cs = setup.cspace.copy()
        cs.hold({"panda_finger_joint1": 0.03})
        chk = CollisionChecker(setup.robot, setup.world, cs, sc.settings.collision)
        finger = cs.robot_joint_names.index("panda_finger_joint1")
        for path in [*planner.ranked_configurations(), np.asarray(data["path"])]:
            np.testing.assert_array_equal(planner.cspace.to_robot(path)[:, finger], 0.03)
            assert chk.path_valid(path), "valid with the fingers where /joint_states put them"


def test_a_held_value_outside_its_limits_is_refused_with_a_warning_naming_joint_value_and_limits(ros, wrist_held):
    with ros.session(scenario=wrist_held) as (node, client):
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.0, joint3=3.0)  # joint3 limits [-2.6, 2.6]
        status = client.status_after(n, lambda s: s["joint_states"].level == "WARN")
        assert status is not None, client.status()["joint_states"]
        text = status["joint_states"].message
        assert "'joint3'" in text and "3.0" in text and "[-2.6, 2.6]" in text and "not used" in text, text
        assert json.loads(status["joint_states"].values["refused"]) == ["joint3"]
        assert _held(status) == {"joint3": 0.0}
        ok, rank = client.rank()
        assert ok and rank["held_joints"] == {"joint3": 0.0}, "the refused value is not ranked with"
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.2)  # back inside: used, the warning gone
        status = client.status_after(n, lambda s: s["joint_states"].level == "OK" and _held(s) == {"joint3": 0.2})
        assert status is not None, client.status()


def test_a_held_joint_moved_beyond_the_tolerance_is_a_change_replanned_for_with_a_warning(ros, wrist_held):
    with ros.session(scenario=wrist_held, joint_states__held_tolerance=0.01) as (node, client):
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.3)
        assert client.status_after(n, lambda s: _held(s) == {"joint3": 0.3})
        assert client.rank()[0] and client.query()[0]
        s = node.session
        # within the tolerance: measured, and nothing changes
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.305)
        assert client.wait(lambda: s.joint_states.measured_held(s.planner.cspace) == {"joint3": 0.305})
        with s.lock:
            assert not s.joint_states.drift_pending() and node.worker.queued() == 0
            assert s.planner.cspace.held_joints() == {"joint3": 0.3}
        # beyond it: a change of the C-space, re-planned at once, and said so
        n, n_traj = len(client.statuses), len(client.trajectories)
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.5)
        status = client.status_after(n, lambda s: s["held"].level == "WARN")
        assert status is not None, client.status()["held"]
        text = status["held"].message
        assert "'joint3'" in text and "measures 0.5" in text and "ranking holds 0.3" in text and "~/rank" in text
        assert _held(status) == {"joint3": 0.5} and json.loads(status["held"].values["ranked"]) == {"joint3": 0.3}
        traj = client.wait(lambda: len(client.trajectories) > n_traj and client.trajectories[-1])
        assert traj, "the node re-plans for the wrist where it is now"
        chk = checker_at(0.5)
        _, q, _, _ = trajectory_arrays(traj)
        assert chk.path_valid(q)
        ok, data = client.query()
        assert ok and data["held_joints"] == {"joint3": 0.5} and chk.path_valid(np.asarray(data["path"]))
        n = len(client.statuses)
        ok, rank = client.rank()  # a ranking for the wrist where it is: the warning goes
        assert ok and rank["held_joints"] == {"joint3": 0.5}
        assert client.status_after(
            n, lambda s: s["held"].level == "OK" and not s["roadmap"].values["ranking"] == "true"
        )


def test_joints_the_urdf_does_not_have_are_named_in_a_warning_and_the_state_is_still_used(ros):
    with ros.session() as (node, client):
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.1, other_arm_joint=1.0, joint3=0.0)
        status = client.status_after(n, lambda s: s["joint_states"].level == "WARN")
        assert status is not None, client.status()["joint_states"]
        assert "other_arm_joint" in status["joint_states"].message
        assert json.loads(status["joint_states"].values["unknown"]) == ["other_arm_joint"]
        np.testing.assert_array_equal(node.session.current_joint_state(), [0.0, 0.1, 0.0])
        n = len(client.statuses)
        _publish(client, other_gripper=0.02)  # only another robot's joints: named, not an error
        status = client.status_after(n, lambda s: "other_gripper" in s["joint_states"].message)
        assert status is not None and status["joint_states"].level == "WARN", client.status()["joint_states"]
        np.testing.assert_array_equal(node.session.current_joint_state(), [0.0, 0.1, 0.0])


def test_collision_padding_is_refused_out_of_range_and_reaches_the_checker_at_the_next_rank(ros):
    with ros.session(collision__padding=0.01) as (node, client):
        assert node.session.planner.checker.settings.padding == 0.01
        assert float(client.status()["world"].values["padding"]) == 0.01
        for bad in (-0.1, math.nan, math.inf, 5.0):
            (result,) = client.set_params(collision__padding=bad)
            assert not result.successful and "collision.padding" in result.reason, (bad, result.reason)
            assert str(bad) in result.reason, result.reason
        (result,) = client.set_params(collision__padding=0.02)
        assert result.successful, result.reason
        assert node.session.planner.checker.settings.padding == 0.01, "the ranking's until ~/rank"
        ok, rank = client.rank()
        assert ok, rank
        assert node.session.planner.checker.settings.padding == 0.02
        ok, data = client.query()
        assert ok and data["padding"] == 0.02
        assert float(client.status()["world"].values["padding"]) == 0.02


def test_collision_gate_is_refused_unless_certified_or_sampled_and_applies_at_once(ros):
    with ros.session(collision__gate="sampled") as (node, client):
        assert node.session.planner.checker.settings.gate == "sampled"
        ok, rank = client.rank()
        assert ok, rank
        ok, data = client.query()
        assert ok and data["proof"] == "sampled" and data["certified_motions"] == 0
        (result,) = client.set_params(collision__gate="proven")
        assert not result.successful and "collision.gate" in result.reason and "'proven'" in result.reason
        assert "certified, sampled" in result.reason, result.reason
        (result,) = client.set_params(collision__gate="certified")
        assert result.successful, result.reason
        assert node.session.planner.checker.settings.gate == "certified", "at once, not at the next ~/rank"
        ok, data = client.query()
        assert ok and data["proof"] == "certified" and data["certified_motions"] > 0, data["reason"]


def test_a_saved_ranking_loads_with_the_held_values_it_was_built_with(ros, wrist_held, tmp_path):
    cache = str(tmp_path / "held.npz")
    with ros.session(scenario=wrist_held, roadmap__cache=cache) as (node, client):
        n = len(client.statuses)
        _publish(client, joint1=0.0, joint2=0.0, joint3=0.3)
        assert client.status_after(n, lambda s: _held(s) == {"joint3": 0.3})
        ok, rank = client.rank()
        assert ok and rank["cache"] == cache and rank["held_joints"] == {"joint3": 0.3}
    # a restart: no joint state yet, the scenario says 0.0, the saved ranking 0.3
    with ros.session(scenario=wrist_held, roadmap__cache=cache) as (node, client):
        status = client.status()
        assert status["roadmap"].values["from_cache"] == "true", status["roadmap"].values["cache"]
        assert _held(status) == {"joint3": 0.3} and json.loads(status["held"].values["ranked"]) == {"joint3": 0.3}
        ok, data = client.query()
        assert ok and data["held_joints"] == {"joint3": 0.3} and checker_at(0.3).path_valid(np.asarray(data["path"]))
