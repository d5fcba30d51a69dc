"""``mpv demo --ros``: the planner node and the scripted fault injector in one process.

One recorded demo run of the ``cluttered`` scenario (module fixture, a few seconds) serves
every test: what it printed, which executor spun which node, and its MCAP recording read
back with the mcap reader.
"""

from __future__ import annotations

import contextlib
import io

import pytest

pytest.importorskip("rclpy")

from rclpy.executors import Executor  # noqa: E402

from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros.recording import McapRecorder  # noqa: E402
from mpv_planner.ros_tools import demo as ros_demo  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """``(exit code, stdout, [(executor, node name)], MCAP path, [(topic, msg, stamp)] given to the recorder)``
    of ``mpv demo --ros --record FILE cluttered``."""
    spun: list[tuple[Executor, str]] = []
    add_node = Executor.add_node
    written: list[tuple[str, object, int]] = []
    write = McapRecorder.write

    def recording_add_node(self, node):
        spun.append((self, node.get_name()))
        return add_node(self, node)

    def keeping_write(self, topic, msg, stamp_ns):
        written.append((topic, msg, stamp_ns))
        return write(self, topic, msg, stamp_ns)

    path = tmp_path_factory.mktemp("recording") / "demo.mcap"
    out = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(out):
        mp.setattr(Executor, "add_node", recording_add_node)
        mp.setattr(McapRecorder, "write", keeping_write)
        code = ros_demo.run_ros_demo(["cluttered"], record=str(path))
    return code, out.getvalue(), spun, path, written


def test_demo_republishes_a_trajectory_after_every_message_of_the_scenario(demo):
    code, out, *_ = demo
    assert code == 0, out
    messages = out.count("trajectory received")
    assert messages >= 1 and f"message {messages}/{messages}: trajectory received" in out, out
    row = next(line for line in out.splitlines() if line.startswith("cluttered "))
    changes, trajectories = row.split()[1:3]
    assert (int(changes), int(trajectories)) == (len(load_scenario("cluttered").changes), messages)
    assert "median fault-message-to-trajectory latency: cluttered" in out


def test_demo_prints_the_execution_time_and_vertices_of_every_trajectory(demo):
    import re

    code, out, *_ = demo
    assert code == 0, out
    timed = re.findall(r"execution time (\d+\.\d+) s through (\d+) vertices", out)
    # the query's trajectory, then one per change message, each with the vertices its status names
    assert len(timed) == 1 + out.count("trajectory received"), out
    assert all(float(d) > 0.0 and int(v) >= 2 for d, v in timed), timed
    row = next(line for line in out.splitlines() if line.startswith("cluttered "))
    duration, vertices = timed[-1]
    assert f" {duration} " in row and f" {vertices} " in row, (row, timed[-1])


def test_demo_spins_the_planner_and_the_injector_on_separate_executors(demo):
    _, _, spun, *_ = demo
    executors = {name: executor for executor, name in spun}
    assert set(executors) == {"mpv_planner", "mpv_fault_injector"}, spun
    assert executors["mpv_planner"] is not executors["mpv_fault_injector"]
    assert isinstance(executors["mpv_planner"], HandOffExecutor), "no busy-looping rclpy MultiThreadedExecutor"


def test_demo_with_an_unknown_scenario_fails_before_any_ros_set_up(capsys):
    assert ros_demo.run_ros_demo(["no_such_scenario"]) == 2
    assert "no_such_scenario" in capsys.readouterr().err


def _read(path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [(c.topic, s.name, m.log_time, d) for s, c, m, d in reader.iter_decoded_messages(log_time_order=False)]


def test_recording_holds_the_scenario_topics_with_their_message_types(demo):
    pytest.importorskip("mcap_ros2")
    code, out, _, path, _ = demo
    assert code == 0, out
    types = {topic: name for topic, name, _, _ in _read(path)}
    assert types == {
        "/robot_description": "std_msgs/msg/String",
        "/mpv_planner/obstacles": "visualization_msgs/msg/MarkerArray",  # cluttered adds two obstacles
        "/mpv_planner/joint_faults": "diagnostic_msgs/msg/DiagnosticArray",  # and locks a joint
        "/mpv_planner/trajectory": "trajectory_msgs/msg/JointTrajectory",
        "/mpv_planner/status": "diagnostic_msgs/msg/DiagnosticArray",
        "/mpv_planner/markers": "visualization_msgs/msg/MarkerArray",
        "/joint_states": "sensor_msgs/msg/JointState",
    }
    assert f"recorded to {path}" in out


def test_recorded_messages_decode_to_what_was_published_and_received(demo):
    pytest.importorskip("mcap_ros2")
    from test_recording import plain

    _, out, _, path, written = demo
    back = _read(path)
    # per topic, in order (callbacks of different threads interleave across topics)
    for topic in {t for t, _, _ in written}:
        got = [(stamp, plain(d)) for t, _, stamp, d in back if t == topic]
        assert got == [(stamp, plain(m)) for t, m, stamp in written if t == topic], topic
    assert len(back) == len(written)
    trajectories = [d for t, _, _, d in back if t == "/mpv_planner/trajectory"]
    # the query's trajectory, then one per change message
    assert len(trajectories) == 1 + out.count("trajectory received")
    sent = [d for t, _, _, d in back if t in ("/mpv_planner/obstacles", "/mpv_planner/joint_faults")]
    assert len(sent) == out.count(" sent: ")
    urdf = next(d for t, _, _, d in back if t == "/robot_description").data
    assert urdf == load_scenario("cluttered").urdf_path.read_text()


def test_recorded_joint_states_follow_the_executed_trajectories_to_the_goal(demo):
    pytest.importorskip("mcap_ros2")
    _, _, _, path, _ = demo
    back = _read(path)
    states = [(stamp, d) for t, _, stamp, d in back if t == "/joint_states"]
    stamps = [s for s, _ in states]
    assert stamps == sorted(stamps) and len(stamps) > 10
    for s, d in states:
        assert d.header.stamp.sec * 10**9 + d.header.stamp.nanosec == s
    last = [d for t, _, _, d in back if t == "/mpv_planner/trajectory"][-1]
    final = dict(zip(states[-1][1].name, states[-1][1].position))
    for name, value in zip(last.joint_names, last.points[-1].positions):
        assert final[name] == pytest.approx(value)  # the robot ends where the last recovery ends
    first = [d for t, _, _, d in back if t == "/mpv_planner/trajectory"][0]
    assert list(states[0][1].position) == pytest.approx(list(first.points[0].positions))


def test_recording_plots_as_joint_positions_over_time(demo, tmp_path):
    pytest.importorskip("mcap_ros2")
    from mpv_planner.cli.plotting import plot_recording

    png = plot_recording(demo[3], tmp_path / "rec.png")
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
