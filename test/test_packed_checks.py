"""The packed checker entries (collision/packed.py, kernels/packed.py): one compiled call
per batch gives the numpy version's verdicts, undecided motions, progress and state
counts, for states, coarse-to-fine motions and midpoints."""

from __future__ import annotations

from functools import cache
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.collision import packed
from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ConfigurationError
from mpv_planner.model.scenario import load_scenario

_SCENARIOS = ("cluttered", "pick_and_place", "object_displacement")
"""A planar arm, a mobile manipulator and the PR2 (continuous joints, wrapped)."""


@cache
def _checker(name: str) -> CollisionChecker:
    sc = load_scenario(name)
    setup = sc.setup()
    from mpv_planner.planning.planner import MPVPlanner

    pl = MPVPlanner(setup.robot, setup.world, setup.cspace, sc.settings.replace(seed=1))
    pl.apply(list(sc.changes), current=setup.start)
    return pl.checker


def _motions(chk: CollisionChecker, seed: int, count: int, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """``count`` random motions, some leaving the bounds, some long."""
    cs = chk.cspace
    rng = np.random.default_rng(seed)
    lo, hi = cs.bounds()
    A = cs.constrain(rng.uniform(lo, hi, (count, cs.dim)))
    B = cs.constrain(cs.interpolate(A, rng.uniform(lo - 0.1, hi + 0.1, (count, cs.dim)), rng.uniform(0, reach, count)))
    return A, B


def _compare(chk: CollisionChecker, run) -> None:
    real = packed.applies
    results = []
    for use in (True, False):
        with mock.patch.object(packed, "applies", real if use else (lambda v: False)):
            s0 = chk.stats.states
            results.append((run(), chk.stats.states - s0))
    (a, na), (b, nb) = results
    assert na == nb, "the states counted differ"
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("name", _SCENARIOS)
@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    count=st.integers(0, 40),
    reach=st.floats(0.0, 0.5),
    ends=st.booleans(),
    stop=st.booleans(),
    resume=st.booleans(),
)
def test_packed_motion_checks_give_the_numpy_verdicts_progress_and_counts(name, seed, count, reach, ends, stop, resume):
    chk = _checker(name)
    A, B = _motions(chk, seed, count, reach)
    start = np.random.default_rng(seed).integers(0, 5, count).astype(np.int64) if resume else None

    def run():
        ver = None if start is None else start.copy()
        valid, decided = chk.motions_status(A, B, ends_known_valid=ends, stop_at_first_invalid=stop, verified=ver)
        return valid, decided, (np.zeros(0) if ver is None else ver), chk.midpoints_valid(A, B), chk.are_valid(B)

    _compare(chk, run)


def test_packed_checks_of_a_mesh_robot_decide_undecided_states_with_fcl_as_numpy_does():
    from real_robots import require_example_robot_data

    require_example_robot_data()
    chk = _checker("ur5_range_cut")
    calls = []
    real = chk.validity._with_fcl

    def spy(Q, tables):
        calls.append(len(Q))
        return real(Q, tables)

    A, B = _motions(chk, 7, 60, 0.3)
    with mock.patch.object(chk.validity, "_with_fcl", spy):
        _compare(chk, lambda: (*chk.motions_status(A, B, stop_at_first_invalid=True), chk.midpoints_valid(A, B)))
    assert calls, "no state went to FCL: the test does not reach the resumed rounds"


@pytest.mark.filterwarnings("ignore:invalid value encountered in cast:RuntimeWarning")
def test_a_non_finite_state_is_refused_naming_it_through_the_packed_entries():
    chk = _checker("cluttered")
    A, B = _motions(chk, 1, 3, 0.2)
    B[1, 0] = np.nan
    with pytest.raises(ConfigurationError, match="finite"):
        chk.are_valid(B)
    with pytest.raises(ConfigurationError, match="finite"):
        chk.motions_valid(A, B)
    with pytest.raises(ConfigurationError, match="finite"):
        chk.midpoints_valid(A, B)


def test_the_packed_entries_serve_one_thread_without_padding_only():
    chk = _checker("cluttered")
    assert packed.applies(chk.validity) == (chk.validity._threads() <= 1)
