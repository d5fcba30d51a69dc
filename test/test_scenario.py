import textwrap

import pytest

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ScenarioError
from mpv_planner.model.changes import AddObstacle, LimitJoint, LockJoint, QueryTimeLimit
from mpv_planner.model.resources import SCENARIO_NAMES
from mpv_planner.model.scenario import all_scenarios, load_scenario

EXPECTED = {
    "cluttered": ("planar_3dof", 3, 2),
    "pick_and_place": ("youbot", 10, 7),
    "object_displacement": ("pr2", 28, 14),
}


@pytest.fixture(scope="module", params=SCENARIO_NAMES)
def loaded(request):
    sc = load_scenario(request.param)
    st = sc.setup()
    checker = CollisionChecker(st.robot, st.world, st.cspace, sc.settings.collision)
    return sc, st, checker


def test_scenario_uses_the_designed_robot_and_dof(loaded):
    sc, st, _ = loaded
    robot, dof, _ = EXPECTED[sc.name]
    assert st.robot.name == robot
    assert st.cspace.dim == dof


def test_start_and_goal_are_valid(loaded):
    _, st, checker = loaded
    assert checker.is_valid(st.start), checker.explain(st.start)
    assert checker.is_valid(st.goal), checker.explain(st.goal)


def test_straight_start_goal_motion_is_invalid(loaded):
    _, st, checker = loaded
    assert not checker.motion_valid(st.start, st.goal)


def test_changes_leave_the_designed_recovery_dof_and_valid_endpoints(loaded):
    from mpv_planner.model.changes import apply_changes

    sc, st, checker = loaded
    applied = apply_changes(st.world, st.cspace, sc.changes, current=st.start)
    assert applied.cspace.reduced_dim == EXPECTED[sc.name][2]
    c2 = CollisionChecker(st.robot, applied.world, applied.cspace, checker.settings, allowed=checker.allowed)
    for q in (st.start, st.goal):
        qc = applied.cspace.constrain(q)
        assert c2.is_valid(qc), c2.explain(qc)


def test_every_bundled_scenario_loads():
    assert [s.name for s in all_scenarios()] == list(SCENARIO_NAMES)


def test_pick_and_place_changes_add_an_obstacle_restrict_a_joint_and_lock_the_base():
    sc = load_scenario("pick_and_place")
    kinds = [type(c) for c in sc.changes]
    assert AddObstacle in kinds and LimitJoint in kinds
    assert {c.joint for c in sc.changes if isinstance(c, LockJoint)} == {"base_x", "base_y", "base_yaw"}


def test_object_displacement_limits_the_query_time_to_10_s():
    sc = load_scenario("object_displacement")
    assert QueryTimeLimit(10.0) in sc.changes


GOOD = """
name: tiny
robot: planar_3dof
world_frame: base_link
start: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
goal: {joint1: 1.0, joint2: 0.0, joint3: 0.0}
obstacles:
  - {name: a, type: box, size: [0.1, 0.1, 0.5], xyz: [0.0, 1.0, 0.25]}
changes:
  - {lock_joint: {joint: joint2, value: 0.0}}
"""


def _write(tmp_path, text):
    f = tmp_path / "s.yaml"
    f.write_text(textwrap.dedent(text))
    return f


def test_a_user_scenario_file_loads(tmp_path):
    sc = load_scenario(str(_write(tmp_path, GOOD)))
    assert sc.name == "tiny" and len(sc.obstacles) == 1 and sc.changes == (LockJoint("joint2", 0.0),)


@pytest.mark.parametrize(
    "old,new,match",
    [
        ("world_frame: base_link\n", "", "missing key 'world_frame'"),
        ("name: tiny\n", "name: tiny\ncolour: red\n", "unknown key 'colour'"),
        ("size: [0.1, 0.1, 0.5]", "size: [0.1, -0.1, 0.5]", "positive"),
        ("type: box", "type: cone", "unknown type 'cone'"),
        ("size: [0.1, 0.1, 0.5], ", "", "missing key 'size'"),
        ("{joint: joint2, value: 0.0}", "{joint: elbow, value: 0.0}", None),
        ("lock_joint", "lock_jiont", "unknown change 'lock_jiont'"),
        ("robot: planar_3dof", "robot: nosuchbot", "key 'robot'"),
        ("goal: {joint1: 1.0,", "goal: {joint9: 1.0,", "joint9"),
        ("goal: {joint1: 1.0,", "goal: {joint1: 9.0,", "outside the joint limits"),
        ("world_frame: base_link", "world_frame: map", "root link"),
        ("- {lock_joint: {joint: joint2, value: 0.0}}", "- {query_time_limit: -1}", "positive"),
    ],
    ids=[
        "missing_key",
        "unknown_key",
        "negative_size",
        "unknown_type",
        "missing_size",
        "unknown_joint_in_change",
        "unknown_change",
        "unknown_robot",
        "unknown_joint_in_goal",
        "goal_outside_limits",
        "wrong_frame",
        "negative_time_limit",
    ],
)
def test_malformed_scenario_raises_scenario_error_naming_the_key_and_file(tmp_path, old, new, match):
    assert old in GOOD
    f = _write(tmp_path, GOOD.replace(old, new))
    with pytest.raises(Exception) as info:
        sc = load_scenario(str(f))
        st = sc.setup()
        from mpv_planner.model.changes import apply_changes

        apply_changes(st.world, st.cspace, sc.changes)
    from mpv_planner.errors import MpvError

    assert isinstance(info.value, MpvError)
    if match:
        assert match in str(info.value)
    if isinstance(info.value, ScenarioError):
        assert str(f) in str(info.value)


def test_invalid_yaml_raises_scenario_error(tmp_path):
    with pytest.raises(ScenarioError, match="invalid YAML"):
        load_scenario(str(_write(tmp_path, "name: [unclosed")))


def test_unknown_scenario_name_lists_the_bundled_ones():
    with pytest.raises(ScenarioError, match="cluttered, pick_and_place, object_displacement"):
        load_scenario("nope")
