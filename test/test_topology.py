"""Tests of mpv_planner.planning.topology: strong collapse, Morse function, critical points."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.errors import RoadmapError
from mpv_planner.planning.topology import (
    critical_points,
    morse_function,
    neighbour_counts,
    strong_collapse,
    topology_graph,
)

# ----------------------------------------------------------------------------------
# helpers (brute force)


def adjacency_sets(n: int, edges: np.ndarray, alive: set[int] | None = None) -> dict[int, set[int]]:
    alive = set(range(n)) if alive is None else alive
    adj = {v: set() for v in alive}
    for a, b in np.asarray(edges).reshape(-1, 2).tolist():
        if a in alive and b in alive:
            adj[a].add(b)
            adj[b].add(a)
    return adj


def dominated_vertices(adj: dict[int, set[int]]) -> set[int]:
    out = set()
    for v, nv in adj.items():
        closed_v = nv | {v}
        if any(closed_v <= (adj[u] | {u}) for u in nv):
            out.add(v)
    return out


def clique_counts(adj: dict[int, set[int]]) -> list[int]:
    """Number of cliques of each size 1, 2, 3, ... (vertices, edges, triangles, ...)."""
    counts: list[int] = []

    def extend(clique_size: int, candidates: set[int]) -> None:
        while len(counts) < clique_size:
            counts.append(0)
        counts[clique_size - 1] += 1
        for u in sorted(candidates):
            extend(clique_size + 1, {w for w in candidates & adj[u] if w > u})

    for v in sorted(adj):
        extend(1, {w for w in adj[v] if w > v})
    return counts


def euler_characteristic(adj: dict[int, set[int]]) -> int:
    return sum((-1) ** k * c for k, c in enumerate(clique_counts(adj)))


def components(adj: dict[int, set[int]]) -> int:
    seen: set[int] = set()
    count = 0
    for v in adj:
        if v in seen:
            continue
        count += 1
        stack = [v]
        seen.add(v)
        while stack:
            x = stack.pop()
            for y in adj[x] - seen:
                seen.add(y)
                stack.append(y)
    return count


def complete(n: int) -> np.ndarray:
    return np.array(list(itertools.combinations(range(n), 2)))


def cycle(n: int, offset: int = 0) -> list[tuple[int, int]]:
    return [(offset + i, offset + (i + 1) % n) for i in range(n)]


def king_annulus(n: int, lo: int, hi: int) -> tuple[int, np.ndarray]:
    """n x n grid with diagonal (king) moves, the block [lo, hi)^2 removed."""
    ids: dict[tuple[int, int], int] = {}
    for r in range(n):
        for c in range(n):
            if not (lo <= r < hi and lo <= c < hi):
                ids[(r, c)] = len(ids)
    edges = []
    for (r, c), v in ids.items():
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            u = ids.get((r + dr, c + dc))
            if u is not None:
                edges.append((v, u))
    return len(ids), np.array(edges)


# ----------------------------------------------------------------------------------
# strong collapse


def test_complete_graph_collapses_to_one_vertex():
    kept = strong_collapse(6, complete(6))
    assert len(kept) == 1


def test_complete_graph_collapses_to_the_kept_vertices():
    tg = topology_graph(6, complete(6), keep=(0, 4))
    assert tg.kept.tolist() == [0, 4]
    assert tg.removed == 4
    assert complete(6)[tg.edges].tolist() == [[0, 4]]


def test_four_cycle_has_no_dominated_vertex_and_stays():
    tg = topology_graph(4, np.array(cycle(4)))
    assert tg.kept.tolist() == [0, 1, 2, 3]
    assert tg.removed == 0
    assert tg.edges.tolist() == [0, 1, 2, 3]


def test_five_cycle_loses_its_pendant_vertex():
    edges = np.array(cycle(5) + [(2, 5)])
    assert strong_collapse(6, edges).tolist() == [0, 1, 2, 3, 4]


def test_pendant_path_collapses_unless_its_end_is_kept():
    edges = np.array(cycle(5) + [(2, 5), (5, 6)])
    assert strong_collapse(7, edges).tolist() == [0, 1, 2, 3, 4]
    assert strong_collapse(7, edges, keep=(6,)).tolist() == [0, 1, 2, 3, 4, 5, 6]


def test_fat_cycle_of_triangles_collapses_to_the_cycle_keeping_start_and_goal():
    # hexagon 0..5 with an apex 6 + i on every side (i, i+1): six triangles in a ring
    edges = cycle(6)
    for i in range(6):
        edges += [(i, 6 + i), ((i + 1) % 6, 6 + i)]
    edges = np.array(edges)
    tg = topology_graph(12, edges, keep=(0, 3))
    assert tg.kept.tolist() == [0, 1, 2, 3, 4, 5]
    assert sorted(map(sorted, edges[tg.edges].tolist())) == sorted(map(sorted, cycle(6)))
    # a kept apex survives as a whisker
    assert 8 in strong_collapse(12, edges, keep=(0, 8))


@pytest.mark.parametrize("n, lo, hi", [(5, 2, 3), (6, 2, 4), (8, 2, 6)])
def test_thick_annulus_collapses_to_a_small_core_with_a_hole(n, lo, hi):
    N, edges = king_annulus(n, lo, hi)
    start, goal = 0, N - 1
    tg = topology_graph(N, edges, keep=(start, goal))
    kept = set(tg.kept.tolist())
    adj = adjacency_sets(N, edges, kept)
    assert {start, goal} <= kept
    assert len(kept) >= 4 and tg.removed > N // 2
    assert dominated_vertices(adj) - {start, goal} == set()
    assert components(adj) == 1
    # the hole survives: clique complex of the core is a circle up to homotopy
    assert euler_characteristic(adj) == euler_characteristic(adjacency_sets(N, edges)) == 0


def test_masked_vertices_are_ignored_by_the_collapse():
    edges = np.array(cycle(4) + [(0, 4), (1, 4)])
    mask = np.ones(5, dtype=bool)
    mask[4] = False
    assert strong_collapse(5, edges, node_mask=mask).tolist() == [0, 1, 2, 3]
    emask = np.ones(len(edges), dtype=bool)
    emask[0] = False  # cut the 4-cycle open: the path collapses to one vertex
    assert len(strong_collapse(5, edges, node_mask=mask, edge_mask=emask)) == 1


def test_isolated_vertices_are_never_dominated():
    assert strong_collapse(3, np.zeros((0, 2), dtype=int)).tolist() == [0, 1, 2]


def test_collapse_is_deterministic_lowest_id_first():
    # path 0-1-2: 0 is examined first and removed, then 1, leaving 2
    assert strong_collapse(3, np.array([[0, 1], [1, 2]])).tolist() == [2]
    assert strong_collapse(3, np.array([[1, 2], [0, 1]])).tolist() == [2]


def test_invalid_keep_raises():
    with pytest.raises(RoadmapError, match="keep vertex 7"):
        strong_collapse(3, np.array([[0, 1]]), keep=(7,))
    mask = np.array([True, False, True])
    with pytest.raises(RoadmapError, match="masked"):
        strong_collapse(3, np.array([[0, 1]]), keep=(1,), node_mask=mask)


@st.composite
def small_graphs(draw):
    n = draw(st.integers(1, 8))
    pairs = list(itertools.combinations(range(n), 2))
    chosen = draw(st.lists(st.booleans(), min_size=len(pairs), max_size=len(pairs)))
    edges = np.array([p for p, c in zip(pairs, chosen) if c], dtype=np.int64).reshape(-1, 2)
    keep = draw(st.sets(st.integers(0, n - 1), max_size=2))
    return n, edges, keep


@settings(max_examples=300, deadline=None, derandomize=True)
@given(small_graphs())
def test_collapse_leaves_no_dominated_vertex_and_preserves_topology(graph):
    n, edges, keep = graph
    tg = topology_graph(n, edges, keep=keep)
    kept = set(tg.kept.tolist())
    assert keep <= kept
    assert tg.removed == n - len(kept)
    assert tg.kept.tolist() == sorted(kept)
    before = adjacency_sets(n, edges)
    after = adjacency_sets(n, edges, kept)
    assert dominated_vertices(after) <= set(keep)
    # homotopy invariants of the clique complex
    assert components(after) == components(before)
    assert euler_characteristic(after) == euler_characteristic(before)
    # induced edges are exactly the input edges between kept vertices
    expected = [i for i, (a, b) in enumerate(edges.tolist()) if a in kept and b in kept]
    assert tg.edges.tolist() == expected


# ----------------------------------------------------------------------------------
# Morse function


def test_neighbour_counts_exclude_self():
    nodes = np.array([[0.0], [1.0], [2.0], [10.0]])
    assert neighbour_counts(nodes, 1.0).tolist() == [1, 2, 1, 0]
    assert neighbour_counts(nodes, 2.5).tolist() == [2, 2, 2, 0]


def test_morse_function_follows_the_formula():
    nodes = np.array([[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [5.0, 5.0]])
    clearance = np.array([0.1, 0.2, 0.3, 0.4])
    f = morse_function(nodes, clearance, eps=0.6, k=2.0)
    delta = np.array([1, 2, 1, 0])
    expected = delta / (1 + delta) * np.exp(2.0 * clearance)
    np.testing.assert_allclose(f, expected)
    assert f[3] == 0.0
    np.testing.assert_allclose(morse_function(nodes, clearance, eps=99.0, k=2.0, delta=delta), expected)


def test_morse_function_overflow_with_no_neighbour_is_zero_not_nan():
    f = morse_function(np.array([[0.0], [9.0]]), np.array([1000.0, 1000.0]), eps=1.0, k=10.0)
    assert f.tolist() == [0.0, 0.0]


def test_morse_function_rejects_bad_input():
    nodes = np.zeros((3, 2))
    with pytest.raises(RoadmapError, match="clearance"):
        morse_function(nodes, np.zeros(2), 1.0, 1.0)
    with pytest.raises(RoadmapError, match="eps"):
        morse_function(nodes, np.zeros(3), 0.0, 1.0)
    with pytest.raises(RoadmapError, match="finite"):
        morse_function(nodes, np.array([0.0, np.inf, 0.0]), 1.0, 1.0)
    with pytest.raises(RoadmapError, match="delta"):
        morse_function(nodes, np.zeros(3), 1.0, 1.0, delta=np.array([-1, 0, 0]))


# ----------------------------------------------------------------------------------
# critical points


def path_graph(n: int) -> np.ndarray:
    return np.array([(i, i + 1) for i in range(n - 1)])


def test_critical_points_on_a_path_graph_are_the_local_minima_by_f():
    f = np.array([3.0, 1.0, 2.0, 0.0, 4.0])
    cp = critical_points(5, path_graph(5), f)
    assert cp.indices.tolist() == [3, 1]
    assert cp.values.tolist() == [0.0, 1.0]
    assert cp.persistence[0] == math.inf
    assert cp.persistence[1] == pytest.approx(1.0)  # born at f=1, dies at vertex 2, f=2


def test_persistence_pruning_removes_a_shallow_minimum_and_keeps_a_deep_one():
    #           0    1    2    3    4    5    6
    f = np.array([5.0, 4.9, 5.0, 0.0, 5.0, 2.0, 6.0])
    cp = critical_points(7, path_graph(7), f)
    assert cp.indices.tolist() == [3, 5, 1]
    np.testing.assert_allclose(cp.persistence, [np.inf, 3.0, 0.1])
    pruned = critical_points(7, path_graph(7), f, persistence=0.5)
    assert pruned.indices.tolist() == [3, 5]


def test_ties_are_broken_by_node_id():
    f = np.zeros(5)
    cp = critical_points(5, path_graph(5), f)
    assert cp.indices.tolist() == [0]  # (0, 0) < (0, 1) < ...
    # two equal minima: the lower id is the elder, the other dies at the saddle
    f = np.array([1.0, 0.0, 1.0, 0.0, 1.0])
    cp = critical_points(5, path_graph(5), f)
    assert cp.indices.tolist() == [1, 3]
    assert cp.persistence.tolist() == [math.inf, 1.0]


def test_zero_persistence_minimum_from_a_tie_is_pruned_by_default():
    # path 0-1-2, f = [1, 1, 0]: 0 is a minimum only by id ((1, 0) < (1, 1)) and dies
    # at vertex 1 with persistence f(1) - f(0) = 0
    f = np.array([1.0, 1.0, 0.0])
    assert critical_points(3, path_graph(3), f).indices.tolist() == [2]
    every = critical_points(3, path_graph(3), f, persistence=-1.0)
    assert every.indices.tolist() == [2, 0]
    assert every.persistence.tolist() == [math.inf, 0.0]


def test_each_connected_component_keeps_its_global_minimum():
    edges = np.array([[0, 1], [1, 2], [3, 4]])
    f = np.array([2.0, 1.0, 3.0, 5.0, 4.0])
    cp = critical_points(5, edges, f, persistence=1e9)
    assert cp.indices.tolist() == [1, 4]
    assert np.all(np.isinf(cp.persistence))


def test_node_mask_hides_removed_vertices():
    edges = path_graph(4)
    f = np.array([0.0, 1.0, 2.0, 3.0])
    mask = np.array([True, True, False, True])
    cp = critical_points(4, edges, f, node_mask=mask)
    assert cp.indices.tolist() == [0, 3]  # 3 is cut off from the rest
    tg = topology_graph(4, edges, keep=(0, 3))
    cp = critical_points(4, edges[tg.edges], f, node_mask=np.isin(np.arange(4), tg.kept))
    assert set(cp.indices.tolist()) <= set(tg.kept.tolist())


def test_critical_points_reject_bad_f():
    with pytest.raises(RoadmapError, match="NaN"):
        critical_points(3, path_graph(3), np.array([0.0, np.nan, 1.0]))
    with pytest.raises(RoadmapError, match="shape"):
        critical_points(3, path_graph(3), np.zeros(2))
    with pytest.raises(RoadmapError, match="threshold"):
        critical_points(3, path_graph(3), np.zeros(3), persistence=math.nan)


def brute_force_persistence(n: int, adj: dict[int, set[int]], f: np.ndarray) -> dict[int, float]:
    """Elder rule by definition: a minimum dies at the first level whose sublevel
    component containing it also contains an older (lower (f, id)) vertex."""
    order = sorted(range(n), key=lambda v: (f[v], v))
    rank = {v: i for i, v in enumerate(order)}
    minima = [v for v in range(n) if all(rank[v] < rank[u] for u in adj[v])]
    out = {}
    for m in minima:
        out[m] = math.inf
        for r in range(rank[m], n):
            level = set(order[: r + 1])
            comp, stack = {m}, [m]
            while stack:
                x = stack.pop()
                for y in adj[x] & level:
                    if y not in comp:
                        comp.add(y)
                        stack.append(y)
            if any(rank[c] < rank[m] for c in comp):
                out[m] = float(f[order[r]] - f[m])
                break
    return out


@settings(max_examples=200, deadline=None, derandomize=True)
@given(small_graphs(), st.lists(st.integers(0, 4), min_size=8, max_size=8))
def test_persistence_matches_brute_force_elder_rule(graph, levels):
    n, edges, _ = graph
    f = np.array(levels[:n], dtype=float)
    cp = critical_points(n, edges, f, persistence=-1.0)
    expected = brute_force_persistence(n, adjacency_sets(n, edges), f)
    assert sorted(cp.indices.tolist()) == sorted(expected)
    assert cp.indices.tolist() == sorted(expected, key=lambda v: (f[v], v))
    for v, p in zip(cp.indices.tolist(), cp.persistence.tolist()):
        assert p == expected[v]
