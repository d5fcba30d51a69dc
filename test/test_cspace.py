import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.errors import ConfigurationError, CSpaceError, UnknownJointError
from mpv_planner.model.cspace import ConfigurationSpace, wrap_angle


def _cs():
    return ConfigurationSpace(
        joint_names=("a", "b", "c", "d"),
        lower=[-1.0, -2.0, 0.0, -math.pi],
        upper=[1.0, 2.0, 0.5, math.pi],
        continuous=[False, False, False, True],
    )


def _state(cs):
    return (cs.locked.copy(), cs.limited.copy(), cs.version, cs.bounds())


def test_locked_joint_is_removed_from_the_reduced_space_and_held_on_lift():
    cs = _cs()
    cs.lock("b", 0.7)
    assert cs.free_joints == ("a", "c", "d")
    q = np.array([0.1, -1.5, 0.2, 3.0])
    r = cs.project(q)
    np.testing.assert_allclose(r, [0.1, 0.2, 3.0])
    np.testing.assert_allclose(cs.lift(r), [0.1, 0.7, 0.2, 3.0])


@settings(max_examples=50, deadline=None)
@given(st.lists(st.booleans(), min_size=4, max_size=4), st.integers(0, 2**31 - 1))
def test_project_lift_round_trip_for_any_set_of_locked_joints(mask, seed):
    cs = _cs()
    rng = np.random.default_rng(seed)
    for name, locked in zip(cs.joint_names, mask):
        if locked:
            i = cs.index(name)
            cs.lock(name, rng.uniform(cs.nominal_lower[i], cs.nominal_upper[i]))
    Qr = rng.uniform(*cs.reduced_bounds(), size=(7, cs.reduced_dim))
    np.testing.assert_allclose(cs.project(cs.lift(Qr)), Qr)
    Q = cs.lift(Qr)
    for name, v in cs.locked.items():
        np.testing.assert_allclose(Q[:, cs.index(name)], v)
    np.testing.assert_allclose(cs.lift(cs.project(Q)), Q)


def test_limit_restricts_bounds_and_clear_restores():
    cs = _cs()
    cs.limit("a", -0.2, 0.3)
    lo, hi = cs.bounds()
    assert lo[0] == -0.2 and hi[0] == 0.3
    assert not cs.within_bounds(np.array([0.5, 0, 0.1, 0]))
    cs.clear("a")
    assert cs.within_bounds(np.array([0.5, 0, 0.1, 0]))


def test_unknown_joint_lists_valid_names_and_changes_nothing():
    cs = _cs()
    before = _state(cs)
    with pytest.raises(UnknownJointError, match="valid joints: a, b, c, d"):
        cs.lock("zz", 0.0)
    assert _state(cs)[:3] == before[:3]


@pytest.mark.parametrize(
    "call",
    [
        lambda cs: cs.lock("a", 5.0),
        lambda cs: cs.lock("a", float("nan")),
        lambda cs: cs.limit("a", 0.5, -0.5),
        lambda cs: cs.limit("a", -5.0, 0.0),
        lambda cs: cs.limit("b", 0.0, float("inf")),
        lambda cs: cs.lock("a", "x"),
    ],
    ids=["lock_outside_limits", "lock_nan", "lower_gt_upper", "limit_beyond_joint", "limit_inf", "lock_not_number"],
)
def test_bad_edit_raises_cspace_error_and_state_is_unchanged(call):
    cs = _cs()
    cs.lock("c", 0.1)
    before = _state(cs)
    with pytest.raises(CSpaceError):
        call(cs)
    after = _state(cs)
    assert after[:3] == before[:3]
    np.testing.assert_array_equal(after[3][0], before[3][0])


def test_limit_that_excludes_a_lock_is_rejected():
    cs = _cs()
    cs.lock("a", 0.5)
    with pytest.raises(CSpaceError, match="locked"):
        cs.limit("a", -0.5, 0.2)


def test_continuous_distance_and_interpolation_wrap_the_short_way():
    cs = _cs()
    a = np.array([0, 0, 0, math.pi - 0.1])
    b = np.array([0, 0, 0, -math.pi + 0.1])
    assert cs.distance(a, b) == pytest.approx(0.2)
    mid = cs.interpolate(a, b, 0.5)
    assert abs(wrap_angle(mid[3] - math.pi)) < 1e-12


def test_discretize_includes_endpoints_and_respects_resolution():
    cs = _cs()
    a, b = np.zeros(4), np.array([1.0, 1.0, 0.5, 2.0])
    S = cs.discretize(a, b, 0.1)
    np.testing.assert_allclose(S[0], a)
    np.testing.assert_allclose(S[-1], b)
    assert np.all(cs.distance(S[:-1], S[1:]) <= 0.1 + 1e-12)


def test_wrong_shape_or_nan_configuration_raises():
    cs = _cs()
    with pytest.raises(ConfigurationError, match="4 values"):
        cs.check_full(np.zeros(3))
    with pytest.raises(ConfigurationError, match="finite"):
        cs.check_full(np.array([0, np.nan, 0, 0]))


def test_samples_lie_within_current_bounds():
    cs = _cs()
    cs.lock("b", 1.0)
    cs.limit("a", 0.0, 0.1)
    Q = cs.sample(np.random.default_rng(0), 500)
    assert cs.within_bounds(Q).all()
    np.testing.assert_allclose(Q[:, 1], 1.0)


def test_copy_keeps_faults_and_is_independent():
    cs = _cs()
    cs.lock("a", 0.2)
    c = cs.copy()
    c.clear("a")
    assert cs.locked == {"a": 0.2} and c.locked == {}


def _within_bounds_reference(cs, q, tol=1e-9):
    """Per joint, written out: continuous joints (not range-limited) count modulo 2 pi."""
    out = []
    for row in np.atleast_2d(q):
        ok = True
        for i, name in enumerate(cs.joint_names):
            x = row[i]
            if cs.continuous[i] and name not in cs.limited:
                x = (x + math.pi) % (2 * math.pi) - math.pi
            lo, hi = cs.bounds()
            ok &= bool(lo[i] - tol <= x <= hi[i] + tol)
        out.append(ok)
    return np.array(out)


@settings(max_examples=80, deadline=None)
@given(
    st.sampled_from(["none", "lock", "limit"]), st.sampled_from(["none", "lock", "limit"]), st.integers(0, 2**31 - 1)
)
def test_within_bounds_agrees_with_a_per_joint_reference_under_locks_and_limits(fault_b, fault_d, seed):
    cs = _cs()
    rng = np.random.default_rng(seed)
    for name, fault in (("b", fault_b), ("d", fault_d)):
        if fault == "lock":
            cs.lock(name, float(rng.uniform(-1.0, 1.0)))
        elif fault == "limit":
            cs.limit(name, -0.5, 0.8)
    # inside the nominal ranges give or take 0.3, and the continuous joint over several turns
    Q = rng.uniform(cs.nominal_lower - 0.3, cs.nominal_upper + 0.3, size=(200, cs.dim))
    Q[:, 3] = np.concatenate([rng.uniform(-1.2, 1.2, size=100), rng.uniform(-8.0, 8.0, size=100)])
    # states exactly at the lock values, and a full turn away from them
    Q[:50] = cs.constrain(Q[:50])
    Q[25:50, 3] += 2 * math.pi
    np.testing.assert_array_equal(cs.within_bounds(Q), _within_bounds_reference(cs, Q))
    np.testing.assert_array_equal(cs.within_bounds(Q, tol=1e-6), _within_bounds_reference(cs, Q, tol=1e-6))
