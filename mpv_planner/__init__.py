"""Fault-tolerant motion planning for manipulators by Minimal Path Violation (MPV).

Rank a set of topologically diverse paths once, then recover from any change of the
configuration space (a locked joint, a cut range, a new obstacle) by keeping what still
works::

    from mpv_planner import LockJoint, MPVPlanner, load_scenario

    setup = load_scenario("cluttered").setup()
    planner = MPVPlanner(setup.robot, setup.world, setup.cspace)
    planner.rank(setup.start, setup.goal)
    planner.apply([LockJoint("joint3", 0.4)])
    result = planner.recover()
    print(result.method, result.cost)

This module exports the core names (``__all__``); everything else is imported from
the subpackage that owns it. The subpackages name the architecture, lowest layer
first: :mod:`.errors` (:class:`MpvError` and its subclasses), :mod:`.kernels`
(compiled kernels), :mod:`.model` (robot, C-space, world, changes, scenarios,
settings), :mod:`.collision` (the checker), :mod:`.ompl` (OMPL planners through our
checker), :mod:`.planning` (roadmap, topology, diverse paths, ranking, the
:mod:`.planning.recovery` package, trajectories, metrics), :mod:`.baselines` (OMPL and
LazyPRM*), :mod:`.bench`, :mod:`.cli` and :mod:`.ros` (the node; the only part that
imports rclpy). See ``docs/design.md``.
"""

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import MpvError
from mpv_planner.model.changes import (
    AddObstacle,
    Change,
    ClearJoint,
    ClearObstacles,
    HoldJoints,
    LimitJoint,
    LockJoint,
    MoveObstacle,
    PutObstacle,
    QueryTimeLimit,
    RemoveObstacle,
    SetGoal,
)
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.settings import (
    CheckerSettings,
    FallbackSettings,
    PlannerSettings,
    RankingSettings,
    RecoverySettings,
    RoadmapSettings,
)
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.planning.trajectory import TimingLimits, Trajectory, time_parameterize

__version__ = "0.1.0"

__all__ = [
    "AddObstacle",
    "Change",
    "CheckerSettings",
    "ClearJoint",
    "ClearObstacles",
    "CollisionChecker",
    "ConfigurationSpace",
    "FallbackSettings",
    "HoldJoints",
    "LimitJoint",
    "LockJoint",
    "MPVPlanner",
    "MoveObstacle",
    "MpvError",
    "Obstacle",
    "PlannerSettings",
    "PutObstacle",
    "QueryTimeLimit",
    "RankResult",
    "RankingSettings",
    "RecoveryResult",
    "RecoverySettings",
    "RemoveObstacle",
    "RoadmapSettings",
    "RobotModel",
    "SetGoal",
    "TimingLimits",
    "Trajectory",
    "World",
    "__version__",
    "load_robot",
    "load_scenario",
    "time_parameterize",
]
