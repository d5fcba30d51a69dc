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


# ---------------------------------------------------------------------------- the trajectory group
# per TrajectorySettings field: a valid value other than the default, and bad values with the words
# of the range their message must give
TRAJECTORY_CASES = {
    "max_deviation": (0.0, [(-0.1, ">= 0 [rad]"), ("0.1", ">= 0 [rad]"), (float("nan"), ">= 0 [rad]")]),
    "velocity_scaling": (0.5, [(0.0, "(0, 1]"), (1.5, "(0, 1]"), (True, "(0, 1]")]),
    "acceleration_limit": (1.5, [(0.0, "> 0 [rad/s^2]"), (-2.0, "> 0 [rad/s^2]"), (None, "> 0 [rad/s^2]")]),
}


def _with_trajectory(tmp_path, group: str):
    return _write(tmp_path, GOOD + f"trajectory: {group}\n")


def test_every_trajectory_setting_has_a_scenario_case():
    from dataclasses import fields

    from mpv_planner.model.trajectory_settings import TrajectorySettings

    assert set(TRAJECTORY_CASES) == {f.name for f in fields(TrajectorySettings)}


def test_a_scenario_without_a_trajectory_group_times_with_the_defaults(tmp_path):
    from mpv_planner.model.trajectory_settings import DEFAULT_MAX_DEVIATION, TrajectorySettings

    sc = load_scenario(str(_write(tmp_path, GOOD)))
    assert sc.trajectory == TrajectorySettings() and sc.trajectory.max_deviation == DEFAULT_MAX_DEVIATION


@pytest.mark.parametrize("name", sorted(TRAJECTORY_CASES))
def test_a_valid_trajectory_setting_is_taken_and_the_others_keep_their_defaults(tmp_path, name):
    from mpv_planner.model.trajectory_settings import TrajectorySettings

    value = TRAJECTORY_CASES[name][0]
    sc = load_scenario(str(_with_trajectory(tmp_path, f"{{{name}: {value}}}")))
    assert getattr(sc.trajectory, name) == value != getattr(TrajectorySettings(), name)
    others = {k: v for k, v in sc.trajectory.as_dict().items() if k != name}
    assert others == {k: v for k, v in TrajectorySettings().as_dict().items() if k != name}


@pytest.mark.parametrize(
    ("name", "value", "words"),
    [(n, v, w) for n, (_, bad) in sorted(TRAJECTORY_CASES.items()) for v, w in bad],
    ids=[f"{n}={v!r}" for n, (_, bad) in sorted(TRAJECTORY_CASES.items()) for v, _ in bad],
)
def test_a_bad_trajectory_setting_is_refused_naming_the_file_the_key_and_the_range(tmp_path, name, value, words):
    import yaml

    f = _with_trajectory(tmp_path, yaml.safe_dump({name: value}, default_flow_style=True).strip())
    with pytest.raises(ScenarioError) as e:
        load_scenario(str(f))
    msg = str(e.value)
    assert str(f) in msg and "key 'trajectory'" in msg and name in msg and words in msg, msg


@pytest.mark.parametrize(
    ("key", "field"),
    [("path_tolerance", "max_deviation"), ("max_velocity_scaling_factor", "velocity_scaling")],
)
def test_a_trajectory_key_under_another_name_is_refused_naming_the_setting(tmp_path, key, field):
    f = _with_trajectory(tmp_path, f"{{{key}: 0.5}}")
    with pytest.raises(ScenarioError) as e:
        load_scenario(str(f))
    assert str(f) in str(e.value) and repr(key) in str(e.value) and repr(field) in str(e.value)


def test_an_unknown_trajectory_key_is_refused_listing_the_valid_keys(tmp_path):
    f = _with_trajectory(tmp_path, "{max_deviaton: 0.05}")
    with pytest.raises(ScenarioError, match="unknown key 'max_deviaton'; valid keys: max_deviation, velocity_scaling"):
        load_scenario(str(f))


def test_a_trajectory_group_that_is_not_a_mapping_is_refused(tmp_path):
    with pytest.raises(ScenarioError, match="key 'trajectory' must be a mapping"):
        load_scenario(str(_with_trajectory(tmp_path, "0.1")))


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("planner: {seed: 1, trajectory: {max_deviation: 0.05}}", "top-level group 'trajectory'"),
        ("planner: {seed: 1, max_deviation: 0.05}", "write trajectory: {max_deviation: ...}"),
        ("trajectory.max_deviation: 0.05", "write trajectory: {max_deviation: ...}"),
    ],
    ids=["group-in-planner", "flat-in-planner", "dotted-parameter-name"],
)
def test_trajectory_settings_elsewhere_are_refused_naming_the_trajectory_group(tmp_path, text, words):
    f = _write(tmp_path, GOOD + text + "\n")
    with pytest.raises(ScenarioError) as e:
        load_scenario(str(f))
    assert str(f) in str(e.value) and words in str(e.value), str(e.value)
