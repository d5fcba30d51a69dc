"""MoveIt planning scenes and motion plan requests as scenarios.

Reads the YAML forms of ``moveit_msgs/PlanningScene`` (its ``world:
collision_objects:``, as MoveIt's scene export and MotionBenchMaker write them) and
``moveit_msgs/MotionPlanRequest`` (``start_state.joint_state`` and the first
``goal_constraints`` entry's ``joint_constraints``), and turns a pair into a scenario
mapping (:mod:`mpv_planner.model.scenario`) for a robot taken from a scenario file.

* **Collision objects.** Each primitive (``shape_msgs/SolidPrimitive``: ``BOX``
  dimensions ``[x, y, z]``, ``SPHERE`` ``[radius]``, ``CYLINDER`` ``[height, radius]``;
  the type as its name in any case or its number 1, 2, 3) becomes one obstacle. Its
  pose is the object's ``pose`` (identity when absent, as in ROS 1 messages) composed
  with the primitive's ``primitive_poses`` entry. A pose is ``position`` and
  ``orientation`` (a quaternion ``[x, y, z, w]``), each a list or a mapping with keys
  ``x, y, z(, w)``. An object of one primitive keeps its ``id`` as name; one of several
  gets ``id_0``, ``id_1``, ... Meshes, planes and cones are errors (the obstacles are
  FCL primitives), as are operations other than ``ADD``.
* **Frames.** Obstacles are given in the planning frame; the scene's
  ``robot_state.multi_dof_joint_state`` pose of the robot's virtual joint places the
  robot's root link in it, so obstacles are expressed in the root link by the
  inverse of that pose. A ``header.frame_id`` other than empty, ``world`` or the root
  link is an error.
* **Joints.** The goal's joint constraints name the planning joints (their robot
  order is kept). The start state's other joints are held at their values
  (:func:`~mpv_planner.model.cspace.split_held`); mimic joints follow their leader and
  are dropped. Held values outside the robot's limits are an error unless
  ``held="clip"`` (clipped into the limits) or ``held="none"`` (not held: defaults).

Every error is a :class:`~mpv_planner.errors.ScenarioError` naming the file and the
key path (``scene.yaml: world.collision_objects[3].primitives[0].dimensions``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import yaml

from mpv_planner.errors import MpvError, ScenarioError
from mpv_planner.model.cspace import split_held
from mpv_planner.model.world import Obstacle

__all__ = [
    "HELD_POLICIES",
    "MotionPlanRequest",
    "matrix_to_rpy",
    "moveit_scenario",
    "quaternion_matrix",
    "read_motion_plan_request",
    "read_planning_scene",
    "read_yaml",
]

HELD_POLICIES = ("request", "clip", "none")
"""What to do with the start state's joints outside the planning group: hold them at the
request's values (an error when outside the limits), hold them clipped into the limits,
or hold them at the defaults."""

_PRIMITIVES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
_DIMENSIONS = {"box": 3, "sphere": 1, "cylinder": 2}


class MotionPlanRequest(NamedTuple):
    """The parts of a ``moveit_msgs/MotionPlanRequest`` a scenario uses."""

    start: dict[str, float]
    """``start_state.joint_state`` as ``{joint: position}``."""
    goal: dict[str, float]
    """The first goal constraint's joint constraints as ``{joint: position}``."""
    group: str
    """``group_name`` (empty when absent)."""


def read_yaml(path: str | Path) -> Any:
    """A YAML file's content.

    Raises:
        ScenarioError: unreadable file or invalid YAML, naming the file.
    """
    p = Path(path)
    try:
        return yaml.safe_load(p.read_text())
    except OSError as e:
        raise ScenarioError(f"cannot read {p}: {e}") from e
    except yaml.YAMLError as e:
        raise ScenarioError(f"{p}: invalid YAML: {e}") from e


def _number(v: Any, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ScenarioError(f"{where}: must be a finite number, got {v!r}")
    return float(v)


def _vector(v: Any, keys: str, where: str) -> np.ndarray:
    """A list of ``len(keys)`` numbers, or a mapping with those keys."""
    if isinstance(v, Mapping):
        missing = [k for k in keys if k not in v]
        if missing:
            raise ScenarioError(f"{where}: missing key {missing[0]!r} (keys {', '.join(keys)})")
        return np.array([_number(v[k], f"{where}.{k}") for k in keys])
    if not isinstance(v, (list, tuple)) or len(v) != len(keys):
        raise ScenarioError(f"{where}: must be {len(keys)} numbers ({', '.join(keys)}), got {v!r}")
    return np.array([_number(x, f"{where}[{i}]") for i, x in enumerate(v)])


def quaternion_matrix(q: Sequence[float]) -> np.ndarray:
    """Rotation matrix (3, 3) of a quaternion ``(x, y, z, w)`` (normalised first).

    Raises:
        ValueError: a zero quaternion.
    """
    x, y, z, w = (float(c) for c in q)
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if n < 1e-12:
        raise ValueError("a zero quaternion is no rotation")
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw of a rotation matrix (``R = Rz(yaw) Ry(pitch) Rx(roll)``) [rad].

    At gimbal lock (pitch = ±pi/2) the roll is 0 and the yaw carries the rotation.
    """
    sp = -float(R[2, 0])
    pitch = math.asin(max(-1.0, min(1.0, sp)))
    if abs(sp) < 1.0 - 1e-9:
        roll = math.atan2(float(R[2, 1]), float(R[2, 2]))
        yaw = math.atan2(float(R[1, 0]), float(R[0, 0]))
    else:
        roll = 0.0
        yaw = math.atan2(-float(R[0, 1]), float(R[1, 1]))
    return roll, pitch, yaw


def _pose(d: Any, where: str) -> np.ndarray:
    """A ``geometry_msgs/Pose`` as a (4, 4) transform; None or {} is the identity."""
    T = np.eye(4)
    if d is None or d == {}:
        return T
    if not isinstance(d, Mapping):
        raise ScenarioError(f"{where}: a pose must be a mapping with position and orientation, got {d!r}")
    if "position" in d:
        T[:3, 3] = _vector(d["position"], "xyz", f"{where}.position")
    if "orientation" in d:
        q = _vector(d["orientation"], "xyzw", f"{where}.orientation")
        try:
            T[:3, :3] = quaternion_matrix(q.tolist())
        except ValueError as e:
            raise ScenarioError(f"{where}.orientation: {e}") from e
    return T


def _base_pose(scene: Mapping, where: str) -> np.ndarray:
    """The robot's root link in the planning frame: the scene's virtual-joint pose."""
    multi = ((scene.get("robot_state") or {}).get("multi_dof_joint_state")) or {}
    transforms = multi.get("transforms") or []
    if not transforms:
        return np.eye(4)
    if len(transforms) != 1:
        raise ScenarioError(f"{where}: robot_state.multi_dof_joint_state: one virtual joint expected, got {transforms}")
    t = transforms[0]
    at = f"{where}: robot_state.multi_dof_joint_state.transforms[0]"
    if not isinstance(t, Mapping):
        raise ScenarioError(f"{at}: must be a mapping with translation and rotation, got {t!r}")
    return _pose({"position": t.get("translation", [0, 0, 0]), "orientation": t.get("rotation", [0, 0, 0, 1])}, at)


def _primitive(p: Any, where: str) -> tuple[str, tuple[float, ...]]:
    if not isinstance(p, Mapping) or "type" not in p or "dimensions" not in p:
        raise ScenarioError(f"{where}: a primitive must be a mapping with 'type' and 'dimensions', got {p!r}")
    t = p["type"]
    if isinstance(t, int) and not isinstance(t, bool):
        shape = _PRIMITIVES.get(t, "")
    elif isinstance(t, str):
        shape = t.strip().lower()
    else:
        shape = ""
    if shape not in _DIMENSIONS:
        raise ScenarioError(f"{where}.type: unsupported primitive {t!r}; supported: BOX (1), SPHERE (2), CYLINDER (3)")
    dims = p["dimensions"]
    n = _DIMENSIONS[shape]
    if not isinstance(dims, (list, tuple)) or len(dims) != n:
        raise ScenarioError(f"{where}.dimensions: a {shape.upper()} has {n} dimensions, got {dims!r}")
    v = tuple(_number(x, f"{where}.dimensions[{i}]") for i, x in enumerate(dims))
    if shape == "cylinder":  # SolidPrimitive: CYLINDER_HEIGHT = 0, CYLINDER_RADIUS = 1
        return shape, (v[1], v[0])
    return shape, v


def read_planning_scene(scene: Any, where: str, root_link: str = "") -> list[Obstacle]:
    """The obstacles of a planning scene's collision objects, in the robot's root link.

    Args:
        scene: the parsed YAML of a ``moveit_msgs/PlanningScene``.
        where: the file name, for errors.
        root_link: the robot's root link (a frame id the objects may name).

    Returns:
        One obstacle per primitive, in the file's order.

    Raises:
        ScenarioError: a missing or malformed key, an unsupported shape, frame or
            operation, or a duplicate name (the message names ``where`` and the key).
    """
    if not isinstance(scene, Mapping):
        raise ScenarioError(f"{where}: a planning scene must be a YAML mapping")
    world = scene.get("world")
    if not isinstance(world, Mapping) or "collision_objects" not in world:
        raise ScenarioError(f"{where}: missing key 'world.collision_objects'")
    objects = world.get("collision_objects") or []
    if not isinstance(objects, list):
        raise ScenarioError(f"{where}: world.collision_objects must be a list")
    base_inv = np.linalg.inv(_base_pose(scene, where))
    out: list[Obstacle] = []
    for i, o in enumerate(objects):
        at = f"{where}: world.collision_objects[{i}]"
        if not isinstance(o, Mapping) or not isinstance(o.get("id"), str) or not o["id"]:
            raise ScenarioError(f"{at}: a collision object must be a mapping with a non-empty 'id'")
        oid = o["id"]
        op = o.get("operation", 0)
        if op not in (0, "ADD", "add", b"\x00"):
            raise ScenarioError(f"{at}.operation: only ADD (0) objects can be read, got {op!r}")
        frame = ((o.get("header") or {}).get("frame_id")) or ""
        if frame not in ("", "world", root_link):
            raise ScenarioError(f"{at}.header.frame_id: frame {frame!r} is unknown; use '', 'world' or {root_link!r}")
        for key in ("meshes", "planes"):
            if o.get(key):
                raise ScenarioError(f"{at}.{key}: {key} are not supported (FCL primitives only: box, sphere, cylinder)")
        prims = o.get("primitives") or []
        poses = o.get("primitive_poses") or []
        if not isinstance(prims, list) or not isinstance(poses, list) or len(prims) != len(poses):
            raise ScenarioError(
                f"{at}: primitives and primitive_poses must be lists of one length, got {len(prims)} and {len(poses)}"
            )
        T_obj = base_inv @ _pose(o.get("pose"), f"{at}.pose")
        for k, (p, pp) in enumerate(zip(prims, poses)):
            shape, size = _primitive(p, f"{at}.primitives[{k}]")
            T = T_obj @ _pose(pp, f"{at}.primitive_poses[{k}]")
            name = oid if len(prims) == 1 else f"{oid}_{k}"
            xyz = tuple(float(x) for x in T[:3, 3])
            try:
                out.append(Obstacle(name, shape, size, xyz, matrix_to_rpy(T[:3, :3])))  # type: ignore[arg-type]
            except MpvError as e:
                raise ScenarioError(f"{at}.primitives[{k}]: {e}") from e
    names = [o.name for o in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ScenarioError(f"{where}: world.collision_objects: duplicate obstacle name {dup[0]!r}")
    return out


def _joint_state(js: Any, where: str) -> dict[str, float]:
    if not isinstance(js, Mapping):
        raise ScenarioError(f"{where}: must be a mapping with 'name' and 'position', got {js!r}")
    names, pos = js.get("name") or [], js.get("position") or []
    if not isinstance(names, list) or not isinstance(pos, list) or len(names) != len(pos):
        raise ScenarioError(f"{where}: 'name' and 'position' must be lists of one length")
    return {str(n): _number(v, f"{where}.position[{i}] ({n})") for i, (n, v) in enumerate(zip(names, pos))}


def read_motion_plan_request(request: Any, where: str) -> MotionPlanRequest:
    """Start state and joint goal of a ``moveit_msgs/MotionPlanRequest``.

    Raises:
        ScenarioError: no ``start_state.joint_state``, no goal constraint, a goal with
            no joint constraints, or a malformed value (naming ``where`` and the key).
    """
    if not isinstance(request, Mapping):
        raise ScenarioError(f"{where}: a motion plan request must be a YAML mapping")
    ss = request.get("start_state")
    if not isinstance(ss, Mapping) or "joint_state" not in ss:
        raise ScenarioError(f"{where}: missing key 'start_state.joint_state'")
    start = _joint_state(ss["joint_state"], f"{where}: start_state.joint_state")
    goals = request.get("goal_constraints")
    if not isinstance(goals, list) or not goals:
        raise ScenarioError(f"{where}: missing key 'goal_constraints' (a non-empty list)")
    g0 = goals[0]
    jcs = g0.get("joint_constraints") if isinstance(g0, Mapping) else None
    if not isinstance(jcs, list) or not jcs:
        raise ScenarioError(
            f"{where}: goal_constraints[0].joint_constraints: a joint goal is needed (a non-empty list)"
        )
    goal: dict[str, float] = {}
    for i, c in enumerate(jcs):
        at = f"{where}: goal_constraints[0].joint_constraints[{i}]"
        if not isinstance(c, Mapping) or not isinstance(c.get("joint_name"), str) or "position" not in c:
            raise ScenarioError(f"{at}: must be a mapping with 'joint_name' and 'position', got {c!r}")
        goal[c["joint_name"]] = _number(c["position"], f"{at}.position")
    return MotionPlanRequest(start, goal, str(request.get("group_name") or ""))


def _reference(written: str, resolved: str) -> str:
    """A robot or SRDF reference that works from any directory: a URI or bundled name as
    written, else the resolved absolute path."""
    from mpv_planner.model.resources import ROBOT_NAMES

    return written if "://" in written or written in ROBOT_NAMES else str(resolved)


def moveit_scenario(
    scene_file: str | Path,
    request_file: str | Path,
    robot_scenario: str | Path,
    *,
    name: str | None = None,
    held: str = "request",
    last_as_change: bool = False,
    planner: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """A scenario mapping (ready for YAML) from a MoveIt scene and request.

    Args:
        scene_file: planning-scene YAML.
        request_file: motion-plan-request YAML.
        robot_scenario: a scenario (bundled name or file) whose ``robot``, ``srdf``,
            ``world_frame`` and ``planner`` settings are used.
        name: the scenario's name; default ``<robot scenario>_<scene file stem>``.
        held: one of :data:`HELD_POLICIES`.
        last_as_change: leave the scene's last obstacle out of the initial world and
            add it back as the scenario's one change (``add_obstacle``).
        planner: planner settings replacing the robot scenario's (grouped keys, as a
            scenario's ``planner:`` block: ``{"roadmap": {"samples": 800}}``).

    Returns:
        The scenario as a mapping (:mod:`mpv_planner.model.scenario`'s format).

    Raises:
        ScenarioError: a bad file or key (naming it), an unknown joint, or a held
            value outside its joint's limits under ``held="request"``.
    """
    from mpv_planner.model.resources import scenario_path
    from mpv_planner.model.scenario import load_scenario

    if held not in HELD_POLICIES:
        raise ScenarioError(f"unknown held policy {held!r}; valid policies: {', '.join(HELD_POLICIES)}")
    template = load_scenario(robot_scenario)
    raw = read_yaml(scenario_path(str(robot_scenario)))
    robot = template.load_robot()
    obstacles = read_planning_scene(read_yaml(scene_file), str(scene_file), robot.root_link)
    req = read_motion_plan_request(read_yaml(request_file), str(request_file))
    rq = str(request_file)
    for j in req.goal:
        if j not in robot.joint_names:
            raise ScenarioError(f"{rq}: goal_constraints[0]: joint {j!r} is not a movable joint of {robot.name}")
    planning = [j for j in robot.joint_names if j in req.goal]
    mimic = getattr(robot, "mimic_joints", {})
    start_values = {j: v for j, v in req.start.items() if j not in mimic}
    try:
        start, hold = split_held(robot, planning, start_values)
    except MpvError as e:
        if held != "clip" or "outside its limits" not in str(e):
            hint = (
                " (held='clip' or 'none' imports it: mpv import-moveit --held clip)"
                if "outside its limits" in str(e)
                else ""
            )
            raise ScenarioError(f"{rq}: start_state.joint_state: {e}{hint}") from e
        start, hold = {}, {}
        for j, v in start_values.items():
            if j in planning:
                start[j] = v
            else:
                i = robot.joint_names.index(j)
                hold[j] = float(np.clip(v, robot.lower[i], robot.upper[i]))
    if held == "none":
        hold = {}
    missing = [j for j in planning if j not in start]
    if missing:
        raise ScenarioError(f"{rq}: start_state.joint_state: no position for planning joint {missing[0]!r}")
    initial = obstacles[:-1] if last_as_change and obstacles else obstacles
    scenario: dict[str, Any] = {
        "name": name or f"{template.name}_{Path(scene_file).stem}",
        "description": (
            f"MoveIt scene {Path(scene_file).name} and request {Path(request_file).name} "
            f"(group {req.group or '?'}) for {template.name}'s robot"
            + (f"; the scene's last object {obstacles[-1].name!r} is added as the change" if last_as_change else "")
            + (f"; held: {', '.join(f'{j} = {v:g}' for j, v in hold.items())}" if hold else "")
        ),
        "robot": _reference(str(raw["robot"]), template.robot),
    }
    if template.srdf is not None:
        scenario["srdf"] = _reference(str(raw.get("srdf")), template.srdf)
    scenario.update(
        world_frame=template.world_frame,
        planning_joints=planning,
        start={**{j: float(start[j]) for j in planning}, **hold},
        goal={j: float(req.goal[j]) for j in planning},
        obstacles=[o.to_dict() for o in initial],
        planner=dict(planner if planner is not None else raw.get("planner") or {}),
        changes=[{"add_obstacle": obstacles[-1].to_dict()}] if last_as_change and obstacles else [],
    )
    return scenario
