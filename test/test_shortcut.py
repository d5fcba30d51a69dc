"""Shortcutting: validated, cost- and deviation-monotone, time-bounded."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from planar_pillars import PILLARS

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import MpvError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.distances import path_deviation
from mpv_planner.planning.recovery.shortcut import random_shortcut


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _checker(robot, lock=None, obstacles=PILLARS, resolution=0.04):
    cs = ConfigurationSpace.from_robot(robot)
    if lock is not None:
        cs.lock(*lock)
    world = World.from_obstacles(obstacles, frame=robot.root_link)
    return CollisionChecker(robot, world, cs, CheckerSettings(resolution=resolution))


@pytest.fixture(scope="module")
def free(robot):
    return _checker(robot)


@pytest.fixture(scope="module")
def locked(robot):
    return _checker(robot, lock=("joint3", 0.3))


def _walk(checker, rng, steps, scale):
    """A valid zig-zag path (every motion valid at r and the midpoints) from a valid state."""
    cs = checker.cspace
    lo, hi = cs.bounds()
    for _ in range(100):
        q = cs.constrain(rng.uniform(lo, hi))
        if checker.is_valid(q):
            break
    path = [q]
    for _ in range(steps * 4):
        if len(path) > steps:
            break
        nxt = cs.constrain(np.clip(path[-1] + rng.normal(0.0, scale, cs.dim), lo, hi))
        a, b = path[-1][None], nxt[None]
        if checker.is_valid(nxt) and checker.motions_valid(a, b)[0] and checker.midpoints_valid(a, b)[0]:
            path.append(nxt)
    return np.array(path)


def _valid(checker, path):
    return checker.path_valid(path) and bool(checker.midpoints_valid(path[:-1], path[1:]).all())


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), steps=st.integers(2, 25), scale=st.floats(0.1, 0.8), use_ref=st.booleans())
def test_shortcut_is_valid_shorter_no_farther_from_the_reference_and_holds_locked_joints(
    locked, seed, steps, scale, use_ref
):
    rng = np.random.default_rng(seed)
    path = _walk(locked, rng, steps, scale)
    ref = _walk(locked, rng, 6, 0.5) if use_ref else None
    res = random_shortcut(path, locked, reference=ref, time_limit=60.0, rng=np.random.default_rng(seed), max_rounds=50)
    cs = locked.cspace
    out = res.path
    assert _valid(locked, out)
    assert cs.path_length(out) <= cs.path_length(path)
    np.testing.assert_array_equal(out[0], path[0])
    np.testing.assert_array_equal(out[-1], path[-1])
    assert np.all(out[:, cs.index("joint3")] == 0.3)  # bit-exact
    # a subsequence of the input's states, in order
    row = -1
    for x in out:
        row += 1 + int(np.flatnonzero((path[row + 1 :] == x).all(axis=1))[0])
    assert res.shortcuts == 0 if len(out) == len(path) else res.shortcuts >= 1
    if ref is not None:
        assert res.deviation_before == path_deviation(cs, path, ref, locked.resolution)
        assert res.deviation_after == path_deviation(cs, out, ref, locked.resolution)
        assert res.deviation_after <= res.deviation_before


def test_shortcut_straightens_a_zigzag_in_free_space(robot):
    chk = _checker(robot, obstacles=[])
    xs = np.linspace(0.0, 1.0, 9)
    path = np.column_stack([xs, 0.2 * (np.arange(9) % 2), np.zeros(9)])
    res = random_shortcut(path, chk, time_limit=60.0, rng=np.random.default_rng(0), max_rounds=100)
    np.testing.assert_array_equal(res.path, path[[0, -1]])
    assert res.shortcuts >= 1


def test_shortcut_never_cuts_through_an_obstacle(robot, free):
    # around a disc of C-space that is invalid: a straight motion from end to end crosses it
    rng = np.random.default_rng(5)
    cs = free.cspace
    for _ in range(20):
        path = _walk(free, rng, 20, 0.6)
        res = random_shortcut(path, free, time_limit=60.0, rng=rng, max_rounds=50)
        assert _valid(free, res.path)
        if not (free.motions_valid(path[:1], path[-1:])[0] and free.midpoints_valid(path[:1], path[-1:])[0]):
            assert len(res.path) > 2
        assert cs.path_length(res.path) <= cs.path_length(path)


def test_shortcut_with_the_path_as_its_own_reference_keeps_every_corner(robot):
    chk = _checker(robot, obstacles=[])
    xs = np.linspace(0.0, 1.0, 7)
    path = np.column_stack([xs, 0.3 * (np.arange(7) % 2), np.zeros(7)])
    res = random_shortcut(path, chk, reference=path, time_limit=60.0, rng=np.random.default_rng(0), max_rounds=100)
    # every shortcut would leave the corners farther than 0 from the path itself
    np.testing.assert_array_equal(res.path, path)
    assert res.shortcuts == 0 and res.deviation_after == res.deviation_before == pytest.approx(0.0, abs=1e-12)


def test_shortcut_is_deterministic_with_a_seed(locked):
    path = _walk(locked, np.random.default_rng(11), 25, 0.5)
    ref = _walk(locked, np.random.default_rng(12), 8, 0.5)
    a = random_shortcut(path, locked, reference=ref, time_limit=60.0, rng=np.random.default_rng(3), max_rounds=30)
    b = random_shortcut(path, locked, reference=ref, time_limit=60.0, rng=np.random.default_rng(3), max_rounds=30)
    np.testing.assert_array_equal(a.path, b.path)
    assert (a.shortcuts, a.rounds) == (b.shortcuts, b.rounds)


def test_time_limit_zero_returns_the_input(locked):
    path = _walk(locked, np.random.default_rng(4), 15, 0.5)
    res = random_shortcut(path, locked, time_limit=0.0, rng=np.random.default_rng(0))
    np.testing.assert_array_equal(res.path, path)
    assert res.rounds == 0 and res.shortcuts == 0


def test_time_limit_stops_the_pass_by_the_clock(robot):
    chk = _checker(robot, obstacles=[])
    xs = np.linspace(0.0, 2.0, 40)
    path = np.column_stack([xs, 0.1 * (np.arange(40) % 2), np.zeros(40)])
    ticks = itertools.count()
    # with the path as its own reference no shortcut is taken, so only the clock (or the
    # round limit) ends the pass before _STALL rounds
    kw = {"reference": path, "rng": np.random.default_rng(0)}
    res = random_shortcut(path, chk, time_limit=3.5, clock=lambda: float(next(ticks)), **kw)
    # the clock reads 0 at the start and advances one second per reading: rounds at 1, 2, 3
    assert res.rounds == 3
    assert random_shortcut(path, chk, time_limit=60.0, max_rounds=2, **kw).rounds == 2


def test_bad_time_limit_names_it(locked):
    with pytest.raises(MpvError, match="time_limit"):
        random_shortcut(np.zeros((2, 3)), locked, time_limit=-1.0, rng=np.random.default_rng(0))


def test_shortcut_settings_are_validated_by_name():
    assert PlannerSettings().recovery.shortcut is False
    with pytest.raises(MpvError, match="shortcut"):
        PlannerSettings.from_dict({"recovery": {"shortcut": 1}})  # an int is not a bool
    with pytest.raises(MpvError, match="shortcut_time"):
        PlannerSettings.from_dict({"recovery": {"shortcut_time": 0.0}})
    with pytest.raises(MpvError, match="shortcut_time"):
        PlannerSettings.from_dict({"recovery": {"shortcut_time": "fast"}})
    assert PlannerSettings.from_dict({"recovery": {"shortcut": True, "shortcut_time": 1}}).recovery.shortcut_time == 1.0


def _recovery(robot, shortcut_on):
    from mpv_planner.model.changes import AddObstacle
    from mpv_planner.planning.planner import MPVPlanner

    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles(PILLARS, frame=robot.root_link)
    s = PlannerSettings.from_dict(
        {
            "seed": 2,
            "roadmap": {"samples": 500},
            "ranking": {"max_paths": 15},
            "recovery": {"shortcut": shortcut_on, "shortcut_time": 5.0},
            "collision": {"resolution": 0.02},
        }
    )
    p = MPVPlanner(robot, world, cs, s)
    start, goal = np.array([0.0, 0.0, 0.0]), np.array([2.9, 0.0, 0.0])
    p.rank(start, goal)
    top = p.initial_path()
    tip = robot.fk_rp(cs.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    return p, p.recover(census=False)


def test_recovery_with_shortcut_is_valid_no_longer_and_no_farther_than_without(robot):
    _, off = _recovery(robot, False)
    p, on = _recovery(robot, True)
    assert off.success and on.success and off.method == on.method
    assert off.shortcuts == 0 and off.shortcut_time_s == 0.0
    half = CollisionChecker(
        p.robot, p.world, p.cspace, CheckerSettings(resolution=p.checker.resolution / 2), allowed=p.checker.allowed
    )
    assert half.path_valid(on.path)
    assert on.cost <= off.cost and on.deviation <= off.deviation
    np.testing.assert_array_equal(on.path[[0, -1]], off.path[[0, -1]])
    assert on.deviation == path_deviation(p.cspace, on.path, on.reference, p.checker.resolution)
    assert (on.shortcuts > 0) == (len(on.path) < len(off.path))
