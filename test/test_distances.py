"""The compiled polyline distances of the reference against brute-force numpy references."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.kernels import search as kernels
from mpv_planner.model.scenario import load_scenario
from mpv_planner.planning.distances import directed_hausdorff, distance_to_polyline, nearest_points
from mpv_planner.planning.diverse import discrete_frechet

CS = load_scenario("pick_and_place").setup().cspace  # a continuous base yaw and bounded joints


def _brute_nearest(cs, Y, x):
    """(distance, point) of the nearest point of Y to x, by the closed form on every segment in numpy."""
    best, point = np.inf, None
    for a, b in zip(Y[:-1], Y[1:], strict=True):
        d = cs.difference(a, b)
        v = cs.difference(a, x)
        dd = float(d @ d)
        t = float(np.clip(v @ d / dd, 0.0, 1.0)) if dd > 0 else 0.0
        r = float(np.linalg.norm(v - t * d))
        if r < best:
            best, point = r, cs.interpolate(a, b, t)
    return best, point


def _paths(seed, m, k):
    rng = np.random.default_rng(seed)
    lo, hi = CS.lower, CS.upper
    return rng.uniform(lo, hi, (m, CS.dim)), rng.uniform(lo, hi, (k, CS.dim))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(2, 12), k=st.integers(1, 20))
def test_polyline_distance_and_nearest_point_match_the_closed_form_per_segment(seed, m, k):
    Y, X = _paths(seed, m, k)
    dist = distance_to_polyline(CS, X, Y)
    near = nearest_points(CS, Y, X)
    for i, x in enumerate(X):
        d, p = _brute_nearest(CS, Y, x)
        assert abs(dist[i] - d) < 1e-9
        assert abs(float(CS.distance(near[i], x)) - d) < 1e-9
        np.testing.assert_allclose(CS.difference(p, near[i]), 0.0, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(1, 12), k=st.integers(1, 30))
def test_directed_hausdorff_is_the_largest_distance_to_the_polyline(seed, m, k):
    Y, X = _paths(seed, m, k)
    expected = float(max(_brute_nearest(CS, Y, x)[0] for x in X)) if m > 1 else float(CS.distance(X, Y[0]).max())
    assert abs(directed_hausdorff(CS, X, Y) - expected) < 1e-9


def test_directed_hausdorff_of_a_path_on_the_polyline_is_zero():
    Y, _ = _paths(3, 6, 1)
    X = np.vstack([CS.interpolate(a, b, np.linspace(0, 1, 7)) for a, b in zip(Y[:-1], Y[1:], strict=True)])
    assert directed_hausdorff(CS, X, Y) < 1e-9


def _frechet_table(cs, P, Q):
    """Eiter and Mannila's coupling table in numpy, distances by ``cs.distance``."""
    d = cs.distance(P[:, None, :], Q[None, :, :])
    ca = np.empty_like(d)
    for i in range(len(P)):
        for j in range(len(Q)):
            if i == 0 and j == 0:
                prev = -np.inf
            elif i == 0:
                prev = ca[0, j - 1]
            elif j == 0:
                prev = ca[i - 1, 0]
            else:
                prev = min(ca[i - 1, j], ca[i - 1, j - 1], ca[i, j - 1])
            ca[i, j] = max(d[i, j], prev)
    return ca[-1, -1]


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(1, 15), k=st.integers(1, 15))
def test_frechet_in_the_cspace_metric_equals_the_coupling_table(seed, m, k):
    P, Q = _paths(seed, m, k)
    expected = _frechet_table(CS, P, Q)
    assert abs(discrete_frechet(P, Q, CS.continuous) - expected) < 1e-9
    assert abs(kernels.discrete_frechet(P, Q, CS.continuous) - expected) < 1e-9
