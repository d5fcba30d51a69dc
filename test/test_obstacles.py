"""The incremental obstacle table: after any sequence of edits it mirrors the world, and a
checker updated edit by edit gives the verdicts of a checker built from scratch."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from toy_arm import toy_robot

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.obstacles import ObstacleTable, changed_obstacles
from mpv_planner.model.changes import (
    AddObstacle,
    ClearObstacles,
    MoveObstacle,
    PutObstacle,
    RemoveObstacle,
    apply_changes,
)
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import Obstacle, World

NAMES = [f"o{i}" for i in range(6)]

_xyz = st.tuples(*[st.floats(-0.9, 0.9)] * 2, st.floats(-0.2, 0.2))
_rpy = st.tuples(*[st.floats(-3.0, 3.0)] * 3)
_shape = st.sampled_from([("box", (0.1, 0.2, 0.3)), ("sphere", (0.08,)), ("cylinder", (0.05, 0.3))])


@st.composite
def _obstacle(draw) -> Obstacle:
    shape, size = draw(_shape)
    return Obstacle(draw(st.sampled_from(NAMES)), shape, size, draw(_xyz), draw(_rpy))


_edit = st.one_of(
    _obstacle().map(PutObstacle),
    st.tuples(st.sampled_from(NAMES), _xyz).map(lambda t: MoveObstacle(t[0], t[1])),
    st.sampled_from(NAMES).map(RemoveObstacle),
    st.just(ClearObstacles()),
)


def _by_name(table: ObstacleTable) -> dict[str, tuple]:
    return {
        o.name: (o, table.R[k].tolist(), table.c[k].tolist(), table.half[k].tolist(), float(table.radius[k]))
        for k, o in enumerate(table.obstacles)
    }


def _apply_valid(world: World, edit) -> World | None:
    try:
        return apply_changes(world, _CSPACE, [edit]).world
    except Exception:
        return None


_ROBOT = toy_robot()
_CSPACE = ConfigurationSpace.from_robot(_ROBOT)


@settings(max_examples=60, deadline=None)
@given(st.lists(_edit, max_size=25))
def test_table_updated_edit_by_edit_equals_the_table_built_from_the_world(edits):
    world, table = World(), ObstacleTable()
    for edit in edits:
        new = _apply_valid(world, edit)
        if new is None:
            continue
        world = new
        table.sync(world, changed_obstacles([edit]))
        fresh = ObstacleTable(world.obstacles)
        assert _by_name(table) == _by_name(fresh)
        assert len(table) == len(world) and all(name in table for name in world.names)
        assert len(table.objects) == len(table) and table.R_cat().shape == (3, 3 * len(table))


@settings(max_examples=15, deadline=None)
@given(st.lists(_edit, min_size=1, max_size=15), st.integers(0, 2**31 - 1))
def test_checker_updated_in_place_gives_the_verdicts_of_a_new_checker(edits, seed):
    cs = _CSPACE
    settings_ = CheckerSettings(resolution=0.05, allowed_samples=200)
    world = World()
    checker = CollisionChecker(_ROBOT, world, cs, settings_)
    for edit in edits:
        new = _apply_valid(world, edit)
        if new is not None:
            world = new
            checker.set_world(world, changed_obstacles([edit]))
    fresh = CollisionChecker(_ROBOT, world, cs, settings_, allowed=checker.allowed)
    rng = np.random.default_rng(seed)
    lo, hi = cs.bounds()
    Q = rng.uniform(lo, hi, size=(64, cs.dim))
    np.testing.assert_array_equal(checker.are_valid(Q), fresh.are_valid(Q))
    np.testing.assert_array_equal(checker.motions_valid(Q[:-1], Q[1:]), fresh.motions_valid(Q[:-1], Q[1:]))
    np.testing.assert_allclose(checker.clearances(Q[:8]), fresh.clearances(Q[:8]))


def test_table_grows_past_its_capacity_and_removes_by_moving_the_last_slot():
    obstacles = [Obstacle(f"s{i}", "sphere", (0.01,), (float(i), 0.0, 0.0)) for i in range(40)]
    table = ObstacleTable(obstacles)
    assert len(table) == 40 and table.c[39, 0] == 39.0
    table.remove("s3")
    assert len(table) == 39 and "s3" not in table
    assert table.obstacles[3].name == "s39" and table.c[3, 0] == 39.0, "the last slot moved into the hole"
    table.remove("absent")
    assert len(table) == 39


def test_changed_obstacles_names_the_edited_obstacles_and_none_for_a_clear():
    o = Obstacle("a", "sphere", (0.1,))
    assert changed_obstacles([AddObstacle(o), MoveObstacle("b", (0, 0, 0)), RemoveObstacle("c")]) == {"a", "b", "c"}
    assert changed_obstacles([AddObstacle(o), ClearObstacles()]) is None
