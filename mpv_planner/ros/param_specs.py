"""The parameters of the ``mpv_planner`` node: their specs (name, type, default, description,
ranges, read-only flag) in declaration order; :mod:`mpv_planner.ros.params` validates and
declares them."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rclpy.parameter import Parameter

from mpv_planner.model.resources import ROBOT_NAMES
from mpv_planner.model.settings import FALLBACK_PLANNERS, GATES, MAX_PADDING
from mpv_planner.model.trajectory_settings import (
    DEFAULT_ACCELERATION_LIMIT,
    DEFAULT_MAX_DEVIATION,
    DEFAULT_VELOCITY_SCALING,
)

_INT32_MAX = 2**31 - 1
SCENARIO_VALUE = -1.0
"""Value of a ``trajectory.*`` parameter that takes the scenario's ``trajectory`` setting
(0 is a value of ``trajectory.max_deviation``, so the sentinel is negative)."""
TRAJECTORY_PARAMETERS: dict[str, str] = {
    "trajectory.velocity_scaling": "velocity_scaling",
    "trajectory.acceleration_limit": "acceleration_limit",
    "trajectory.max_deviation": "max_deviation",
}
"""The parameters of :class:`~mpv_planner.model.trajectory_settings.TrajectorySettings`, and their fields."""
MAX_HELD_TOLERANCE = 0.5
"""Largest ``joint_states.held_tolerance`` [rad or m]: beyond it a held joint could be
far from where the planner poses it."""


@dataclass(frozen=True)
class ParamSpec:
    """One node parameter: name, type, default and documentation."""

    name: str
    type: Parameter.Type
    default: Any
    description: str
    read_only: bool = False
    int_range: tuple[int, int] | None = None
    float_range: tuple[float, float] | None = None
    constraints: str = ""


def _trajectory_spec(field: str, what: str, default: float, upper: float, constraints: str) -> ParamSpec:
    """The ``trajectory.<field>`` parameter: a double up to ``upper``, or
    :data:`SCENARIO_VALUE` (its default) for the scenario's setting (``default`` when the
    scenario sets none)."""
    return ParamSpec(
        f"trajectory.{field}",
        Parameter.Type.DOUBLE,
        SCENARIO_VALUE,
        f"{what}; -1: the scenario's (trajectory.{field}, default {default:g})",
        float_range=(SCENARIO_VALUE, upper),
        constraints=constraints,
    )


PARAMETERS: tuple[ParamSpec, ...] = (
    ParamSpec(
        "robot_description",
        Parameter.Type.STRING,
        "",
        "URDF XML of the robot; when set it is used instead of `robot` and of the scenario's robot",
        read_only=True,
    ),
    ParamSpec(
        "robot_description_semantic",
        Parameter.Type.STRING,
        "",
        "SRDF XML of the robot (MoveIt's name): its disable_collisions pairs and its groups, so that "
        "planning_joints may name a group; empty: the scenario's srdf, else an allowed-collision matrix "
        "computed from the URDF",
        read_only=True,
    ),
    ParamSpec(
        "package_paths",
        Parameter.Type.STRING_ARRAY,
        [],
        "directories searched first for package:// mesh URIs (each holding <package>/ or being the "
        "package itself), before AMENT_PREFIX_PATH and ROS_PACKAGE_PATH",
        read_only=True,
    ),
    ParamSpec(
        "robot",
        Parameter.Type.STRING,
        "planar_3dof",
        "bundled robot name or URDF file, used when robot_description is empty and no scenario is set",
        read_only=True,
        constraints=f"one of {', '.join(ROBOT_NAMES)}, or a URDF file path",
    ),
    ParamSpec(
        "scenario",
        Parameter.Type.STRING,
        "",
        "bundled scenario name or scenario YAML path: robot, world, start, goal and planner settings "
        "(empty: the robot alone in an empty world). Setting it reloads everything and drops the ranking",
        constraints="cluttered, pick_and_place, object_displacement, a .yaml file, or empty",
    ),
    ParamSpec(
        "start",
        Parameter.Type.DOUBLE_ARRAY,
        [],
        "start configuration over the planning joints [rad or m]; empty: the latest /joint_states, "
        "else the scenario's start",
    ),
    ParamSpec(
        "goal",
        Parameter.Type.DOUBLE_ARRAY,
        [],
        "goal configuration over the planning joints [rad or m]; empty: the scenario's goal. "
        "Must be collision-free in the current C-space",
    ),
    ParamSpec(
        "planning_joints",
        Parameter.Type.STRING_ARRAY,
        [],
        "joints to plan for; empty: the scenario's, else every movable joint",
        read_only=True,
    ),
    ParamSpec(
        "collision.mesh_model",
        Parameter.Type.STRING,
        "",
        "geometry of the robot's collision meshes: triangles (exact, FCL BVH models, as MoveIt) or hulls "
        "(the convex hull of each mesh piece, decided in the compiled kernels: faster, but a cover that "
        "may reject states whose triangles are free); empty: the scenario's (default triangles)",
        read_only=True,
        constraints="triangles, hulls, or empty",
    ),
    ParamSpec(
        "collision.padding",
        Parameter.Type.DOUBLE,
        0.0,
        "clearance every state and motion keeps from the obstacles and from the links it may hit, as "
        f"MoveIt's padding [m], at most {MAX_PADDING}; 0: the scenario's (0 unless it sets one). Like "
        "roadmap.*, a change takes effect at the next ~/rank",
        float_range=(0.0, MAX_PADDING),
        constraints=f"0 <= value <= {MAX_PADDING} [m]",
    ),
    ParamSpec(
        "collision.gate",
        Parameter.Type.STRING,
        "",
        "what a path must pass before the node publishes it: certified (every motion of the path and every "
        "chord of its blends proven free at every configuration on it; a path that fails is refused and "
        "recovery goes on to its next method) or sampled (the checks at the resolution and the midpoints "
        "alone); empty: the scenario's (default certified). Applies at once",
        constraints=f"{', '.join(GATES)}, or empty",
    ),
    ParamSpec(
        "joint_states.held_tolerance",
        Parameter.Type.DOUBLE,
        0.002,
        "how far /joint_states may move a joint outside the planning group (a gripper's finger) from the "
        "value the planner holds it at before the planner holds it at the new value [rad or m]: a change "
        "of the C-space, every path validated again with the links there",
        float_range=(0.0, MAX_HELD_TOLERANCE),
        constraints=f"0 <= value <= {MAX_HELD_TOLERANCE} [rad or m]",
    ),
    ParamSpec(
        "seed",
        Parameter.Type.INTEGER,
        -1,
        "seed of every random choice; -1: the scenario's",
        int_range=(-1, _INT32_MAX),
    ),
    ParamSpec(
        "roadmap.samples",
        Parameter.Type.INTEGER,
        0,
        "valid roadmap nodes to sample; 0: the scenario's",
        int_range=(0, 10_000_000),
    ),
    ParamSpec(
        "roadmap.neighbours",
        Parameter.Type.INTEGER,
        0,
        "connection attempts per roadmap node (the paper's K); 0: the scenario's",
        int_range=(0, 1000),
    ),
    ParamSpec(
        "diverse.max_paths",
        Parameter.Type.INTEGER,
        0,
        "coarsely diverse paths to extract and rank (n); 0: the scenario's",
        int_range=(0, 100_000),
    ),
    ParamSpec(
        "fallback.planner",
        Parameter.Type.STRING,
        "",
        "OMPL planner used when no ranked or repaired path survives; empty: the scenario's",
        constraints=", ".join(FALLBACK_PLANNERS),
    ),
    ParamSpec(
        "fallback.time_limit",
        Parameter.Type.DOUBLE,
        0.0,
        "time budget of the fallback planner [s]; 0: the scenario's",
        float_range=(0.0, 3600.0),
    ),
    ParamSpec(
        "query.time_limit",
        Parameter.Type.DOUBLE,
        0.0,
        "wall-clock limit of one recovery query [s]; 0: none (unless the scenario sets one). "
        "Applies at once (and re-plans when a trajectory is active)",
        float_range=(0.0, 3600.0),
    ),
    _trajectory_spec(
        "velocity_scaling",
        "factor in (0, 1] applied to the URDF velocity limits of the trajectory",
        DEFAULT_VELOCITY_SCALING,
        1.0,
        "0 < value <= 1, or -1",
    ),
    _trajectory_spec(
        "acceleration_limit",
        "acceleration limit of every joint for the trajectory [rad/s^2 or m/s^2]",
        DEFAULT_ACCELERATION_LIMIT,
        1000.0,
        "value > 0, or -1",
    ),
    _trajectory_spec(
        "max_deviation",
        "largest distance of a corner blend of the trajectory to its waypoint [rad]; 0: stop at every waypoint",
        DEFAULT_MAX_DEVIATION,
        10.0,
        "value >= 0, or -1",
    ),
    ParamSpec(
        "roadmap.cache",
        Parameter.Type.STRING,
        "",
        "roadmap/ranking file (.npz); empty: none. Loaded at start-up when its key matches the "
        "problem (ignored with a log message otherwise); written after every successful ~/rank",
    ),
    ParamSpec(
        "record.path",
        Parameter.Type.STRING,
        "",
        "MCAP file that records every published ~/trajectory, ~/status and ~/markers and every received "
        "~/obstacles and ~/joint_faults message; empty: no recording",
        read_only=True,
    ),
    ParamSpec(
        "trajectory.replace",
        Parameter.Type.STRING,
        "stop",
        "how a new trajectory replaces a running one: stop (it starts at rest at the latest joint state) or "
        "splice (when /joint_states carries velocities: it starts where and when the arm will be, at that "
        "velocity, and blends into the new path)",
        constraints="stop or splice",
    ),
    ParamSpec(
        "trajectory.splice_lead",
        Parameter.Type.DOUBLE,
        0.05,
        "shortest time from a splice's prediction to the new trajectory's start [s]; the lead used is "
        "the larger of this and twice the measured prediction-to-publication time",
        float_range=(0.0, 5.0),
        constraints="0 <= value <= 5",
    ),
)
"""Every parameter of the node, in declaration order."""

SPECS = {p.name: p for p in PARAMETERS}
STRUCTURAL = (
    "robot_description",
    "robot_description_semantic",
    "package_paths",
    "robot",
    "scenario",
    "planning_joints",
)
"""Parameters that define robot, world and C-space (a change reloads them)."""


def parameter_defaults() -> dict[str, Any]:
    """Default value of every parameter."""
    return {p.name: (list(p.default) if isinstance(p.default, list) else p.default) for p in PARAMETERS}
