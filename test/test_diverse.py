"""Tests of mpv_planner.planning.diverse: Fréchet distance, loop removal, coarsely diverse paths."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.errors import ConfigurationError, PlanningError
from mpv_planner.planning.diverse import (
    DiverseSettings,
    coarsely_diverse_paths,
    discrete_frechet,
    remove_loops,
)
from mpv_planner.planning.graph import edge_index, path_edges

# ----------------------------------------------------------------------------------
# discrete Fréchet


def frechet_reference(P: np.ndarray, Q: np.ndarray) -> float:
    """Eiter & Mannila's memoised recursion (small inputs only)."""

    @cache
    def c(i: int, j: int) -> float:
        d = float(np.linalg.norm(P[i] - Q[j]))
        if i == 0 and j == 0:
            return d
        if i == 0:
            return max(c(0, j - 1), d)
        if j == 0:
            return max(c(i - 1, 0), d)
        return max(min(c(i - 1, j), c(i - 1, j - 1), c(i, j - 1)), d)

    return c(len(P) - 1, len(Q) - 1)


points = st.lists(st.tuples(st.integers(-5, 5), st.integers(-5, 5)), min_size=1, max_size=7).map(
    lambda xs: np.array(xs, dtype=float)
)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(points, points)
def test_discrete_frechet_matches_memoised_recursion(P, Q):
    assert discrete_frechet(P, Q) == pytest.approx(frechet_reference(P, Q), abs=1e-12)
    assert discrete_frechet(P, Q) == pytest.approx(discrete_frechet(Q, P), abs=1e-12)


def test_discrete_frechet_of_parallel_lines_is_their_offset():
    P = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    assert discrete_frechet(P, P + [0.0, 1.0]) == pytest.approx(1.0)
    assert discrete_frechet(P, P) == 0.0


def test_discrete_frechet_respects_order_unlike_hausdorff():
    P = np.array([[0.0], [1.0], [2.0]])
    assert discrete_frechet(P, P[::-1]) == pytest.approx(2.0)


def test_discrete_frechet_measures_the_wrapped_coordinates_along_the_shorter_arc():
    P = np.array([[3.1, 0.0], [3.1, 1.0]])
    Q = np.array([[-3.1, 0.0], [-3.1, 1.0]])
    assert discrete_frechet(P, Q) == pytest.approx(6.2)
    assert discrete_frechet(P, Q, [True, False]) == pytest.approx(2 * math.pi - 6.2)


def test_discrete_frechet_handles_long_paths_in_blocks():
    rng = np.random.default_rng(3)
    P = np.cumsum(rng.normal(size=(400, 3)), axis=0)
    Q = P + rng.normal(scale=0.01, size=P.shape)
    assert 0.0 < discrete_frechet(P, Q) < 0.1


def test_discrete_frechet_rejects_bad_input():
    with pytest.raises(ConfigurationError, match="non-empty"):
        discrete_frechet(np.zeros((0, 2)), np.zeros((1, 2)))
    with pytest.raises(ConfigurationError, match="dimension"):
        discrete_frechet(np.zeros((2, 2)), np.zeros((2, 3)))
    with pytest.raises(ConfigurationError, match="NaN"):
        discrete_frechet(np.array([[np.nan, 0.0]]), np.zeros((1, 2)))
    with pytest.raises(ConfigurationError, match="wrap"):
        discrete_frechet(np.zeros((2, 2)), np.zeros((2, 2)), [True])


# ----------------------------------------------------------------------------------
# remove_loops


def test_remove_loops_cuts_cycles():
    assert remove_loops([0, 1, 2, 1, 3]) == [0, 1, 3]
    assert remove_loops([0, 1, 2, 0, 3]) == [0, 3]
    assert remove_loops([4, 1, 2, 3]) == [4, 1, 2, 3]
    assert remove_loops([5]) == [5]
    assert remove_loops([]) == []


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.lists(st.integers(0, 6), min_size=1, max_size=25))
def test_remove_loops_yields_a_simple_subsequence_with_the_same_endpoints(path):
    out = remove_loops(path)
    assert len(out) == len(set(out))
    assert out[0] == path[0] and out[-1] == path[-1]
    it = iter(path)
    assert all(v in it for v in out)  # subsequence
    if len(set(path)) == len(path):
        assert out == path


# ----------------------------------------------------------------------------------
# coarsely diverse paths on a grid with a hole


def king_grid(n: int):
    """n x n grid, 8-connected, Euclidean weights; node id = row * n + col."""
    nodes = np.array([(c, r) for r in range(n) for c in range(n)], dtype=float)
    edges = []
    for r in range(n):
        for c in range(n):
            v = r * n + c
            for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
                rr, cc = r + dr, c + dc
                if 0 <= rr < n and 0 <= cc < n:
                    edges.append((v, rr * n + cc))
    edges = np.array(edges)
    weights = np.linalg.norm(nodes[edges[:, 0]] - nodes[edges[:, 1]], axis=1)
    return nodes, edges, weights


N_GRID = 11
NODES, EDGES, WEIGHTS = king_grid(N_GRID)
HOLE = (NODES[:, 0] >= 3) & (NODES[:, 0] <= 7) & (NODES[:, 1] >= 3) & (NODES[:, 1] <= 7)
MASK = ~HOLE
START = 5 * N_GRID + 0  # (x=0, y=5)
GOAL = 5 * N_GRID + 10  # (x=10, y=5)
TOP = 9 * N_GRID + 5  # (x=5, y=9), above the hole
BOTTOM = 1 * N_GRID + 5  # (x=5, y=1), below the hole


def side(path: list[int]) -> str:
    """'above' / 'below' the hole, judged where the path crosses x = 5."""
    ys = NODES[path][NODES[path][:, 0] == 5, 1]
    if np.all(ys > 7):
        return "above"
    if np.all(ys < 3):
        return "below"
    return "mixed"


def assert_valid_paths(result, start=START, goal=GOAL, mask=MASK):
    lookup = edge_index(EDGES)
    for p in result.paths:
        assert p[0] == start and p[-1] == goal
        assert len(p) == len(set(p))
        assert mask[p].all()
        path_edges(p, lookup)  # every hop is a roadmap edge (raises otherwise)
    for i in range(len(result.paths)):
        for j in range(i):
            assert discrete_frechet(NODES[result.paths[i]], NODES[result.paths[j]]) > result.tau
    assert len(result.sources) == len(result.paths)
    assert result.sources[0] == "shortest"


def test_critical_points_give_one_path_on_each_side_of_the_hole():
    res = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, [TOP, BOTTOM], DiverseSettings(max_paths=5, ball_attempts=0), node_mask=MASK
    )
    assert_valid_paths(res)
    assert {side(p) for p in res.paths} == {"above", "below"}
    assert res.sources == ["shortest", "critical"]
    assert res.candidates_tried == 3 and res.rejected == 1


def test_ball_avoidance_alone_finds_the_other_side_of_the_hole():
    res = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, [], DiverseSettings(max_paths=4, seed=1), node_mask=MASK
    )
    assert_valid_paths(res)
    assert set(res.sources) <= {"shortest", "ball"}
    assert {"above", "below"} <= {side(p) for p in res.paths}


def test_default_tau_is_a_tenth_of_the_start_goal_distance_or_one_edge():
    res = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, [], DiverseSettings(ball_attempts=0), node_mask=MASK
    )
    assert res.tau == pytest.approx(max(0.1 * 10.0, 1.0))
    assert res.ball_radius == res.tau
    res = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, [], DiverseSettings(tau=0.5, ball_attempts=0), node_mask=MASK
    )
    assert res.tau == 0.5 and res.ball_radius == 0.5


def test_frechet_filter_rejects_near_duplicates_of_the_shortest_path():
    first = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, [], DiverseSettings(ball_attempts=0), node_mask=MASK
    )
    sp = first.paths[0]
    assert side(sp) == "below"  # hugs the hole along y = 2 (ties resolved by lowest id)
    on_path = sp[len(sp) // 2]
    assert NODES[on_path].tolist() == [5.0, 2.0]
    beside = on_path - N_GRID  # (5, 1): one row further from the hole
    res = coarsely_diverse_paths(
        NODES,
        EDGES,
        WEIGHTS,
        START,
        GOAL,
        [on_path, beside],
        DiverseSettings(tau=2.0, ball_attempts=0),
        node_mask=MASK,
    )
    assert res.paths == [sp]
    assert res.candidates_tried == 3 and res.rejected == 2


def test_stops_at_max_paths():
    crit = [TOP, BOTTOM, 10 * N_GRID + 5, 0 * N_GRID + 5, 10 * N_GRID + 0, 0]
    res = coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, crit, DiverseSettings(max_paths=2), node_mask=MASK)
    assert len(res.paths) == 2
    assert res.candidates_tried == 2
    res = coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, crit, DiverseSettings(max_paths=1), node_mask=MASK)
    assert res.paths and len(res.paths) == 1 and res.candidates_tried == 1


def test_returns_fewer_paths_when_candidates_run_out():
    # a single corridor: a path graph has exactly one simple start-goal path
    nodes = np.arange(6, dtype=float)[:, None]
    edges = np.array([(i, i + 1) for i in range(5)])
    res = coarsely_diverse_paths(nodes, edges, np.ones(5), 0, 5, [2, 4], DiverseSettings(max_paths=5))
    assert res.paths == [[0, 1, 2, 3, 4, 5]]
    assert res.rejected == res.candidates_tried - 1


def test_ball_fill_is_deterministic_for_a_seed():
    cfg = DiverseSettings(max_paths=6, seed=42, tau=1.5)
    a = coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, [], cfg, node_mask=MASK)
    b = coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, [], cfg, node_mask=MASK)
    assert a == b
    assert_valid_paths(a)
    assert len(a.paths) > 1


def test_critical_points_object_and_unreachable_points_are_accepted():
    class Critical:
        indices = np.array([TOP, int(np.flatnonzero(HOLE)[0])])  # second one is masked

    res = coarsely_diverse_paths(
        NODES, EDGES, WEIGHTS, START, GOAL, Critical(), DiverseSettings(ball_attempts=0), node_mask=MASK
    )
    assert res.candidates_tried == 2


def test_disconnected_start_and_goal_raise_planning_error():
    wall = NODES[:, 0] == 4
    with pytest.raises(PlanningError, match="not connected"):
        coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, [], node_mask=MASK & ~wall)


def test_masked_or_unknown_start_or_goal_raises_planning_error():
    mask = MASK.copy()
    mask[GOAL] = False
    with pytest.raises(PlanningError, match="goal node"):
        coarsely_diverse_paths(NODES, EDGES, WEIGHTS, START, GOAL, [], node_mask=mask)
    with pytest.raises(PlanningError, match="start 999"):
        coarsely_diverse_paths(NODES, EDGES, WEIGHTS, 999, GOAL, [], node_mask=MASK)


@pytest.mark.parametrize(
    "kwargs",
    [dict(max_paths=0), dict(tau=-1.0), dict(tau=math.nan), dict(ball_radius=0.0), dict(ball_attempts=-1)],
)
def test_invalid_settings_raise_planning_error(kwargs):
    with pytest.raises(PlanningError):
        DiverseSettings(**kwargs)
