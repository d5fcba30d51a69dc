import math

import numpy as np
import pytest

from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.planning.recovery.deadline import Deadline
from mpv_planner.planning.recovery.dedup import SAME_STATE, merge_repeats


class _Clock:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def test_a_deadline_expires_after_its_time_and_says_what_is_left():
    clock = _Clock()
    d = Deadline.after(2.0, clock)
    assert not d() and not d.expired() and d.remaining() == pytest.approx(2.0)
    clock.t += 2.5
    assert d() and d.expired() and d.remaining() == pytest.approx(-0.5)


def test_never_and_none_do_not_expire():
    for d in (Deadline.never(), Deadline.after(None), Deadline.after(math.inf)):
        assert not d.expired() and d.remaining() == math.inf and d.budget(3.0) == 3.0


def test_or_stops_at_the_sooner_and_within_caps_a_budget():
    clock = _Clock()
    late, soon = Deadline.after(10.0, clock), Deadline.after(1.0, clock)
    assert (late | soon).remaining() == pytest.approx(1.0)
    assert late.within(0.5).remaining() == pytest.approx(0.5)
    assert late.within(20.0).remaining() == pytest.approx(10.0)
    assert late.budget(4.0) == 4.0 and soon.budget(4.0) == pytest.approx(1.0)


def test_a_stop_condition_ends_a_deadline_early_and_composes():
    flag = {"stop": False}
    d = Deadline.never() | Deadline(stops=(lambda: flag["stop"],))
    assert not d.expired()
    flag["stop"] = True
    assert d.expired() and d.remaining() == math.inf


def test_merge_repeats_drops_only_states_closer_than_the_tolerance():
    cs = ConfigurationSpace.from_robot(RobotModel.from_name("planar_3dof"))
    x = np.array([0.1, 0.2, 0.3])
    X = np.array([x, x + SAME_STATE / 4, x + [0.0, 0.0, 1e-9], x + [0.0, 0.0, 1e-9]])
    out = merge_repeats(cs, X)
    np.testing.assert_array_equal(out, X[[0, 2]])
    assert merge_repeats(cs, X[:1]) is not None and len(merge_repeats(cs, X[:1])) == 1
