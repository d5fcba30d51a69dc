"""The recovery fallback seeded from the roadmap and the scenario where
the ranked set dies and the roadmap disconnects (point 8)."""

from collections import deque

import numpy as np
import pytest
from disc_checker import DiscChecker
from toy_arm import GOAL, START, make_checker, toy_robot

from mpv_planner.bench.scenario_run import run_scenario
from mpv_planner.errors import MpvError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.resources import EXTRA_SCENARIO_NAMES
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import FallbackSettings, PlannerSettings, RecoverySettings
from mpv_planner.ompl.bridge import plan_between
from mpv_planner.planning.recovery import RecoveryContext, recover
from mpv_planner.planning.recovery.fallback import _ATTACH, fallback, roadmap_seeds
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, Roadmap


def _grid_roadmap(cs, rng):
    """A 6 x 4 grid of nodes over (joint1, joint2) joined to their grid neighbours, random marks."""
    xs, ys = np.linspace(0.0, 2.5, 6), np.linspace(-1.0, 1.0, 4)
    nodes = np.array([[x, y, 0.0] for y in ys for x in xs])
    idx = np.arange(len(nodes)).reshape(4, 6)
    edges = np.array(
        [(idx[r, c], idx[r, c + 1]) for r in range(4) for c in range(5)]
        + [(idx[r, c], idx[r + 1, c]) for r in range(3) for c in range(6)]
    )
    lengths = cs.distance(nodes[edges[:, 0]], nodes[edges[:, 1]])
    rm = Roadmap(nodes, edges, lengths, np.full(len(nodes), 2), 5)
    rm.node_mark[:] = rng.choice([VALID, UNKNOWN], len(nodes), p=[0.8, 0.2])
    rm.edge_mark[:] = rng.choice([VALID, INVALID, UNKNOWN], len(edges), p=[0.6, 0.2, 0.2])
    return rm


@pytest.mark.parametrize("seed", range(8))
def test_seeds_are_the_nodes_reached_through_edges_marked_valid_by_brute_force(seed):
    cs = ConfigurationSpace.from_robot(RobotModel.from_name("planar_3dof"))
    rng = np.random.default_rng(seed)
    rm = _grid_roadmap(cs, rng)
    chk = DiscChecker(cs, (1.25, 0.0), 0.2)
    x, other = np.array([-0.2, -0.9, 0.0]), np.array([2.7, 0.9, 0.0])
    q = RecoveryContext(rm, chk, x, other, RecoverySettings(connect_neighbours=3))
    s = roadmap_seeds(q, x, other)
    # brute force: the nearest nodes x reaches by a valid straight motion, then
    # breadth-first over VALID edges between VALID nodes
    joined = [
        i
        for i in range(rm.n_nodes)
        if rm.node_mark[i] == VALID and chk.motions_status(x[None], rm.nodes[i][None])[0][0]
    ]
    near = set(np.argsort(cs.distance(rm.nodes, x), kind="stable")[:_ATTACH].tolist())
    seen, todo = set(), deque(i for i in joined if i in near)
    while todo:
        u = todo.popleft()
        if u in seen:
            continue
        seen.add(u)
        for e, (a, b) in enumerate(rm.edges):
            if rm.edge_mark[e] == VALID and u in (a, b):
                v = int(b if u == a else a)
                if rm.node_mark[v] == VALID:
                    todo.append(v)
    assert set(s.nodes.tolist()) == seen
    d = cs.distance(rm.nodes[s.nodes], other)
    assert np.all(np.diff(d) >= 0)  # nearest the other end first
    for v in s.nodes:
        route = s.route(int(v))
        assert route[0] == v and route[-1] in joined
        for a, b in zip(route[:-1], route[1:], strict=True):
            e = np.flatnonzero(
                ((rm.edges[:, 0] == a) & (rm.edges[:, 1] == b)) | ((rm.edges[:, 0] == b) & (rm.edges[:, 1] == a))
            )
            assert e.size and rm.edge_mark[e[0]] == VALID


def test_plan_between_joins_one_of_the_starts_to_one_of_the_goals():
    robot = toy_robot()
    chk = make_checker(robot)
    cs = chk.cspace
    starts = np.array([START, [-1.2, 0.3, 0.0], [-0.8, -0.3, 0.2]])
    goals = np.array([GOAL, [1.2, 0.3, 0.0]])
    res = plan_between(chk, starts, goals, time_limit=5.0, seed=3, range=0.5)
    assert res.result.success
    path = res.result.path
    np.testing.assert_array_equal(path[0], cs.constrain(starts[res.start_index]))
    np.testing.assert_array_equal(path[-1], cs.constrain(goals[res.goal_index]))
    assert chk.path_valid(path)


def test_plan_between_rejects_seeds_of_the_wrong_width():
    chk = make_checker(toy_robot())
    with pytest.raises(MpvError, match="starts"):
        plan_between(chk, np.zeros((2, 2)), GOAL[None])


@pytest.fixture(scope="module")
def bulkhead_stages():
    """cluttered_bulkhead on seed 1 (with the fallback), and recovered again without it
    from unknown marks (every other stage runs)."""
    sc_run = run_scenario("cluttered_bulkhead", seed=1, census=False)
    p = sc_run.planner
    p.roadmap.reset_marks(valid=False)
    r = recover(
        p.roadmap,
        p.ranked_set,
        p.checker,
        sc_run.setup.start,
        sc_run.setup.goal,
        p.settings.recovery,
        None,
        seed=p.settings.seed,
        reference=sc_run.initial_path,
        census_paths=False,
    )
    return sc_run, r


def test_bulkhead_kills_every_ranked_path_and_disconnects_the_roadmap(bulkhead_stages):
    run, r = bulkhead_stages
    n = len(run.planner.ranked_set)
    assert r.method == "failed"
    assert f"ranked: all {n} ranked paths are invalid in the changed C-space" in r.reason
    assert "repaired: the roadmap is disconnected in the changed C-space" in r.reason
    # and with the fallback the scenario is solved
    assert run.result.method == "fallback"


def test_seeded_fallback_path_is_valid_at_the_midpoints_and_holds_the_wrist(bulkhead_stages):
    run, _ = bulkhead_stages
    p = run.planner
    cs = p.cspace
    q = RecoveryContext(
        p.roadmap,
        p.checker,
        cs.constrain(run.setup.start),
        cs.constrain(run.setup.goal),
        RecoverySettings(connect_neighbours=10),
    )
    path, why = fallback(q, FallbackSettings("RRTConnect", seeded=True), 10.0)
    assert path is not None, why
    np.testing.assert_array_equal(path[0], q.Sa)
    np.testing.assert_array_equal(path[-1], q.Sb)
    assert p.checker.path_valid(path) and p.checker.midpoints_valid(path[:-1], path[1:]).all()
    assert np.all(path[:, cs.index("joint3")] == 0.0)


def test_bulkhead_is_an_extra_scenario():
    assert "cluttered_bulkhead" in EXTRA_SCENARIO_NAMES


def test_fallback_seeded_setting_is_validated_by_name():
    assert PlannerSettings().fallback.seeded is False
    with pytest.raises(MpvError, match="seeded"):
        PlannerSettings.from_dict({"fallback": {"seeded": "yes"}})
