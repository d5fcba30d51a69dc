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

The subpackages name the architecture: :mod:`.model` (robot, C-space, world, changes,
scenarios, settings, errors), :mod:`.kernels` and :mod:`.collision` (compiled checking),
:mod:`.planning` (roadmap, topology, diverse paths, ranking, recovery, trajectories,
metrics), :mod:`.baselines` (OMPL and LazyPRM*), :mod:`.bench`, :mod:`.cli` and
:mod:`.ros` (the node; the only part that imports rclpy). See ``docs/design.md``.
"""

from mpv_planner.collision.acm import AllowedCollisions, allowed_collisions
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.obstacles import ObstacleTable
from mpv_planner.errors import (
    ConfigurationError,
    CSpaceError,
    MessageError,
    MpvError,
    PlanningError,
    RoadmapError,
    RobotModelError,
    ScenarioError,
    UnknownJointError,
    WorldError,
)
from mpv_planner.model.changes import (
    AddObstacle,
    Change,
    ClearJoint,
    ClearObstacles,
    LimitJoint,
    LockJoint,
    MoveObstacle,
    PutObstacle,
    QueryTimeLimit,
    RemoveObstacle,
    SetGoal,
    apply_changes,
    changed_goal,
)
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.scenario import Scenario, ScenarioSetup, load_scenario
from mpv_planner.model.settings import PlannerSettings, SettingsError
from mpv_planner.model.srdf import Srdf, load_srdf
from mpv_planner.model.uris import find_package, resolve_uri
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.metrics import PathMetrics, hausdorff, path_metrics
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult, ShortcutResult, random_shortcut
from mpv_planner.planning.trajectory import TimingLimits, Trajectory, TrajectoryError, time_parameterize

__version__ = "0.1.0"

__all__ = [
    "AddObstacle",
    "AllowedCollisions",
    "CSpaceError",
    "Change",
    "CheckerSettings",
    "ClearJoint",
    "ClearObstacles",
    "CollisionChecker",
    "ConfigurationError",
    "ConfigurationSpace",
    "LimitJoint",
    "LockJoint",
    "MPVPlanner",
    "MessageError",
    "MoveObstacle",
    "MpvError",
    "Obstacle",
    "ObstacleTable",
    "PathMetrics",
    "PlannerSettings",
    "PlanningError",
    "PutObstacle",
    "QueryTimeLimit",
    "RankResult",
    "RecoveryResult",
    "RemoveObstacle",
    "RoadmapError",
    "RobotModel",
    "RobotModelError",
    "Scenario",
    "ScenarioError",
    "ScenarioSetup",
    "SetGoal",
    "SettingsError",
    "ShortcutResult",
    "Srdf",
    "TimingLimits",
    "Trajectory",
    "TrajectoryError",
    "UnknownJointError",
    "World",
    "WorldError",
    "__version__",
    "allowed_collisions",
    "apply_changes",
    "changed_goal",
    "find_package",
    "hausdorff",
    "load_robot",
    "load_scenario",
    "load_srdf",
    "path_metrics",
    "resolve_uri",
    "random_shortcut",
    "time_parameterize",
]
