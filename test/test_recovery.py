import math

import numpy as np
import pytest
from planar_pillars import GOAL, PILLARS, START

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import PlanningError
from mpv_planner.model.changes import AddObstacle, LockJoint
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.recovery import RankedSet, theorem1_log_bound
from mpv_planner.planning.roadmap import UNKNOWN


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _planner(robot, obstacles, samples=500, seed=2, **kw):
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


def _half_resolution_checker(p):
    return CollisionChecker(
        p.robot, p.world, p.cspace, CheckerSettings(resolution=p.checker.resolution / 2), allowed=p.checker.allowed
    )


def test_unchanged_c_space_keeps_the_top_ranked_path(robot):
    p = _planner(robot, PILLARS)
    r = p.recover()
    assert r.method == "kept" and r.violated_stretches == 0
    np.testing.assert_allclose(r.path, p.initial_path())
    assert r.valid_paths == r.ranked_paths and r.feasible


def test_locked_joint_is_held_constant_on_recovery(robot):
    p = _planner(robot, PILLARS)
    p.apply(LockJoint("joint3", 0.0))
    r = p.recover()
    assert r.success
    np.testing.assert_allclose(r.path[:, 2], 0.0)
    assert r.joint_names == ("joint1", "joint2")
    assert r.reduced_path.shape[1] == 2
    assert _half_resolution_checker(p).path_valid(r.path)


def test_an_obstacle_on_the_top_path_offers_a_lower_ranked_path_as_a_candidate(robot):
    p = _planner(robot, PILLARS)
    top = p.initial_path()
    # put a pillar where the top path's end effector passes halfway
    tip = robot.fk_rp(p.cspace.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    assert not p.checker.path_valid(top)
    r = p.recover()
    ranked = [c for c in r.candidates if c["name"] == "ranked"]
    assert len(ranked) == 1 and ranked[0]["rank"] >= 1
    assert _half_resolution_checker(p).path_valid(r.path)
    np.testing.assert_allclose(r.path[0], START)
    np.testing.assert_allclose(r.path[-1], GOAL)


def test_when_every_ranked_path_is_blocked_the_reference_is_repaired(robot):
    p = _planner(robot, PILLARS)
    # keep only the top path in the ranked set, then block it
    rs = p.ranked_set
    p.ranked_set = RankedSet(rs.paths[:1], rs.edge_ids[:1], rs.initial_nodes)
    top = p.initial_path()
    tip = robot.fk_rp(p.cspace.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    r = p.recover()
    assert r.method in ("local", "repaired")
    assert r.valid_paths == 0 and not r.feasible
    assert _half_resolution_checker(p).path_valid(r.path)


def test_repair_checks_candidate_paths_not_the_whole_roadmap(robot):
    p = _planner(robot, PILLARS, samples=800)
    rs = p.ranked_set
    p.ranked_set = RankedSet(rs.paths[:1], rs.edge_ids[:1], rs.initial_nodes)
    top = p.initial_path()
    tip = robot.fk_rp(p.cspace.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    r = p.recover(census=False)
    assert r.method in ("local", "repaired")
    checked_nodes = int((p.roadmap.node_mark != UNKNOWN).sum())
    assert checked_nodes < p.roadmap.n_nodes // 2
    assert _half_resolution_checker(p).path_valid(r.path)


def test_fallback_planner_runs_when_the_roadmap_cannot_repair(robot):
    # no bends of the reference and no planned detours of a stretch: only the roadmap
    p = _planner(robot, PILLARS, samples=30, seed=5, recovery={"bends": False, "planned_detours": False})
    p.apply(LockJoint("joint3", 0.0))
    top = p.initial_path()
    tip = robot.fk_rp(p.cspace.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    # every node marked invalid in the changed state (as if checked): no detour, ranked
    # path or repair can use the roadmap
    p.roadmap.node_mark[:] = 0
    r = p.recover()
    assert r.method == "fallback", r.reason
    assert _half_resolution_checker(p).path_valid(r.path)
    np.testing.assert_allclose(r.path[:, 2], 0.0)


def test_an_unreachable_goal_fails_with_a_reason_and_no_path(robot):
    p = _planner(robot, PILLARS, fallback={"time_limit": 0.3})
    # a post next to the base on the +y side: link1 must sweep through it, and the -y way
    # round is closed by joint1's limits, so no path exists
    p.apply(AddObstacle(Obstacle("post", "cylinder", (0.05, 0.6), (0.0, 0.3, 0.3))))
    assert p.checker.is_valid(START) and p.checker.is_valid(GOAL)
    r = p.recover()
    assert r.method == "failed" and len(r.path) == 0
    assert "RRTConnect" in r.reason


def test_invalid_start_in_the_changed_c_space_raises_planning_error(robot):
    p = _planner(robot, PILLARS)
    p.apply(AddObstacle(Obstacle("on_start", "box", (0.2, 0.2, 0.6), (1.0, 0.0, 0.3))))
    with pytest.raises(PlanningError, match="start"):
        p.recover()


def test_query_time_limit_stops_the_query(robot):
    p = _planner(robot, PILLARS)
    p.apply(LockJoint("joint3", 0.0))
    p.time_limit = 1e-9
    r = p.recover()
    assert r.method == "failed" and "time limit" in r.reason


def test_theorem1_bound_matches_the_factorial_formula():
    for m, r in [(10, 3), (20, 5), (7, 1), (30, 29)]:
        exact = r * math.factorial(m - r) * math.factorial(r) / math.factorial(m)
        assert math.exp(theorem1_log_bound(m, r)) == pytest.approx(exact, rel=1e-9)
    assert theorem1_log_bound(5, 5) == -math.inf
    assert math.isfinite(theorem1_log_bound(100000, 40))
