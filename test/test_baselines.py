"""Tests of mpv_planner.baselines.planners: one interface over OMPL planners and our LazyPRM*."""

from __future__ import annotations

import math

import numpy as np
import pytest
from toy_arm import BLOCK, GOAL, START, TOY_XML, checker, make_checker, robot, toy_robot  # noqa: F401

from mpv_planner.baselines import lazy_prm_star
from mpv_planner.baselines import planners as BL
from mpv_planner.errors import PlanningError
from mpv_planner.model.world import Obstacle
from mpv_planner.ompl.bridge import PlanResult


def test_every_baseline_constructs():
    assert {"LazyPRMstar", "RRTConnect", "PRMstar", "RRTstar", "InformedRRTstar", "AORRTC", "BITstar"} <= set(
        BL.BASELINES
    )
    for name in BL.BASELINES:
        b = BL.get_baseline(name)
        assert b.name == name
        assert isinstance(b, BL.Baseline)
    for paper, ours in BL.PAPER_BASELINES.items():
        assert BL.get_baseline(paper).name == ours


def test_unknown_baseline_and_bad_options():
    with pytest.raises(PlanningError) as e:
        BL.get_baseline("RRT*")
    assert "RRT*" in str(e.value) and "LazyPRMstar" in str(e.value) and "AORRTC" in str(e.value)
    with pytest.raises(PlanningError, match="options"):
        BL.get_baseline("RRTConnect", colour="red")
    with pytest.raises(PlanningError, match="initial_samples"):
        BL.get_baseline("LazyPRMstar", initial_samples=0)
    with pytest.raises(PlanningError, match="planner"):
        BL.OmplBaseline("x", "NoSuchPlanner")


def test_prm_star_radius_and_k():
    r1 = BL.prm_star_radius(100, 3, 100.0)
    r2 = BL.prm_star_radius(1000, 3, 100.0)
    assert 0 < r2 < r1
    # gamma for d = 2, mu = pi (unit disc volume): 2 (3/2)^(1/2)
    assert BL.prm_star_radius(2, 2, math.pi) == pytest.approx(2 * math.sqrt(1.5) * math.sqrt(math.log(2) / 2))
    assert BL.prm_star_k(1000, 2) == math.ceil(math.e * 1.5 * math.log(1000))


def test_lazy_prm_star_finds_valid_path(checker):
    lz = BL.LazyPRMstar(initial_samples=300)
    r = lz.plan(checker, START, GOAL, time_limit=5.0, seed=4)
    assert isinstance(r, PlanResult)
    assert r.success and r.status == "solved" and r.planner == "LazyPRMstar"
    assert checker.path_valid(r.path)
    np.testing.assert_allclose(r.path[0], START)
    np.testing.assert_allclose(r.path[-1], GOAL)
    assert r.tree_nodes >= 302 and r.cost == pytest.approx(checker.cspace.path_length(r.path))
    again = lz.plan(checker, START, GOAL, time_limit=5.0, seed=4)
    np.testing.assert_array_equal(r.path, again.path)


def test_lazy_checking_checks_fewer_states_than_all_edges(checker):
    lz = BL.LazyPRMstar(initial_samples=300)
    checker.stats.reset()
    r = lz.plan(checker, START, GOAL, time_limit=5.0, seed=4)
    used = checker.stats.states
    assert r.success and r.tree_nodes == 302  # solved on the first roadmap
    assert r.checks <= used
    cs = checker.cspace
    rng = np.random.default_rng(4)
    lo, hi = cs.reduced_bounds()
    nodes = np.vstack([START, GOAL, cs.lift(rng.uniform(lo, hi, size=(300, cs.reduced_dim)))])
    E = lz.connections(checker, nodes, cs.reduced_dim, float(np.prod(hi - lo)))
    steps = np.maximum(1, np.ceil(cs.distance(nodes[E[:, 0]], nodes[E[:, 1]]) / checker.resolution))
    all_states = int(np.sum(steps + 1)) + len(nodes)
    assert used < all_states / 5, (used, all_states)


def test_lazy_prm_star_dnf_when_disconnected(robot):
    post = Obstacle("post", "box", (0.1, 0.1, 1.0), (0.25, 0.0, 0.0))
    ch = make_checker(robot, obstacles=(post,), edit=lambda cs: cs.limit("j1", -1.5, 1.5))
    r = BL.LazyPRMstar(initial_samples=50).plan(ch, START, GOAL, time_limit=1.0, seed=1)
    assert not r.success and r.status == "DNF" and r.path.shape == (0, 3)
    assert r.tree_nodes > 52  # the roadmap was densified


@pytest.mark.parametrize(
    "name, options", [("LazyPRMstar", {}), ("RRTConnect", {}), ("AORRTC", {"stop_at_first": True})]
)
def test_replan_respects_lock(robot, name, options):
    changed = make_checker(robot, edit=lambda cs: cs.lock("j3", -0.3))
    b = BL.get_baseline(name, **options)
    r = b.replan(changed, START, GOAL, time_limit=3.0, seed=3)
    assert r.success, r.message
    assert np.all(r.path[:, 2] == -0.3)
    assert r.reduced_path.shape[1] == 2
    assert changed.path_valid(r.path)


def test_ompl_baseline_dnf(robot):
    post = Obstacle("post", "box", (0.1, 0.1, 1.0), (0.25, 0.0, 0.0))
    ch = make_checker(robot, obstacles=(post,), edit=lambda cs: cs.limit("j1", -1.5, 1.5))
    r = BL.get_baseline("Informed RRT*-Connect").plan(ch, START, GOAL, time_limit=0.2, seed=1)
    assert not r.success and r.status == "DNF" and r.planner == "InformedRRTstar"


def _brute_force_pairs(cs, nodes, r, cap):
    """Reference roadmap edges: every pair within r (periodic metric), each node's cap nearest."""
    N = len(nodes)
    D = np.array([[cs.distance(nodes[i], nodes[j]) for j in range(N)] for i in range(N)])
    out = {(0, 1)}
    for i in range(N):
        near = [j for j in np.argsort(D[i], kind="stable") if j != i and D[i, j] <= r]
        for j in near[: cap if cap else None]:
            out.add((min(i, j), max(i, j)))
    return out


@pytest.mark.parametrize("cap", [0, 4])
@pytest.mark.parametrize("chunk", [7, 2048])  # queried in many chunks (deadline checks between) or in one
def test_lazy_prm_star_connections_match_a_brute_force_reference(checker, cap, chunk, monkeypatch):
    monkeypatch.setattr(lazy_prm_star, "_QUERY_CHUNK", chunk)
    cs = checker.cspace
    rng = np.random.default_rng(7)
    lo, hi = cs.reduced_bounds()
    nodes = cs.lift(rng.uniform(lo, hi, size=(60, cs.reduced_dim)))
    planner = BL.LazyPRMstar(max_neighbours=cap, radius_factor=0.5)
    d = cs.reduced_dim
    measure = float(np.prod(hi - lo))
    E = planner.connections(checker, nodes, d, measure)
    r = BL.prm_star_radius(len(nodes), d, measure, 0.5)
    got = {tuple(map(int, e)) for e in E}
    assert got == _brute_force_pairs(cs, nodes, r, cap)  # random samples: no distance ties
    assert [tuple(e) for e in E] == sorted(got)


def test_lazy_prm_star_connecting_stops_at_a_passed_deadline(checker):
    cs = checker.cspace
    lo, hi = cs.reduced_bounds()
    nodes = cs.lift(np.random.default_rng(1).uniform(lo, hi, size=(50, cs.reduced_dim)))
    planner = BL.LazyPRMstar()
    assert planner.connections(checker, nodes, cs.reduced_dim, 1.0, deadline=0.0) is None
