"""Tests of mpv_planner.ros.recording: MCAP files read back with the mcap reader.

Every message type the demo records (nested types included) goes in and must come out with
the same topic, type and field values.
"""

from __future__ import annotations

import array

import numpy as np
import pytest

pytest.importorskip("rclpy")
pytest.importorskip("mcap_ros2")

from builtin_interfaces.msg import Duration  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue  # noqa: E402
from mcap.reader import make_reader  # noqa: E402
from mcap_ros2.decoder import DecoderFactory  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import String  # noqa: E402
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint  # noqa: E402
from visualization_msgs.msg import Marker, MarkerArray  # noqa: E402

from mpv_planner.ros.recording import McapRecorder, find_msg_file, message_definition  # noqa: E402


def plain(m):
    """A message (rclpy or decoded) as nested dicts / lists of Python values."""
    if hasattr(type(m), "get_fields_and_field_types"):
        out = {}
        for f, typ in type(m).get_fields_and_field_types().items():
            v = plain(getattr(m, f))
            if typ == "float":  # float32 on the wire: compare at that precision
                v = float(np.float32(v))
            elif typ.startswith(("sequence<float>", "float[")):
                v = [float(np.float32(x)) for x in v]
            out[f] = v
        return out
    if hasattr(m, "__slots__") and not isinstance(m, (str, bytes)):
        return {f: plain(getattr(m, f)) for f in m.__slots__}
    if isinstance(m, (list, tuple, array.array, np.ndarray)):
        return [plain(x) for x in m]
    if isinstance(m, (bytes, bytearray)):  # rclpy's byte fields; decoded as ints
        return m[0] if len(m) == 1 else list(m)
    if isinstance(m, (np.floating, float)):
        return float(m)
    if isinstance(m, (np.integer, int)) and not isinstance(m, bool):
        return int(m)
    return m


class Decoded:
    """One message of an MCAP file: its channel, schema, record and decoded message."""

    def __init__(self, schema, channel, message, ros_msg):
        self.schema, self.channel, self.message, self.ros_msg = schema, channel, message, ros_msg


def read_back(path):
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [Decoded(*x) for x in reader.iter_decoded_messages(log_time_order=True)]


def sample_messages():
    traj = JointTrajectory(joint_names=["joint1", "joint2"])
    traj.header.frame_id = "base_link"
    traj.points = [
        JointTrajectoryPoint(positions=[0.0, 0.5], time_from_start=Duration(sec=0, nanosec=0)),
        JointTrajectoryPoint(positions=[0.25, -0.5], velocities=[0.1, 0.2], time_from_start=Duration(sec=1)),
    ]
    status = DiagnosticArray(
        status=[DiagnosticStatus(level=DiagnosticStatus.WARN, name="recovery", values=[KeyValue(key="k", value="v")])]
    )
    marker = Marker(ns="obstacles", id=3, type=Marker.CUBE, action=Marker.ADD, text="box")
    marker.scale.x, marker.pose.position.y, marker.color.a = 0.2, -1.5, 1.0
    js = JointState(name=["joint1"], position=[0.125])
    js.header.stamp.sec, js.header.stamp.nanosec = 12, 345
    return [
        ("/robot_description", String(data="<robot name='r'/>")),
        ("/mpv_planner/trajectory", traj),
        ("/mpv_planner/status", status),
        ("/mpv_planner/markers", MarkerArray(markers=[marker])),
        ("/joint_states", js),
        ("/mpv_planner/trajectory", JointTrajectory(joint_names=["joint1"])),
    ]


def test_recorded_messages_read_back_with_their_topics_types_and_values(tmp_path):
    sent = sample_messages()
    path = tmp_path / "sub" / "rec.mcap"
    with McapRecorder(str(path)) as rec:
        for i, (topic, msg) in enumerate(sent):
            rec.write(topic, msg, 1_000_000_000 + i)
    back = read_back(path)
    assert [(m.channel.topic, m.schema.name) for m in back] == [
        (t, f"{type(msg).__module__.split('.')[0]}/msg/{type(msg).__name__}") for t, msg in sent
    ]
    assert [m.message.log_time for m in back] == [1_000_000_000 + i for i in range(len(sent))]
    for (_, msg), m in zip(sent, back):
        assert plain(m.ros_msg) == plain(msg)
    assert [m.message.sequence for m in back if m.channel.topic == "/mpv_planner/trajectory"] == [0, 1]


def test_schema_holds_every_nested_definition_once():
    text = message_definition("visualization_msgs", "MarkerArray")
    names = [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]
    assert len(names) == len(set(names))
    for nested in ("visualization_msgs/Marker", "std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose"):
        assert nested in names
    assert text.startswith(find_msg_file("visualization_msgs", "MarkerArray").read_text().rstrip("\n"))


def test_writing_after_close_and_unknown_types_fail_clearly(tmp_path):
    rec = McapRecorder(str(tmp_path / "x.mcap"))
    with pytest.raises(TypeError, match="not a ROS 2 message"):
        rec.write("/x", object(), 0)
    rec.close()
    rec.close()  # idempotent
    with pytest.raises(ValueError, match="closed"):
        rec.write("/x", String(data="a"), 0)
    with pytest.raises(FileNotFoundError, match="no_such_pkg/msg/Nope.msg"):
        find_msg_file("no_such_pkg", "Nope")
