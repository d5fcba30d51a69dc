import numpy as np
import pytest
from planar_pillars import GOAL, PILLARS, START

from mpv_planner.errors import MpvError, PlanningError, RoadmapError, UnknownJointError, WorldError
from mpv_planner.model.changes import AddObstacle, LockJoint, RemoveObstacle
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.planner import MPVPlanner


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


def _sparse(robot, growth_steps):
    # 5 samples cannot link start and goal around the pillars on this seed
    cs = ConfigurationSpace.from_robot(robot)
    world = World.from_obstacles(PILLARS, frame=robot.root_link)
    return MPVPlanner(
        robot,
        world,
        cs,
        PlannerSettings.from_dict(
            {
                "seed": 1,
                "roadmap": {"samples": 5, "growth_steps": growth_steps},
                "ranking": {"max_paths": 3},
                "collision": {"resolution": 0.02},
            }
        ),
    )


def test_rank_grows_a_roadmap_that_leaves_start_and_goal_unconnected(robot):
    with pytest.raises(PlanningError, match="not connected"):
        _sparse(robot, 0).rank(START, GOAL)
    p = _sparse(robot, 6)
    res = p.rank(START, GOAL)
    assert res.roadmap_nodes > 7
    assert p.checker.path_valid(p.initial_path())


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
