"""Tests of mpv_planner.planning.graph: CSR construction, masks, Dijkstra, edge lookup."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra as scipy_dijkstra
from scipy.sparse.csgraph import shortest_path as scipy_all_pairs

from mpv_planner.errors import MpvError, PlanningError, RoadmapError
from mpv_planner.planning.graph import (
    arcs,
    arcs_csr,
    csr_graph,
    edge_index,
    neighbours,
    path_edges,
    validate_graph,
)
from mpv_planner.planning.shortest_paths import (
    NO_PREDECESSOR,
    masked_shortest_paths,
    path_from_predecessors,
    shortest_path,
    shortest_path_tree,
)

# 0 -1- 1 -1- 3 ,  0 -1- 2 -1- 3 (two equal routes),  3 -5- 4 ,  5 isolated
SQUARE = np.array([[0, 1], [1, 3], [0, 2], [2, 3], [3, 4]])
SQUARE_W = np.array([1.0, 1.0, 1.0, 1.0, 5.0])


def random_graph(rng: np.random.Generator, n: int, p: float) -> tuple[np.ndarray, np.ndarray]:
    iu = np.array([(i, j) for i in range(n) for j in range(i + 1, n)])
    edges = iu[rng.random(len(iu)) < p]
    return edges, rng.uniform(0.1, 2.0, len(edges))


def path_length(path: list[int], edges: np.ndarray, weights: np.ndarray) -> float:
    lookup = edge_index(edges)
    return float(weights[path_edges(path, lookup)].sum())


def test_csr_graph_is_symmetric_with_edge_weights():
    g = csr_graph(6, SQUARE, SQUARE_W)
    dense = g.toarray()
    assert g.shape == (6, 6)
    np.testing.assert_array_equal(dense, dense.T)
    assert dense[3, 4] == 5.0 and dense[4, 3] == 5.0
    assert g.nnz == 2 * len(SQUARE)
    assert g.has_sorted_indices


def test_masked_node_loses_all_edges_and_masked_edge_disappears():
    node_mask = np.ones(6, dtype=bool)
    node_mask[3] = False
    edge_mask = np.ones(len(SQUARE), dtype=bool)
    edge_mask[0] = False
    dense = csr_graph(6, SQUARE, SQUARE_W, node_mask, edge_mask).toarray()
    assert not dense[3].any() and not dense[:, 3].any()
    assert dense[0, 1] == 0 and dense[1, 0] == 0
    assert dense[0, 2] == 1.0


def test_zero_length_edge_is_an_edge():
    g = csr_graph(3, np.array([[0, 1], [1, 2]]), np.array([0.0, 1.0]))
    assert g.nnz == 4
    assert shortest_path(3, np.array([[0, 1], [1, 2]]), np.array([0.0, 1.0]), 0, 2) == [0, 1, 2]


def test_shortest_path_on_a_weighted_graph():
    edges = np.array([[0, 1], [1, 2], [0, 2], [2, 3]])
    weights = np.array([1.0, 1.0, 3.0, 1.0])
    assert shortest_path(4, edges, weights, 0, 3) == [0, 1, 2, 3]
    assert shortest_path(4, edges, weights, 3, 0) == [3, 2, 1, 0]
    assert shortest_path(4, edges, weights, 2, 2) == [2]


def test_shortest_path_is_none_when_unreachable_or_endpoint_masked():
    assert shortest_path(6, SQUARE, SQUARE_W, 0, 5) is None
    mask = np.ones(6, dtype=bool)
    mask[4] = False
    assert shortest_path(6, SQUARE, SQUARE_W, 0, 4, node_mask=mask) is None
    mask = np.ones(6, dtype=bool)
    mask[0] = False
    assert shortest_path(6, SQUARE, SQUARE_W, 0, 0, node_mask=mask) is None


def test_masked_node_reroutes_the_shortest_path():
    mask = np.ones(6, dtype=bool)
    mask[1] = False
    assert shortest_path(6, SQUARE, SQUARE_W, 0, 3, node_mask=mask) == [0, 2, 3]
    emask = np.ones(len(SQUARE), dtype=bool)
    emask[2] = False  # 0-2
    assert shortest_path(6, SQUARE, SQUARE_W, 0, 3, edge_mask=emask) == [0, 1, 3]


def test_equal_length_paths_tie_to_lowest_node_id_regardless_of_edge_order():
    for perm in ([0, 1, 2, 3, 4], [3, 2, 1, 0, 4], [2, 3, 0, 1, 4]):
        assert shortest_path(6, SQUARE[perm], SQUARE_W[perm], 0, 3) == [0, 1, 3]
    # swapping labels 1 <-> 2 lists the other route's edges first; still id 1 wins
    relabel = np.array([0, 2, 1, 3, 4, 5])
    assert shortest_path(6, relabel[SQUARE], SQUARE_W, 0, 3) == [0, 1, 3]


def test_grid_ties_are_deterministic_and_lowest_id():
    # 3x3 unit grid, ids row-major; many equal shortest paths 0 -> 8
    edges = []
    for r in range(3):
        for c in range(3):
            v = 3 * r + c
            if c < 2:
                edges.append((v, v + 1))
            if r < 2:
                edges.append((v, v + 3))
    edges = np.array(edges)
    w = np.ones(len(edges))
    p = shortest_path(9, edges, w, 0, 8)
    assert p == shortest_path(9, edges[::-1], w, 0, 8)
    # predecessor of 8 is min(5, 7) = 5, of 5 is min(2, 4) = 2, of 2 is 1, of 1 is 0
    assert p == [0, 1, 2, 5, 8]


def test_shortest_path_tree_matches_all_pairs_dijkstra():
    rng = np.random.default_rng(7)
    for _ in range(5):
        edges, w = random_graph(rng, 30, 0.15)
        tree = shortest_path_tree(30, edges, w, 0)
        ref = scipy_all_pairs(csr_graph(30, edges, w), directed=False, indices=0)
        np.testing.assert_allclose(tree.dist, ref)
        assert tree.predecessors[0] == NO_PREDECESSOR
        for t in range(30):
            p = path_from_predecessors(tree.predecessors, 0, t)
            if np.isfinite(ref[t]):
                assert p[0] == 0 and p[-1] == t
                assert path_length(p, edges, w) == pytest.approx(ref[t])
            else:
                assert p is None
                assert tree.predecessors[t] == NO_PREDECESSOR


def test_path_from_predecessors_accepts_scipy_sentinel_and_detects_cycles():
    pred = np.array([-9999, 0, 1, -9999])
    assert path_from_predecessors(pred, 0, 2) == [0, 1, 2]
    assert path_from_predecessors(pred, 0, 3) is None
    assert path_from_predecessors(pred, 0, 0) == [0]
    with pytest.raises(RoadmapError, match="cycle"):
        path_from_predecessors(np.array([-1, 2, 1]), 0, 2)


def test_neighbours_are_sorted_and_respect_masks():
    adj = neighbours(6, SQUARE)
    assert adj.of(3).tolist() == [1, 2, 4]
    assert adj.of(5).tolist() == []
    assert adj.degree().tolist() == [2, 2, 2, 3, 1, 0]
    mask = np.ones(6, dtype=bool)
    mask[1] = False
    assert neighbours(6, SQUARE, node_mask=mask).of(3).tolist() == [2, 4]


def test_edge_index_maps_both_orders_and_path_edges_follows_a_path():
    lookup = edge_index(SQUARE)
    assert lookup[(1, 3)] == 1 and lookup[(3, 1)] == 1
    assert len(lookup) == 2 * len(SQUARE)
    assert path_edges([0, 2, 3, 4], lookup).tolist() == [2, 3, 4]
    assert path_edges([4], lookup).tolist() == []
    with pytest.raises(PlanningError, match=r"\(0, 3\) is not a roadmap edge"):
        path_edges([0, 3], lookup)


def test_edge_index_lower_id_wins_for_a_repeated_edge():
    lookup = edge_index(np.array([[1, 2], [0, 1], [2, 1]]))
    assert lookup[(1, 2)] == 0 and lookup[(2, 1)] == 0


@pytest.mark.parametrize(
    "edges, weights, match",
    [
        (np.array([[0, 6]]), np.ones(1), "outside"),
        (np.array([[0, -1]]), np.ones(1), "outside"),
        (np.array([[0, 1, 2]]), np.ones(1), "shape"),
        (np.array([[0.0, 1.0]]), np.ones(1), "integer"),
        (np.array([[0, 1]]), np.ones(2), "weights"),
        (np.array([[0, 1]]), np.array([-1.0]), ">= 0"),
        (np.array([[0, 1]]), np.array([np.nan]), "finite"),
        (np.array([[1, 1]]), np.ones(1), "self-loop"),
        (np.array([[0, 1], [1, 0]]), np.ones(2), "both connect"),
    ],
)
def test_invalid_graphs_raise_roadmap_error(edges, weights, match):
    with pytest.raises(RoadmapError, match=match):
        csr_graph(6, edges, weights)


def test_invalid_masks_and_endpoints_raise():
    with pytest.raises(RoadmapError, match="boolean"):
        validate_graph(6, SQUARE, SQUARE_W, node_mask=np.ones(6))
    with pytest.raises(RoadmapError, match="shape"):
        validate_graph(6, SQUARE, SQUARE_W, edge_mask=np.ones(3, dtype=bool))
    with pytest.raises(RoadmapError, match="source 9"):
        shortest_path(6, SQUARE, SQUARE_W, 9, 0)
    with pytest.raises(MpvError):
        shortest_path(6, SQUARE, SQUARE_W, 0, "a")


def test_empty_graph_has_no_paths_but_self_path():
    assert shortest_path(3, np.zeros((0, 2), dtype=int), np.zeros(0), 0, 0) == [0]
    assert shortest_path(3, np.zeros((0, 2), dtype=int), np.zeros(0), 0, 2) is None
    assert csr_graph(3, [], []).nnz == 0


@pytest.mark.parametrize("seed", range(8))
def test_masked_shortest_paths_match_scipy_dijkstra_on_the_masked_csr(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 60))
    edges, w = random_graph(rng, n, float(rng.uniform(0.02, 0.3)))
    if len(edges) == 0:
        return
    sk = arcs(n, edges, w)
    node_mask = rng.random(n) > 0.2
    edge_mask = rng.random(len(edges)) > 0.2
    source = int(rng.integers(0, n))
    node_mask[source] = True
    dist, pred = masked_shortest_paths(sk, source, node_mask, edge_mask)
    ref = scipy_dijkstra(arcs_csr(sk, node_mask, edge_mask), directed=True, indices=source)
    np.testing.assert_allclose(dist, ref)
    # every predecessor is a usable edge on a shortest path
    for v in np.flatnonzero(np.isfinite(dist) & (np.arange(n) != source)):
        u = pred[v]
        k = np.flatnonzero(((edges[:, 0] == u) & (edges[:, 1] == v)) | ((edges[:, 0] == v) & (edges[:, 1] == u)))
        assert k.size == 1 and edge_mask[k[0]] and node_mask[u]
        assert dist[u] + w[k[0]] == pytest.approx(dist[v])
    assert np.all(pred[~np.isfinite(dist)] == NO_PREDECESSOR)


@pytest.mark.parametrize("seed", range(12))
def test_guided_search_is_exact_wherever_it_settles_and_at_the_target(seed):
    # the heuristic of a repair round: exact distances to the target with every edge
    # usable, a consistent lower bound once masks remove edges
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(2, 60))
    edges, w = random_graph(rng, n, float(rng.uniform(0.05, 0.3)))
    if len(edges) == 0:
        return
    sk = arcs(n, edges, w)
    source, target = (int(x) for x in rng.choice(n, 2, replace=n < 2))
    h = scipy_dijkstra(arcs_csr(sk), directed=True, indices=target)
    node_mask = rng.random(n) > 0.15
    edge_mask = rng.random(len(edges)) > 0.15
    node_mask[[source, target]] = True
    ref = scipy_dijkstra(arcs_csr(sk, node_mask, edge_mask), directed=True, indices=source)
    slack = float(rng.choice([0.0, 0.2, 1.0]))
    dist, pred = masked_shortest_paths(sk, source, node_mask, edge_mask, target=target, heuristic=h, slack=slack)
    assert dist[target] == pytest.approx(ref[target]) if np.isfinite(ref[target]) else np.isinf(dist[target])
    assert np.all(dist >= ref - 1e-9), "never below the true distance"
    # settled: reachable, not pruned (h = inf: the target is out of reach from there)
    near = np.isfinite(ref) & np.isfinite(h) & (ref + h <= (1 + slack) * ref[target] - 1e-9)
    np.testing.assert_allclose(dist[near], ref[near])
    if np.isfinite(ref[target]):  # the predecessors trace a shortest path
        v, length = target, 0.0
        while v != source:
            u = pred[v]
            k = np.flatnonzero(((edges[:, 0] == u) & (edges[:, 1] == v)) | ((edges[:, 0] == v) & (edges[:, 1] == u)))
            assert k.size == 1 and edge_mask[k[0]] and node_mask[u]
            length, v = length + w[k[0]], u
        assert length == pytest.approx(ref[target])


def test_a_guided_search_needs_both_target_and_heuristic():
    sk = arcs(4, SQUARE[:4], SQUARE_W[:4])
    with pytest.raises(RoadmapError, match="together"):
        masked_shortest_paths(sk, 0, target=3)
    with pytest.raises(RoadmapError, match="one value per vertex"):
        masked_shortest_paths(sk, 0, target=3, heuristic=np.zeros(2))


def test_masked_shortest_paths_from_a_masked_source_reach_nothing():
    sk = arcs(4, SQUARE[:4], SQUARE_W[:4])
    dist, _ = masked_shortest_paths(sk, 0, np.array([False, True, True, True]))
    assert dist[0] == 0 and np.all(np.isinf(dist[1:]))
    with pytest.raises(RoadmapError, match="source"):
        masked_shortest_paths(sk, 7)
