"""Scenarios: robot, world, start, goal, planner settings and the ordered changes.

A scenario is a YAML file (``config/<name>.yaml`` for the bundled ones)::

    name: cluttered
    description: ...
    robot: planar_3dof            # bundled robot, a URDF path relative to the file, or a package:// URI
    srdf: package://.../x.srdf    # optional SRDF (path or URI): disabled pairs, groups
    world_frame: base_link        # the URDF root frame the obstacles are given in
    planning_joints: [joint1, joint2, joint3]   # optional, default every movable joint; SRDF group names too
    start: {joint1: 0.0, ...}     # a mapping over the planning joints, or a list; a mapping may
                                  # also hold joints that are not planned (fingers) at a value
    goal: {joint1: 2.5, ...}
    obstacles:
      - {name: a, type: box, size: [x, y, z], xyz: [...], rpy: [...]}
      - {name: b, type: cylinder, radius: r, length: l, xyz: [...]}
      - {name: c, type: sphere, radius: r, xyz: [...]}
    planner: {seed: 1, roadmap: {samples: 1500}, ...}  # PlannerSettings groups
    trajectory: {max_deviation: 0.1, velocity_scaling: 1.0, acceleration_limit: 2.0}  # TrajectorySettings
    changes:
      - {add_obstacle: {name: ..., type: ..., ...}}
      - {move_obstacle: {name: a, xyz: [...], rpy: [...]}}
      - {remove_obstacle: {name: a}}
      - {lock_joint: {joint: joint2, value: 0.3}}
      - {limit_joint: {joint: j, lower: ..., upper: ...}}
      - {query_time_limit: 10.0}
      - {set_goal: {joint2: 0.5}}               # a new goal for some joints
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import yaml

from mpv_planner.errors import MpvError, ScenarioError, UnknownJointError, WorldError
from mpv_planner.model.changes import (
    AddObstacle,
    Change,
    ClearJoint,
    LimitJoint,
    LockJoint,
    MoveObstacle,
    QueryTimeLimit,
    RemoveObstacle,
    SetGoal,
    apply_changes,
)
from mpv_planner.model.cspace import ConfigurationSpace, split_held
from mpv_planner.model.resources import ROBOT_NAMES, SCENARIO_NAMES, scenario_path
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.trajectory_settings import TrajectorySettings
from mpv_planner.model.uris import resolve_uri
from mpv_planner.model.world import Obstacle, World

_TOP_KEYS = {
    "name",
    "description",
    "robot",
    "srdf",
    "world_frame",
    "planning_joints",
    "start",
    "goal",
    "obstacles",
    "planner",
    "trajectory",
    "changes",
}
_REQUIRED = ("robot", "world_frame", "start", "goal")
_OBSTACLE_KEYS = {"name", "type", "size", "radius", "length", "xyz", "rpy"}
_CHANGE_KEYS = {
    "add_obstacle": _OBSTACLE_KEYS,
    "move_obstacle": {"name", "xyz", "rpy"},
    "remove_obstacle": {"name"},
    "lock_joint": {"joint", "value"},
    "limit_joint": {"joint", "lower", "upper"},
    "clear_joint": {"joint"},
    "query_time_limit": None,
    "set_goal": None,
}


def _number(value: Any, where: str) -> float:
    """A YAML number as a float; ``where`` is the key path for the error.

    Raises:
        ScenarioError: not a number (a string, even ``"nan"``, a bool, a list ...) or not finite.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f"{where}: must be a number, got {value!r} ({type(value).__name__})")
    if not math.isfinite(value):
        raise ScenarioError(f"{where}: must be finite, got {value!r}")
    return float(value)


def _numbers(value: Any, n: int, where: str) -> tuple[float, ...]:
    """A YAML list of ``n`` numbers."""
    if not isinstance(value, (list, tuple)):
        raise ScenarioError(f"{where}: must be a list of {n} numbers, got {value!r} ({type(value).__name__})")
    if len(value) != n:
        raise ScenarioError(f"{where}: must have {n} values, got {len(value)}: {value!r}")
    return tuple(_number(x, f"{where}[{i}]") for i, x in enumerate(value))


def _vec3(value: Any, where: str) -> tuple[float, float, float]:
    x, y, z = _numbers(value, 3, where)
    return (x, y, z)


def _string(value: Any, where: str) -> str:
    """A non-empty YAML string."""
    if not isinstance(value, str) or not value:
        raise ScenarioError(f"{where}: must be a non-empty string, got {value!r} ({type(value).__name__})")
    return value


def change_kind(change: Change) -> str:
    """The YAML key of a change (``LockJoint`` -> ``lock_joint``)."""
    name = type(change).__name__
    return "".join("_" + c.lower() if c.isupper() and i else c.lower() for i, c in enumerate(name))


def _change_key(change: Change, error: MpvError) -> str:
    """The key path suffix (``.joint``, ``.name``, ``.value``) of the value a failed change is about."""
    if isinstance(error, UnknownJointError):
        return ".joint" if hasattr(change, "joint") else ""
    if isinstance(error, WorldError) and isinstance(change, (MoveObstacle, RemoveObstacle)):
        return ".name"
    if isinstance(error, WorldError) and isinstance(change, AddObstacle):
        return ".name"
    if isinstance(change, LockJoint) and change.value is not None:
        return ".value"
    return ""


def obstacle_from_dict(d: Mapping[str, Any], where: str) -> Obstacle:
    """An obstacle from its YAML/JSON form (the ``obstacles`` entries of :meth:`Obstacle.to_dict`).

    Raises:
        ScenarioError: missing or unknown key, or an invalid value, naming ``where``.
    """
    if not isinstance(d, Mapping):
        raise ScenarioError(f"{where}: an obstacle must be a mapping, got {d!r}")
    unknown = set(d) - _OBSTACLE_KEYS
    if unknown:
        raise ScenarioError(
            f"{where}: unknown obstacle key {sorted(unknown)[0]!r}; valid keys: {', '.join(sorted(_OBSTACLE_KEYS))}"
        )
    for key in ("name", "type"):
        if key not in d:
            raise ScenarioError(f"{where}: obstacle is missing key {key!r}")
    name = _string(d["name"], f"{where}.name")
    shape = d["type"]
    if shape == "box":
        if "size" not in d:
            raise ScenarioError(f"{where}: box obstacle {name!r} is missing key 'size'")
        size = _numbers(d["size"], 3, f"{where}.size")
    elif shape == "sphere":
        if "radius" not in d:
            raise ScenarioError(f"{where}: sphere obstacle {name!r} is missing key 'radius'")
        size = (_number(d["radius"], f"{where}.radius"),)
    elif shape == "cylinder":
        for key in ("radius", "length"):
            if key not in d:
                raise ScenarioError(f"{where}: cylinder obstacle {name!r} is missing key {key!r}")
        size = (_number(d["radius"], f"{where}.radius"), _number(d["length"], f"{where}.length"))
    else:
        raise ScenarioError(
            f"{where}.type: obstacle {name!r} has unknown type {shape!r}; valid types: box, sphere, cylinder"
        )
    xyz = _vec3(d.get("xyz", [0.0, 0.0, 0.0]), f"{where}.xyz")
    rpy = _vec3(d.get("rpy", [0.0, 0.0, 0.0]), f"{where}.rpy")
    try:
        return Obstacle(name, shape, size, xyz, rpy)
    except MpvError as e:
        raise ScenarioError(f"{where}: {e}") from e


def _change_from_dict(d: Any, where: str) -> Change:
    if not isinstance(d, Mapping) or len(d) != 1:
        raise ScenarioError(
            f"{where}: a change must be a mapping with one key out of {', '.join(_CHANGE_KEYS)}, got {d!r}"
        )
    ((kind, body),) = d.items()
    if kind not in _CHANGE_KEYS:
        raise ScenarioError(f"{where}: unknown change {kind!r}; valid changes: {', '.join(_CHANGE_KEYS)}")
    if kind == "query_time_limit":
        seconds = _number(body, f"{where}.query_time_limit")
        try:
            return QueryTimeLimit(seconds)
        except MpvError as e:
            raise ScenarioError(f"{where}.query_time_limit: {e}") from e
    if not isinstance(body, Mapping):
        raise ScenarioError(f"{where}.{kind}: must be a mapping, got {body!r} ({type(body).__name__})")
    if kind == "set_goal":
        if not body:
            raise ScenarioError(f"{where}.set_goal: must name at least one joint, as {{joint: position}}")
        values = tuple((str(j), _number(v, f"{where}.set_goal.{j}")) for j, v in body.items())
        try:
            return SetGoal(values)
        except MpvError as e:
            raise ScenarioError(f"{where}.set_goal: {e}") from e
    if kind == "add_obstacle":
        return AddObstacle(obstacle_from_dict(body, f"{where}.{kind}"))
    unknown = set(body) - (_CHANGE_KEYS[kind] or set())
    if unknown:
        raise ScenarioError(
            f"{where}.{kind}: unknown key {sorted(unknown)[0]!r}; "
            f"valid keys: {', '.join(sorted(_CHANGE_KEYS[kind] or ()))}"
        )
    required = {
        "move_obstacle": ("name", "xyz"),
        "remove_obstacle": ("name",),
        "lock_joint": ("joint",),
        "limit_joint": ("joint", "lower", "upper"),
        "clear_joint": ("joint",),
    }[kind]
    for key in required:
        if key not in body:
            raise ScenarioError(f"{where}.{kind}: missing key {key!r}")
    at = f"{where}.{kind}"
    if kind == "move_obstacle":
        rpy = body.get("rpy")
        return MoveObstacle(
            _string(body["name"], f"{at}.name"),
            _vec3(body["xyz"], f"{at}.xyz"),
            None if rpy is None else _vec3(rpy, f"{at}.rpy"),
        )
    if kind == "remove_obstacle":
        return RemoveObstacle(_string(body["name"], f"{at}.name"))
    joint = _string(body["joint"], f"{at}.joint")
    if kind == "lock_joint":
        v = body.get("value")
        return LockJoint(joint, None if v is None else _number(v, f"{at}.value"))
    if kind == "limit_joint":
        return LimitJoint(joint, _number(body["lower"], f"{at}.lower"), _number(body["upper"], f"{at}.upper"))
    return ClearJoint(joint)


class ScenarioSetup(NamedTuple):
    """Everything a scenario instantiates."""

    robot: RobotModel
    """The robot model."""
    world: World
    """The initial world."""
    cspace: ConfigurationSpace
    """The initial C-space (no faults)."""
    start: np.ndarray
    """Start, full configuration."""
    goal: np.ndarray
    """Goal, full configuration."""


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario file (see the module docstring for the format)."""

    name: str
    """Scenario name."""
    path: Path
    """File it was read from."""
    description: str
    """Free text."""
    robot: str
    """Bundled robot name or URDF path (absolute)."""
    world_frame: str
    """Frame of the obstacles (the URDF root link)."""
    planning_joints: tuple[str, ...] | None
    """Planning joints; None for every movable joint."""
    start: Mapping[str, float] | tuple[float, ...]
    """Start configuration as given; a mapping may name joints outside the planning
    group too, which are held at those values (validated against their limits)."""
    goal: Mapping[str, float] | tuple[float, ...]
    """Goal configuration as given."""
    obstacles: tuple[Obstacle, ...]
    """Initial obstacles."""
    settings: PlannerSettings
    """Planner settings."""
    changes: tuple[Change, ...]
    """Ordered changes of the C-space."""
    srdf: str | None = None
    """SRDF file (absolute path) used with the robot, or None."""
    trajectory: TrajectorySettings = TrajectorySettings()
    """How its paths are timed for the robot (the ``trajectory:`` group; defaults without one)."""

    @property
    def urdf_path(self) -> Path:
        """Path of the URDF file used."""
        from mpv_planner.model.resources import robot_path

        return robot_path(self.robot) if self.robot in ROBOT_NAMES else Path(self.robot)

    def load_robot(self) -> RobotModel:
        """The scenario's robot model."""
        return RobotModel.from_file(self.urdf_path, srdf=self.srdf)

    def setup(self, robot: RobotModel | None = None) -> ScenarioSetup:
        """Instantiate robot, world, C-space, start and goal.

        Raises:
            ScenarioError: unknown joints, a wrong frame, or an out-of-limits start/goal.
        """
        robot = robot or self.load_robot()
        if self.srdf is not None and robot.srdf is None:  # a robot_description without its SRDF
            robot = RobotModel(robot.urdf_xml, robot.source, package_paths=robot.package_paths, srdf=self.srdf)
        if self.world_frame != robot.root_link:
            raise ScenarioError(
                f"{self.path}: world_frame {self.world_frame!r} must be the URDF root link {robot.root_link!r}"
            )
        try:
            joints = None if self.planning_joints is None else robot.resolve_joints(self.planning_joints)
            cspace = ConfigurationSpace.from_robot(robot, joints)
        except MpvError as e:
            raise ScenarioError(f"{self.path}: planning_joints: {e}") from e
        held: dict[str, float] = {}
        start_value = self.start
        if isinstance(start_value, Mapping):
            try:
                start_value, held = split_held(robot, cspace.joint_names, start_value)
            except MpvError as e:
                raise ScenarioError(f"{self.path}: start: {e}") from e
            if held:  # held joints take their values before the planning joints' defaults are read
                cspace = ConfigurationSpace.from_robot(robot, joints, reference=held)
        ends = []
        for what, value in (("start", start_value), ("goal", self.goal)):
            try:
                q = self._vector(cspace, value, what)
            except MpvError as e:
                raise ScenarioError(f"{self.path}: {what}: {e}") from e
            bad = cspace.out_of_bounds_joints(q)
            if bad:
                raise ScenarioError(f"{self.path}: {what}: {what} is outside the joint limits of {bad}")
            ends.append(q)
        start, goal = ends
        reference = cspace.to_robot(start)
        cspace = ConfigurationSpace.from_robot(robot, joints, reference=reference.tolist())
        world = World.from_obstacles(self.obstacles, frame=self.world_frame)
        self._check_changes(world, cspace, start)
        return ScenarioSetup(robot, world, cspace, start, goal)

    def _check_changes(self, world: World, cspace: ConfigurationSpace, start: np.ndarray) -> None:
        """Apply the changes in order to copies, so that a bad one fails before any roadmap is built.

        Raises:
            ScenarioError: naming the file and the key path (``changes[2].lock_joint.joint``).
        """
        for i, ch in enumerate(self.changes):
            try:
                world, cspace, _ = apply_changes(world, cspace, [ch], start)
            except MpvError as e:
                raise ScenarioError(f"{self.path}: changes[{i}].{change_kind(ch)}{_change_key(ch, e)}: {e}") from e

    @staticmethod
    def _vector(cspace: ConfigurationSpace, value, what: str) -> np.ndarray:
        if isinstance(value, Mapping):
            assert cspace.reference is not None  # ConfigurationSpace.__post_init__ sets it
            return cspace.from_mapping(value, default=cspace.from_robot_configuration(cspace.reference))
        arr = np.asarray(value, dtype=float)
        return cspace.check_full(arr, what)


def load_scenario(name_or_file: str | Path) -> Scenario:
    """Read a bundled scenario by name (``cluttered``, ``pick_and_place``,
    ``object_displacement``) or a scenario YAML file.

    Raises:
        ScenarioError: unreadable file, bad YAML, a missing or unknown key, or an invalid
            value; the message names the key and the file.
    """
    path = scenario_path(str(name_or_file))
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as e:
        raise ScenarioError(f"cannot read scenario {path}: {e}") from e
    except yaml.YAMLError as e:
        raise ScenarioError(f"{path}: invalid YAML: {e}") from e
    if not isinstance(data, Mapping):
        raise ScenarioError(f"{path}: a scenario must be a YAML mapping")
    unknown = set(data) - _TOP_KEYS
    if unknown:
        key = sorted(unknown)[0]
        group, _, name = str(key).partition(".")
        if group == "trajectory" and name:  # the node parameter's name, e.g. trajectory.max_deviation
            raise ScenarioError(
                f"{path}: unknown key {key!r}: it is a key of the group 'trajectory' "
                f"(write trajectory: {{{name}: ...}})"
            )
        raise ScenarioError(f"{path}: unknown key {key!r}; valid keys: {', '.join(sorted(_TOP_KEYS))}")
    for key in _REQUIRED:
        if key not in data:
            raise ScenarioError(f"{path}: missing key {key!r}")
    robot = str(data["robot"])
    if robot not in ROBOT_NAMES:
        rp = _resolve_file(robot, path, "robot")
        if not rp.exists():
            raise ScenarioError(
                f"{path}: key 'robot': {robot!r} is neither a bundled robot ({', '.join(ROBOT_NAMES)}) nor a URDF file"
            )
        robot = str(rp)
    srdf = None if data.get("srdf") is None else str(_resolve_file(str(data["srdf"]), path, "srdf"))
    for key in ("start", "goal"):
        v = data[key]
        if isinstance(v, Mapping):
            for j, x in v.items():
                _number(x, f"{path}: {key}.{_string(j, f'{path}: {key} (a joint name)')}")
        elif isinstance(v, list):
            for i, x in enumerate(v):
                _number(x, f"{path}: {key}[{i}]")
        else:
            raise ScenarioError(f"{path}: key {key!r} must be a mapping joint -> value or a list, got {v!r}")
    pj = data.get("planning_joints")
    if pj is not None and not (isinstance(pj, list) and all(isinstance(j, str) for j in pj)):
        raise ScenarioError(f"{path}: key 'planning_joints' must be a list of joint names")
    obstacles = data.get("obstacles") or []
    if not isinstance(obstacles, list):
        raise ScenarioError(f"{path}: key 'obstacles' must be a list")
    obs = tuple(obstacle_from_dict(o, f"{path}: obstacles[{i}]") for i, o in enumerate(obstacles))
    names = [o.name for o in obs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ScenarioError(f"{path}: key 'obstacles': duplicate obstacle name {dup[0]!r}")
    planner = data.get("planner") or {}
    if not isinstance(planner, Mapping):
        raise ScenarioError(f"{path}: key 'planner' must be a mapping")
    try:
        settings = PlannerSettings.from_dict(planner, where=f"{path}: key 'planner'")
    except MpvError as e:
        raise ScenarioError(str(e)) from e
    trajectory = data.get("trajectory")
    try:
        timing = TrajectorySettings.from_mapping(
            {} if trajectory is None else trajectory, where=f"{path}: key 'trajectory'"
        )
    except MpvError as e:
        raise ScenarioError(str(e)) from e
    changes = data.get("changes") or []
    if not isinstance(changes, list):
        raise ScenarioError(f"{path}: key 'changes' must be a list")
    ch = tuple(_change_from_dict(c, f"{path}: changes[{i}]") for i, c in enumerate(changes))
    start = data["start"] if isinstance(data["start"], Mapping) else tuple(data["start"])
    goal = data["goal"] if isinstance(data["goal"], Mapping) else tuple(data["goal"])
    return Scenario(
        name=str(data.get("name", path.stem)),
        path=path,
        description=str(data.get("description", "")),
        robot=robot,
        world_frame=str(data["world_frame"]),
        planning_joints=None if pj is None else tuple(pj),
        start=start,
        goal=goal,
        obstacles=obs,
        settings=settings,
        changes=ch,
        srdf=srdf,
        trajectory=timing,
    )


def _resolve_file(value: str, path: Path, key: str) -> Path:
    """A scenario's file reference: a ``package://`` / ``file://`` URI, or a path relative to it."""
    try:
        return resolve_uri(value, path.parent).resolve()
    except MpvError as e:
        raise ScenarioError(f"{path}: key {key!r}: {e}") from e


def all_scenarios() -> list[Scenario]:
    """Every bundled scenario, in table order."""
    return [load_scenario(n) for n in SCENARIO_NAMES]
