"""The ``mpv_planner`` ROS 2 node: a thin adapter over :class:`~mpv_planner.planning.planner.MPVPlanner`.

Interface (DESIGN §5; names and QoS from :mod:`mpv_msgs_py`):

* ``~/rank`` (std_srvs/Trigger): roadmap, diverse paths and ranking for the current
  start, goal, world and faults; response ``message`` = JSON of
  :meth:`RankResult.as_dict` plus ``success`` (and ``reason`` on failure).
* ``~/query`` (std_srvs/Trigger): Algorithm 2 in the current C-space, publishes
  ``~/trajectory``; response ``message`` = the DESIGN §6 JSON (:meth:`RecoveryResult.to_dict`).
* ``~/obstacles`` (MarkerArray), ``~/joint_faults`` (DiagnosticArray): C-space changes.
  Each accepted message is applied atomically; when a trajectory is active (a query
  succeeded before) recovery runs at once and ``~/trajectory`` is republished.
* ``/joint_states``: the current configuration (query start when ``start`` is empty,
  lock position of a fault that gives none).
* ``~/trajectory``, ``~/status``, ``~/markers``: latched outputs.

Threading (spin the node with a multi-threaded executor of at least 3 threads; use
:class:`HandOffExecutor`, as :func:`main` does: rclpy's own
:class:`~rclpy.executors.MultiThreadedExecutor` busy-loops and starts callbacks tens
to hundreds of milliseconds late):

* ``~/rank`` and ``~/query`` are in one :class:`ReentrantCallbackGroup`. A ranking runs
  on the service's executor thread, on a *new* :class:`MPVPlanner` built from a
  snapshot of the world and C-space, without holding the planner lock: the old
  ranking keeps serving queries and changes until the new one is installed (under the
  lock, with every change accepted meanwhile replayed onto it). A second ``~/rank``
  while one runs is answered at once with "ranking already in progress".
* ``~/obstacles`` and ``~/joint_faults`` share one mutually exclusive group, so
  messages are handled in arrival order. Their callbacks only convert (validate) the
  message and queue the result; they never wait for the planner, so no message is
  lost while a recovery runs.
* One change worker thread drains the queue: it applies every queued change in order
  (each message atomically; a rejected one changes nothing) and then runs ONE
  recovery for the resulting state (bursts are coalesced, the last state wins). It
  publishes ``~/trajectory`` as soon as the path is checked, then ``~/status``; the
  display work (census of valid ranked paths, ``~/markers``) waits until input has
  been quiet for a moment (at most a second under continuous input) and gives way to
  input that arrives while it runs.
* One re-entrant lock (``_lock``) serialises everything that touches the planner:
  the worker, ``~/query``, the parameter callback and the install step of a ranking.

Safety: a trajectory is published only when ``planner.checker.path_valid`` holds for
its path in the current C-space. When recovery fails after a change the last
trajectory is left as it is (no stop trajectory: this node plans, it does not
supervise execution; whether to stop, hold or ask for help is the controller's and
the application's decision) and ``~/status`` reports an ERROR, including whether the
last published trajectory is still valid in the changed C-space.
"""

from __future__ import annotations

import collections
import math
import sys
import threading
import time
import traceback
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import rclpy
import rclpy.exceptions
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_planner import kernels
from mpv_planner.blas import limit_blas_threads
from mpv_planner.model.changes import Change, LockJoint
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.errors import MpvError, PlanningError
from mpv_planner.model.jsonable import dumps
from mpv_planner.model.resources import ROBOT_NAMES, robot_path
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.scenario import Scenario, load_scenario
from mpv_planner.model.settings import FALLBACK_PLANNERS, PlannerSettings, SettingsError
from mpv_planner.model.world import World
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.planning.trajectory import TimingLimits, Trajectory, time_parameterize, unwrap_path

# ----------------------------------------------------------------------------- parameters

_INT32_MAX = 2**31 - 1
_QUIET_S = 0.05
"""Input-free time after a change before its display work (census, markers) is done [s]."""
_DISPLAY_MAX_DELAY_S = 1.0
"""Longest continuing input puts off the display work owed after a change [s]."""
_TRACE_TOLERANCE_M = 0.005
"""Largest distance of a dropped point from a simplified ``~/markers`` trace [m] (line width: 4-12 mm)."""
_HANDOFF_WAIT_S = 0.1
"""Longest the spinning thread of :class:`HandOffExecutor` waits for a pool thread to start a callback [s]."""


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


PARAMETERS: tuple[ParamSpec, ...] = (
    ParamSpec(
        "robot_description",
        Parameter.Type.STRING,
        "",
        "URDF XML of the robot; when set it is used instead of `robot` and of the scenario's robot",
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
        "roadmap.k",
        Parameter.Type.INTEGER,
        0,
        "connection attempts per roadmap node (K); 0: the scenario's",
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
    ParamSpec(
        "trajectory.velocity_scaling",
        Parameter.Type.DOUBLE,
        1.0,
        "factor in (0, 1] applied to the URDF velocity limits of the trajectory",
        float_range=(0.0, 1.0),
        constraints="0 < value <= 1",
    ),
    ParamSpec(
        "trajectory.acceleration_limit",
        Parameter.Type.DOUBLE,
        2.0,
        "acceleration limit of every joint for the trajectory [rad/s^2 or m/s^2]",
        float_range=(0.0, 1000.0),
        constraints="value > 0",
    ),
    ParamSpec(
        "roadmap.cache",
        Parameter.Type.STRING,
        "",
        "roadmap/ranking file (.npz); empty: none. Loaded at start-up when its key matches the "
        "problem (ignored with a log message otherwise); written after every successful ~/rank",
    ),
)
"""Every parameter of the node, in declaration order."""

_SPECS = {p.name: p for p in PARAMETERS}
_STRUCTURAL = ("robot_description", "robot", "scenario", "planning_joints")
"""Parameters that define robot, world and C-space (a change reloads them)."""


def parameter_defaults() -> dict[str, Any]:
    """Default value of every parameter."""
    return {p.name: (list(p.default) if isinstance(p.default, list) else p.default) for p in PARAMETERS}


def check_parameter(name: str, value: Any) -> None:
    """Validate one parameter value on its own.

    Raises:
        SettingsError: naming the parameter, the bad value and what is allowed.
    """

    def bad(why: str) -> SettingsError:
        return SettingsError(f"parameter {name!r}: {why}, got {value!r}")

    if name not in _SPECS:
        raise SettingsError(f"unknown parameter {name!r}; valid parameters: {', '.join(_SPECS)}")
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
    elif name == "robot":
        if not value:
            raise bad(f"must be one of {', '.join(ROBOT_NAMES)} or a URDF file")
    elif name == "seed":
        if not isinstance(value, int) or value < -1:
            raise bad("must be an integer >= -1 (-1: the scenario's)")
    elif name in ("roadmap.samples", "roadmap.k", "diverse.max_paths"):
        if not isinstance(value, int) or value < 0:
            raise bad("must be an integer >= 0 (0: the scenario's)")
    elif name == "fallback.planner":
        if value and value not in FALLBACK_PLANNERS:
            raise bad(f"must be empty (the scenario's) or one of {', '.join(FALLBACK_PLANNERS)}")
    elif name in ("fallback.time_limit", "query.time_limit"):
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise bad("must be a finite number of seconds >= 0")
    elif name == "trajectory.velocity_scaling":
        if not isinstance(value, (int, float)) or not (math.isfinite(value) and 0.0 < value <= 1.0):
            raise bad("must be in (0, 1]")
    elif name == "trajectory.acceleration_limit":
        if not isinstance(value, (int, float)) or not (math.isfinite(value) and value > 0.0):
            raise bad("must be a positive finite acceleration [rad/s^2]")


def effective_settings(base: PlannerSettings, values: Mapping[str, Any]) -> PlannerSettings:
    """``base`` (the scenario's settings) with the node parameters that are set applied.

    Raises:
        SettingsError: an invalid combination.
    """
    kw: dict[str, Any] = {}
    if int(values.get("seed", -1)) >= 0:
        kw["seed"] = int(values["seed"])
    for param, field_name in (("roadmap.samples", "samples"), ("roadmap.k", "k"), ("diverse.max_paths", "max_paths")):
        if int(values.get(param, 0)) > 0:
            kw[field_name] = int(values[param])
    if values.get("fallback.planner"):
        kw["fallback_planner"] = str(values["fallback.planner"])
    if float(values.get("fallback.time_limit", 0.0)) > 0:
        kw["fallback_time_limit"] = float(values["fallback.time_limit"])
    if float(values.get("query.time_limit", 0.0)) > 0:
        kw["query_time_limit"] = float(values["query.time_limit"])
    return base.replace(**kw) if kw else base


def configuration_vector(value: Sequence[float], cspace: ConfigurationSpace, what: str) -> np.ndarray | None:
    """A ``start``/``goal`` parameter as a full configuration, or None when empty.

    Raises:
        ConfigurationError: wrong length, non-finite, or outside the joint limits.
    """
    from mpv_planner.model.errors import ConfigurationError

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
    given = RobotModel.from_xml(xml) if xml.strip() else None
    if scen:
        sc = load_scenario(scen)
        if joints:
            sc = replace(sc, planning_joints=tuple(joints))
        setup = sc.setup(robot=given)
        urdf = "robot_description" if given is not None else str(sc.urdf_path)
        return NodeConfig(
            setup.robot, setup.cspace, setup.world, setup.start, setup.goal, sc.settings, sc, sc.name, urdf
        )
    name = str(values.get("robot", "planar_3dof"))
    robot = given if given is not None else load_robot(name)
    cspace = ConfigurationSpace.from_robot(robot, joints or None)
    urdf = "robot_description" if given is not None else str(robot_path(name) if name in ROBOT_NAMES else Path(name))
    start = cspace.from_robot_configuration(cspace.reference)
    return NodeConfig(robot, cspace, World(frame=robot.root_link), start, None, PlannerSettings(), None, "", urdf)


# ---------------------------------------------------------------------- pure conversions


def timing_limits(
    robot: RobotModel, joint_names: Sequence[str], velocity_scaling: float, acceleration_limit: float
) -> TimingLimits:
    """Velocity limits of ``joint_names`` from the URDF and one acceleration limit for all.

    Raises:
        MpvError: unknown joint, no joints, or a scaling outside (0, 1].
    """
    idx = [robot.joint_index(j) for j in joint_names]
    vel = np.asarray(robot.velocity_limits, dtype=float)[idx]
    return TimingLimits(vel, np.full(len(idx), float(acceleration_limit)), velocity_scaling=float(velocity_scaling))


def timed_reduced_path(
    result: RecoveryResult,
    robot: RobotModel,
    cspace: ConfigurationSpace,
    velocity_scaling: float,
    acceleration_limit: float,
) -> Trajectory:
    """Time-parameterise the recovery path over the movable joints.

    Continuous joints (not restricted) are unwrapped first, so they take the short way
    round, as the collision checker interpolated them.

    Raises:
        MpvError: no movable joint, or the path cannot be timed.
    """
    names = list(result.joint_names)
    limits = timing_limits(robot, names, velocity_scaling, acceleration_limit)
    mask = np.array([bool(cspace.continuous[cspace.index(j)]) and j not in cspace.limited for j in names], dtype=bool)
    path = unwrap_path(np.asarray(result.reduced_path, dtype=float), mask)
    return time_parameterize(path, limits)


def end_effector_trace(
    robot: RobotModel,
    cspace: ConfigurationSpace,
    path: np.ndarray,
    link: str | None = None,
    step: float = 0.1,
    max_per_segment: int = 20,
) -> np.ndarray:
    """Positions (m, 3) of ``link`` (default the end effector) along a full-configuration path.

    Each segment is densified to states at most ``step`` [rad] apart (at most
    ``max_per_segment`` per segment), interpolated as the checker does.
    """
    P = np.atleast_2d(np.asarray(path, dtype=float))
    if len(P) > 1:
        parts = []
        for a, b in zip(P[:-1], P[1:]):
            n = int(min(max_per_segment, max(1, math.ceil(float(cspace.distance(a, b)) / step))))
            parts.append(cspace.interpolate(a, b, np.arange(n) / n))
        parts.append(P[-1:])
        P = np.vstack(parts)
    return robot.link_positions(cspace.to_robot(P), link or robot.end_effector_link)


def to_json(data: Mapping[str, Any]) -> str:
    """Compact JSON of a response dict (non-finite numbers become null)."""
    return dumps(data)


def describe_changes(changes: Sequence[Change]) -> str:
    """A short human-readable list of changes."""
    out = []
    for ch in changes:
        d = getattr(ch, "obstacle", None)
        name = d.name if d is not None else getattr(ch, "name", getattr(ch, "joint", ""))
        out.append(f"{type(ch).__name__}({name})" if name else type(ch).__name__)
    return ", ".join(out) or "nothing"


def _check_endpoints(planner: MPVPlanner, configurations: Mapping[str, np.ndarray | None]) -> None:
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


# ----------------------------------------------------------------------------- executor


class _HandOffPool(ThreadPoolExecutor):
    """A thread pool whose :meth:`submit` returns once a pool thread has started the call.

    A callable submitted again while it is still queued or running is not queued a
    second time: the caller waits for the start of the first submission instead.

    Args:
        max_workers: pool threads.
        wait_s: longest :meth:`submit` waits for the start [s] (all threads busy: it
            returns, the call stays queued).
    """

    def __init__(self, max_workers: int, wait_s: float = _HANDOFF_WAIT_S) -> None:
        super().__init__(max_workers, thread_name_prefix="mpv_executor")
        self._wait_s = wait_s
        self._pending_lock = threading.Lock()
        self._pending: dict[Any, tuple[threading.Event, Future]] = {}

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        with self._pending_lock:
            entry = self._pending.get(fn)
            if entry is None:
                started = threading.Event()

                def run() -> Any:
                    started.set()
                    try:
                        return fn(*args, **kwargs)
                    finally:
                        with self._pending_lock:
                            self._pending.pop(fn, None)

                entry = self._pending[fn] = (started, super().submit(run))
        started, future = entry
        started.wait(self._wait_s)  # the GIL is free meanwhile: this is what lets the pool thread start
        return future


class HandOffExecutor(MultiThreadedExecutor):
    """rclpy's :class:`~rclpy.executors.MultiThreadedExecutor` without its busy loop.

    In rclpy up to at least 7.1.x (Jazzy) the executor hands a ready callback to its
    thread pool and goes straight back to looking for work; a callback that is queued
    in the pool but not started yet is found again, handed over again and the loop
    does not wait (ros2/rclpy#1452, fixed upstream by ros2/rclpy#1547). The spinning
    thread then loops holding the GIL, and the pool thread that should run the
    callback starts it only after 20-300 ms (measured here: ``mpv demo --ros``,
    publication to subscription callback, 2 CPUs). This executor's pool makes the
    spinning thread wait, GIL released, until a pool thread has started the
    callback (at most ``_HANDOFF_WAIT_S`` when every thread is busy), so a callback
    starts within about a millisecond, and it never queues a callback twice.

    Args:
        num_threads: pool threads (the node needs at least 3, see the module docstring).
        context: the rclpy context.
    """

    def __init__(self, num_threads: int = 4, *, context: Any = None) -> None:
        super().__init__(num_threads=num_threads, context=context)
        self._executor.shutdown(wait=False)  # the stock pool has started no thread yet
        self._executor = _HandOffPool(num_threads)


# ------------------------------------------------------------------------ display work


class _GiveWay(MpvError):
    """Display work stopped because input is waiting (caught in the node, never raised out of it)."""


class _YieldingChecker:
    """A collision checker that checks in small batches and gives way to input between them.

    The census re-runs the core's recovery with it so that new input interrupts the
    census within milliseconds (:class:`_GiveWay` is raised before a batch once
    ``stop()`` holds) instead of waiting for all of it (20-100 ms). Results and
    statistics are the wrapped checker's: validity is per configuration and per
    motion, so splitting a batch changes nothing, and an interrupted census leaves the
    roadmap marks consistent (the core writes a batch's marks after its check returns).

    Args:
        checker: the planner's checker (every other attribute is read from it).
        stop: asked before every batch.
        states: configurations per :meth:`are_valid` batch.
        motions: motions per :meth:`motions_valid` batch.
    """

    def __init__(self, checker: Any, stop: Callable[[], bool], states: int = 256, motions: int = 8) -> None:
        self._checker, self._stop = checker, stop
        self._states, self._motions = states, motions

    def __getattr__(self, name: str) -> Any:
        return getattr(self._checker, name)

    def _give_way(self) -> None:
        if self._stop():
            raise _GiveWay("input is waiting")

    def is_valid(self, q: np.ndarray) -> bool:
        self._give_way()
        return self._checker.is_valid(q)

    def are_valid(self, Q: np.ndarray) -> np.ndarray:
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        parts = []
        for i in range(0, max(len(Q), 1), self._states):
            self._give_way()
            parts.append(self._checker.are_valid(Q[i : i + self._states]))
        return np.concatenate(parts)

    def _by_motions(self, check: Callable[..., Any], A: np.ndarray, B: np.ndarray, **options: Any) -> list:
        A, B = np.atleast_2d(np.asarray(A, dtype=float)), np.atleast_2d(np.asarray(B, dtype=float))
        parts = []
        verified = options.pop("verified", None)
        for i in range(0, max(len(A), 1), self._motions):
            self._give_way()
            if verified is not None:  # a view: the checker's progress lands in the caller's array
                options["verified"] = verified[i : i + self._motions]
            parts.append(check(A[i : i + self._motions], B[i : i + self._motions], **options))
        return parts

    def motions_status(self, A: np.ndarray, B: np.ndarray, **options: Any) -> tuple[np.ndarray, np.ndarray]:
        parts = self._by_motions(self._checker.motions_status, A, B, **options)
        return np.concatenate([v for v, _ in parts]), np.concatenate([d for _, d in parts])

    def motions_valid(self, A: np.ndarray, B: np.ndarray, **options: Any) -> np.ndarray:
        return np.concatenate(self._by_motions(self._checker.motions_valid, A, B, **options))

    def midpoints_valid(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        return np.concatenate(self._by_motions(self._checker.midpoints_valid, A, B))

    def path_valid(self, path: np.ndarray) -> bool:
        path = np.atleast_2d(np.asarray(path, dtype=float))
        if len(path) == 1:
            return self.is_valid(path[0])
        return bool(np.all(self.motions_valid(path[:-1], path[1:])))


# --------------------------------------------------------------------------------- node


@dataclass
class _Edit:
    """One queued input for the change worker."""

    source: str
    changes: list
    error: str | None = None
    received: float = 0.0
    recover: bool = True
    generation: int = -1
    """Configuration generation the message was read in (-1: any)."""


@dataclass(frozen=True)
class _Display:
    """Display work the change worker owes after changes."""

    since: float
    """When the markers became owed (``perf_counter``); input puts them off until ``_DISPLAY_MAX_DELAY_S`` later."""
    census_of: tuple | None
    """``(planner, checker, active)`` of the publication whose census is owed, or None."""
    markers: bool = True
    """Whether ``~/markers`` is owed."""


def display_wait(since: float, now: float, quiet: float = _QUIET_S, max_delay: float = _DISPLAY_MAX_DELAY_S) -> float:
    """How long the change worker waits for more input before display work owed since ``since`` [s].

    Args:
        since: when the work was first owed [s, any monotonic clock].
        now: the current time on that clock [s].
        quiet: input-free time wanted before display work [s].
        max_delay: longest the work may be put off in all [s].

    Returns:
        ``quiet``, shortened so that the work is done by ``since + max_delay``; 0 when
        it is due now (then it is done even if input is waiting).
    """
    return max(0.0, min(quiet, since + max_delay - now))


@dataclass(eq=False)  # compared by identity (a state key); field equality would compare numpy arrays
class _Active:
    """The last published trajectory."""

    path: np.ndarray
    """Full-configuration path it follows."""
    joint_names: tuple[str, ...]
    points: int
    duration: float
    method: str
    path_rank: int


class MPVPlannerNode(Node):
    """ROS 2 node serving Minimal Path Violation planning (see the module docstring).

    Args:
        node_name: node name (default ``mpv_planner``).
        **kwargs: passed to :class:`rclpy.node.Node` (``context``, ``namespace``,
            ``parameter_overrides``, ``cli_args`` ...).

    Raises:
        MpvError: the initial parameters do not describe a usable robot, scenario or
            C-space (the message says which).
    """

    def __init__(self, node_name: str = mm.NODE_NAME, **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self._lock = threading.RLock()
        self._js_lock = threading.Lock()
        self._rank_lock = threading.Lock()
        self._cv = threading.Condition()
        self._queue: collections.deque[_Edit] = collections.deque()
        self._stopping = False
        self._joint_state: np.ndarray | None = None
        self._joint_state_error = ""
        self._journal: list | None = None
        self._generation = 0
        self._ranking = False
        self._active: _Active | None = None
        self._last_result: RecoveryResult | None = None
        self._last_census: RecoveryResult | None = None
        self._last_trigger = ""
        self._recovery_error = ""
        self._recoveries = 0
        self._rank_result: RankResult | None = None
        self._initial_path: np.ndarray | None = None
        self._cache_note = ""
        self._input = mm.status_entry("input", "OK", "no input yet", source="")
        self._trace_cache: tuple[Any, list[np.ndarray]] | None = None
        self._valid_memo: tuple[Any, bool] | None = None

        # load the compiled checker and search kernels now: a first call costs up to a
        # few hundred ms, which the first fault message must not pay
        kernels.warm_up()
        self._values = self._declare_parameters()
        for name, value in self._values.items():
            check_parameter(name, value)
        cfg = load_configuration(self._values)
        settings = effective_settings(cfg.settings, self._values)
        self._start_param = configuration_vector(self._values["start"], cfg.cspace, "start")
        self._goal_param = configuration_vector(self._values["goal"], cfg.cspace, "goal")
        self._cfg = cfg
        self._planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, settings)
        _check_endpoints(self._planner, {"start": self._start_param, "goal": self._goal_param})

        latched = mm.LATCHED_QOS
        self._traj_pub = self.create_publisher(JointTrajectory, mm.TRAJECTORY_TOPIC, latched)
        self._status_pub = self.create_publisher(DiagnosticArray, mm.STATUS_TOPIC, latched)
        self._markers_pub = self.create_publisher(MarkerArray, mm.MARKERS_TOPIC, latched)
        self._service_group = ReentrantCallbackGroup()
        self._input_group = MutuallyExclusiveCallbackGroup()
        self._state_group = MutuallyExclusiveCallbackGroup()
        self.create_subscription(
            MarkerArray, mm.OBSTACLES_TOPIC, self._on_obstacles, mm.INPUT_QOS, callback_group=self._input_group
        )
        self.create_subscription(
            DiagnosticArray,
            mm.JOINT_FAULTS_TOPIC,
            self._on_joint_faults,
            mm.INPUT_QOS,
            callback_group=self._input_group,
        )
        self.create_subscription(
            JointState,
            mm.JOINT_STATES_TOPIC,
            self._on_joint_state,
            mm.JOINT_STATES_QOS,
            callback_group=self._state_group,
        )
        self.create_service(Trigger, mm.RANK_SERVICE, self._on_rank, callback_group=self._service_group)
        self.create_service(Trigger, mm.QUERY_SERVICE, self._on_query, callback_group=self._service_group)

        with self._lock:
            self._try_load_cache()
            self._publish_status()
            self._publish_markers()
        self._worker = threading.Thread(target=self._worker_loop, name="mpv_change_worker", daemon=True)
        self._worker.start()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.get_logger().info(
            f"ready: robot {cfg.robot.name} ({cfg.cspace.dim} planning joints), "
            f"scenario {cfg.scenario_name or '(none)'}, world frame {cfg.world_frame}, "
            f"{len(cfg.world)} obstacles; {'ranked (from cache)' if self._planner.is_ranked else 'call ~/rank'}"
        )

    @property
    def robot(self) -> RobotModel:
        """The robot model in use."""
        return self._cfg.robot

    @property
    def world_frame(self) -> str:
        """The planning frame (URDF root link): obstacle markers must be given in it."""
        return self._cfg.world_frame

    # ------------------------------------------------------------------ parameters
    def _declare_parameters(self) -> dict[str, Any]:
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
                p = self.declare_parameter(spec.name, spec.type, desc)
                if p.type_ == Parameter.Type.NOT_SET:
                    self.set_parameters([Parameter(spec.name, spec.type, list(spec.default))])
                if spec.read_only:  # a new descriptor object: rclpy keeps (and compares with) the old one
                    ro = ParameterDescriptor(
                        description=spec.description,
                        additional_constraints=spec.constraints,
                        read_only=True,
                        type=spec.type.value,
                    )
                    self.set_descriptor(spec.name, ro)
            else:
                desc.read_only = spec.read_only
                self.declare_parameter(spec.name, spec.default, desc)
            values[spec.name] = self.get_parameter(spec.name).value
        return values

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        proposed = {p.name: p.value for p in params}
        try:
            with self._lock:
                self._commit_parameters(proposed)
        except Exception as e:  # MpvError: bad value; anything else: a bug, still reject cleanly
            reason = str(e) if isinstance(e, MpvError) else f"internal error: {type(e).__name__}: {e}"
            self.get_logger().warn(f"rejected parameter change {sorted(proposed)}: {reason}")
            with self._lock:
                self._set_input("parameters", False, reason)
                self._publish_status()
            return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True, reason="")

    def _commit_parameters(self, proposed: Mapping[str, Any]) -> None:
        """Validate ``proposed`` against the current state and apply it (caller holds _lock)."""
        for name, value in proposed.items():
            if name in _SPECS:
                check_parameter(name, value)
        values = {**self._values, **proposed}
        structural = any(n in proposed and proposed[n] != self._values.get(n) for n in _STRUCTURAL)
        cfg = load_configuration(values) if structural else self._cfg
        settings = effective_settings(cfg.settings, values)
        planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, settings) if structural else self._planner
        start = configuration_vector(values["start"], cfg.cspace, "start")
        goal = configuration_vector(values["goal"], cfg.cspace, "goal")
        _check_endpoints(planner, {n: q for n, q in (("start", start), ("goal", goal)) if structural or n in proposed})
        # --- commit
        old_limit = self._values.get("query.time_limit")
        self._values = values
        self._start_param, self._goal_param = start, goal
        if structural:
            self._install_config(cfg, planner)
            self._set_input("parameters", True, f"reconfigured: scenario {cfg.scenario_name or '(none)'}")
        else:
            self._apply_live_settings(settings)
            self._set_input("parameters", True, f"set {', '.join(sorted(proposed))}")
            if "query.time_limit" in proposed and proposed["query.time_limit"] != old_limit:
                self._enqueue(_Edit("parameter query.time_limit", [], received=time.perf_counter()))
            if "goal" in proposed and self._planner.is_ranked:
                self.get_logger().info("goal changed: the ranking was built for the old goal; call ~/rank to re-rank")
        self._publish_status()

    def _apply_live_settings(self, settings: PlannerSettings) -> None:
        """Fallback and query time limit act on the live planner; the rest waits for ~/rank."""
        p = self._planner
        p.settings = p.settings.replace(
            fallback_planner=settings.fallback_planner,
            fallback_time_limit=settings.fallback_time_limit,
            query_time_limit=settings.query_time_limit,
        )
        p.time_limit = settings.query_time_limit or None

    def _install_config(self, cfg: NodeConfig, planner: MPVPlanner) -> None:
        """Switch to a new robot/scenario (caller holds _lock): the ranking and trajectory are dropped."""
        self._cfg, self._planner = cfg, planner
        self._generation += 1
        self._active = None
        self._last_result = self._last_census = None
        self._recovery_error = ""
        self._rank_result, self._initial_path = None, None
        self._trace_cache = None
        with self._js_lock:
            self._joint_state = None
        self._try_load_cache()
        self._publish_markers()
        self.get_logger().info(
            f"configured: robot {cfg.robot.name}, scenario {cfg.scenario_name or '(none)'}, {len(cfg.world)} obstacles"
        )

    def _settings(self) -> PlannerSettings:
        return effective_settings(self._cfg.settings, self._values)

    # ------------------------------------------------------------------ start / goal
    def _current_joint_state(self) -> np.ndarray | None:
        with self._js_lock:
            return None if self._joint_state is None else self._joint_state.copy()

    def _start(self) -> tuple[np.ndarray, str]:
        q, src = choose_start(self._start_param, self._current_joint_state(), self._cfg.start)
        return q, ("scenario" if src == "default" and self._cfg.scenario is not None else src)

    def _goal(self) -> np.ndarray | None:
        return self._goal_param if self._goal_param is not None else self._cfg.goal

    # ------------------------------------------------------------------ cache
    def _cache_path(self) -> str:
        return str(self._values.get("roadmap.cache", "") or "")

    def _try_load_cache(self) -> None:
        """Load the saved ranking when its key matches the current problem (caller holds _lock)."""
        path = self._cache_path()
        if not path:
            self._cache_note = ""
            return
        if not Path(path).exists():
            self._cache_note = f"no cache file {path} yet"
            self.get_logger().info(f"roadmap cache {path} does not exist yet; call ~/rank")
            return
        goal = self._goal()
        if goal is None:
            self._cache_note = f"cache {path} not loaded: no goal"
            return
        start, _ = self._start()
        p = self._planner
        try:
            rr = p.load(path, p.cspace.constrain(start), p.cspace.constrain(goal))
        except MpvError as e:
            self._cache_note = f"ignored {path}: {e}"
            self.get_logger().warn(f"roadmap cache ignored: {e}; call ~/rank to re-rank")
            return
        self._rank_result = rr
        self._initial_path = p.initial_path().copy()
        self._trace_cache = None
        self._cache_note = f"loaded {path}"
        self.get_logger().info(
            f"roadmap cache loaded from {path}: {rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths"
        )

    # ------------------------------------------------------------------ inputs
    def _on_joint_state(self, msg: JointState) -> None:
        try:
            q = mm.read_joint_state(msg, self._cfg.cspace.joint_names)
        except MpvError as e:
            self._joint_state_error = str(e)
            self.get_logger().warn(f"ignoring /joint_states: {e}", throttle_duration_sec=5.0)
            return
        self._joint_state_error = ""
        with self._js_lock:
            self._joint_state = q

    def _on_obstacles(self, msg: MarkerArray) -> None:
        t = time.perf_counter()
        try:
            changes = mm.read_obstacle_markers(msg, self._cfg.world_frame)
        except MpvError as e:
            self._enqueue(_Edit("obstacles", [], error=str(e), received=t))
            return
        self._enqueue(_Edit("obstacles", list(changes), received=t, recover=bool(changes)))

    def _on_joint_faults(self, msg: DiagnosticArray) -> None:
        t = time.perf_counter()
        try:
            changes = mm.read_joint_faults(msg, self._cfg.cspace.joint_names)
        except MpvError as e:
            self._enqueue(_Edit("joint_faults", [], error=str(e), received=t))
            return
        self._enqueue(_Edit("joint_faults", list(changes), received=t, recover=bool(changes)))

    def _enqueue(self, edit: _Edit) -> None:
        if edit.generation < 0:
            edit.generation = self._generation
        with self._cv:
            self._queue.append(edit)
            self._cv.notify()

    def _set_input(self, source: str, ok: bool, detail: str) -> None:
        self._input = mm.status_entry(
            "input",
            "OK" if ok else "ERROR",
            f"{source}: {'accepted' if ok else 'rejected'}: {detail}",
            source=source,
            accepted=ok,
            detail=detail,
        )

    # ------------------------------------------------------------------ change worker
    def _worker_loop(self) -> None:
        """Drain the queue; do the display work owed after changes once input is quiet.

        A batch publishes its trajectory and then its status at once (:meth:`_process`).
        The census of valid ranked paths and the markers are display work: they wait
        until no input arrived for ``_QUIET_S`` (a burst goes straight to the next
        recovery) but at most ``_DISPLAY_MAX_DELAY_S`` (so a steady stream of changes
        still updates them), and they give way to input that arrives while they run.
        """
        owed: _Display | None = None
        while True:
            with self._cv:
                if owed is None:
                    while not self._queue and not self._stopping:
                        self._cv.wait()
                elif not self._queue and not self._stopping:
                    self._cv.wait(display_wait(owed.since, time.perf_counter()))
                if self._stopping:
                    return
                batch = list(self._queue)
                self._queue.clear()
            try:
                if batch:
                    owed = self._process(batch, owed)
                    if owed is not None and display_wait(owed.since, time.perf_counter()) == 0.0:
                        owed = self._finish(owed, overdue=True)
                elif owed is not None:
                    owed = self._finish(owed)
            except Exception as e:  # keep the worker alive whatever happens
                owed = None
                self.get_logger().error(f"change worker: unexpected {type(e).__name__}: {e}\n{traceback.format_exc()}")

    def _input_waiting(self) -> bool:
        with self._cv:
            return bool(self._queue) or self._stopping

    def _lock_reference(self) -> np.ndarray | None:
        """The configuration a lock without a position holds: joint state, else ranking/query start."""
        js = self._current_joint_state()
        if js is not None:
            return js
        if self._planner.start is not None:
            return self._planner.start
        return self._start()[0]

    def _process(self, batch: list[_Edit], owed: _Display | None) -> _Display | None:
        """Apply a batch in order, then recover once, publish the trajectory, then the status.

        Returns:
            The display work owed afterwards: ``owed`` (still due since when it was
            first owed) extended by this batch, or ``owed`` itself when the batch
            changed nothing.
        """
        with self._lock:
            p = self._planner
            recover, changed, sources = False, False, []
            for ed in batch:
                if ed.error is None and ed.generation != self._generation:
                    ed.error = "the robot or scenario was reconfigured after the message arrived; dropped"
                if ed.error is not None:
                    self.get_logger().warn(f"rejected {ed.source} message: {ed.error}")
                    self._set_input(ed.source, False, ed.error)
                    continue
                if ed.changes:
                    current = self._lock_reference()
                    try:
                        resolved = [
                            LockJoint(c.joint, float(np.asarray(current)[p.cspace.index(c.joint)]))
                            if isinstance(c, LockJoint) and c.value is None and current is not None
                            else c
                            for c in ed.changes
                        ]
                        p.apply(resolved, current=current)
                    except MpvError as e:
                        self.get_logger().warn(f"rejected {ed.source} message: {e}")
                        self._set_input(ed.source, False, str(e))
                        continue
                    if self._journal is not None:
                        self._journal.extend(resolved)
                    self._set_input(ed.source, True, describe_changes(resolved))
                    self.get_logger().info(f"applied {ed.source}: {describe_changes(resolved)}")
                    changed = True
                recover = recover or ed.recover
                sources.append(ed.source)
            census_of = None
            recovered = recover and self._active is not None and p.is_ranked
            if recovered:
                trigger = ", ".join(dict.fromkeys(sources))
                received = min(ed.received for ed in batch)
                _, published = self._recover_and_publish(trigger, census=False, received=received)
                if published:
                    census_of = (p, p.checker, self._active)
            self._publish_status()  # right after the trajectory: it reports this recovery
            if not (changed or recovered):
                return owed
            since = owed.since if owed is not None and owed.markers else time.perf_counter()
            return _Display(since, census_of)

    def _finish(self, owed: _Display, overdue: bool = False) -> _Display | None:
        """The census of the last publication and its status, then the markers, unless input is waiting.

        Both give way to input that arrives while they run (they stop and stay owed).
        When ``overdue`` the markers are published even so: a steady stream of changes
        holds one recovery up by the marker work once every ``_DISPLAY_MAX_DELAY_S``.

        Returns:
            None when everything is done, else the display work still owed.
        """
        waiting = self._input_waiting
        if owed.census_of is not None and not waiting():
            with self._lock:
                if self._census(owed.census_of, waiting):
                    owed = replace(owed, census_of=None)
        if owed.markers and (overdue or not waiting()):
            with self._lock:
                if self._publish_markers(stop=None if overdue else waiting):
                    owed = replace(owed, markers=False, since=time.perf_counter())
        return None if owed.census_of is None and not owed.markers else owed

    def _census(self, census_of: tuple, stop: Callable[[], bool]) -> bool:
        """Count the valid ranked paths for the status of the publication ``census_of`` (caller holds _lock).

        The recovery is re-run (the roadmap marks make that quick) with the census,
        through a :class:`_YieldingChecker` so that ``stop`` can interrupt it, and
        without the fallback planner: a fallback path is not counted (re-planning for
        display only could take seconds), its status keeps ``valid_paths`` -1.

        Returns:
            False when ``stop`` interrupted it, else True (counted, moot, or failed).
        """
        p = self._planner
        if census_of != (p, p.checker, self._active) or self._active.method == "fallback":
            return True  # the state changed since (its own census is owed), or not countable
        try:
            start, _ = self._start()
            self._last_census = p.census(start, self._goal(), _YieldingChecker(p.checker, stop))
        except _GiveWay:
            return False
        except MpvError:
            self._last_census = None
        self._publish_status()
        return True

    # ------------------------------------------------------------------ recovery
    def _recover_and_publish(
        self, trigger: str, census: bool, received: float | None = None
    ) -> tuple[RecoveryResult | None, bool]:
        """Recover in the current C-space; publish when the path is valid (caller holds _lock).

        ``received`` is when the input that triggered it arrived (``perf_counter``), for the log.

        Returns:
            ``(result, published)``: the recovery result (None when recovery raised, e.g.
            an invalid start or goal) and whether a trajectory was published; on failure
            the reason is in ``_recovery_error``.
        """
        p = self._planner
        self._recoveries += 1
        self._last_trigger = trigger
        self._last_census = None
        goal = self._goal()
        if goal is None:
            return self._recovery_failed(None, "no goal: set the goal parameter or a scenario")
        start, src = self._start()
        try:
            result = p.recover(start, goal, census=census)
        except MpvError as e:
            return self._recovery_failed(None, f"{e} (start from {src})")
        self._last_result = result
        if not result.success:
            return self._recovery_failed(result, result.reason)
        # no second check here: recover() returns a path only after validating every
        # motion of it in this C-space (and, for ranked and repaired paths, the
        # midpoints too), under the same lock; a failed check is method "failed" above
        v = self._values
        try:
            traj = timed_reduced_path(
                result, self._cfg.robot, p.cspace, v["trajectory.velocity_scaling"], v["trajectory.acceleration_limit"]
            )
            msg = mm.create_joint_trajectory(
                result.joint_names,
                traj.positions,
                traj.times,
                traj.velocities,
                frame_id=self._cfg.world_frame,
                stamp=self.get_clock().now().to_msg(),
            )
        except MpvError as e:
            return self._recovery_failed(result, f"cannot time the path: {e}")
        self._traj_pub.publish(msg)
        self._recovery_error = ""
        self._active = _Active(
            np.asarray(result.path, dtype=float).copy(),
            tuple(result.joint_names),
            len(traj.times),
            float(traj.duration),
            result.method,
            int(result.path_rank),
        )
        self._valid_memo = (
            (id(self._active), id(p.checker)),
            True,
        )  # recover() checked it: the status needs no recheck
        since = "" if received is None else f", {1e3 * (time.perf_counter() - received):.1f} ms after the input arrived"
        self.get_logger().info(
            f"published trajectory ({trigger}): {result.method}, {result.nodes} nodes, cost {result.cost:.3f}, "
            f"{len(traj.times)} points, {traj.duration:.2f} s; recovery {1e3 * result.time_s:.1f} ms{since}"
        )
        return result, True

    def _recovery_failed(self, result: RecoveryResult | None, reason: str) -> tuple[RecoveryResult | None, bool]:
        self._recovery_error = reason
        self._last_result = result
        still = self._active_valid()
        self.get_logger().error(
            f"recovery failed ({self._last_trigger}): {reason}; last trajectory kept"
            + (
                ""
                if self._active is None
                else " (it is still valid)"
                if still
                else " (it is INVALID in the changed C-space: do not execute it)"
            )
        )
        return result, False

    def _active_valid(self) -> bool | None:
        """Whether the last published trajectory is valid in the current C-space (memoised)."""
        if self._active is None:
            return None
        key = (id(self._active), id(self._planner.checker))
        if self._valid_memo is not None and self._valid_memo[0] == key:
            return self._valid_memo[1]
        try:
            valid = bool(self._planner.checker.path_valid(self._active.path))
        except MpvError:
            valid = False
        self._valid_memo = (key, valid)
        return valid

    # ------------------------------------------------------------------ services
    def _on_query(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        with self._lock:
            p = self._planner
            if not p.is_ranked:
                reason = "no ranking yet: call ~/rank first" + (" (ranking in progress)" if self._ranking else "")
                return self._service_failed(response, "~/query", reason)
            result, published = self._recover_and_publish("~/query", census=True)
            if not published:
                data: dict[str, Any] = {"success": False, "reason": self._recovery_error}
                if result is not None:
                    data = {"success": False, **self._recovery_json(result), "reason": self._recovery_error}
                self._set_input("~/query", False, self._recovery_error)
                self._publish_status()
                response.success = False
                response.message = to_json(data)
                return response
            self._set_input("~/query", True, f"{result.method} path published")
            data = {
                "success": True,
                **self._recovery_json(result),
                "path_rank": int(result.path_rank),
                "start_source": self._start()[1],
                "trajectory": {
                    "joint_names": list(self._active.joint_names),
                    "points": self._active.points,
                    "duration_s": self._active.duration,
                },
            }
            self._publish_status()
            self._publish_markers()
        response.success = True
        response.message = to_json(data)
        return response

    def _recovery_json(self, result: RecoveryResult) -> dict[str, Any]:
        cfg = self._cfg
        initial = self._initial_path if self._initial_path is not None else np.zeros((0, cfg.cspace.dim))
        return result.to_dict(
            self._planner,
            scenario=cfg.scenario_name,
            robot=cfg.robot.name,
            urdf=cfg.urdf,
            initial_path=initial,
            rank_time_s=self._rank_result.time_s if self._rank_result else 0.0,
        )

    def _service_failed(self, response: Trigger.Response, source: str, reason: str) -> Trigger.Response:
        self.get_logger().error(f"{source} failed: {reason}")
        with self._lock:
            self._set_input(source, False, reason)
            self._publish_status()
        response.success = False
        response.message = to_json({"success": False, "reason": reason})
        return response

    def _on_rank(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        if not self._rank_lock.acquire(blocking=False):
            self.get_logger().warn("~/rank refused: ranking already in progress")
            response.success = False
            response.message = to_json({"success": False, "reason": "ranking already in progress"})
            return response
        try:
            return self._rank(response)
        finally:
            with self._lock:
                self._journal = None
                if self._ranking:
                    self._ranking = False
                    self._publish_status()
            self._rank_lock.release()

    def _rank(self, response: Trigger.Response) -> Trigger.Response:
        with self._lock:
            cfg, generation = self._cfg, self._generation
            old = self._planner
            world, cspace = old.world.copy(), old.cspace.copy()
            settings = self._settings()
            start, src = self._start()
            goal = self._goal()
            if goal is None:
                return self._service_failed(response, "~/rank", "no goal: set the goal parameter or a scenario")
            start, goal = cspace.constrain(start), cspace.constrain(goal)
            self._journal = []
            self._ranking = True
            self._publish_status()
        self.get_logger().info(
            f"ranking: {settings.samples} samples, K={settings.k}, n={settings.max_paths} (start from {src}) ..."
        )
        try:  # the slow part, without the lock: the old ranking keeps serving
            planner = MPVPlanner(cfg.robot, world, cspace, settings)
            rr = planner.rank(start, goal)
        except MpvError as e:
            self._ranking = False
            return self._service_failed(response, "~/rank", str(e))
        with self._lock:
            self._ranking = False
            if generation != self._generation:
                return self._service_failed(
                    response, "~/rank", "the robot or scenario changed while ranking; ranking discarded"
                )
            try:
                if self._journal:
                    planner.apply(list(self._journal))
            except MpvError as e:  # cannot happen: the same changes were accepted by the old planner
                return self._service_failed(response, "~/rank", f"cannot replay changes onto the new ranking: {e}")
            planner.time_limit = old.time_limit
            planner.settings = planner.settings.replace(
                fallback_planner=old.settings.fallback_planner, fallback_time_limit=old.settings.fallback_time_limit
            )
            self._planner = planner  # atomic switch to the new ranking
            self._rank_result = rr
            self._initial_path = planner.initial_path().copy()
            self._trace_cache = None
            cache = self._cache_path()
            saved = None
            if cache:
                try:
                    planner.save(cache)
                    saved = cache
                    self._cache_note = f"saved {cache}"
                except (MpvError, OSError) as e:
                    self._cache_note = f"cannot save {cache}: {e}"
                    self.get_logger().error(f"cannot save the roadmap cache {cache}: {e}")
            self._set_input("~/rank", True, f"{rr.ranked_paths} ranked paths")
            self._valid_memo = None
            self._publish_status()
            self._publish_markers()
        self.get_logger().info(
            f"ranked: {rr.roadmap_nodes} roadmap nodes, {rr.ranked_paths} ranked paths in {rr.time_s:.2f} s"
            + (f"; saved to {saved}" if saved else "")
        )
        response.success = True
        response.message = to_json({"success": True, **rr.as_dict(), "start_source": src, "cache": saved})
        return response

    # ------------------------------------------------------------------ outputs
    def _status_entries(self) -> list[mm.StatusEntry]:
        p, cfg = self._planner, self._cfg
        rr = self._rank_result
        if p.is_ranked and rr is not None:
            roadmap = mm.status_entry(
                "roadmap",
                "OK",
                f"{rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths"
                + (" (from cache)" if rr.from_cache else "")
                + ("; re-ranking" if self._ranking else ""),
                roadmap_nodes=rr.roadmap_nodes,
                roadmap_edges=rr.roadmap_edges,
                ranked_paths=rr.ranked_paths,
                diverse_paths=rr.diverse_paths,
                critical_points=rr.critical_points,
                rank_time_s=rr.time_s,
                from_cache=rr.from_cache,
                ranking=self._ranking,
                cache=self._cache_note,
            )
        else:
            roadmap = mm.status_entry(
                "roadmap",
                "WARN",
                "ranking in progress" if self._ranking else "no ranking yet: call ~/rank",
                roadmap_nodes=0,
                ranked_paths=0,
                ranking=self._ranking,
                cache=self._cache_note,
            )
        cs = p.cspace
        world = mm.status_entry(
            "world",
            "OK",
            f"{len(p.world)} obstacles, {len(cs.locked)} locked, {len(cs.limited)} limited joints",
            scenario=cfg.scenario_name,
            robot=cfg.robot.name,
            world_frame=cfg.world_frame,
            obstacle_count=len(p.world),
            obstacles=list(p.world.names),
            locked=dict(cs.locked),
            limited={j: list(v) for j, v in cs.limited.items()},
            joint_names=list(cs.free_joints),
            query_time_limit=p.time_limit,
            joint_states=self._joint_state_error or ("none" if self._current_joint_state() is None else "ok"),
        )
        r = self._last_result
        c = self._last_census
        if r is None and not self._recovery_error:
            recovery = mm.status_entry("recovery", "OK", "no recovery yet", recoveries=self._recoveries)
        else:
            level = "ERROR" if self._recovery_error else ("OK" if r.method == "ranked" else "WARN")
            src = c if c is not None else r
            vals: dict[str, Any] = dict(recoveries=self._recoveries, trigger=self._last_trigger)
            if r is not None:
                vals.update(
                    method="failed" if self._recovery_error else r.method,
                    reason=self._recovery_error or r.reason,
                    time_s=r.time_s,
                    cost=r.cost if math.isfinite(r.cost) else None,
                    nodes=r.nodes,
                    reconfigurations=r.reconfigurations,
                    path_rank=r.path_rank,
                    ranked_paths=r.ranked_paths,
                    valid_paths=src.valid_paths,
                    feasible=src.feasible,
                    mpv_bound=src.mpv_bound,
                    checks=r.checks,
                )
            else:
                vals.update(method="failed", reason=self._recovery_error)
            recovery = mm.status_entry(
                "recovery",
                level,
                f"failed: {self._recovery_error}"
                if self._recovery_error
                else f"{r.method}: {r.nodes} nodes, cost {r.cost:.3f}, {1e3 * r.time_s:.1f} ms",
                **vals,
            )
        a = self._active
        if a is None:
            traj = mm.status_entry("trajectory", "OK", "no trajectory published yet", active=False)
        else:
            valid = self._active_valid()
            traj = mm.status_entry(
                "trajectory",
                "OK" if valid else "ERROR",
                "active trajectory valid in the current C-space"
                if valid
                else "the last published trajectory is INVALID in the current C-space and no valid replacement "
                "was found: do not execute it",
                active=True,
                valid=bool(valid),
                points=a.points,
                duration_s=a.duration,
                method=a.method,
                joint_names=list(a.joint_names),
            )
        return [roadmap, world, recovery, traj, self._input]

    def _publish_status(self) -> None:
        try:
            self._status_pub.publish(mm.create_status(self._status_entries(), stamp=self.get_clock().now().to_msg()))
        except MpvError as e:
            self.get_logger().error(f"cannot publish status: {e}")

    def _trace(self, path: np.ndarray) -> np.ndarray:
        """The display trace of a full-configuration path in the current C-space."""
        return mm.simplify_trace(end_effector_trace(self._cfg.robot, self._planner.cspace, path), _TRACE_TOLERANCE_M)

    def _ranked_traces(self, stop: Callable[[], bool] | None = None) -> list[np.ndarray] | None:
        """Traces of the ranked paths projected into the current C-space (memoised per ranking and locks).

        They are computed one path at a time and ``stop`` is asked between paths, so
        that new input need not wait for all of them; the traces done so far are kept
        for the next call.

        Returns:
            The traces in rank order, or None when ``stop`` said so.
        """
        p = self._planner
        key = (id(p.ranked_set), tuple(sorted(p.cspace.locked.items())))
        if self._trace_cache is None or self._trace_cache[0] != key:
            self._trace_cache = (key, [])
        done = self._trace_cache[1]
        cs = p.cspace
        for path in p.ranked_configurations()[len(done) :]:
            if stop is not None and stop():
                return None
            done.append(self._trace(cs.constrain(path)))
        return list(done)

    def _publish_markers(self, stop: Callable[[], bool] | None = None) -> bool:
        """Ranked-path traces (projected into the current C-space) and the active path.

        The active path is drawn as its rank (its trace replaces the ranked one) when it
        is a ranked path, else appended as one more trace (id = number of ranked paths).

        Args:
            stop: asked while the traces are computed and before the message is built;
                when it returns True nothing is published (see :meth:`_ranked_traces`).

        Returns:
            False when ``stop`` interrupted it, else True (published, or the error logged).
        """
        frame = self._cfg.world_frame
        try:
            if not self._planner.is_ranked:
                self._markers_pub.publish(mm.create_path_markers([], frame, stamp=self.get_clock().now().to_msg()))
                return True
            traces = self._ranked_traces(stop)
            if traces is None or (stop is not None and stop()):
                return False
            active = None
            a = self._active
            if a is not None:
                trace = self._trace(a.path)
                if a.method == "ranked" and 0 <= a.path_rank < len(traces):
                    traces[a.path_rank] = trace
                    active = a.path_rank
                else:
                    traces.append(trace)
                    active = len(traces) - 1
            stamp = self.get_clock().now().to_msg()
            self._markers_pub.publish(mm.create_path_markers(traces, frame, active=active, stamp=stamp))
        except MpvError as e:
            self.get_logger().error(f"cannot publish markers: {e}")
        return True

    # ------------------------------------------------------------------ lifecycle
    def destroy_node(self) -> None:
        """Stop the change worker, then destroy the node."""
        with self._cv:
            self._stopping = True
            self._cv.notify_all()
        worker = getattr(self, "_worker", None)
        if worker is not None and worker.is_alive() and worker is not threading.current_thread():
            worker.join(timeout=10.0)
        super().destroy_node()


def main(args: Sequence[str] | None = None) -> int:
    """Entry point of ``mpv_planner_node`` (``--ros-args -p name:=value ...``)."""
    limit_blas_threads()
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = MPVPlannerNode()
        executor = HandOffExecutor(num_threads=4)
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (MpvError, rclpy.exceptions.ParameterException) as e:
        print(f"mpv_planner_node: error: {e}", file=sys.stderr)
        code = 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    sys.exit(main())
