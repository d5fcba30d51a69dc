"""Parameters of the ``mpv_planner`` node: validation, descriptors, effective settings
(their specs are in :mod:`mpv_planner.ros.param_specs`).

Everything here is pure except :func:`declare_parameters`, which declares the specs on
a node with their descriptors (ranges, read-only flags, constraints).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.node import Node
from rclpy.parameter import Parameter

from mpv_planner.errors import ConfigurationError, MpvError, PlanningError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.meshes import MESH_MODELS
from mpv_planner.model.resources import ROBOT_NAMES, robot_path
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.scenario import Scenario, load_scenario
from mpv_planner.model.settings import FALLBACK_PLANNERS, GATES, MAX_PADDING, PlannerSettings, SettingsError
from mpv_planner.model.trajectory_settings import RANGES, TrajectorySettings
from mpv_planner.model.world import World
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.ros.param_specs import (  # noqa: F401 (the specs are public here too)
    MAX_HELD_TOLERANCE,
    PARAMETERS,
    SCENARIO_VALUE,
    SPECS,
    STRUCTURAL,
    TRAJECTORY_PARAMETERS,
    ParamSpec,
    parameter_defaults,
)


def check_parameter(name: str, value: Any) -> None:
    """Validate one parameter value on its own.

    Raises:
        SettingsError: naming the parameter, the bad value and what is allowed.
    """

    def bad(why: str) -> SettingsError:
        return SettingsError(f"parameter {name!r}: {why}, got {value!r}")

    if name not in SPECS:
        raise SettingsError(f"unknown parameter {name!r}; valid parameters: {', '.join(SPECS)}")
    if name in ("start", "goal"):
        try:
            arr = np.asarray(list(value), dtype=float)
        except (TypeError, ValueError):
            raise bad("must be an array of numbers") from None
        if not np.all(np.isfinite(arr)):
            raise bad("must be finite")
    elif name == "planning_joints":
        names = list(value)
        if any(not isinstance(j, str) or not j for j in names) or len(set(names)) != len(names):
            raise bad("must be unique, non-empty joint names")
    elif name == "package_paths":
        if any(not isinstance(p, str) or not p for p in value):
            raise bad("must be non-empty directory paths")
    elif name == "robot":
        if not value:
            raise bad(f"must be one of {', '.join(ROBOT_NAMES)} or a URDF file")
    elif name == "seed":
        if not isinstance(value, int) or value < -1:
            raise bad("must be an integer >= -1 (-1: the scenario's)")
    elif name in ("roadmap.samples", "roadmap.neighbours", "diverse.max_paths"):
        if not isinstance(value, int) or value < 0:
            raise bad("must be an integer >= 0 (0: the scenario's)")
    elif name == "collision.mesh_model":
        if value and value not in MESH_MODELS:
            raise bad(f"must be empty (the scenario's) or one of {', '.join(MESH_MODELS)}")
    elif name == "collision.gate":
        if value and value not in GATES:
            raise bad(f"must be empty (the scenario's) or one of {', '.join(GATES)}")
    elif name == "fallback.planner":
        if value and value not in FALLBACK_PLANNERS:
            raise bad(f"must be empty (the scenario's) or one of {', '.join(FALLBACK_PLANNERS)}")
    elif name in ("fallback.time_limit", "query.time_limit"):
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise bad("must be a finite number of seconds >= 0")
    elif name in TRAJECTORY_PARAMETERS:
        if value != SCENARIO_VALUE:
            try:
                TrajectorySettings(**{TRAJECTORY_PARAMETERS[name]: value})
            except MpvError:
                raise bad(f"must be {RANGES[TRAJECTORY_PARAMETERS[name]]}, or -1 for the scenario's") from None
    elif name == "trajectory.replace":
        if value not in ("stop", "splice"):
            raise bad("must be stop or splice")
    elif name == "trajectory.splice_lead":
        if not isinstance(value, (int, float)) or not (math.isfinite(value) and 0.0 <= value <= 5.0):
            raise bad("must be a finite time from 0 to 5 [s]")
    elif name == "collision.padding":
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not (math.isfinite(value) and 0.0 <= value <= MAX_PADDING)
        ):
            raise bad(f"must be a distance from 0 to {MAX_PADDING} [m] (0: the scenario's)")
    elif name == "joint_states.held_tolerance":
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not (math.isfinite(value) and 0.0 <= value <= MAX_HELD_TOLERANCE)
        ):
            raise bad(f"must be a tolerance from 0 to {MAX_HELD_TOLERANCE} [rad or m]")


def effective_settings(base: PlannerSettings, values: Mapping[str, Any]) -> PlannerSettings:
    """``base`` (the scenario's settings) with the node parameters that are set applied.

    Raises:
        SettingsError: an invalid combination.
    """
    kw: dict[str, Any] = {}
    groups: dict[str, dict[str, Any]] = {"roadmap": {}, "ranking": {}, "recovery": {}, "fallback": {}, "collision": {}}
    if int(values.get("seed", -1)) >= 0:
        kw["seed"] = int(values["seed"])
    for param, (group, field_name) in (
        ("roadmap.samples", ("roadmap", "samples")),
        ("roadmap.neighbours", ("roadmap", "neighbours")),
        ("diverse.max_paths", ("ranking", "max_paths")),
    ):
        if int(values.get(param, 0)) > 0:
            groups[group][field_name] = int(values[param])
    if values.get("collision.mesh_model"):
        groups["collision"]["mesh_model"] = str(values["collision.mesh_model"])
    if float(values.get("collision.padding", 0.0)) > 0.0:
        groups["collision"]["padding"] = float(values["collision.padding"])
    if values.get("collision.gate"):
        groups["collision"]["gate"] = str(values["collision.gate"])
    if values.get("fallback.planner"):
        groups["fallback"]["planner"] = str(values["fallback.planner"])
    if float(values.get("fallback.time_limit", 0.0)) > 0:
        groups["fallback"]["time_limit"] = float(values["fallback.time_limit"])
    if float(values.get("query.time_limit", 0.0)) > 0:
        groups["recovery"]["time_limit"] = float(values["query.time_limit"])
    kw.update({g: v for g, v in groups.items() if v})
    return base.replace(**kw) if kw else base


def effective_trajectory(base: TrajectorySettings, values: Mapping[str, Any]) -> TrajectorySettings:
    """``base`` (the scenario's ``trajectory`` settings) with the ``trajectory.*`` parameters that are set
    (not -1) applied.

    Raises:
        TrajectoryError: a value outside its range (the parameter callback refuses it first).
    """
    given = {
        field_name: float(values[param])
        for param, field_name in TRAJECTORY_PARAMETERS.items()
        if float(values.get(param, SCENARIO_VALUE)) != SCENARIO_VALUE
    }
    return replace(base, **given) if given else base


def configuration_vector(value: Sequence[float], cspace: ConfigurationSpace, what: str) -> np.ndarray | None:
    """A ``start``/``goal`` parameter as a full configuration, or None when empty.

    Raises:
        ConfigurationError: wrong length, non-finite, or outside the joint limits.
    """
    if value is None or len(value) == 0:
        return None
    q = cspace.check_full(np.asarray(list(value), dtype=float), what)
    lo, hi = cspace.nominal_lower, cspace.nominal_upper
    wrap = cspace.continuous
    qq = np.where(wrap, (q + math.pi) % (2 * math.pi) - math.pi, q)
    out = [cspace.joint_names[i] for i in np.flatnonzero((qq < lo - 1e-9) | (qq > hi + 1e-9))]
    if out:
        raise ConfigurationError(f"{what} is outside the joint limits of {out}")
    return q.copy()


def choose_start(
    param: np.ndarray | None, joint_state: np.ndarray | None, default: np.ndarray
) -> tuple[np.ndarray, str]:
    """The query start: the ``start`` parameter, else the latest joint state, else ``default``.

    Returns:
        ``(configuration, source)`` with source ``"parameter"``, ``"joint_states"`` or ``"default"``.
    """
    if param is not None:
        return np.asarray(param, dtype=float), "parameter"
    if joint_state is not None:
        return np.asarray(joint_state, dtype=float), "joint_states"
    return np.asarray(default, dtype=float), "default"


@dataclass(frozen=True)
class NodeConfig:
    """Robot, C-space, world, default start/goal and base settings of the node."""

    robot: RobotModel
    cspace: ConfigurationSpace
    world: World
    start: np.ndarray
    """Default start (the scenario's, else the C-space reference)."""
    goal: np.ndarray | None
    """Default goal (the scenario's), or None."""
    settings: PlannerSettings
    """The scenario's planner settings (or the defaults)."""
    scenario: Scenario | None
    scenario_name: str
    urdf: str
    """Where the URDF came from (file path, or ``"robot_description"``)."""
    trajectory: TrajectorySettings = TrajectorySettings()
    """The scenario's trajectory settings (or the defaults)."""

    @property
    def world_frame(self) -> str:
        """The planning frame: the URDF root link."""
        return self.robot.root_link


def load_configuration(values: Mapping[str, Any]) -> NodeConfig:
    """Robot, scenario and C-space from the structural parameters.

    The robot is ``robot_description`` when set, else the scenario's robot, else
    ``robot``. ``planning_joints`` (when non-empty) overrides the scenario's.

    Raises:
        MpvError: unparsable URDF, unknown robot or scenario, a scenario that does not
            fit the robot (frame, joints), or a start/goal outside the limits.
    """
    xml = str(values.get("robot_description", "") or "")
    scen = str(values.get("scenario", "") or "")
    joints = [str(j) for j in (values.get("planning_joints") or [])]
    paths = [str(p) for p in (values.get("package_paths") or [])]
    semantic = str(values.get("robot_description_semantic", "") or "")
    given = RobotModel.from_xml(xml, package_paths=paths, srdf=semantic or None) if xml.strip() else None
    if scen:
        sc = load_scenario(scen)
        if joints:
            sc = replace(sc, planning_joints=tuple(joints))
        setup = sc.setup(robot=given)
        urdf = "robot_description" if given is not None else str(sc.urdf_path)
        return NodeConfig(
            setup.robot,
            setup.cspace,
            setup.world,
            setup.start,
            setup.goal,
            sc.settings,
            sc,
            sc.name,
            urdf,
            sc.trajectory,
        )
    name = str(values.get("robot", "planar_3dof"))
    robot = given if given is not None else load_robot(name, package_paths=paths, srdf=semantic or None)
    cspace = ConfigurationSpace.from_robot(robot, robot.resolve_joints(joints) if joints else None)
    urdf = "robot_description" if given is not None else str(robot_path(name) if name in ROBOT_NAMES else Path(name))
    assert cspace.reference is not None  # ConfigurationSpace.__post_init__ sets it
    start = cspace.from_robot_configuration(cspace.reference)
    return NodeConfig(robot, cspace, World(frame=robot.root_link), start, None, PlannerSettings(), None, "", urdf)


def declare_parameters(node: Node) -> dict[str, Any]:
    """Declare every parameter of :data:`PARAMETERS` on ``node`` with its descriptor.

    Returns:
        The value of every parameter after declaration (overrides applied).
    """
    values: dict[str, Any] = {}
    for spec in PARAMETERS:
        desc = ParameterDescriptor(description=spec.description, additional_constraints=spec.constraints)
        if spec.int_range is not None:
            desc.integer_range = [IntegerRange(from_value=spec.int_range[0], to_value=spec.int_range[1], step=1)]
        if spec.float_range is not None:
            desc.floating_point_range = [
                FloatingPointRange(from_value=spec.float_range[0], to_value=spec.float_range[1], step=0.0)
            ]
        if spec.type in (Parameter.Type.DOUBLE_ARRAY, Parameter.Type.STRING_ARRAY):
            # an empty list default would be typed BYTE_ARRAY: declare typed, then set []
            p = node.declare_parameter(spec.name, spec.type, desc)
            if p.type_ == Parameter.Type.NOT_SET:
                node.set_parameters([Parameter(spec.name, spec.type, list(spec.default))])
            if spec.read_only:  # a new descriptor object: rclpy keeps (and compares with) the old one
                ro = ParameterDescriptor(
                    description=spec.description,
                    additional_constraints=spec.constraints,
                    read_only=True,
                    type=spec.type.value,
                )
                node.set_descriptor(spec.name, ro)
        else:
            desc.read_only = spec.read_only
            node.declare_parameter(spec.name, spec.default, desc)
        values[spec.name] = node.get_parameter(spec.name).value
    return values


def check_endpoints(planner: MPVPlanner, configurations: Mapping[str, np.ndarray | None]) -> None:
    """Reject a ``start``/``goal`` parameter that is invalid (in collision, outside a
    restricted range) in the planner's current C-space.

    Raises:
        PlanningError: naming the parameter and why (the checker's explanation).
    """
    for name, q in configurations.items():
        if q is None:
            continue
        qc = planner.cspace.constrain(q)
        if not planner.checker.is_valid(qc):
            raise PlanningError(
                f"parameter {name!r}: the {name} configuration is invalid in the current "
                f"C-space: {planner.checker.explain(qc)}"
            )
