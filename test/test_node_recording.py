"""``record.path``: every published output and every received input goes to the recorder.

The recorder itself (:mod:`mpv_planner.ros.recording`, an MCAP writer) is tested on its
own; here a stand-in with its interface records what the node hands it."""

from __future__ import annotations

import sys
import types

import pytest

pytest.importorskip("rclpy")

from test_node import FRAME, Ros  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.world import Obstacle  # noqa: E402

pytestmark = pytest.mark.ros


class FakeRecorder:
    opened: list[FakeRecorder] = []

    def __init__(self, path: str) -> None:
        self.path, self.written, self.closed = path, [], False
        FakeRecorder.opened.append(self)

    def write(self, topic: str, msg, stamp_ns: int) -> None:
        assert isinstance(stamp_ns, int) and stamp_ns > 0
        self.written.append((topic, type(msg).__name__))

    def close(self) -> None:
        self.closed = True


@pytest.fixture
def fake_recording(monkeypatch):
    module = types.ModuleType("mpv_planner.ros.recording")
    module.McapRecorder = FakeRecorder
    monkeypatch.setitem(sys.modules, "mpv_planner.ros.recording", module)
    FakeRecorder.opened.clear()
    return FakeRecorder


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


def test_record_path_records_outputs_and_inputs_and_closes_with_the_node(ros, fake_recording, tmp_path):
    path = str(tmp_path / "run.mcap")
    with ros.session(record__path=path) as (node, client):
        assert client.rank()[0] and client.query()[0]
        n = len(client.trajectories)
        client.obstacles.publish(mm.create_obstacle_markers([Obstacle("rec", "sphere", (0.04,), (0, 2, 0.1))], FRAME))
        client.faults.publish(mm.create_joint_faults([]))
        assert client.wait(lambda: len(client.trajectories) > n)
        (recorder,) = fake_recording.opened
        assert recorder.path == path
        ns = node.get_fully_qualified_name()
        topics = {t for t, _ in recorder.written}
        assert {f"{ns}/trajectory", f"{ns}/status", f"{ns}/markers", f"{ns}/obstacles"} <= topics
        assert client.wait(lambda: f"{ns}/joint_faults" in {t for t, _ in recorder.written}, 10.0)
        assert (f"{ns}/obstacles", "MarkerArray") in recorder.written
    assert recorder.closed


def test_without_record_path_nothing_is_recorded(ros, fake_recording):
    with ros.session() as (_, client):
        assert client.rank()[0]
    assert fake_recording.opened == []
