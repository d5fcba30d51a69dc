"""ROS message layer: create -> wire -> read round trips and rejection of malformed input.

Every round trip goes through a strictly type-checked copy (``check_fields=True``,
since Jazzy does not check field types by default) and rclpy serialisation, so a
wrongly typed field would fail here instead of arriving as garbage.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

pytest.importorskip("rclpy")

from builtin_interfaces.msg import Duration, Time  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue  # noqa: E402
from rclpy.qos import DurabilityPolicy, HistoryPolicy, ReliabilityPolicy  # noqa: E402
from rclpy.serialization import deserialize_message, serialize_message  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint  # noqa: E402
from visualization_msgs.msg import Marker, MarkerArray  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.errors import MessageError  # noqa: E402
from mpv_planner.model.changes import (  # noqa: E402
    ClearJoint,
    ClearObstacles,
    LimitJoint,
    LockJoint,
    PutObstacle,
    RemoveObstacle,
)
from mpv_planner.model.world import Obstacle, rpy_to_matrix  # noqa: E402
from mpv_planner.planning.trajectory import TimingLimits, time_parameterize  # noqa: E402

pytestmark = pytest.mark.ros

FRAME = "base_link"


# --------------------------------------------------------------------------- helpers


def strict_copy(msg):
    """Rebuild ``msg`` with field type checks on (raises AssertionError on a wrong type)."""
    cls = type(msg)
    new = cls(check_fields=True)
    for field in cls.get_fields_and_field_types():
        value = getattr(msg, field)
        if hasattr(value, "get_fields_and_field_types"):
            value = strict_copy(value)
        elif isinstance(value, list):
            value = [strict_copy(v) if hasattr(v, "get_fields_and_field_types") else v for v in value]
        setattr(new, field, value)
    return new


def wire(msg):
    """``msg`` after a strict type check and a serialise/deserialise round trip."""
    return deserialize_message(serialize_message(strict_copy(msg)), type(msg))


def ros_text(**kw):
    """Strings a ROS string field carries (C strings: no NUL)."""
    return st.text(st.characters(codec="utf-8", exclude_characters="\x00"), **kw)


finite = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)
sizes = st.floats(1e-3, 10.0, allow_nan=False, allow_infinity=False)
joint_names = st.lists(
    st.text(st.characters(codec="ascii", categories=("L", "N", "Pc")), min_size=1, max_size=12),
    min_size=1,
    max_size=6,
    unique=True,
)


@st.composite
def obstacles(draw, name=None):
    shape = draw(st.sampled_from(["box", "sphere", "cylinder"]))
    n = {"box": 3, "sphere": 1, "cylinder": 2}[shape]
    if name is None:
        ns = draw(ros_text(min_size=1, max_size=10).filter(lambda s: mm.markers._split_suffix(s) is None))
        ident = draw(st.integers(-(2**31), 2**31 - 1))
        name = mm.obstacle_name(ns, ident)
    return Obstacle(
        name=name,
        shape=shape,
        size=tuple(draw(sizes) for _ in range(n)),
        xyz=(draw(finite), draw(finite), draw(finite)),
        rpy=(
            draw(st.floats(-math.pi, math.pi)),
            draw(st.floats(-1.5, 1.5)),
            draw(st.floats(-math.pi, math.pi)),
        ),
    )


def assert_same_obstacle(got: Obstacle, want: Obstacle) -> None:
    assert got.name == want.name
    assert got.shape == want.shape
    np.testing.assert_allclose(got.size, want.size, rtol=0, atol=1e-9)
    np.testing.assert_allclose(got.xyz, want.xyz, rtol=0, atol=1e-9)
    np.testing.assert_allclose(got.rotation, want.rotation, rtol=0, atol=1e-9)


def cube(ns="box", id=0, frame=FRAME, action=Marker.ADD):  # noqa: A002
    m = Marker()
    m.header.frame_id = frame
    m.ns, m.id, m.type, m.action = ns, id, Marker.CUBE, action
    m.scale.x, m.scale.y, m.scale.z = 0.1, 0.2, 0.3
    m.pose.position.x, m.pose.position.y, m.pose.position.z = 0.5, 0.0, 0.25
    return m


def array(*markers) -> MarkerArray:
    return MarkerArray(markers=list(markers))


def fault(joint, level, **values) -> DiagnosticArray:
    st_ = DiagnosticStatus(name=joint, level=level)
    st_.values = [KeyValue(key=k, value=v) for k, v in values.items()]
    return DiagnosticArray(status=[st_])


# ----------------------------------------------------------------------------- names


def test_names_are_the_design_names():
    assert mm.NODE_NAME == "mpv_planner"
    assert (mm.OBSTACLES_TOPIC, mm.JOINT_FAULTS_TOPIC, mm.JOINT_STATES_TOPIC) == (
        "~/obstacles",
        "~/joint_faults",
        "/joint_states",
    )
    assert (mm.TRAJECTORY_TOPIC, mm.STATUS_TOPIC, mm.MARKERS_TOPIC) == ("~/trajectory", "~/status", "~/markers")
    assert (mm.RANK_SERVICE, mm.QUERY_SERVICE) == ("~/rank", "~/query")


def test_latched_qos_is_reliable_transient_local_depth_one():
    q = mm.LATCHED_QOS
    assert q.reliability == ReliabilityPolicy.RELIABLE
    assert q.durability == DurabilityPolicy.TRANSIENT_LOCAL
    assert q.history == HistoryPolicy.KEEP_LAST and q.depth == 1


def test_input_qos_is_reliable_transient_local_keeping_bursts_of_a_thousand():
    q = mm.INPUT_QOS
    assert q.reliability == ReliabilityPolicy.RELIABLE
    assert q.durability == DurabilityPolicy.TRANSIENT_LOCAL, "a restarted node gets latched inputs back"
    assert q.history == HistoryPolicy.KEEP_LAST and q.depth == mm.INPUT_DEPTH >= 1000


def test_joint_states_qos_is_best_effort_so_any_publisher_matches():
    q = mm.JOINT_STATES_QOS
    assert q.reliability == ReliabilityPolicy.BEST_EFFORT
    assert q.history == HistoryPolicy.KEEP_LAST and q.depth == 10


# -------------------------------------------------------------------------- identity


@settings(max_examples=50, deadline=None)
@given(st.text(min_size=1, max_size=20))
def test_any_obstacle_name_round_trips_through_its_marker_identity(name):
    ns, ident = mm.marker_identity(name)
    assert -(2**31) <= ident <= 2**31 - 1
    assert mm.obstacle_name(ns, ident) == name


@settings(max_examples=50, deadline=None)
@given(st.text(max_size=10), st.integers(-(2**31), 2**31 - 1))
def test_any_accepted_marker_identity_round_trips_through_its_name(ns, ident):
    try:
        name = mm.obstacle_name(ns, ident)
    except MessageError:
        assume(False)
    assert mm.marker_identity(name) == (ns, ident)


def test_identity_uses_ns_alone_for_id_zero_and_a_suffix_otherwise():
    assert mm.obstacle_name("table", 0) == "table"
    assert mm.obstacle_name("boxes", 7) == "boxes/7"
    assert mm.marker_identity("boxes/7") == ("boxes", 7)
    assert mm.marker_identity("boxes/07") == ("boxes/07", 0)
    assert mm.marker_identity("a/b") == ("a/b", 0)


def test_identity_without_name_or_ambiguous_is_rejected():
    with pytest.raises(MessageError, match="no identity"):
        mm.obstacle_name("", 0)
    with pytest.raises(MessageError, match="ambiguous"):
        mm.obstacle_name("boxes/7", 0)


# ------------------------------------------------------------------------- obstacles


@settings(max_examples=50, deadline=None)
@given(obstacles())
def test_any_obstacle_round_trips_create_read_to_an_equal_obstacle(ob):
    msg = wire(mm.create_obstacle_markers([ob], FRAME))
    changes = mm.read_obstacle_markers(msg, FRAME)
    assert len(changes) == 1 and isinstance(changes[0], PutObstacle)
    assert_same_obstacle(changes[0].obstacle, ob)


@pytest.mark.parametrize("shape", ["box", "sphere", "cylinder"])
@settings(max_examples=50, deadline=None)
@given(data=st.data())
def test_each_shape_marker_round_trips_to_the_same_obstacle(shape, data):
    ob = data.draw(obstacles(name="thing").filter(lambda o: o.shape == shape))
    (change,) = mm.read_obstacle_markers(wire(mm.create_obstacle_markers([ob], FRAME)), FRAME)
    assert_same_obstacle(change.obstacle, ob)


@settings(max_examples=50, deadline=None)
@given(st.floats(-math.pi, math.pi), st.sampled_from([-math.pi / 2, math.pi / 2]), st.floats(-math.pi, math.pi))
def test_orientation_survives_gimbal_lock(roll, pitch, yaw):
    ob = Obstacle("g", "box", (1.0, 2.0, 3.0), rpy=(roll, pitch, yaw))
    (change,) = mm.read_obstacle_markers(mm.create_obstacle_markers([ob], FRAME), FRAME)
    np.testing.assert_allclose(change.obstacle.rotation, ob.rotation, atol=1e-9)


def test_cylinder_marker_round_trips_to_the_same_obstacle():
    ob = Obstacle("pillar/3", "cylinder", (0.05, 1.2), xyz=(0.4, -0.2, 0.6), rpy=(0.3, -0.4, 2.0))
    msg = wire(mm.create_obstacle_markers([ob], FRAME))
    m = msg.markers[0]
    assert (m.ns, m.id, m.type, m.action) == ("pillar", 3, Marker.CYLINDER, Marker.ADD)
    assert (m.scale.x, m.scale.y, m.scale.z) == (0.1, 0.1, 1.2)
    (change,) = mm.read_obstacle_markers(msg, FRAME)
    assert_same_obstacle(change.obstacle, ob)


def test_sphere_scale_is_the_diameter():
    m = cube("ball")
    m.type = Marker.SPHERE
    m.scale.x = m.scale.y = m.scale.z = 0.4
    (change,) = mm.read_obstacle_markers(array(m), FRAME)
    assert change.obstacle.shape == "sphere" and change.obstacle.size == (0.2,)


def test_marker_quaternion_is_normalised_and_read_as_urdf_rpy():
    m = cube()
    m.pose.orientation.z, m.pose.orientation.w = 2.0 * math.sin(math.pi / 4), 2.0 * math.cos(math.pi / 4)
    (change,) = mm.read_obstacle_markers(array(m), FRAME)
    np.testing.assert_allclose(change.obstacle.rpy, (0.0, 0.0, math.pi / 2), atol=1e-12)
    np.testing.assert_allclose(change.obstacle.rotation, rpy_to_matrix((0, 0, math.pi / 2)), atol=1e-12)


def test_quaternion_of_rpy_gives_the_urdf_rotation_matrix():
    rpy = (0.3, -0.7, 2.1)
    x, y, z, w = mm.rpy_to_quaternion(*rpy)
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    np.testing.assert_allclose(r, rpy_to_matrix(rpy), atol=1e-12)


def test_delete_and_delete_all_markers_become_remove_and_clear():
    msg = wire(mm.create_obstacle_deletions(["table", "boxes/4"], FRAME))
    assert [(m.ns, m.id, m.action) for m in msg.markers] == [("table", 0, 2), ("boxes", 4, 2)]
    assert mm.read_obstacle_markers(msg, FRAME) == [RemoveObstacle("table"), RemoveObstacle("boxes/4")]
    assert mm.read_obstacle_markers(wire(mm.create_delete_all(FRAME)), FRAME) == [ClearObstacles()]


def test_deletions_with_an_empty_frame_are_accepted():
    d = cube("table", action=Marker.DELETE, frame="")
    c = Marker(action=Marker.DELETEALL)
    assert mm.read_obstacle_markers(array(d, c), FRAME) == [RemoveObstacle("table"), ClearObstacles()]


def test_mixed_array_keeps_marker_order():
    changes = mm.read_obstacle_markers(
        array(Marker(action=Marker.DELETEALL, header=cube().header), cube("a"), cube("b", action=Marker.DELETE)),
        FRAME,
    )
    assert [type(c) for c in changes] == [ClearObstacles, PutObstacle, RemoveObstacle]


def test_marker_in_a_wrong_frame_is_rejected_naming_the_expected_frame():
    with pytest.raises(MessageError, match=r"ns='box', id=0.*'map'.*expected frame_id 'base_link'"):
        mm.read_obstacle_markers(array(cube(frame="map")), FRAME)


def test_marker_with_an_empty_frame_is_rejected():
    with pytest.raises(MessageError, match="expected frame_id 'base_link'"):
        mm.read_obstacle_markers(array(cube(frame="")), FRAME)


def test_deletion_in_a_wrong_frame_is_rejected():
    with pytest.raises(MessageError, match="frame_id"):
        mm.read_obstacle_markers(array(cube(action=Marker.DELETE, frame="map")), FRAME)


def test_marker_with_nan_position_is_rejected():
    m = cube()
    m.pose.position.y = math.nan
    with pytest.raises(MessageError, match=r"ns='box', id=0.*position must be finite"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_with_zero_quaternion_is_rejected():
    m = cube()
    m.pose.orientation.w = 0.0
    with pytest.raises(MessageError, match="quaternion must be non-zero"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_with_nan_quaternion_is_rejected():
    m = cube()
    m.pose.orientation.x = math.nan
    with pytest.raises(MessageError, match="quaternion must be finite"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_with_negative_scale_is_rejected():
    m = cube()
    m.scale.y = -0.2
    with pytest.raises(MessageError, match=r"scale must be positive.*-0\.2"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_with_zero_scale_is_rejected():
    m = cube()
    m.scale.z = 0.0
    with pytest.raises(MessageError, match="scale must be positive"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_sphere_marker_with_unequal_scales_is_rejected():
    m = cube()
    m.type = Marker.SPHERE
    with pytest.raises(MessageError, match="SPHERE needs scale x = y = z"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_cylinder_marker_with_unequal_diameters_is_rejected():
    m = cube()
    m.type = Marker.CYLINDER
    with pytest.raises(MessageError, match="CYLINDER needs scale x = y"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_of_unknown_type_is_rejected_listing_valid_types():
    m = cube()
    m.type = Marker.ARROW
    with pytest.raises(MessageError, match=r"unknown type 0; valid types: CUBE \(1\), SPHERE \(2\), CYLINDER \(3\)"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_with_unknown_action_is_rejected_listing_valid_actions():
    with pytest.raises(MessageError, match=r"unknown action 1; valid actions: ADD/MODIFY \(0\), DELETE \(2\)"):
        mm.read_obstacle_markers(array(cube(action=1)), FRAME)


def test_namespace_delete_all_is_rejected_rather_than_clearing_everything():
    m = Marker(action=Marker.DELETEALL, ns="boxes")
    m.header.frame_id = FRAME
    with pytest.raises(MessageError, match="DELETEALL of one namespace"):
        mm.read_obstacle_markers(array(m), FRAME)


def test_marker_without_identity_is_rejected():
    with pytest.raises(MessageError, match="no identity"):
        mm.read_obstacle_markers(array(cube(ns="")), FRAME)


def test_one_malformed_marker_rejects_the_whole_array():
    bad = cube("b")
    bad.scale.x = math.nan
    with pytest.raises(MessageError, match="ns='b'"):
        mm.read_obstacle_markers(array(cube("a"), bad, cube("c")), FRAME)


# ---------------------------------------------------------------------- joint faults

faults = st.lists(
    st.one_of(
        st.builds(LockJoint, st.sampled_from(["j1", "j2", "elbow"]), st.one_of(st.none(), finite)),
        st.tuples(st.sampled_from(["j1", "wrist_3"]), finite, finite).map(
            lambda t: LimitJoint(t[0], min(t[1], t[2]), max(t[1], t[2]))
        ),
        st.builds(ClearJoint, st.sampled_from(["j1", "shoulder_pan"])),
    ),
    max_size=6,
)


@settings(max_examples=50, deadline=None)
@given(faults)
def test_joint_faults_round_trip(changes):
    msg = wire(mm.create_joint_faults(changes))
    assert mm.read_joint_faults(msg) == changes


def test_received_level_is_one_byte_and_int_levels_are_read_too():
    msg = wire(mm.create_joint_faults([LockJoint("j1", 0.5)]))
    assert msg.status[0].level == DiagnosticStatus.ERROR == b"\x02"
    assert mm.read_joint_faults(fault("j1", 2, mode="locked")) == [LockJoint("j1", None)]
    assert mm.read_joint_faults(fault("j1", 0)) == [ClearJoint("j1")]


def test_lock_without_position_means_current_position():
    assert mm.read_joint_faults(fault("j1", DiagnosticStatus.WARN, mode="locked")) == [LockJoint("j1", None)]


def test_fault_mode_is_case_insensitive_and_extra_keys_are_ignored():
    msg = fault("j1", DiagnosticStatus.ERROR, mode=" Limited ", lower="-0.5", upper="0.5", reason="encoder")
    assert mm.read_joint_faults(msg) == [LimitJoint("j1", -0.5, 0.5)]


def test_stale_fault_level_is_rejected():
    with pytest.raises(MessageError, match="STALE"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.STALE, mode="locked"))


def test_unknown_fault_level_is_rejected():
    with pytest.raises(MessageError, match="unknown level 7"):
        mm.read_joint_faults(fault("j1", b"\x07", mode="locked"))


def test_unknown_fault_mode_is_rejected_listing_valid_modes():
    with pytest.raises(MessageError, match="unknown mode 'broken'; valid modes: locked, limited"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.ERROR, mode="broken"))


def test_fault_without_mode_is_rejected():
    with pytest.raises(MessageError, match="needs key 'mode'"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.ERROR, position="0.1"))


def test_limited_fault_without_lower_is_rejected():
    with pytest.raises(MessageError, match=r"missing \['lower'\]"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.WARN, mode="limited", upper="1.0"))


def test_limited_fault_without_upper_is_rejected():
    with pytest.raises(MessageError, match=r"missing \['upper'\]"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.WARN, mode="limited", lower="1.0"))


def test_limited_fault_with_lower_above_upper_is_rejected():
    with pytest.raises(MessageError, match="lower 1.0 > upper 0.0"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.WARN, mode="limited", lower="1.0", upper="0.0"))


def test_fault_with_non_number_value_is_rejected():
    with pytest.raises(MessageError, match="position must be a number, got 'half'"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.ERROR, mode="locked", position="half"))


def test_fault_with_nan_value_is_rejected():
    with pytest.raises(MessageError, match="upper must be finite"):
        mm.read_joint_faults(fault("j1", DiagnosticStatus.WARN, mode="limited", lower="0", upper="nan"))


def test_fault_with_repeated_key_is_rejected():
    msg = fault("j1", DiagnosticStatus.ERROR, mode="locked")
    msg.status[0].values = list(msg.status[0].values) + [KeyValue(key="mode", value="limited")]
    with pytest.raises(MessageError, match="appears twice"):
        mm.read_joint_faults(msg)


def test_fault_of_unknown_joint_is_rejected_listing_valid_joints_when_given():
    with pytest.raises(MessageError, match="unknown joint 'j9'; valid joints: j1, j2"):
        mm.read_joint_faults(fault("j9", DiagnosticStatus.OK), valid_joints=["j1", "j2"])
    assert mm.read_joint_faults(fault("j9", DiagnosticStatus.OK)) == [ClearJoint("j9")]


def test_fault_without_joint_name_is_rejected():
    with pytest.raises(MessageError, match="needs the joint"):
        mm.read_joint_faults(fault("", DiagnosticStatus.OK))


def test_only_joint_changes_can_be_written_as_faults():
    with pytest.raises(MessageError, match="ClearObstacles"):
        mm.create_joint_faults([ClearObstacles()])


# ----------------------------------------------------------------------- joint state


@settings(max_examples=50, deadline=None)
@given(
    joint_names.flatmap(
        lambda names: st.tuples(st.just(names), st.lists(finite, min_size=len(names), max_size=len(names)))
    )
)
def test_joint_states_round_trip(names_positions):
    names, positions = names_positions
    msg = wire(mm.create_joint_state(names, positions))
    np.testing.assert_array_equal(mm.read_joint_state(msg, names), positions)
    np.testing.assert_array_equal(mm.read_joint_state(msg, names[::-1]), positions[::-1])


def test_joint_state_is_read_in_the_requested_order_ignoring_other_joints():
    msg = JointState(name=["gripper", "j2", "j1"], position=[0.04, 2.0, 1.0])
    np.testing.assert_array_equal(mm.read_joint_state(msg, ["j1", "j2"]), [1.0, 2.0])


def test_joint_state_missing_a_joint_is_rejected():
    msg = JointState(name=["j1"], position=[1.0])
    with pytest.raises(MessageError, match=r"lacks joint\(s\) \['j2'\]; it has: j1"):
        mm.read_joint_state(msg, ["j1", "j2"])


def test_joint_state_with_nan_position_is_rejected():
    msg = JointState(name=["j1", "j2"], position=[1.0, math.nan])
    with pytest.raises(MessageError, match="'j2' must be finite"):
        mm.read_joint_state(msg, ["j1", "j2"])


def test_joint_state_with_fewer_positions_than_names_is_rejected():
    with pytest.raises(MessageError, match="2 names but 1 positions"):
        mm.read_joint_state(JointState(name=["j1", "j2"], position=[1.0]), ["j1"])


def test_joint_state_naming_a_joint_twice_is_rejected():
    with pytest.raises(MessageError, match="twice"):
        mm.read_joint_state(JointState(name=["j1", "j1"], position=[1.0, 2.0]), ["j1"])


def test_joint_state_parts_split_planning_held_and_unknown_joints():
    msg = JointState(
        name=["other_robot_j1", "finger", "j2", "finger_mimic", "j1"],
        position=[9.0, 0.03, 2.0, 0.03, 1.0],
        velocity=[0.0, 0.0, 0.2, 0.0, 0.1],
    )
    parts = mm.read_joint_state_parts(msg, ["j1", "j2"], ["finger"], {"finger_mimic"})
    np.testing.assert_array_equal(parts.position, [1.0, 2.0])
    np.testing.assert_array_equal(parts.velocity, [0.1, 0.2])
    assert dict(parts.held) == {"finger": 0.03}
    assert parts.unknown == ("other_robot_j1",), "a mimic joint is the robot's, not unknown"


def test_joint_state_parts_of_a_message_without_planning_joints_carry_only_the_held_ones():
    parts = mm.read_joint_state_parts(JointState(name=["finger"], position=[math.nan]), ["j1", "j2"], ["finger"])
    assert parts.position is None and parts.velocity is None and parts.unknown == ()
    assert math.isnan(parts.held["finger"]), "a held value is checked by the caller against the limits"


def test_joint_state_parts_with_some_planning_joints_missing_are_rejected():
    with pytest.raises(MessageError, match=r"lacks joint\(s\) \['j2'\]"):
        mm.read_joint_state_parts(JointState(name=["j1", "finger"], position=[1.0, 0.0]), ["j1", "j2"], ["finger"])
    with pytest.raises(MessageError, match="'finger' twice"):
        mm.read_joint_state_parts(JointState(name=["finger", "finger"], position=[0.0, 0.0]), ["j1"], ["finger"])
    with pytest.raises(MessageError, match="2 names but 1 positions"):
        mm.read_joint_state_parts(JointState(name=["j1", "finger"], position=[1.0]), ["j1"], ["finger"])


def test_joint_state_stamp_is_kept():
    msg = wire(mm.create_joint_state(["j1"], [0.0], stamp=Time(sec=5, nanosec=7)))
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (5, 7)


# ------------------------------------------------------------------------ trajectory


@st.composite
def trajectories(draw):
    names = draw(joint_names)
    m = draw(st.integers(0, 8))
    n = len(names)
    steps = draw(st.lists(st.floats(1e-3, 10.0), min_size=m, max_size=m))
    times = np.cumsum(steps) - (steps[0] if steps else 0.0)
    rows = st.lists(st.lists(finite, min_size=n, max_size=n), min_size=m, max_size=m)
    positions = np.array(draw(rows)).reshape(m, n)
    velocities = np.array(draw(rows)).reshape(m, n)
    return names, positions, times, velocities


@settings(max_examples=50, deadline=None)
@given(trajectories())
def test_joint_trajectories_round_trip(traj):
    names, positions, times, velocities = traj
    msg = wire(mm.create_joint_trajectory(names, positions, times, velocities, frame_id="", stamp=Time(sec=3)))
    got_names, got_positions, got_times = mm.read_joint_trajectory(msg)
    assert got_names == tuple(names)
    np.testing.assert_array_equal(got_positions, positions)
    np.testing.assert_allclose(got_times, times, rtol=0, atol=1e-9)
    if len(times):
        np.testing.assert_array_equal(mm.read_joint_trajectory_velocities(msg), velocities)
    else:
        assert mm.read_joint_trajectory_velocities(msg) is None
    assert msg.header.stamp.sec == 3


def test_timed_path_round_trips_as_a_joint_trajectory():
    tr = time_parameterize(np.array([[0.0, 0.0], [1.0, -0.5], [0.2, 0.3]]), TimingLimits([1.0, 2.0], [2.0, 3.0]))
    msg = wire(mm.create_joint_trajectory(["a", "b"], tr.positions, tr.times, tr.velocities))
    names, q, t = mm.read_joint_trajectory(msg)
    assert names == ("a", "b")
    np.testing.assert_array_equal(q, tr.positions)
    np.testing.assert_allclose(t, tr.times, atol=1e-9)
    assert all(len(p.accelerations) == 0 for p in msg.points)


def test_time_from_start_is_seconds_and_nanoseconds():
    msg = mm.create_joint_trajectory(["a"], [[0.0], [1.0]], [0.0, 1.25])
    d = msg.points[1].time_from_start
    assert (d.sec, d.nanosec) == (1, 250_000_000)
    assert mm.read_joint_trajectory_velocities(msg) is None


def test_trajectory_with_decreasing_time_from_start_is_rejected():
    msg = JointTrajectory(joint_names=["a"])
    msg.points = [
        JointTrajectoryPoint(positions=[0.0], time_from_start=Duration(sec=1)),
        JointTrajectoryPoint(positions=[1.0], time_from_start=Duration(sec=0, nanosec=500)),
    ]
    with pytest.raises(MessageError, match="strictly increasing"):
        mm.read_joint_trajectory(msg)


@pytest.mark.parametrize(
    "times",
    [[0.0, 1.0, 1.0], [0.0, 2.0, 1.0], [0.0, 1.0, 1.0 + 1e-11], [-1.0, 0.0, 1.0]],
    ids=["equal", "decreasing", "equal-at-nanoseconds", "negative"],
)
def test_creating_a_trajectory_with_bad_times_is_rejected(times):
    with pytest.raises(MessageError):
        mm.create_joint_trajectory(["a"], [[0.0], [1.0], [2.0]], times)


def test_trajectory_point_with_wrong_width_is_rejected():
    msg = JointTrajectory(joint_names=["a", "b"], points=[JointTrajectoryPoint(positions=[0.0])])
    with pytest.raises(MessageError, match="1 positions for 2 joints"):
        mm.read_joint_trajectory(msg)


def test_creating_a_trajectory_with_mismatched_shapes_is_rejected():
    with pytest.raises(MessageError, match="shape"):
        mm.create_joint_trajectory(["a", "b"], [[0.0], [1.0]], [0.0, 1.0])
    with pytest.raises(MessageError, match="shape"):
        mm.create_joint_trajectory(["a"], [[0.0], [1.0]], [0.0])


def test_duration_conversion_rounds_to_nanoseconds():
    d = mm.to_duration(2.000000001)
    assert (d.sec, d.nanosec) == (2, 1)
    assert mm.from_duration(d) == pytest.approx(2.000000001, abs=1e-12)
    with pytest.raises(MessageError):
        mm.to_duration(math.nan)


# ---------------------------------------------------------------------------- status

entries = st.lists(
    st.builds(
        mm.StatusEntry,
        ros_text(max_size=10),
        st.sampled_from(mm.LEVELS),
        ros_text(max_size=20),
        st.dictionaries(ros_text(max_size=8), ros_text(max_size=8), max_size=4),
    ),
    max_size=5,
)


@settings(max_examples=50, deadline=None)
@given(entries)
def test_status_round_trips(es):
    assert mm.read_status(wire(mm.create_status(es))) == es


def test_status_entry_stringifies_values():
    e = mm.status_entry(
        "recovery",
        "ok",
        "done",
        cost=0.1,
        ok=True,
        bad=False,
        n=3,
        path=[1, 2],
        info={"a": 1.5},
        none=None,
        arr=np.array([1.0, 2.0]),
        method="roadmap",
    )
    assert e.level == "OK"
    assert e.values == {
        "cost": "0.1",
        "ok": "true",
        "bad": "false",
        "n": "3",
        "path": "[1, 2]",
        "info": '{"a": 1.5}',
        "none": "null",
        "arr": "[1.0, 2.0]",
        "method": "roadmap",
    }
    assert json.loads(e.values["info"]) == {"a": 1.5}
    assert float(mm.status_entry("x", "WARN", "", v=1 / 3).values["v"]) == 1 / 3


def test_status_with_unknown_level_is_rejected():
    with pytest.raises(MessageError, match="unknown status level 'FINE'"):
        mm.status_entry("x", "FINE", "")
    with pytest.raises(MessageError, match="unknown level 9"):
        mm.read_status(DiagnosticArray(status=[DiagnosticStatus(name="x", level=b"\x09")]))


def test_status_values_must_be_strings():
    with pytest.raises(MessageError, match="must be strings"):
        mm.create_status([mm.StatusEntry("x", "OK", "", {"n": 3})])


# ----------------------------------------------------------------------- path markers


@settings(max_examples=50, deadline=None)
@given(
    st.lists(
        st.integers(1, 6).flatmap(lambda m: st.lists(st.tuples(finite, finite, finite), min_size=m, max_size=m)),
        max_size=5,
    ),
    st.data(),
)
def test_path_markers_round_trip_with_the_active_path(traces, data):
    traces = [np.array(t) for t in traces]
    active = data.draw(st.one_of(st.none(), st.integers(0, len(traces) - 1)) if traces else st.none())
    msg = wire(mm.create_path_markers(traces, FRAME, active=active))
    got = mm.read_path_markers(msg)
    assert len(got) == len(traces)
    for g, t in zip(got, traces):
        np.testing.assert_array_equal(g, t)
    act = mm.read_active_path(msg)
    if active is None:
        assert act is None
    else:
        assert act[0] == active
        np.testing.assert_array_equal(act[1], traces[active])


def test_path_markers_start_with_delete_all_and_highlight_the_active_path():
    traces = [np.zeros((2, 3)), np.ones((3, 3))]
    msg = mm.create_path_markers(traces, FRAME, active=1)
    first, *rest = msg.markers
    assert first.action == Marker.DELETEALL
    assert [(m.ns, m.id, m.type) for m in rest] == [
        ("ranked_paths", 0, Marker.LINE_STRIP),
        ("ranked_paths", 1, Marker.LINE_STRIP),
        ("active_path", 1, Marker.LINE_STRIP),
    ]
    assert rest[2].scale.x > rest[1].scale.x
    assert (rest[2].color.r, rest[2].color.g, rest[2].color.b) != (rest[1].color.r, rest[1].color.g, rest[1].color.b)
    assert all(m.header.frame_id == FRAME for m in msg.markers)


def test_path_markers_reject_bad_traces_and_active_index():
    with pytest.raises(MessageError, match="shape"):
        mm.create_path_markers([np.zeros((3, 2))], FRAME)
    with pytest.raises(MessageError, match="active path"):
        mm.create_path_markers([np.zeros((3, 3))], FRAME, active=1)


def _segment_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    den = float(ab @ ab)
    t = np.clip((points - a) @ ab / den, 0.0, 1.0) if den > 0 else np.zeros(len(points))
    return np.linalg.norm(points - a - t[:, None] * ab, axis=1)


def _simplify_recursively(pts: np.ndarray, tol: float) -> np.ndarray:
    """Textbook Ramer-Douglas-Peucker, the reference for the batched implementation."""
    if len(pts) < 3:
        return pts
    d = _segment_distances(pts[1:-1], pts[0], pts[-1])
    k = int(np.argmax(d)) + 1
    if d[k - 1] <= tol:
        return pts[[0, -1]]
    return np.vstack([_simplify_recursively(pts[: k + 1], tol)[:-1], _simplify_recursively(pts[k:], tol)])


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 80), st.integers(0, 2**31 - 1), st.sampled_from([0.0, 0.002, 0.01, 0.05]))
def test_simplified_trace_keeps_its_ends_and_every_dropped_point_within_the_tolerance(m, seed, tol):
    trace = np.cumsum(np.random.default_rng(seed).normal(scale=0.01, size=(m, 3)), axis=0)
    out = mm.simplify_trace(trace, tol)
    kept = [int(np.flatnonzero((trace == p).all(axis=1))[0]) for p in out]
    assert kept == sorted(kept) and kept[0] == 0 and kept[-1] == m - 1, "an ordered subset with both ends"
    for i, j in zip(kept, kept[1:]):
        if j > i + 1:
            assert _segment_distances(trace[i + 1 : j], trace[i], trace[j]).max() <= tol
    np.testing.assert_array_equal(out, _simplify_recursively(trace, tol))


def test_simplified_trace_drops_points_on_straight_stretches_and_keeps_corners():
    leg = np.linspace(0.0, 1.0, 50)
    corner = np.vstack([np.c_[leg, 0 * leg, 0 * leg], np.c_[1 + 0 * leg[1:], leg[1:], 0 * leg[1:]]])
    np.testing.assert_allclose(mm.simplify_trace(corner, 0.001), [[0, 0, 0], [1, 0, 0], [1, 1, 0]])
    np.testing.assert_array_equal(mm.simplify_trace(np.ones((1, 3)), 0.01), np.ones((1, 3)))


def test_simplify_trace_rejects_a_bad_trace_or_tolerance():
    with pytest.raises(MessageError, match="shape"):
        mm.simplify_trace(np.zeros((3, 2)), 0.01)
    for tol in (-0.001, float("nan"), float("inf"), "1"):
        with pytest.raises(MessageError, match="tolerance"):
            mm.simplify_trace(np.zeros((3, 3)), tol)


@settings(max_examples=200, deadline=None)
@given(
    st.tuples(*[st.floats(-2.0, 2.0)] * 4).filter(lambda q: math.sqrt(sum(v * v for v in q)) > 1e-3),
)
def test_quaternion_to_rpy_reproduces_the_rotation_of_any_quaternion(q):
    x, y, z, w = np.asarray(q) / np.linalg.norm(q)
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    np.testing.assert_allclose(rpy_to_matrix(mm.quaternion_to_rpy(*q)), r, atol=1e-9)


_text = st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs", "Cc"]), max_size=7)


@st.composite
def _marker(draw) -> Marker:
    from geometry_msgs.msg import Point
    from std_msgs.msg import ColorRGBA

    m = Marker()
    m.header.frame_id = draw(_text)
    m.header.stamp.sec, m.header.stamp.nanosec = draw(st.integers(0, 2**31 - 1)), draw(st.integers(0, 10**9 - 1))
    m.ns = draw(_text)
    m.id = draw(st.integers(-(2**31), 2**31 - 1))
    m.type = draw(st.integers(0, 12))
    m.action = draw(st.integers(0, 3))
    f = st.floats(-1e3, 1e3, allow_nan=False)
    p = m.pose
    p.position.x, p.position.y, p.position.z = draw(f), draw(f), draw(f)
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = draw(f), draw(f), draw(f), draw(f)
    m.scale.x, m.scale.y, m.scale.z = draw(f), draw(f), draw(f)
    m.frame_locked = draw(st.booleans())
    m.points = [Point(x=draw(f)) for _ in range(draw(st.integers(0, 3)))]
    m.colors = [ColorRGBA(r=0.5) for _ in range(draw(st.integers(0, 2)))]
    m.texture_resource, m.text, m.mesh_resource = draw(_text), draw(_text), draw(_text)
    m.texture.header.frame_id, m.texture.format = draw(_text), draw(_text)
    m.texture.data = draw(st.lists(st.integers(0, 255), max_size=5))
    m.mesh_file.filename = draw(_text)
    m.mesh_file.data = draw(st.lists(st.integers(0, 255), max_size=5))
    m.mesh_use_embedded_materials = draw(st.booleans())
    return m


@settings(max_examples=150, deadline=None)
@given(st.lists(_marker(), max_size=6))
def test_cdr_reader_gives_the_fields_rclpy_deserialises(markers):
    from rclpy.serialization import deserialize_message, serialize_message

    msg = MarkerArray(markers=markers)
    data = serialize_message(msg)
    view = mm.read_marker_array_cdr(data)
    back = deserialize_message(data, MarkerArray)
    assert view is not None and len(view.markers) == len(back.markers)
    for v, m in zip(view.markers, back.markers):
        assert (v.header.frame_id, v.ns, v.id, v.type, v.action) == (m.header.frame_id, m.ns, m.id, m.type, m.action)
        p, o = m.pose.position, m.pose.orientation
        assert tuple(v.pose.position) == (p.x, p.y, p.z) and tuple(v.pose.orientation) == (o.x, o.y, o.z, o.w)
        assert tuple(v.scale) == (m.scale.x, m.scale.y, m.scale.z)


def test_cdr_reader_declines_truncated_bytes_and_other_encodings():
    from rclpy.serialization import serialize_message

    data = serialize_message(mm.create_obstacle_markers([Obstacle("a", "sphere", (0.1,), (1, 2, 3))], FRAME))
    assert mm.read_marker_array_cdr(data) is not None
    assert mm.read_marker_array_cdr(data[:-20]) is None, "bytes that end early"
    assert mm.read_marker_array_cdr(b"\x00\x07" + data[2:]) is None, "XCDR2 is left to rclpy"


def test_obstacles_read_from_cdr_equal_those_read_from_the_message():
    from rclpy.serialization import serialize_message

    rng = np.random.default_rng(5)
    obstacles = [
        Obstacle(f"o{i}", shape, size, tuple(rng.uniform(-1, 1, 3)), tuple(rng.uniform(-3, 3, 3)))
        for i, (shape, size) in enumerate([("box", (0.1, 0.2, 0.3)), ("sphere", (0.1,)), ("cylinder", (0.1, 0.5))] * 5)
    ]
    msg = mm.create_obstacle_markers(obstacles, FRAME)
    msg.markers.append(mm.create_obstacle_deletions(["o3"], FRAME).markers[0])
    view = mm.read_marker_array_cdr(serialize_message(msg))
    assert mm.read_obstacle_markers(view, FRAME) == mm.read_obstacle_markers(msg, FRAME)
