"""Tests of mpv_planner.planning.ranking: Algorithm 1, Propositions 1-3."""

from __future__ import annotations

import numpy as np
import pytest

from mpv_planner.errors import PlanningError, RoadmapError
from mpv_planner.planning.ranking import expansive_edges, rank_paths, visibility_scores

K = 5
D = 2.0
N = 12
NODES = np.zeros((N, 2))
NODES[0] = [0.0, 0.0]  # start
NODES[5] = [2.0, 0.0]  # goal, |start - goal| = 2 = D

#                   id: pair     weight
EDGE_LIST = [
    ((0, 1), 1.0),  # 0  path A: 0-1-5, cost 2
    ((1, 5), 1.0),  # 1
    ((0, 2), 1.4),  # 2  path B: 0-2-5, cost 2, one long edge
    ((2, 5), 0.6),  # 3
    ((0, 3), 1.0),  # 4  path C: 0-3-4-5, cost 3
    ((3, 4), 1.0),  # 5
    ((4, 5), 1.0),  # 6
    ((0, 6), 1.0),  # 7  path E: 0-6-5, cost 2 (same geometry as A)
    ((6, 5), 1.0),  # 8
    ((0, 7), 1.25),  # 9  path F: 0-7-5, cost 2.5
    ((7, 5), 1.25),  # 10
    ((8, 9), 0.1),  # 11 filler
    ((9, 10), 0.1),  # 12 filler
]
EDGES = np.array([e for e, _ in EDGE_LIST])
WEIGHTS = np.array([w for _, w in EDGE_LIST])
A, B, C, E, F = [0, 1, 5], [0, 2, 5], [0, 3, 4, 5], [0, 6, 5], [0, 7, 5]


def visibility(**j_of_node: int) -> np.ndarray:
    j = np.full(N, K, dtype=np.int64)  # fully visible: score 0
    for key, value in j_of_node.items():
        j[int(key[1:])] = value
    return j


def rank(paths, j=None, **kwargs):
    return rank_paths(paths, NODES, EDGES, WEIGHTS, visibility() if j is None else j, K, D, **kwargs)


def test_cost_decides_first_even_against_visibility_and_expansiveness():
    # the long path C has the lowest-visibility nodes, F the longest edges; cost wins
    j = visibility(n3=1, n4=1)
    r = rank([C, F, A], j)
    assert [r.paths[i] for i in range(3)] == [A, F, C]
    assert r.order.tolist() == [2, 1, 0]
    np.testing.assert_allclose(r.cost, [2.0, 2.5, 3.0])
    assert r.visibility_score.tolist() == [0, 0, 8]


def test_equal_cost_is_broken_by_visibility():
    # A and E have the same cost and edge lengths; node 6 (on E) has low visibility
    j = visibility(n1=4, n6=2)  # scores K - j: 1 for node 1, 3 for node 6
    for paths in ([A, E], [E, A]):
        r = rank(paths, j)
        assert r.paths == [E, A]
        assert r.visibility_score.tolist() == [3, 1]


def test_visibility_ignores_unconnected_and_fully_visible_nodes():
    scores = visibility_scores(np.array([0, 1, 4, 5]), K)
    assert scores.tolist() == [0, 4, 1, 0]


def test_equal_cost_and_visibility_are_broken_by_expansiveness():
    # B has one edge of length 1.4 >= 0.6 D; A's edges (1.0) are not expansive
    for paths in ([A, B], [B, A]):
        r = rank(paths, expansive_fraction=0.6)
        assert r.paths == [B, A]
        assert r.expansiveness_score.tolist() == [1, 0]
        assert r.expansive_min_length == pytest.approx(1.2)


def test_visibility_outranks_expansiveness():
    j = visibility(n1=3)  # A's interior node is in a narrow passage
    r = rank([B, A], j, expansive_fraction=0.6)
    assert r.paths == [A, B]


def test_default_expansiveness_is_the_longest_quarter_of_roadmap_edges():
    mask, min_len = expansive_edges(WEIGHTS, D)
    # 13 edges -> the lowest 25 % of D - h ("lower" quantile) is the 4 longest scores:
    # 1.4, 1.25, 1.25, 1.0 ... -> threshold h >= 1.0
    k = int(np.floor(0.25 * (len(WEIGHTS) - 1))) + 1
    assert min_len == pytest.approx(np.sort(WEIGHTS)[::-1][k - 1])
    assert mask.tolist() == (WEIGHTS >= min_len).tolist()
    r = rank([A, F])
    assert r.expansive_min_length == pytest.approx(min_len)
    assert r.expansiveness_score.tolist() == [2, 2]


def test_quantile_counts_only_usable_edges():
    usable = np.zeros(len(WEIGHTS), dtype=bool)
    usable[[2, 3]] = True  # only B's edges: 1.4 and 0.6
    mask, min_len = expansive_edges(WEIGHTS, D, usable, quantile=0.25)
    assert min_len == pytest.approx(1.4)
    assert np.flatnonzero(mask).tolist() == [2]
    assert expansive_edges(WEIGHTS, D, np.zeros(len(WEIGHTS), dtype=bool))[1] == np.inf


def test_costs_within_the_tolerance_tie_and_larger_differences_do_not():
    w = WEIGHTS.copy()
    w[1] = 1.0 + 1e-4  # A costs 2.0001: within the default 1e-3 * D = 2e-3 of E
    j = visibility(n1=2)  # A has the low-visibility node
    r = rank_paths([E, A], NODES, EDGES, w, j, K, D)
    assert r.cost_tolerance == pytest.approx(2e-3)
    assert r.paths == [A, E]
    w[1] = 1.01  # 0.01 > tolerance: cost decides
    r = rank_paths([E, A], NODES, EDGES, w, j, K, D)
    assert r.paths == [E, A]
    r = rank_paths([E, A], NODES, EDGES, w, j, K, D, cost_tolerance=0.1)
    assert r.paths == [A, E]


def test_identical_scores_keep_input_order_and_ranking_is_deterministic():
    r1 = rank([E, A, A])
    assert r1.order.tolist() == [0, 1, 2]
    r2 = rank([E, A, A])
    assert r1.order.tolist() == r2.order.tolist() and r1.paths == r2.paths


def test_counts_and_parameters_are_reported():
    r = rank([C, A])
    assert r.n_nodes.tolist() == [3, 4]
    assert r.n_edges.tolist() == [2, 3]
    assert r.D == D and r.K == K


def test_default_D_is_the_start_goal_distance_of_the_first_path():
    r = rank_paths([A], NODES, EDGES, WEIGHTS, visibility(), K)
    assert r.D == pytest.approx(2.0)


def test_empty_path_set_gives_an_empty_ranking():
    r = rank([])
    assert r.order.tolist() == [] and r.paths == [] and r.cost.shape == (0,)


@pytest.mark.parametrize(
    "paths, j, k, kwargs, error, match",
    [
        ([[0, 5]], None, K, {}, PlanningError, r"\(0, 5\) is not a roadmap edge"),
        ([[]], None, K, {}, PlanningError, "empty"),
        ([A], None, 0, {}, PlanningError, "K must"),
        ([A], np.full(N, K + 1), K, {}, RoadmapError, r"\[0, K=5\]"),
        ([A], np.full(N - 1, K), K, {}, RoadmapError, "shape"),
        ([A], None, K, {"cost_tolerance": 0.0}, PlanningError, "cost_tolerance"),
        ([A], None, K, {"expansive_quantile": 1.5}, PlanningError, "quantile"),
        ([[0, 99]], None, K, {}, RoadmapError, "outside"),
    ],
)
def test_invalid_input_raises(paths, j, k, kwargs, error, match):
    with pytest.raises(error, match=match):
        rank_paths(paths, NODES, EDGES, WEIGHTS, visibility() if j is None else j, k, D, **kwargs)


def test_negative_D_raises():
    with pytest.raises(PlanningError, match="D must"):
        rank_paths([A], NODES, EDGES, WEIGHTS, visibility(), K, -1.0)
