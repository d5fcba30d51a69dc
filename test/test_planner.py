import numpy as np
import pytest
from planar_pillars import GOAL, PILLARS, START

from mpv_planner.errors import MpvError, PlanningError, RoadmapError, UnknownJointError, WorldError
from mpv_planner.model.changes import AddObstacle, LockJoint, RemoveObstacle
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning import connection
from mpv_planner.planning.connection import components
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.roadmap import Roadmap


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _make(robot, seed=4, samples=400):
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles(PILLARS, frame=robot.root_link)
    return MPVPlanner(
        robot,
        world,
        cs,
        PlannerSettings.from_dict(
            {
                "seed": seed,
                "roadmap": {"samples": samples},
                "ranking": {"max_paths": 12},
                "collision": {"resolution": 0.02},
            }
        ),
    )


@pytest.fixture(scope="module")
def ranked(robot):
    p = _make(robot)
    p.rank(START, GOAL)
    return p


def test_rank_reports_sizes_and_times(ranked):
    r = ranked.rank_result
    assert r.roadmap_nodes == 402 and r.ranked_paths >= 2
    assert r.cost_range[0] == pytest.approx(r.raw_initial_cost)
    assert r.initial_cost <= r.raw_initial_cost + 1e-9
    assert r.time_s >= r.roadmap_time_s > 0 and r.checks > 0


def test_ranked_paths_are_valid_and_sorted_by_cost(ranked):
    costs = ranked.ranked.cost
    tol = ranked.ranked.cost_tolerance
    assert np.all(np.round(costs / tol)[:-1] <= np.round(costs / tol)[1:])
    for path in ranked.ranked_configurations():
        assert ranked.checker.path_valid(path)
        np.testing.assert_allclose(path[0], START)
        np.testing.assert_allclose(path[-1], GOAL)


def test_same_seed_gives_the_same_ranking(robot, ranked):
    again = _make(robot)
    again.rank(START, GOAL)
    assert [p.tolist() for p in again.ranked_set.paths] == [p.tolist() for p in ranked.ranked_set.paths]


@pytest.mark.parametrize(
    "start,goal,what",
    [
        (np.array([1.35, 0.0, 0.0]), GOAL, "start"),
        (START, np.array([9.0, 0.0, 0.0]), "goal"),
        (START, np.array([np.nan, 0, 0]), "goal"),
    ],
    ids=["start_in_collision", "goal_outside_limits", "goal_nan"],
)
def test_rank_rejects_bad_start_or_goal_naming_it(robot, start, goal, what):
    p = _make(robot, samples=50)
    with pytest.raises(MpvError, match=what):
        p.rank(start, goal)
    assert not p.is_ranked


def _sparse(robot, **ranking):
    # 5 uniform samples cannot link start and goal around the pillars on this seed
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles(PILLARS, frame=robot.root_link)
    return MPVPlanner(
        robot,
        world,
        cs,
        PlannerSettings.from_dict(
            {
                "seed": 1,
                "roadmap": {"samples": 5},
                "ranking": {"max_paths": 3, **ranking},
                "collision": {"resolution": 0.02},
            }
        ),
    )


def test_rank_grows_a_roadmap_that_leaves_start_and_goal_unconnected(robot):
    p = _sparse(robot)
    built = Roadmap.build(p.checker, START, GOAL, 5, seed=1)
    assert components(built)[0] != components(built)[1]
    res = p.rank(START, GOAL)
    assert res.roadmap_nodes > 7 and res.connection in ("growth", "planner")
    assert p.checker.path_valid(p.initial_path())


def test_rank_inserts_the_planners_path_when_the_uniform_roadmap_cannot_connect(robot, monkeypatch):
    # no growth at all: only the fallback planner's path can join start and goal
    monkeypatch.setattr(connection, "GROWTH_SHARE", 0.0)
    p = _sparse(robot, path_samples=40)
    res = p.rank(START, GOAL)
    assert res.connection == "planner" and res.growth_steps == 0 and res.planner_time_s > 0
    assert res.inserted_nodes >= 1 and res.roadmap_nodes == 7 + res.inserted_nodes
    rm = p.roadmap
    # every edge, the planner's included, is a valid motion at the checker's resolution
    assert p.checker.motions_valid(rm.nodes[rm.edges[:, 0]], rm.nodes[rm.edges[:, 1]]).all()
    for path in p.ranked_configurations():
        assert p.checker.path_valid(path)
        np.testing.assert_allclose(path[0], START)
        np.testing.assert_allclose(path[-1], GOAL)
    assert res.ranked_paths <= res.requested_paths == 3
    assert (res.shortfall == "") == (res.ranked_paths == 3)


def test_rank_names_the_budget_when_the_planner_cannot_connect(robot, monkeypatch):
    monkeypatch.setattr(connection, "GROWTH_SHARE", 0.0)
    # a wall along +y that the first link hits at 90 degrees: the base joint (limits
    # [-pi, pi]) cannot sweep from 0 to 2.9 rad, so no planner can connect them
    wall = Obstacle("wall", "box", (0.05, 1.2, 0.3), (0.0, 0.8, 0.15))
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles([*PILLARS, wall], frame=robot.root_link)
    settings = PlannerSettings.from_dict(
        {"seed": 1, "roadmap": {"samples": 5}, "ranking": {"time_limit": 0.5}, "collision": {"resolution": 0.02}}
    )
    p = MPVPlanner(robot, world, cs, settings)
    with pytest.raises(PlanningError, match=r"ranking\.time_limit 0\.5 s"):
        p.rank(START, GOAL)
    assert not p.is_ranked


def test_recover_before_rank_raises(robot):
    with pytest.raises(PlanningError, match="rank"):
        _make(robot).recover()


@pytest.mark.parametrize(
    "changes,error",
    [
        ([LockJoint("joint2", 0.1), LockJoint("wrist9", 0.0)], UnknownJointError),
        ([RemoveObstacle("nope")], WorldError),
        ([AddObstacle(Obstacle("a", "box", (1, 1, 1)))], WorldError),
    ],
    ids=["unknown_joint", "unknown_obstacle", "duplicate_obstacle"],
)
def test_a_bad_change_leaves_the_planner_unchanged(ranked, changes, error):
    before = (ranked.world.to_list(), dict(ranked.cspace.locked), ranked.checker, ranked.roadmap.node_mark.copy())
    with pytest.raises(error):
        ranked.apply(changes)
    assert ranked.world.to_list() == before[0] and ranked.cspace.locked == before[1]
    assert ranked.checker is before[2]
    np.testing.assert_array_equal(ranked.roadmap.node_mark, before[3])


def test_reset_returns_to_the_ranking_c_space(ranked):
    ranked.apply(LockJoint("joint3", 0.0))
    assert ranked.cspace.locked
    ranked.reset()
    assert not ranked.cspace.locked
    r = ranked.recover()
    assert r.method == "kept"
    np.testing.assert_allclose(r.path, ranked.initial_path())


def test_save_and_load_restore_the_ranking_and_refuse_another_world(robot, ranked, tmp_path):
    f = tmp_path / "rank.npz"
    ranked.save(f)
    other = _make(robot)
    other.load(f, START, GOAL)
    assert other.rank_result.from_cache
    assert [p.tolist() for p in other.ranked_set.paths] == [p.tolist() for p in ranked.ranked_set.paths]
    np.testing.assert_allclose(other.recover().path, ranked.recover().path)
    moved = _make(robot)
    moved.apply(RemoveObstacle("a"))
    moved._rank_world = moved.world.copy()
    with pytest.raises(RoadmapError, match="world"):
        moved.load(f, START, GOAL)
