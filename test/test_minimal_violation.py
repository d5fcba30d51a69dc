"""Minimal-violation recovery: the reference, the local repair and the choice by deviation."""

import math
from fractions import Fraction

import numpy as np
import pytest
from disc_checker import DiscChecker
from hypothesis import given, settings
from hypothesis import strategies as st
from planar_pillars import GOAL, PILLARS, START

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.changes import AddObstacle, LockJoint, SetGoal, changed_goal
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.resources import EXTRA_SCENARIO_NAMES
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.settings import PlannerSettings, RecoverySettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.distances import distance_to_polyline, nearest_point, nearest_points
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.recovery import Candidate, RankedSet, RecoveryContext, choose, recover
from mpv_planner.planning.recovery.lazy import lazy_route
from mpv_planner.planning.recovery.reference import make_reference
from mpv_planner.planning.roadmap import Roadmap


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _ladder(cs):
    """A reference along joint1 at joint2 = 0 through a disc, and two rails around it:
    a near one (joint2 = 0.3) and a far, shorter-looking one (joint2 = -0.8)."""
    xs = np.linspace(0.0, 2.0, 5)
    ref = np.array([[x, 0.0, 0.0] for x in xs])
    near = np.array([[x, 0.3, 0.0] for x in xs[1:-1]])
    far = np.array([[x, -0.8, 0.0] for x in xs[1:-1]])
    nodes = np.vstack([ref, near, far])
    edges = [(i, i + 1) for i in range(4)]
    edges += [(0, 5), (5, 6), (6, 7), (7, 4)]  # near rail
    edges += [(0, 8), (8, 9), (9, 10), (10, 4)]  # far rail
    edges = np.array(edges)
    lengths = cs.distance(nodes[edges[:, 0]], nodes[edges[:, 1]])
    return ref, Roadmap(nodes, edges, lengths, np.full(len(nodes), 2), 5)


def _simple_paths(edges, s, t):
    adj = {}
    for u, v in edges:
        adj.setdefault(int(u), []).append(int(v))
        adj.setdefault(int(v), []).append(int(u))
    stack = [(s, [s])]
    while stack:
        u, path = stack.pop()
        if u == t:
            yield path
            continue
        for v in adj.get(u, []):
            if v not in path:
                stack.append((v, [*path, v]))


def _weight(cs, X, ref, penalty):
    off = distance_to_polyline(cs, X, ref)
    seg = cs.distance(X[:-1], X[1:])
    return float(np.sum(seg * (1 + penalty * 0.5 * (off[:-1] + off[1:]))))


def _exhaustive_cheapest(cs, chk, nodes, edges, ref, penalty, xa, xb):
    """Least penalised weight from ``xa`` to ``xb`` over the roadmap edges and the straight
    motions from either end to every node, every motion checked (states, resolution and
    midpoints) before the search: inf when no valid path exists."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    V = np.vstack([nodes, xa[None], xb[None]])
    a, b = len(nodes), len(nodes) + 1
    pairs = np.array([*map(tuple, edges), *((a, j) for j in range(len(nodes))), *((b, j) for j in range(len(nodes)))])
    u, v = pairs[:, 0], pairs[:, 1]
    ok = chk.are_valid(V)[u] & chk.are_valid(V)[v]
    ok &= chk.motions_valid(V[u], V[v]) & chk.midpoints_valid(V[u], V[v])
    off = distance_to_polyline(cs, V, ref)
    w = cs.distance(V[u], V[v]) * (1 + penalty * 0.5 * (off[u] + off[v]))
    w = np.maximum(w, 1e-300)  # an explicit zero is no edge to scipy
    G = coo_matrix((w[ok], (u[ok], v[ok])), shape=(len(V), len(V)))
    return float(dijkstra(G, directed=False, indices=a)[b])


def test_hand_made_roadmap_detour_takes_the_rail_nearest_the_reference(robot):
    cs = ConfigurationSpace.from_robot(robot)
    ref, rm = _ladder(cs)
    chk = DiscChecker(cs, (1.0, 0.0), 0.15)
    rm.reset_marks(valid=False)
    q = RecoveryContext(rm, chk, ref[0], ref[-1], RecoverySettings(connect_neighbours=3))
    offsets = distance_to_polyline(cs, q.P, ref)
    allowed = np.ones(rm.n_nodes, dtype=bool)
    allowed[1:4] = False  # the reference's own inner states are not offered to the detour
    path, _ = lazy_route(q, ref[0], ref[-1], allowed=allowed, penalty=2.0, node_offset=offsets)
    assert path is not None
    # the near rail, exactly: its states are at joint2 = 0.3
    np.testing.assert_allclose(path[1:-1, 1], 0.3)


def test_detour_search_minimises_the_penalised_weight_over_every_simple_path(robot):
    cs = ConfigurationSpace.from_robot(robot)
    rng = np.random.default_rng(3)
    for _ in range(5):
        ref = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
        pts = np.column_stack([rng.uniform(0.1, 1.9, 9), rng.uniform(-1.0, 1.0, 9), np.zeros(9)])
        nodes = np.vstack([ref, pts])
        near = np.linalg.norm(nodes[:, None, :2] - nodes[None, :, :2], axis=2) < 0.9
        edges = np.array(
            [(i, j) for i in range(len(nodes)) for j in range(i + 1, len(nodes)) if near[i, j] and (i, j) != (0, 1)]
        )
        lengths = cs.distance(nodes[edges[:, 0]], nodes[edges[:, 1]])
        rm = Roadmap(nodes, edges, lengths, np.full(len(nodes), 2), 5)
        rm.reset_marks(valid=False)
        chk = DiscChecker(cs, (1.0, 0.0), 0.2)
        q = RecoveryContext(rm, chk, ref[0], ref[-1], RecoverySettings(connect_neighbours=1))
        offsets = distance_to_polyline(cs, q.P, ref)
        path, _ = lazy_route(q, ref[0], ref[-1], penalty=1.5, node_offset=offsets)
        # brute force: every simple roadmap path from node 0 to node 1 whose motions are valid
        best = math.inf
        for sp in _simple_paths(edges, 0, 1):
            X = nodes[sp]
            if (
                chk.are_valid(X).all()
                and chk.motions_valid(X[:-1], X[1:]).all()
                and chk.midpoints_valid(X[:-1], X[1:]).all()
            ):
                best = min(best, _weight(cs, X, ref, 1.5))
        # and every motion the search may take, the attachments of the ends to every node
        # included, checked exhaustively: the cheapest valid path over all of them
        least = _exhaustive_cheapest(cs, chk, nodes, edges, ref, 1.5, ref[0], ref[-1])
        if math.isinf(least):
            assert path is None
            continue
        assert path is not None
        assert chk.motions_valid(path[:-1], path[1:]).all() and chk.midpoints_valid(path[:-1], path[1:]).all()
        w = _weight(cs, path, ref, 1.5)
        assert least - 1e-9 <= w <= best + 1e-9


def test_choice_is_the_smallest_deviation_within_the_cost_bound_by_brute_force():
    # the oracle decides the bound in exact rational arithmetic; draws whose cost is within
    # a relative 1e-9 of the bound are left out, so that rounding cannot decide them
    rng = np.random.default_rng(0)
    tried = 0
    while tried < 200:
        k = int(rng.integers(1, 5))
        cands = [
            Candidate(f"c{i}", np.zeros((2, 1)), float(rng.uniform(1, 4)), float(rng.uniform(0, 3))) for i in range(k)
        ]
        bound, floor = float(rng.uniform(1, 2)), float(rng.uniform(0, 4))
        limit = Fraction(bound) * max(min(Fraction(c.cost) for c in cands), Fraction(floor))
        if any(abs(Fraction(c.cost) - limit) <= limit * Fraction(1, 10**9) for c in cands):
            continue
        tried += 1
        i, margin = choose(cands, bound, floor)
        ok = [j for j, c in enumerate(cands) if Fraction(c.cost) <= limit]
        assert i in ok
        assert cands[i].deviation == min(cands[j].deviation for j in ok)
        assert i == min(j for j in ok if cands[j].deviation == cands[i].deviation)  # ties: the earlier
        rest = [cands[j].deviation for j in ok if j != i]
        assert margin == (min(rest) - cands[i].deviation if rest else math.inf)


def test_choice_keeps_a_candidate_whose_cost_is_the_bound_up_to_rounding():
    cheap, bound = 1.1, 1.5
    at = bound * cheap  # the bound as the floating-point product rounds it
    over = at * (1 + 1e-9)
    cands = [
        Candidate("cheap", np.zeros((2, 1)), cheap, 1.0),
        Candidate("at", np.zeros((2, 1)), math.nextafter(at, math.inf), 0.5),
        Candidate("over", np.zeros((2, 1)), over, 0.1),
    ]
    assert choose(cands, bound)[0] == 1


def test_nearest_point_is_on_the_polyline_not_just_a_vertex(robot):
    cs = ConfigurationSpace.from_robot(robot)
    Y = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 2.0, 0.0]])
    i, p = nearest_point(cs, Y, np.array([1.3, 0.2, 0.0]))
    assert i == 0
    np.testing.assert_allclose(p, [1.3, 0.0, 0.0])
    ref = make_reference(cs, Y, np.array([1.3, 0.2, 0.0]), Y[-1], Y)
    np.testing.assert_allclose(ref.states[:2], [[1.3, 0.2, 0.0], [1.3, 0.0, 0.0]])
    assert ref.travelled_nodes.tolist() == [0]


def _planner(robot, obstacles=PILLARS, samples=500, seed=2, **kw):
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles(obstacles, frame=robot.root_link)
    p = MPVPlanner(
        robot,
        world,
        cs,
        PlannerSettings.from_dict(
            {
                "seed": seed,
                "roadmap": {"samples": samples},
                "ranking": {"max_paths": 15},
                "collision": {"resolution": 0.02},
            }
        ).replace(**kw),
    )
    p.rank(START, GOAL)
    return p


def _half(p):
    return CollisionChecker(
        p.robot, p.world, p.cspace, CheckerSettings(resolution=p.checker.resolution / 2), allowed=p.checker.allowed
    )


def _tip(robot, p, q):
    return robot.fk_rp(p.cspace.to_robot(q[None]))[1][0, robot.link_index("tool_link")]


def test_unchanged_c_space_keeps_the_reference_with_zero_deviation(robot):
    p = _planner(robot)
    r = p.recover()
    assert r.method == "kept"
    assert r.deviation == pytest.approx(0.0, abs=1e-12) and r.kept_fraction == 1.0 and r.violated_stretches == 0
    np.testing.assert_allclose(r.path, p.initial_path())


def test_recovery_from_mid_path_starts_there_rejoins_the_rest_and_never_goes_back(robot):
    p = _planner(robot)
    top = p.initial_path()
    k = max(1, len(top) // 3)
    current = 0.5 * (top[k - 1] + top[k])  # halfway along a segment
    ahead = top[(2 * len(top)) // 3]
    tip = _tip(robot, p, ahead)
    p.apply(AddObstacle(Obstacle("ahead", "cylinder", (0.05, 0.6), (tip[0], tip[1], 0.3))))
    assert p.checker.is_valid(current) and not p.checker.path_valid(top)
    r = p.recover(start=current)
    assert r.success and r.method != "failed"
    np.testing.assert_allclose(r.path[0], current)
    np.testing.assert_allclose(r.path[-1], GOAL)
    travelled = top[:k]
    d = np.min(np.linalg.norm(r.path[1:, None, :] - travelled[None], axis=2), axis=1)
    assert np.all(d > 1e-9)  # no travelled vertex is visited again
    assert _half(p).path_valid(r.path)
    # the reference's remaining vertices that are still valid are kept
    assert r.kept_fraction > 0
    np.testing.assert_allclose(p.reference, r.path)  # the recovery is the new active path


def test_every_returned_path_is_valid_at_half_resolution_and_holds_locked_joints(robot):
    p = _planner(robot)
    top = p.initial_path()
    tip = _tip(robot, p, top[len(top) // 2])
    p.apply([LockJoint("joint3", 0.0), AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3)))])
    r = p.recover()
    assert r.success
    np.testing.assert_allclose(r.path[:, 2], 0.0)
    chk = _half(p)
    assert chk.path_valid(r.path)
    assert p.checker.path_valid(r.path) and p.checker.midpoints_valid(r.path[:-1], r.path[1:]).all()
    # the winner is the closest candidate within the bound, returned shortened within r of its deviation
    ok = [c for c in r.candidates if c["within_bound"]]
    assert r.deviation <= min(c["deviation"] for c in ok) + p.checker.resolution


def test_set_goal_changes_the_query_goal_only(robot):
    p = _planner(robot)
    p.apply(SetGoal((("joint1", 2.5),)))
    assert p.query_goal[0] == 2.5 and p.goal[0] == 2.9
    r = p.recover()
    assert r.success
    np.testing.assert_allclose(r.path[-1], [2.5, 0.0, 0.0])
    np.testing.assert_allclose(changed_goal(GOAL, p.cspace, [SetGoal((("joint2", 0.1),))]), [2.9, 0.1, 0.0])
    p.reset()
    assert p.query_goal[0] == 2.9


def test_set_goal_parses_from_a_scenario():
    sc = load_scenario("pr2_right_goal")
    goals = [c for c in sc.changes if isinstance(c, SetGoal)]
    assert goals and dict(goals[0].values)["r_shoulder_pan_joint"] == -0.3


def test_to_dict_has_the_minimal_violation_fields(robot):
    p = _planner(robot)
    r = p.recover()
    d = r.to_dict(
        cspace=p.cspace,
        resolution=p.checker.resolution,
        obstacles=p.world.to_list(),
        scenario="s",
        robot="r",
        urdf="u",
        initial_path=p.initial_path(),
        rank_time_s=0.0,
    )
    for k in (
        "deviation",
        "frechet",
        "kept_fraction",
        "violated_stretches",
        "reconfigurations",
        "candidates",
        "margin",
    ):
        assert k in d
    assert d["method"] == "kept" and d["deviation"] == pytest.approx(0.0, abs=1e-12)


def test_a_ranked_set_of_one_still_recovers_by_local_repair(robot):
    p = _planner(robot)
    rs = p.ranked_set
    p.ranked_set = RankedSet(rs.paths[:1], rs.edge_ids[:1], rs.initial_nodes)
    top = p.initial_path()
    tip = _tip(robot, p, top[len(top) // 2])
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    r = recover(p.roadmap, p.ranked_set, p.checker, START, GOAL, p.settings.recovery, None, seed=1, reference=top)
    assert r.method in ("local", "repaired")
    assert r.violated_stretches >= 1
    assert _half(p).path_valid(r.path)


@pytest.mark.slow
@pytest.mark.ci
@pytest.mark.parametrize("name", EXTRA_SCENARIO_NAMES)
def test_every_extra_scenario_is_solved_on_15_seeds(name):
    from mpv_planner.bench.scenario_run import run_scenario

    for seed in range(1, 16):
        run = run_scenario(name, seed=seed, census=False)
        r = run.result
        assert r.success, (seed, r.reason)
        limit = run.planner.time_limit
        if limit:
            assert r.time_s <= limit + 1.0
        assert run.planner.checker.path_valid(r.path)
        assert run.planner.checker.midpoints_valid(r.path[:-1], r.path[1:]).all()
        for j, v in run.planner.cspace.locked.items():
            np.testing.assert_allclose(r.path[:, run.planner.cspace.index(j)], v)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(1, 12), k=st.integers(1, 30))
def test_nearest_points_of_a_batch_equal_nearest_point_row_by_row(seed, m, k):
    cs = load_scenario("pick_and_place").setup().cspace  # continuous base yaw and bounded joints
    rng = np.random.default_rng(seed)
    Y = rng.uniform(cs.lower, cs.upper, (m, cs.dim))
    X = rng.uniform(cs.lower, cs.upper, (k, cs.dim))
    expected = np.stack([nearest_point(cs, Y, x)[1] for x in X])
    np.testing.assert_array_equal(nearest_points(cs, Y, X), expected)


def test_pull_brings_a_far_detour_to_the_obstacle_keeping_it_valid_and_no_state_farther(robot):
    from mpv_planner.planning.metrics import densify
    from mpv_planner.planning.recovery.detours import pull

    cs = ConfigurationSpace.from_robot(robot)
    ref, rm = _ladder(cs)
    chk = DiscChecker(cs, (1.0, 0.0), 0.15)
    q = RecoveryContext(rm, chk, ref[0], ref[-1], RecoverySettings(connect_neighbours=3))
    far = np.array([[0.0, 0.0, 0.0], [0.5, 0.9, 0.0], [1.5, 0.9, 0.0], [2.0, 0.0, 0.0]])  # 0.9 rad off, the disc 0.15
    assert chk.motions_valid(far[:-1], far[1:]).all()
    pulled, within = pull(q, far, ref)
    for X in (pulled, within):
        np.testing.assert_allclose(X[[0, -1]], far[[0, -1]])
        assert chk.are_valid(X).all()
        assert chk.motions_valid(X[:-1], X[1:]).all() and chk.midpoints_valid(X[:-1], X[1:]).all()
    off = distance_to_polyline(cs, pulled, ref)
    before = distance_to_polyline(cs, densify(far, 4 * chk.resolution, cs.distance, cs.interpolate), ref).max()
    assert off.max() <= before + 1e-9
    # up against the disc: nothing of it stays much farther off than the disc's radius
    assert 0.15 <= off.max() < 0.3
    # the bounded version never grows past the longer of the detour and the reference
    assert cs.path_length(within) <= max(cs.path_length(far), cs.path_length(ref)) + 1e-9


def test_recover_runs_the_stages_it_is_given(robot):
    from mpv_planner.planning.recovery import Stages
    from mpv_planner.planning.recovery.kept import KeptStage
    from mpv_planner.planning.recovery.shortcut import ShortcutStage
    from mpv_planner.planning.recovery.shorten import ShortenStage

    p = _planner(robot)
    top = p.initial_path()
    tip = _tip(robot, p, top[len(top) // 2])
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    only_kept = Stages(KeptStage(), (), None, ShortenStage(), ShortcutStage())
    s = p.settings
    r = recover(p.roadmap, p.ranked_set, p.checker, START, GOAL, s.recovery, None, seed=1, stages=only_kept)
    assert r.method == "failed" and r.violated_stretches >= 1 and len(r.path) == 0
    full = recover(p.roadmap, p.ranked_set, p.checker, START, GOAL, s.recovery, None, seed=1)
    assert full.method in ("local", "ranked", "repaired")
