"""Changes of the C-space: obstacle edits, joint faults, held joints and query limits.

A change is an immutable value. :func:`apply_changes` applies a sequence of them to
copies of a world and a C-space and returns the copies, so a rejected change (any
one of the sequence) leaves the caller's objects exactly as they were.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from mpv_planner.errors import CSpaceError, MpvError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import Obstacle, World


@dataclass(frozen=True)
class AddObstacle:
    """Add a new obstacle (error if the name exists)."""

    obstacle: Obstacle
    """The obstacle to add."""


@dataclass(frozen=True)
class PutObstacle:
    """Add an obstacle or replace the one of the same name (ROS ADD/MODIFY)."""

    obstacle: Obstacle
    """The obstacle to add or replace."""


@dataclass(frozen=True)
class MoveObstacle:
    """Move an existing obstacle."""

    name: str
    """Obstacle name."""
    xyz: tuple[float, float, float]
    """New position [m]."""
    rpy: tuple[float, float, float] | None = None
    """New orientation [rad]; None keeps the current one."""


@dataclass(frozen=True)
class RemoveObstacle:
    """Remove an existing obstacle."""

    name: str
    """Obstacle name."""


@dataclass(frozen=True)
class ClearObstacles:
    """Remove every obstacle (ROS DELETEALL)."""


@dataclass(frozen=True)
class LockJoint:
    """A joint fails and is held at a position."""

    joint: str
    """Planning joint name."""
    value: float | None = None
    """Position to hold [rad or m]; None means the joint's current position."""


@dataclass(frozen=True)
class LimitJoint:
    """A joint's range is restricted."""

    joint: str
    """Planning joint name."""
    lower: float
    """New lower limit [rad or m]."""
    upper: float
    """New upper limit [rad or m]."""


@dataclass(frozen=True)
class ClearJoint:
    """A joint recovers: remove its lock or restriction."""

    joint: str
    """Planning joint name."""


@dataclass(frozen=True)
class HoldJoints:
    """Joints outside the planning group are held at new values (a gripper's fingers moved).

    Their links are part of every state's geometry, so this is a change of the C-space
    like an obstacle's: the planner's roadmap marks are reset and every path is
    validated again with the links at the new values
    (:meth:`~mpv_planner.model.cspace.ConfigurationSpace.hold`).
    """

    values: tuple[tuple[str, float], ...]
    """``(joint, position)`` pairs [rad or m], each a robot joint that is not planned."""

    def __post_init__(self) -> None:
        for item in self.values:
            if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[0], str)):
                raise CSpaceError(f"hold_joints takes (joint, position) pairs, got {item!r}")
        if not self.values:
            raise CSpaceError("hold_joints needs at least one joint")


@dataclass(frozen=True)
class QueryTimeLimit:
    """Limit the time a recovery query may take."""

    seconds: float
    """Wall-clock limit [s], positive."""

    def __post_init__(self) -> None:
        if not (isinstance(self.seconds, (int, float)) and math.isfinite(self.seconds) and self.seconds > 0):
            raise CSpaceError(f"query time limit must be a positive number of seconds, got {self.seconds!r}")


@dataclass(frozen=True)
class SetGoal:
    """The task changes: a new goal for some joints (e.g. the free arm's), the others kept.

    :func:`apply_changes` leaves the world and the C-space as they are; the planner
    applies it to its goal (:func:`changed_goal`).
    """

    values: tuple[tuple[str, float], ...]
    """``(joint, position)`` pairs of the new goal [rad or m]."""

    def __post_init__(self) -> None:
        for item in self.values:
            if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[0], str)):
                raise CSpaceError(f"set_goal takes (joint, position) pairs, got {item!r}")
            if not (isinstance(item[1], (int, float)) and math.isfinite(item[1])):
                raise CSpaceError(f"set_goal: position of joint {item[0]!r} must be a finite number, got {item[1]!r}")
        if not self.values:
            raise CSpaceError("set_goal needs at least one joint")


Change = (
    AddObstacle
    | PutObstacle
    | MoveObstacle
    | RemoveObstacle
    | ClearObstacles
    | LockJoint
    | LimitJoint
    | ClearJoint
    | HoldJoints
    | QueryTimeLimit
    | SetGoal
)
"""Any change of the C-space."""


class Applied(NamedTuple):
    """The outcome of :func:`apply_changes`."""

    world: World
    """The changed world (a copy)."""
    cspace: ConfigurationSpace
    """The changed C-space (a copy)."""
    time_limit: float | None
    """The query time limit in force [s], None for no limit."""


def apply_changes(
    world: World,
    cspace: ConfigurationSpace,
    changes: Sequence[Change],
    current: np.ndarray | None = None,
    time_limit: float | None = None,
) -> Applied:
    """Apply ``changes`` in order to copies of ``world`` and ``cspace``.

    Args:
        world: the world before the changes (not modified).
        cspace: the C-space before the changes (not modified).
        changes: changes to apply, in order.
        current: the robot's current full configuration, used by ``LockJoint`` without
            a value.
        time_limit: the query time limit in force before the changes [s].

    Returns:
        The changed copies and the time limit.

    Raises:
        MpvError: (a subclass) for the first change that is invalid; nothing is changed.
    """
    w, c = world.copy(), cspace.copy()
    for ch in changes:
        if isinstance(ch, AddObstacle):
            w.add(ch.obstacle)
        elif isinstance(ch, PutObstacle):
            w.put(ch.obstacle)
        elif isinstance(ch, MoveObstacle):
            w.move(ch.name, ch.xyz, ch.rpy)
        elif isinstance(ch, RemoveObstacle):
            w.remove(ch.name)
        elif isinstance(ch, ClearObstacles):
            w.clear()
        elif isinstance(ch, LockJoint):
            value = ch.value
            if value is None:
                if current is None:
                    raise CSpaceError(
                        f"lock of joint {ch.joint!r} gives no position and the current configuration is unknown"
                    )
                value = float(np.asarray(current, dtype=float)[c.index(ch.joint)])
            c.lock(ch.joint, value)
        elif isinstance(ch, LimitJoint):
            c.limit(ch.joint, ch.lower, ch.upper)
        elif isinstance(ch, ClearJoint):
            c.clear(ch.joint)
        elif isinstance(ch, HoldJoints):
            c.hold(dict(ch.values))
        elif isinstance(ch, QueryTimeLimit):
            time_limit = float(ch.seconds)
        elif isinstance(ch, SetGoal):
            for joint, _ in ch.values:
                c.index(joint)  # an unknown joint is an error here, with the others
        else:
            raise MpvError(f"unknown change type {type(ch).__name__}")
    return Applied(w, c, time_limit)


def changed_goal(goal: np.ndarray, cspace: ConfigurationSpace, changes: Sequence[Change]) -> np.ndarray:
    """``goal`` (a full configuration) with every :class:`SetGoal` of ``changes`` applied in order.

    Raises:
        UnknownJointError: a joint that is not a planning joint.
    """
    out = np.array(goal, dtype=float, copy=True)
    for ch in changes:
        if isinstance(ch, SetGoal):
            for joint, value in ch.values:
                out[cspace.index(joint)] = float(value)
    return out
