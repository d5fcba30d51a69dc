"""Tests of mpv_planner.ompl.bridge: OMPL planning in the reduced C-space, our validity."""

from __future__ import annotations

import dataclasses
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from ompl import geometric as og
from toy_arm import BLOCK, GOAL, START, TOY_XML, checker, make_checker, robot, toy_robot  # noqa: F401

from mpv_planner.errors import PlanningError
from mpv_planner.model.cspace import wrap_angle
from mpv_planner.model.world import Obstacle
from mpv_planner.ompl import bridge as B

REPO = Path(__file__).resolve().parents[1]


def test_planners_exist_in_bindings():
    assert "RRTConnect" in B.PLANNERS and "BITstar" in B.PLANNERS and "AORRTC" in B.PLANNERS
    for name in B.PLANNERS:
        assert isinstance(getattr(og, name), type)
    assert B.OPTIMAL_PLANNERS <= set(B.PLANNERS)
    assert "RRTConnect" not in B.OPTIMAL_PLANNERS


def test_rrtconnect_around_obstacle(checker):
    assert not checker.path_valid(np.stack([START, GOAL]))  # the straight line is blocked
    r = B.plan(checker, START, GOAL, "RRTConnect", time_limit=2.0, seed=1)
    assert r.success and r.status == B.STATUS_SOLVED and r.planner == "RRTConnect"
    assert r.path.shape[1] == 3 and len(r.path) >= 3
    np.testing.assert_allclose(r.path[0], START)
    np.testing.assert_allclose(r.path[-1], GOAL)
    assert checker.path_valid(r.path)
    np.testing.assert_allclose(r.reduced_path, checker.cspace.project(r.path))
    assert r.cost == pytest.approx(checker.cspace.path_length(r.path))
    assert r.tree_nodes > 0 and r.checks > 0 and r.time_s > 0
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.success = False  # frozen


def test_same_seed_same_path(checker):
    a = B.plan(checker, START, GOAL, "RRTConnect", time_limit=2.0, seed=5)
    b = B.plan(checker, START, GOAL, "RRTConnect", time_limit=2.0, seed=5)
    assert a.success and b.success
    np.testing.assert_array_equal(a.path, b.path)


def test_optimal_planner_stop_at_first_and_simplify(checker):
    r = B.plan(checker, START, GOAL, "RRTstar", time_limit=3.0, seed=2, stop_at_first=True, simplify=True)
    assert r.success and checker.path_valid(r.path)
    # it stopped at its first solution: its tree is smaller than one grown for a whole limit
    full = B.plan(checker, START, GOAL, "RRTstar", time_limit=0.5, seed=2)
    assert full.success and r.tree_nodes < full.tree_nodes


def test_straight_line_shortcut(robot):
    ch = make_checker(robot, obstacles=())
    r = B.plan(ch, START, GOAL, "AORRTC", time_limit=0.5)
    assert r.success and r.tree_nodes == 0 and len(r.path) == 2 and ch.path_valid(r.path)


def test_locked_joint_stays_at_lock_value(robot):
    ch = make_checker(robot, edit=lambda cs: cs.lock("j3", 0.4))
    r = B.plan(ch, START, GOAL, "RRTConnect", time_limit=2.0, seed=3)
    assert r.success and ch.path_valid(r.path)
    assert np.all(r.path[:, 2] == 0.4)  # the goal is projected too: its j3 = 0 became 0.4
    assert r.reduced_path.shape == (len(r.path), 2)


def test_continuous_joint_crosses_the_seam(robot):
    # with j2 locked the arm cannot fold past the block: j1 must go round through +-pi
    ch = make_checker(robot, edit=lambda cs: cs.lock("j2", 0.5))
    r = B.plan(ch, START, GOAL, "RRTConnect", time_limit=3.0, seed=2)
    assert r.success and ch.path_valid(r.path)
    assert np.max(np.abs(wrap_angle(r.path[:, 0]))) > 2.5  # went round the back
    steps = np.abs(np.diff(r.path[:, 0]))
    steps = np.minimum(steps, 2 * math.pi - steps)
    assert np.all(steps < math.pi)
    assert np.all(np.abs(r.path[1:-1, 0]) <= math.pi)  # interior waypoints wrapped


def test_wrapped_short_arc_blocked_long_way_valid(robot):
    # the block behind the arm blocks the short arc 2.6 -> -2.6 through pi
    behind = Obstacle("behind", "box", (0.2, 0.2, 1.0), (-0.7, 0.0, 0.0))
    ch = make_checker(robot, obstacles=(behind,))
    s, g = np.array([2.6, 0.0, 0.0]), np.array([-2.6, 0.0, 0.0])
    assert not ch.path_valid(np.stack([s, g]))
    r = B.plan(ch, s, g, "RRTConnect", time_limit=2.0, seed=1)
    assert r.success and ch.path_valid(r.path)
    d = ch.cspace.difference(r.path[:-1], r.path[1:])[:, 0]
    assert np.all(np.abs(d) < math.pi)


def test_split_helpers():
    cont = np.array([True, False])
    W = B.split_motion(np.array([-3.0, 0.0]), np.array([3.0, 1.0]), cont)
    assert len(W) == 3 and np.all(np.abs(np.diff(W[:, 0])) <= B.MAX_CONTINUOUS_STEP)
    np.testing.assert_array_equal(W[0], [-3.0, 0.0])
    np.testing.assert_array_equal(W[-1], [3.0, 1.0])
    P = B.split_path(np.array([[0.0, 0.0], [6.0, 0.0], [6.1, 0.0]]), cont)
    assert len(P) == 4
    reps = B.goal_representatives(np.array([2.6, 0.0]), np.array([-2.6, 0.0]), cont)
    np.testing.assert_allclose(reps[:, 0], [2.6 + (2 * math.pi - 5.2), -2.6])


def test_unknown_planner_lists_valid_ones(checker):
    with pytest.raises(PlanningError) as e:
        B.plan(checker, START, GOAL, "LazyPRMstarX")
    assert "LazyPRMstarX" in str(e.value) and "RRTConnect" in str(e.value) and "BITstar" in str(e.value)


def test_invalid_start_goal_and_shapes(checker):
    with pytest.raises(PlanningError, match="start .*invalid.*block"):
        B.plan(checker, np.zeros(3), GOAL)
    with pytest.raises(PlanningError, match="goal"):
        B.plan(checker, START, np.zeros(3))
    with pytest.raises(PlanningError, match="3 values"):
        B.plan(checker, np.zeros(2), GOAL)
    with pytest.raises(PlanningError, match="time_limit"):
        B.plan(checker, START, GOAL, time_limit=0)
    with pytest.raises(PlanningError, match="seed"):
        B.plan(checker, START, GOAL, seed=-1)


def test_dnf_when_goal_walled_off(robot):
    # a post next to the base blocks j1 near 0 whatever j2, j3 do; with j1 restricted to
    # [-1.5, 1.5] the goal side is unreachable
    post = Obstacle("post", "box", (0.1, 0.1, 1.0), (0.25, 0.0, 0.0))
    ch = make_checker(robot, obstacles=(post,), edit=lambda cs: cs.limit("j1", -1.5, 1.5))
    assert ch.is_valid(START) and ch.is_valid(GOAL)
    r = B.plan(ch, START, GOAL, "RRTConnect", time_limit=0.2, seed=1)
    assert not r.success and r.status == B.STATUS_DNF
    assert r.path.shape == (0, 3) and r.reduced_path.shape == (0, 3) and math.isinf(r.cost)


def test_no_nanobind_leak_warnings_in_subprocess():
    script = textwrap.dedent(f"""
        import numpy as np
        from mpv_planner.ompl import bridge as B
        from mpv_planner.model.robot import RobotModel
        from mpv_planner.model.world import World, Obstacle
        from mpv_planner.model.cspace import ConfigurationSpace
        from mpv_planner.collision.checker import CollisionChecker, CheckerSettings
        robot = RobotModel.from_xml({TOY_XML!r})
        cs = ConfigurationSpace.from_robot(robot)
        ch = CollisionChecker(robot, World.from_obstacles([Obstacle("b", "box", (0.2, 0.2, 1.0), (0.7, 0.0, 0.0))]),
                              cs, CheckerSettings(resolution=0.05, self_collision=False))
        s, g = np.array([-1.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])
        for name in ("RRTConnect", "PRMstar", "InformedRRTstar", "AORRTC", "BITstar"):
            r = B.plan(ch, s, g, name, time_limit=0.1, seed=1, simplify=True)
            print(name, r.status)
    """)
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "leaked" not in out.stderr, out.stderr
    assert "RRTConnect" in out.stdout
    assert "Info:" not in out.stdout + out.stderr  # OMPL's info output is silenced


def test_restricted_continuous_joint_moves_straight(robot):
    # j1 restricted to [-3, 3]: -2.5 -> 2.5 must pass 0 (the short arc leaves the range)
    ch = make_checker(robot, obstacles=(), edit=lambda cs: cs.limit("j1", -3.0, 3.0))
    s, g = np.array([-2.5, 0.0, 0.0]), np.array([2.5, 0.0, 0.0])
    assert not ch.path_valid(np.stack([s, g]))
    r = B.plan(ch, s, g, "RRTConnect", time_limit=1.0, seed=1)
    assert r.success and len(r.path) >= 3 and ch.path_valid(r.path)
    assert np.all(np.abs(np.diff(r.path[:, 0])) < math.pi)
