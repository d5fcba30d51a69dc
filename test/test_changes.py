import numpy as np
import pytest

from mpv_planner.errors import CSpaceError, MpvError, UnknownJointError, WorldError
from mpv_planner.model.changes import (
    AddObstacle,
    ClearJoint,
    ClearObstacles,
    LimitJoint,
    LockJoint,
    MoveObstacle,
    PutObstacle,
    QueryTimeLimit,
    RemoveObstacle,
    apply_changes,
)
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import Obstacle, World


def _setup():
    cs = ConfigurationSpace(("a", "b"), [-1, -1], [1, 1], [False, False])
    w = World.from_obstacles([Obstacle("o", "sphere", (0.1,))])
    return w, cs


def test_changes_apply_in_order_to_copies():
    w, cs = _setup()
    out = apply_changes(
        w,
        cs,
        [
            AddObstacle(Obstacle("p", "box", (1, 1, 1))),
            MoveObstacle("p", (1, 0, 0)),
            RemoveObstacle("o"),
            LockJoint("a", 0.2),
            LimitJoint("b", -0.5, 0.5),
            QueryTimeLimit(10.0),
        ],
    )
    assert out.world.names == ("p",) and out.world.get("p").xyz == (1.0, 0.0, 0.0)
    assert out.cspace.locked == {"a": 0.2} and out.cspace.limited == {"b": (-0.5, 0.5)}
    assert out.time_limit == 10.0
    assert w.names == ("o",) and cs.locked == {} and cs.limited == {}


def test_lock_without_value_uses_the_current_configuration():
    w, cs = _setup()
    out = apply_changes(w, cs, [LockJoint("b", None)], current=np.array([0.0, 0.3]))
    assert out.cspace.locked == {"b": 0.3}


def test_lock_without_value_or_current_configuration_raises():
    w, cs = _setup()
    with pytest.raises(CSpaceError, match="current configuration"):
        apply_changes(w, cs, [LockJoint("b", None)])


@pytest.mark.parametrize(
    "changes,error",
    [
        ([LockJoint("a", 0.1), LockJoint("zz", 0.0)], UnknownJointError),
        ([AddObstacle(Obstacle("p", "box", (1, 1, 1))), RemoveObstacle("nope")], WorldError),
        ([LockJoint("a", 3.0)], CSpaceError),
        ([AddObstacle(Obstacle("o", "box", (1, 1, 1)))], WorldError),
        ([LimitJoint("a", 0.5, -0.5)], CSpaceError),
    ],
    ids=[
        "unknown_joint_after_a_good_change",
        "unknown_obstacle",
        "lock_outside_limits",
        "duplicate_obstacle",
        "lower_gt_upper",
    ],
)
def test_a_bad_change_anywhere_in_the_sequence_changes_nothing(changes, error):
    w, cs = _setup()
    before = (w.obstacles, w.version, dict(cs.locked), dict(cs.limited), cs.version)
    with pytest.raises(error):
        apply_changes(w, cs, changes)
    assert (w.obstacles, w.version, dict(cs.locked), dict(cs.limited), cs.version) == before


def test_put_replaces_and_clear_removes_everything_and_clear_joint_restores():
    w, cs = _setup()
    out = apply_changes(w, cs, [PutObstacle(Obstacle("o", "box", (1, 1, 1))), LockJoint("a", 0.0), ClearJoint("a")])
    assert out.world.get("o").shape == "box" and out.cspace.locked == {}
    assert len(apply_changes(w, cs, [ClearObstacles()]).world) == 0


@pytest.mark.parametrize("seconds", [0, -1, float("nan"), float("inf")])
def test_query_time_limit_must_be_positive_and_finite(seconds):
    with pytest.raises(MpvError):
        QueryTimeLimit(seconds)
