import numpy as np
import pytest

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import RoadmapError
from mpv_planner.model.changes import AddObstacle, apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, Roadmap, kdtree_coordinates

START = np.array([0.0, 0.0, 0.0])
GOAL = np.array([2.9, 0.0, 0.0])


@pytest.fixture(scope="module")
def setup():
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles([Obstacle("p", "cylinder", (0.1, 0.6), (0.2, 1.0, 0.3))], frame=robot.root_link)
    checker = CollisionChecker(robot, world, cs, CheckerSettings(resolution=0.02))
    rm = Roadmap.build(checker, START, GOAL, samples=300, k=5, seed=3)
    return robot, cs, world, checker, rm


def test_roadmap_nodes_and_edges_are_valid_at_the_checker_resolution(setup):
    _, _, _, checker, rm = setup
    assert rm.n_nodes == 302
    assert checker.are_valid(rm.nodes).all()
    assert checker.motions_valid(rm.nodes[rm.edges[:, 0]], rm.nodes[rm.edges[:, 1]]).all()
    np.testing.assert_allclose(rm.nodes[0], START)
    np.testing.assert_allclose(rm.nodes[1], GOAL)


def test_edges_are_unique_and_ordered(setup):
    rm = setup[4]
    assert np.all(rm.edges[:, 0] < rm.edges[:, 1])
    assert len(np.unique(rm.edges, axis=0)) == rm.n_edges


def test_visibility_counts_successful_connections_out_of_k(setup):
    rm = setup[4]
    assert rm.visibility.min() >= 0 and rm.visibility.max() <= rm.k
    deg = np.bincount(rm.edges.reshape(-1), minlength=rm.n_nodes)
    # a node's own successful attempts are edges of that node
    assert np.all(rm.visibility <= deg)


def test_same_seed_builds_the_same_roadmap(setup):
    _, _, _, checker, rm = setup
    again = Roadmap.build(checker, START, GOAL, samples=300, k=5, seed=3)
    np.testing.assert_array_equal(again.nodes, rm.nodes)
    np.testing.assert_array_equal(again.edges, rm.edges)


def test_periodic_kdtree_coordinates_match_the_wrapped_metric():
    robot = RobotModel.from_name("pr2")
    cs = ConfigurationSpace.from_robot(robot)
    from scipy.spatial import cKDTree

    Q = cs.sample(np.random.default_rng(0), 200)
    X, box = kdtree_coordinates(cs, Q)
    d, _ = cKDTree(X, boxsize=box).query(X[:20], k=2)
    brute = np.sort(cs.distance(Q[:20, None], Q[None]), axis=1)[:, 1]
    np.testing.assert_allclose(d[:, 1], brute, rtol=1e-9)


def test_marks_after_a_change_are_lazy_and_removing_the_obstacle_restores_them(setup):
    robot, cs, world, checker, rm = setup
    rm = Roadmap(rm.nodes.copy(), rm.edges.copy(), rm.lengths.copy(), rm.visibility.copy(), rm.k)
    block = Obstacle("block", "box", (0.3, 0.3, 0.6), (0.7, 0.0, 0.3))
    changed = apply_changes(world, cs, [AddObstacle(block)])
    c2 = CollisionChecker(robot, changed.world, changed.cspace, checker.settings, allowed=checker.allowed)
    rm.reset_marks()
    assert np.all(rm.node_mark == UNKNOWN)
    ok = rm.mark_nodes(c2, changed.cspace, np.arange(rm.n_nodes))
    assert (~ok).any(), "the block should invalidate some nodes"
    assert np.all(rm.node_mark[~ok] == INVALID)
    eok = rm.mark_edges(c2, changed.cspace, np.arange(rm.n_edges))
    # an edge touching an invalid node is invalid
    bad_nodes = np.flatnonzero(~ok)
    touching = np.isin(rm.edges, bad_nodes).any(axis=1)
    assert not eok[touching].any()
    # nothing was deleted; back in the original world every mark is valid again
    rm.reset_marks()
    assert rm.mark_nodes(checker, cs, np.arange(rm.n_nodes)).all()
    assert rm.mark_edges(checker, cs, np.arange(rm.n_edges)).all()
    assert np.all(rm.edge_mark == VALID)


def test_save_load_round_trip_and_refuse_a_different_key(setup, tmp_path):
    rm = setup[4]
    rm.key = {"robot": "abc", "world": "w1"}
    f = tmp_path / "rm.npz"
    rm.save(f, extra={"paths": np.array([0, 5, 1])})
    back, extra = Roadmap.load(f, key={"robot": "abc", "world": "w1"})
    np.testing.assert_array_equal(back.nodes, rm.nodes)
    np.testing.assert_array_equal(back.edges, rm.edges)
    np.testing.assert_array_equal(extra["paths"], [0, 5, 1])
    with pytest.raises(RoadmapError, match="differs in: world"):
        Roadmap.load(f, key={"robot": "abc", "world": "w2"})


def test_load_of_a_missing_file_raises_roadmap_error(tmp_path):
    with pytest.raises(RoadmapError):
        Roadmap.load(tmp_path / "nope.npz")


def test_build_refuses_an_invalid_start(setup):
    _, _, _, checker, _ = setup
    with pytest.raises(RoadmapError, match="start"):
        Roadmap.build(checker, np.array([1.35, 0.0, 0.0]), GOAL, samples=10)


def test_grow_adds_valid_nodes_and_edges_and_keeps_the_old_ones(setup):
    _, cs, _, checker, _ = setup
    rm = Roadmap.build(checker, START, GOAL, samples=40, k=5, seed=3)
    nodes, edges = rm.nodes.copy(), rm.edges.copy()
    added = rm.grow(checker, 30, seed=4)
    assert rm.n_nodes == 72 and rm.n_edges == len(edges) + added > len(edges)
    np.testing.assert_array_equal(rm.nodes[:42], nodes)
    np.testing.assert_array_equal(rm.edges[: len(edges)], edges)
    assert checker.are_valid(rm.nodes).all()
    assert checker.motions_valid(rm.nodes[rm.edges[:, 0]], rm.nodes[rm.edges[:, 1]]).all()
    assert len(np.unique(rm.edges, axis=0)) == rm.n_edges and np.all(rm.edges[:, 0] < rm.edges[:, 1])
    assert len(rm.visibility) == len(rm.node_mark) == rm.n_nodes and len(rm.edge_mark) == rm.n_edges
    np.testing.assert_allclose(rm.lengths, cs.distance(rm.nodes[rm.edges[:, 0]], rm.nodes[rm.edges[:, 1]]))
    assert rm.edge_lookup()[tuple(rm.edges[-1])] == rm.n_edges - 1


def test_a_cut_range_marks_exactly_the_nodes_outside_it_invalid_without_collision_checks(setup):
    robot, _, _, checker, rm = setup
    saved = rm.node_mark.copy(), rm.edge_mark.copy()
    try:
        cs = ConfigurationSpace.from_robot(robot)
        joint = cs.joint_names[1]
        cs.limit(joint, -0.5, 0.5)
        rm.reset_marks(valid=False)
        rm.node_mark[:3] = VALID  # known marks are left alone
        before = checker.stats.states
        n = rm.mark_out_of_bounds(cs)
        assert checker.stats.states == before
        outside = np.abs(rm.nodes[:, 1]) > 0.5 + 1e-9
        outside[:3] = False
        assert n == outside.sum() > 0
        assert np.all(rm.node_mark[outside] == INVALID)
        assert np.all(rm.node_mark[3:][~outside[3:]] == UNKNOWN)
    finally:
        rm.node_mark[:], rm.edge_mark[:] = saved
