"""Tests of mpv_planner.planning.metrics: Section VI path metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.errors import ConfigurationError, PlanningError
from mpv_planner.model.cspace import wrap_angle
from mpv_planner.planning.metrics import (
    PathMetrics,
    densify,
    hausdorff,
    min_clearance,
    path_cost,
    path_metrics,
    path_nodes,
    reconfigurations,
    smoothness,
)


def wrapped_difference(a, b):
    return wrap_angle(np.asarray(b) - np.asarray(a))


def wrapped_distance(a, b):
    return np.linalg.norm(wrapped_difference(a, b), axis=-1)


def brute_hausdorff(P: np.ndarray, Q: np.ndarray) -> float:
    def directed(X, Y):
        return max(min(float(np.linalg.norm(x - y)) for y in Y) for x in X)

    return max(directed(P, Q), directed(Q, P))


paths = st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10), st.floats(-10, 10)), min_size=1, max_size=8).map(
    lambda xs: np.array(xs, dtype=float)
)


# ----------------------------------------------------------------------------------
# cost and nodes


def test_path_cost_is_the_polyline_length():
    assert path_cost([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]) == pytest.approx(6.0)
    assert path_cost([[1.0, 2.0]]) == 0.0
    assert path_cost(np.zeros((0, 2))) == 0.0


def test_path_cost_uses_the_wrapped_distance():
    p = np.array([[3.0], [-3.0]])
    assert path_cost(p) == pytest.approx(6.0)
    assert path_cost(p, wrapped_distance) == pytest.approx(2 * math.pi - 6.0)


def test_path_nodes_counts_configurations_or_ids():
    assert path_nodes([4, 7, 9]) == 3
    assert path_nodes(np.zeros((5, 3))) == 5


# ----------------------------------------------------------------------------------
# Hausdorff


def test_hausdorff_of_identical_paths_is_zero():
    p = np.random.default_rng(0).normal(size=(10, 4))
    assert hausdorff(p, p) == 0.0
    assert hausdorff(p, p, resolution=0.05) == pytest.approx(0.0, abs=1e-12)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(paths, paths)
def test_hausdorff_is_symmetric_and_matches_brute_force(P, Q):
    h = hausdorff(P, Q)
    assert h == pytest.approx(hausdorff(Q, P), abs=1e-12)
    assert h == pytest.approx(brute_hausdorff(P, Q), abs=1e-9)


def test_hausdorff_densified_compares_polylines_not_just_vertices():
    P = np.array([[0.0, 0.0], [10.0, 0.0]])
    Q = np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]])
    assert hausdorff(P, Q) == pytest.approx(5.0)  # vertex (5, 0) is far from P's vertices
    assert hausdorff(P, Q, resolution=0.1) == pytest.approx(0.0, abs=1e-9)
    R = np.array([[0.0, 1.0], [10.0, 1.0]])
    assert hausdorff(P, R, resolution=0.5) == pytest.approx(1.0)


def test_densify_keeps_vertices_and_bounds_the_step():
    p = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 2.5]])
    d = densify(p, 0.3)
    steps = np.linalg.norm(np.diff(d, axis=0), axis=1)
    assert steps.max() <= 0.3 + 1e-12
    for v in p:
        assert np.any(np.all(np.isclose(d, v), axis=1))
    assert d[0].tolist() == p[0].tolist() and d[-1].tolist() == p[-1].tolist()


def test_densify_follows_the_given_interpolation_across_the_wrap():
    p = np.array([[3.0], [-3.0]])

    def interp(a, b, t):
        return wrap_angle(a + t[:, None] * wrapped_difference(a, b))

    d = densify(p, 0.05, wrapped_distance, interp)
    assert np.all(np.abs(d) >= 3.0 - 1e-12)  # went through +-pi, not through 0


def test_hausdorff_rejects_bad_input():
    with pytest.raises(ConfigurationError):
        hausdorff(np.zeros((0, 2)), np.zeros((2, 2)))
    with pytest.raises(ConfigurationError, match="dimension"):
        hausdorff(np.zeros((2, 2)), np.zeros((2, 3)))
    with pytest.raises(ConfigurationError, match="resolution"):
        hausdorff(np.zeros((2, 2)), np.zeros((2, 2)), resolution=0.0)


# ----------------------------------------------------------------------------------
# smoothness, clearance, reconfigurations


def test_smoothness_of_a_right_angle_turn_is_half_pi():
    assert smoothness([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]) == pytest.approx(math.pi / 2)


def test_smoothness_of_a_straight_line_is_zero():
    line = np.linspace([0.0, 0.0, 0.0], [1.0, 2.0, 3.0], 7)
    assert smoothness(line) == pytest.approx(0.0, abs=1e-12)
    assert smoothness(line[:2]) == 0.0


def test_smoothness_sums_turns_and_skips_zero_length_segments():
    zigzag = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 1.0], [2.0, 1.0]]
    assert smoothness(zigzag) == pytest.approx(math.pi)
    assert smoothness([[0.0], [1.0], [0.0]]) == pytest.approx(math.pi)  # reversal


def test_smoothness_uses_the_wrapped_difference():
    # 3 -> -3 is a short step forward across the wrap; then on to -2.5: straight
    p = np.array([[3.0], [-3.0], [-2.5]])
    assert smoothness(p) == pytest.approx(math.pi)
    assert smoothness(p, wrapped_difference) == pytest.approx(0.0, abs=1e-12)


def test_min_clearance_and_empty_path():
    assert min_clearance([0.3, 0.1, 0.2]) == pytest.approx(0.1)
    assert math.isnan(min_clearance([]))
    with pytest.raises(ConfigurationError):
        min_clearance([0.1, math.nan])


def test_reconfigurations_is_the_node_count_difference():
    assert reconfigurations([0, 1, 2, 3, 4], [0, 3, 4]) == 2
    assert reconfigurations(np.zeros((3, 2)), np.zeros((5, 2))) == -2


# ----------------------------------------------------------------------------------
# path_metrics


def test_path_metrics_collects_every_metric():
    initial = np.array([[0.0, 0.0], [2.0, 0.0]])
    new = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    m = path_metrics(new, initial, clearances=[0.5, 0.2, 0.4])
    assert isinstance(m, PathMetrics)
    assert m.cost == pytest.approx(2 * math.sqrt(2))
    assert m.nodes == 3
    assert m.hausdorff == pytest.approx(math.sqrt(2))
    assert m.clearance == pytest.approx(0.2)
    assert m.smoothness == pytest.approx(math.pi / 2)
    assert m.reconfigurations == 1
    dense = path_metrics(new, initial, resolution=0.01)
    assert dense.hausdorff == pytest.approx(1.0, abs=0.01)


def test_path_metrics_without_initial_path_or_clearances():
    m = path_metrics(np.array([[0.0], [1.0]]))
    assert math.isnan(m.hausdorff) and math.isnan(m.clearance) and m.reconfigurations is None
    with pytest.raises(PlanningError, match="empty"):
        path_metrics(np.zeros((0, 1)), np.zeros((2, 1)))
