"""``mpv demo --ros``: the planner node and the scripted fault injector in one process.

One demo run of the ``cluttered`` scenario (module fixture, a few seconds) serves every
test: what it printed and which executor spun which node.
"""

from __future__ import annotations

import contextlib
import io

import pytest

pytest.importorskip("rclpy")

from rclpy.executors import Executor  # noqa: E402

from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros import demo as ros_demo  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def demo():
    """``(exit code, stdout, [(executor, node name)])`` of ``mpv demo --ros cluttered``."""
    spun: list[tuple[Executor, str]] = []
    add_node = Executor.add_node

    def recording_add_node(self, node):
        spun.append((self, node.get_name()))
        return add_node(self, node)

    out = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(out):
        mp.setattr(Executor, "add_node", recording_add_node)
        code = ros_demo.run_ros_demo(["cluttered"])
    return code, out.getvalue(), spun


def test_demo_republishes_a_trajectory_after_every_message_of_the_scenario(demo):
    code, out, _ = demo
    assert code == 0, out
    messages = out.count("trajectory received")
    assert messages >= 1 and f"message {messages}/{messages}: trajectory received" in out, out
    row = next(line for line in out.splitlines() if line.startswith("cluttered "))
    changes, trajectories = row.split()[1:3]
    assert (int(changes), int(trajectories)) == (len(load_scenario("cluttered").changes), messages)
    assert "median fault-message-to-trajectory latency: cluttered" in out


def test_demo_spins_the_planner_and_the_injector_on_separate_executors(demo):
    _, _, spun = demo
    executors = {name: executor for executor, name in spun}
    assert set(executors) == {"mpv_planner", "mpv_fault_injector"}, spun
    assert executors["mpv_planner"] is not executors["mpv_fault_injector"]
    assert isinstance(executors["mpv_planner"], HandOffExecutor), "no busy-looping rclpy MultiThreadedExecutor"


def test_demo_with_an_unknown_scenario_fails_before_any_ros_set_up(capsys):
    assert ros_demo.run_ros_demo(["no_such_scenario"]) == 2
    assert "no_such_scenario" in capsys.readouterr().err
