"""Path shortening: ranked paths shortened at the guarantee and still diverse; local
detours shortened within their deviation bound, with no vertex they do not need."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from planar_pillars import GOAL, PILLARS, START, ranked_planner

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.changes import AddObstacle
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.distances import resampled_frechet
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.vertex_reduction import DeviationBound, shorten_detour


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _planner(robot, obstacles=PILLARS, shorten=True):
    return ranked_planner(robot, obstacles, ranking={"shorten": shorten})


@pytest.fixture(scope="module")
def ranked(robot):
    return _planner(robot)


def _fresh_checker(p, resolution=None):
    """A checker built anew for the planner's C-space (nothing shared but the robot)."""
    return CollisionChecker(
        p.robot,
        p.world.copy(),
        p.cspace.copy(),
        CheckerSettings(resolution=resolution or p.checker.resolution),
        allowed=p.checker.allowed,
    )


def _motions_at_guarantee(chk, X):
    A, B = X[:-1], X[1:]
    return chk.motions_valid(A, B) & chk.midpoints_valid(A, B)


def test_shortened_ranked_paths_are_valid_at_the_guarantee_and_no_longer(ranked):
    chk = _fresh_checker(ranked)
    cs = ranked.cspace
    for raw, path in zip(ranked.roadmap_paths(), ranked.ranked_configurations()):
        np.testing.assert_array_equal(path[0], raw[0])
        np.testing.assert_array_equal(path[-1], raw[-1])
        assert chk.are_valid(path).all()
        ok = _motions_at_guarantee(chk, path)
        # a motion that fails is a roadmap edge of the raw path kept as it is
        raw_edges = {(a.tobytes(), b.tobytes()) for a, b in zip(raw[:-1], raw[1:])}
        for i in np.flatnonzero(~ok):
            assert (path[i].tobytes(), path[i + 1].tobytes()) in raw_edges
        assert cs.path_length(path) <= cs.path_length(raw) + 1e-9
    assert ranked.rank_result.shortened_paths >= 1
    assert ranked.rank_result.initial_cost < ranked.rank_result.raw_initial_cost


def test_shortened_ranked_paths_stay_pairwise_distinct_by_the_frechet_test(ranked):
    paths, raws, tau = ranked.ranked_configurations(), ranked.roadmap_paths(), ranked.rank_result.tau
    cs, step = ranked.cspace, tau / 4
    assert tau > 0 and len(paths) >= 2
    for i in range(len(paths)):
        for j in range(i + 1, len(paths)):
            f = resampled_frechet(cs, paths[i], paths[j], step)
            # above tau, or (a pair the raw paths already had closer) no closer than raw
            assert f > tau or f >= resampled_frechet(cs, raws[i], raws[j], step), (i, j)


def test_the_active_path_is_the_shortened_top_path_and_results_keep_the_roadmap_figures(ranked):
    r, cs = ranked.rank_result, ranked.cspace
    np.testing.assert_array_equal(ranked.reference, ranked.initial_path())
    np.testing.assert_array_equal(ranked.initial_path(), ranked.ranked_configurations()[0])
    assert r.raw_initial_cost == pytest.approx(float(ranked.ranked.cost[0]))
    assert r.raw_initial_nodes == len(ranked.roadmap_paths()[0])
    assert r.initial_cost == pytest.approx(cs.path_length(ranked.initial_path()))
    assert r.initial_nodes == len(ranked.initial_path())
    assert r.cost_range[0] == pytest.approx(float(ranked.ranked.cost.min()))
    assert r.shortened_cost_range[0] <= r.initial_cost
    assert r.shortening_time_s > 0


def test_a_saved_ranking_loads_its_shortened_paths(ranked, tmp_path, robot):
    f = tmp_path / "rank.npz"
    ranked.save(f)
    cs = ConfigurationSpace.from_robot(robot)
    other = MPVPlanner(robot, World.from_obstacles(PILLARS, frame=robot.root_link), cs, ranked.settings)
    rr = other.load(f, START, GOAL)
    assert rr.from_cache and rr.shortened_paths == ranked.rank_result.shortened_paths
    assert rr.tau == ranked.rank_result.tau and rr.initial_cost == ranked.rank_result.initial_cost
    for a, b in zip(other.ranked_configurations(), ranked.ranked_configurations()):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(other.reference, ranked.reference)


def test_shortening_off_follows_the_roadmap_path(robot):
    p = _planner(robot, shorten=False)
    for a, b in zip(p.ranked_configurations(), p.roadmap_paths()):
        np.testing.assert_array_equal(a, b)
    assert p.rank_result.shortened_paths == 0
    assert p.rank_result.initial_cost == p.rank_result.raw_initial_cost


def _on_chord(cs, u, v, w, tol=1e-9):
    """Whether v lies on the straight motion u -> w."""
    d = cs.difference(u, w)
    dd = float(d @ d)
    t = 0.0 if dd == 0 else float(np.clip(cs.difference(u, v) @ d / dd, 0.0, 1.0))
    return float(cs.distance(cs.interpolate(u, w, t), v)) < tol


def test_a_local_recovery_keeps_no_subdivision_vertex(robot):
    p = _planner(robot)
    top = p.initial_path()
    tip = robot.fk_rp(p.cspace.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.05, 0.6), (tip[0], tip[1], 0.3))))
    r = p.recover(census=False)
    assert r.success
    cs, X = p.cspace, r.path
    assert _motions_at_guarantee(_fresh_checker(p), X).all()
    ref = cs.constrain(top)
    for i in range(1, len(X) - 1):
        if np.any(cs.distance(ref, X[i]) < 1e-9):
            continue  # a vertex of the reference, kept where valid
        assert not _on_chord(cs, X[i - 1], X[i], X[i + 1]), i
    assert r.nodes == len(X)  # reconfigurations are counted on this polyline


def _walk(checker, rng, steps, scale):
    """A valid path (every motion valid at the guarantee) from a random valid state."""
    cs = checker.cspace
    lo, hi = cs.bounds()
    q = None
    for _ in range(200):
        q = rng.uniform(lo, hi)
        if checker.is_valid(q):
            break
    path = [q]
    for _ in range(steps * 6):
        if len(path) > steps:
            break
        nxt = np.clip(path[-1] + rng.normal(0.0, scale, cs.dim), lo, hi)
        if checker.is_valid(nxt) and _motions_at_guarantee(checker, np.stack([path[-1], nxt])).all():
            path.append(nxt)
    return np.array(path)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000), n_obstacles=st.integers(0, 3))
def test_a_shortened_detour_is_no_farther_no_longer_and_keeps_only_needed_vertices(robot, seed, n_obstacles):
    rng = np.random.default_rng(seed)
    obstacles = [
        Obstacle(f"o{i}", "cylinder", (float(rng.uniform(0.05, 0.12)), 0.6), (*rng.uniform(-1.2, 1.2, 2), 0.3))
        for i in range(n_obstacles)
    ]
    cs = ConfigurationSpace.from_robot(robot)
    chk = CollisionChecker(robot, World.from_obstacles(obstacles, frame=robot.root_link), cs, CheckerSettings(0.04))
    walk = _walk(chk, rng, 5, 0.4)
    if len(walk) < 3:
        return
    from mpv_planner.planning.metrics import densify

    X = densify(walk, 4 * chk.resolution, cs.distance, cs.interpolate)  # subdivided, as a pulled detour
    # the stretch it replaces: a bent polyline between the same ends (invalid in the changed space)
    mid = cs.interpolate(X[0], X[-1], 0.5) + rng.normal(0.0, 0.3, cs.dim)
    S = np.stack([X[0], mid, X[-1]])
    Y = np.vstack([X[0] - 0.1, S, X[-1] + 0.1])  # the whole reference around it
    Z = shorten_detour(X, chk, S, Y)
    np.testing.assert_array_equal(Z[0], X[0])
    np.testing.assert_array_equal(Z[-1], X[-1])
    assert cs.path_length(Z) <= cs.path_length(X) + 1e-9
    bound = DeviationBound.of(cs, X, S, Y, chk.resolution)
    fwd, bwd = bound.measure(Z)
    assert fwd <= bound.forward + 1e-9 and bwd <= bound.backward + 1e-9
    fresh = CollisionChecker(robot, World.from_obstacles(obstacles, frame=robot.root_link), cs, CheckerSettings(0.04))
    assert fresh.are_valid(Z).all() and _motions_at_guarantee(fresh, Z).all()
    # every interior vertex is needed: without it a motion is invalid or the detour leaves the bound
    for i in range(1, len(Z) - 1):
        W = np.delete(Z, i, axis=0)
        valid = _motions_at_guarantee(fresh, Z[[i - 1, i + 1]]).all()
        f, b = bound.measure(W)
        assert not valid or f > bound.forward + 1e-12 or b > bound.backward + 1e-12, i
