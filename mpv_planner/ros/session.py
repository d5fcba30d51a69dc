"""The planning state the node serves: configuration, planner, inputs, recovery and outputs.

A :class:`PlannerSession` holds everything the ``mpv_planner`` node knows (robot,
scenario, parameters, the :class:`~mpv_planner.planning.planner.MPVPlanner`, the last
published trajectory, what the last recovery said) and does the work behind every
callback, under one re-entrant lock (:attr:`PlannerSession.lock`). It publishes through
an :class:`Outputs` bundle of callables, so it holds no rclpy publisher, subscription
or timer; the node (:mod:`mpv_planner.ros.node`) wires those.

Safety: a trajectory is published only when ``planner.checker.path_valid`` holds for its
path in the current C-space (``recover()`` checks every motion, and the midpoints of a
ranked or repaired path, before it returns a path). When recovery fails the last
trajectory is left as it is and ``~/status`` reports an ERROR.

The module is a little over 500 lines: it is the one object that holds the node's
planning state under its lock; the work that runs on other threads is in
:mod:`.worker`, :mod:`.services` and :mod:`.census`.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_planner.errors import MpvError
from mpv_planner.model.changes import Change, LockJoint, apply_changes
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.ros import display
from mpv_planner.ros.params import (
    STRUCTURAL,
    NodeConfig,
    check_endpoints,
    check_parameter,
    choose_start,
    configuration_vector,
    effective_settings,
    load_configuration,
)
from mpv_planner.ros.worker import Edit, describe_changes, timed_reduced_path


class Logger(Protocol):
    """What the session logs through (an rclpy logger fits)."""

    def info(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102
    def warn(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102
    def error(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102


@dataclass(frozen=True)
class Outputs:
    """Where the session sends what it produces (the node binds these to its publishers)."""

    trajectory: Callable[[JointTrajectory], None]
    """Publishes ``~/trajectory``."""
    status: Callable[[DiagnosticArray], None]
    """Publishes ``~/status``."""
    markers: Callable[[MarkerArray], None]
    """Publishes ``~/markers``."""
    stamp: Callable[[], Time]
    """The node clock's current time as a message stamp."""
    logger: Logger
    """Log sink."""


@dataclass(eq=False)  # compared by identity (a state key); field equality would compare numpy arrays
class Active:
    """The last published trajectory."""

    path: np.ndarray
    """Full-configuration path it follows."""
    joint_names: tuple[str, ...]
    """Joints of the trajectory message (the movable ones)."""
    points: int
    """Points of the trajectory message."""
    duration: float
    """Duration of the trajectory [s]."""
    method: str
    """How the path was found (``ranked``, ``repaired``, ``fallback``)."""
    path_rank: int
    """Rank of the path in the ranking, -1 when not a ranked path."""
    stamp_ns: int = 0
    """``header.stamp`` of the trajectory message [ns]: which status entry describes which message."""
    applied: dict[str, int] | None = None
    """Input messages accepted per topic when it was planned: the world it is valid in."""


class PlannerSession:
    """Configuration, planner and published state of one node.

    Args:
        values: every parameter value (after declaration).
        outputs: where trajectories, status and markers go.

    Raises:
        MpvError: the parameters do not describe a usable robot, scenario or C-space.
    """

    def __init__(self, values: Mapping[str, Any], outputs: Outputs) -> None:
        self.lock = threading.RLock()
        """Serialises everything that touches the planner."""
        self._wanted = 0
        self._wanted_lock = threading.Lock()
        self._js_lock = threading.Lock()
        self.out = outputs
        self.log = outputs.logger
        self.values = dict(values)
        for name, value in self.values.items():
            check_parameter(name, value)
        cfg = load_configuration(self.values)
        self.start_param = configuration_vector(self.values["start"], cfg.cspace, "start")
        self.goal_param = configuration_vector(self.values["goal"], cfg.cspace, "goal")
        self.cfg = cfg
        self.planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, effective_settings(cfg.settings, self.values))
        check_endpoints(self.planner, {"start": self.start_param, "goal": self.goal_param})
        self.generation = 0
        """Increases when the robot or scenario is reconfigured (queued input of an older one is dropped)."""
        self.state = 0
        """Increases on every accepted change and every publication (keys of memoised display work)."""
        self.joint_state: np.ndarray | None = None
        self.joint_state_entry = mm.status_entry("joint_states", "OK", "no joint state received yet", joints=[])
        self.journal: list | None = None
        self.ranking = False
        self.serving = False
        """Whether changes re-plan at once: after a successful query, or a ranking loaded at start-up."""
        self.active: Active | None = None
        self.last_result: RecoveryResult | None = None
        self.last_census: RecoveryResult | None = None
        self.last_trigger = ""
        self.recovery_error = ""
        self.recoveries = 0
        self.rank_result: RankResult | None = None
        self.initial_path: np.ndarray | None = None
        self.cache_note = ""
        self.dropped = 0
        """Input messages dropped because the change worker's queue was full (``worker.MAX_QUEUED``)."""
        self.applied: dict[str, int] = {"obstacles": 0, "joint_faults": 0}
        """Input messages accepted since start, per topic (``obstacles``, ``joint_faults``)."""
        self.last_apply_s = 0.0
        """Receipt of the oldest message of the last applied batch to the batch applied [s]."""
        self.last_batch = 0
        """Messages in the last applied batch."""
        self.last_apply_parts: dict[str, float] = {}
        """``last_apply_s`` in parts: message conversion, wait for the worker, apply [s]."""
        self.input_entry = mm.status_entry("input", "OK", "no input yet", source="")
        self.paths = display.PathMarkers()
        self.markers_owed = False
        """Whether ``~/markers`` must be redrawn (after a query) by the change worker."""
        self._valid_memo: tuple[Any, bool] | None = None

    @contextlib.contextmanager
    def service_lock(self) -> Iterator[None]:
        """:attr:`lock` for a service call: display work in progress gives way to it (see :meth:`lock_wanted`)."""
        with self._wanted_lock:
            self._wanted += 1
        try:
            self.lock.acquire()
        finally:
            with self._wanted_lock:
                self._wanted -= 1
        try:
            yield
        finally:
            self.lock.release()

    def lock_wanted(self) -> bool:
        """Whether a service call waits for :attr:`lock` (the census and the markers then stop and stay owed)."""
        return self._wanted > 0

    # ------------------------------------------------------------------ start / goal
    def current_joint_state(self) -> np.ndarray | None:
        """The latest accepted joint state (full configuration), or None."""
        with self._js_lock:
            return None if self.joint_state is None else self.joint_state.copy()

    def start(self) -> tuple[np.ndarray, str]:
        """The query start and where it came from (``parameter``, ``joint_states``, ``scenario``, ``default``)."""
        q, src = choose_start(self.start_param, self.current_joint_state(), self.cfg.start)
        return q, ("scenario" if src == "default" and self.cfg.scenario is not None else src)

    def goal(self) -> np.ndarray | None:
        """The query goal: the parameter, else the scenario's, else None."""
        return self.goal_param if self.goal_param is not None else self.cfg.goal

    def settings(self) -> PlannerSettings:
        """The planner settings the parameters ask for (a ranking uses all of them)."""
        return effective_settings(self.cfg.settings, self.values)

    def lock_reference(self) -> np.ndarray | None:
        """The configuration a lock without a position holds: joint state, else ranking/query start."""
        js = self.current_joint_state()
        if js is not None:
            return js
        if self.planner.start is not None:
            return self.planner.start
        return self.start()[0]

    # ------------------------------------------------------------------ joint states
    def joint_state_received(self, q: np.ndarray | None, error: str = "") -> bool:
        """Record a joint state (``q``) or its rejection (``error``).

        A state outside the current joint limits is kept (it is where the robot is) and
        reported as a WARN naming the joints; a rejected message as an ERROR.

        Returns:
            Whether the joint-state status entry changed (then ``~/status`` is owed).
        """
        if q is None:
            entry = mm.status_entry("joint_states", "ERROR", f"rejected: {error}", joints=[], reason=error)
        else:
            with self._js_lock:
                self.joint_state = q
            out = self.planner.cspace.out_of_bounds_joints(q)
            if out:
                entry = mm.status_entry(
                    "joint_states",
                    "WARN",
                    f"joints {', '.join(out)} outside their current limits: no valid plan starts here",
                    joints=out,
                )
            else:
                entry = mm.status_entry("joint_states", "OK", "ok", joints=[])
        changed = entry != self.joint_state_entry
        self.joint_state_entry = entry
        return changed

    # ------------------------------------------------------------------ parameters
    def commit_parameters(self, proposed: Mapping[str, Any]) -> list[Edit]:
        """Validate ``proposed`` against the current state and apply it (caller holds :attr:`lock`).

        Returns:
            Input the change worker must handle (a re-plan after a new query time limit).

        Raises:
            MpvError: a bad value or combination; nothing is changed.
        """
        for name, value in proposed.items():
            check_parameter(name, value)
        values = {**self.values, **proposed}
        structural = any(n in proposed and proposed[n] != self.values.get(n) for n in STRUCTURAL)
        cfg = load_configuration(values) if structural else self.cfg
        settings = effective_settings(cfg.settings, values)
        planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, settings) if structural else self.planner
        start = configuration_vector(values["start"], cfg.cspace, "start")
        goal = configuration_vector(values["goal"], cfg.cspace, "goal")
        check_endpoints(planner, {n: q for n, q in (("start", start), ("goal", goal)) if structural or n in proposed})
        # --- commit
        edits: list[Edit] = []
        old_limit = self.values.get("query.time_limit")
        self.values = values
        self.start_param, self.goal_param = start, goal
        if structural:
            self.install_config(cfg, planner)
            self.set_input("parameters", True, f"reconfigured: scenario {cfg.scenario_name or '(none)'}")
        else:
            self._apply_live_settings(settings)
            self.set_input("parameters", True, f"set {', '.join(sorted(proposed))}")
            if "query.time_limit" in proposed and proposed["query.time_limit"] != old_limit:
                edits.append(Edit("parameter query.time_limit", [], received=time.perf_counter()))
            if "goal" in proposed and self.planner.is_ranked:
                self.log.info("goal changed: the ranking was built for the old goal; call ~/rank to re-rank")
        self.publish_status()
        return edits

    def _apply_live_settings(self, settings: PlannerSettings) -> None:
        """Fallback and query time limit act on the live planner; the rest waits for ~/rank."""
        p = self.planner
        p.settings = p.settings.replace(
            fallback={"planner": settings.fallback.planner, "time_limit": settings.fallback.time_limit},
            recovery={"time_limit": settings.recovery.time_limit},
        )
        p.time_limit = settings.recovery.time_limit

    def install_config(self, cfg: NodeConfig, planner: MPVPlanner) -> None:
        """Switch to a new robot/scenario (caller holds :attr:`lock`): the ranking and trajectory are dropped."""
        self.cfg, self.planner = cfg, planner
        self.generation += 1
        self.state += 1
        self.active = None
        self.serving = False
        self.last_result = self.last_census = None
        self.recovery_error = ""
        self.rank_result, self.initial_path = None, None
        self.paths.forget()
        with self._js_lock:
            self.joint_state = None
        self.try_load_cache()
        self.publish_markers()
        self.log.info(
            f"configured: robot {cfg.robot.name}, scenario {cfg.scenario_name or '(none)'}, {len(cfg.world)} obstacles"
        )

    # ------------------------------------------------------------------ cache
    def cache_path(self) -> str:
        """The ``roadmap.cache`` parameter."""
        return str(self.values.get("roadmap.cache", "") or "")

    def try_load_cache(self) -> bool:
        """Load the saved ranking when its key matches the current problem (caller holds :attr:`lock`).

        Returns:
            Whether a ranking was loaded.
        """
        path = self.cache_path()
        if not path:
            self.cache_note = ""
            return False
        if not Path(path).exists():
            self.cache_note = f"no cache file {path} yet"
            self.log.info(f"roadmap cache {path} does not exist yet; call ~/rank")
            return False
        goal = self.goal()
        if goal is None:
            self.cache_note = f"cache {path} not loaded: no goal"
            return False
        start, _ = self.start()
        p = self.planner
        try:
            rr = p.load(path, p.cspace.constrain(start), p.cspace.constrain(goal))
        except MpvError as e:
            self.cache_note = f"ignored {path}: {e}"
            self.log.warn(f"roadmap cache ignored: {e}; call ~/rank to re-rank")
            return False
        self.rank_result = rr
        self.initial_path = p.initial_path().copy()
        self.paths.forget()
        self.cache_note = f"loaded {path}"
        self.log.info(f"roadmap cache loaded from {path}: {rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths")
        return True

    def set_input(self, source: str, ok: bool, detail: str) -> None:
        """The ``input`` status entry: what the last input was and whether it was accepted."""
        self.input_entry = mm.status_entry(
            "input",
            "OK" if ok else "ERROR",
            f"{source}: {'accepted' if ok else 'rejected'}: {detail}",
            source=source,
            accepted=ok,
            detail=detail,
        )

    # ------------------------------------------------------------------ changes
    def apply_batch(self, batch: Sequence[Edit]) -> tuple[bool, bool, list[str]]:
        """Apply queued input in order as one planner change (caller holds :attr:`lock`).

        Each message is applied atomically: a rejected one changes nothing and is
        reported; the accepted ones are applied to the planner together, so the checker
        is updated once and the roadmap marks reset once for the whole batch.

        Returns:
            ``(changed, recover, sources)``: whether anything changed, whether some
            input asks for a recovery, and the sources of the accepted input.
        """
        p = self.planner
        t_start = time.perf_counter()
        world, cspace, limit = p.world, p.cspace, p.time_limit
        accepted: list[Change] = []
        recover, sources = False, []
        current = self.lock_reference()
        for ed in batch:
            if ed.error is None and ed.generation != self.generation:
                ed.error = "the robot or scenario was reconfigured after the message arrived; dropped"
            if ed.error is not None:
                self.log.warn(f"rejected {ed.source} message: {ed.error}")
                self.set_input(ed.source, False, ed.error)
                continue
            if ed.changes:
                try:
                    resolved = [
                        LockJoint(c.joint, float(np.asarray(current)[cspace.index(c.joint)]))
                        if isinstance(c, LockJoint) and c.value is None and current is not None
                        else c
                        for c in ed.changes
                    ]
                    world, cspace, limit = apply_changes(world, cspace, resolved, current, limit)
                except MpvError as e:
                    self.log.warn(f"rejected {ed.source} message: {e}")
                    self.set_input(ed.source, False, str(e))
                    continue
                accepted.extend(resolved)
                self.applied[ed.source] = self.applied.get(ed.source, 0) + 1
                self.set_input(ed.source, True, describe_changes(resolved))
                self.log.info(f"applied {ed.source}: {describe_changes(resolved)}")
            recover = recover or ed.recover
            sources.append(ed.source)
        if accepted:
            p.apply(accepted, current=current)  # validated message by message above: cannot fail
            if self.journal is not None:
                self.journal.extend(accepted)
            self.state += 1
            now = time.perf_counter()
            first = min(batch, key=lambda ed: ed.received)
            self.last_apply_s = now - first.received
            self.last_apply_parts = {
                "convert_s": max(0.0, first.queued - first.received),
                "wait_s": max(0.0, t_start - (first.queued or first.received)),
                "apply_s": now - t_start,
            }
            self.last_batch = len(batch)
        return bool(accepted), recover, sources

    # ------------------------------------------------------------------ recovery
    def recover_and_publish(
        self, trigger: str, census: bool, received: float | None = None
    ) -> tuple[RecoveryResult | None, bool]:
        """Recover in the current C-space; publish when the path is valid (caller holds :attr:`lock`).

        ``received`` is when the input that triggered it arrived (``perf_counter``), for the log.

        Returns:
            ``(result, published)``: the recovery result (None when recovery raised, e.g.
            an invalid start or goal) and whether a trajectory was published; on failure
            the reason is in :attr:`recovery_error`.
        """
        p = self.planner
        self.recoveries += 1
        self.last_trigger = trigger
        self.last_census = None
        goal = self.goal()
        if goal is None:
            return self._recovery_failed(None, "no goal: set the goal parameter or a scenario")
        start, src = self.start()
        try:
            result = p.recover(start, goal, census=census)
        except MpvError as e:
            return self._recovery_failed(None, f"{e} (start from {src})")
        self.last_result = result
        if not result.success:
            return self._recovery_failed(result, result.reason)
        # no second check here: recover() returns a path only after validating every
        # motion of it in this C-space (and, for ranked and repaired paths, the
        # midpoints too), under the same lock; a failed check is method "failed" above
        v = self.values
        try:
            traj = timed_reduced_path(
                result, self.cfg.robot, p.cspace, v["trajectory.velocity_scaling"], v["trajectory.acceleration_limit"]
            )
            msg = mm.create_joint_trajectory(
                result.joint_names,
                traj.positions,
                traj.times,
                traj.velocities,
                frame_id=self.cfg.world_frame,
                stamp=self.out.stamp(),
            )
        except MpvError as e:
            return self._recovery_failed(result, f"cannot time the path: {e}")
        self.out.trajectory(msg)
        stamp_ns = int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)
        self.recovery_error = ""
        self.state += 1
        self.active = Active(
            np.asarray(result.path, dtype=float).copy(),
            tuple(result.joint_names),
            len(traj.times),
            float(traj.duration),
            result.method,
            int(result.path_rank),
            stamp_ns,
            dict(self.applied),
        )
        self._valid_memo = ((id(self.active), self.state), True)  # recover() checked it: no recheck
        since = "" if received is None else f", {1e3 * (time.perf_counter() - received):.1f} ms after the input arrived"
        self.log.info(
            f"published trajectory ({trigger}): {result.method}, {result.nodes} nodes, cost {result.cost:.3f}, "
            f"{len(traj.times)} points, {traj.duration:.2f} s; recovery {1e3 * result.time_s:.1f} ms{since}"
        )
        return result, True

    def _recovery_failed(self, result: RecoveryResult | None, reason: str) -> tuple[RecoveryResult | None, bool]:
        self.recovery_error = reason
        self.last_result = result
        still = self.active_valid()
        self.log.error(
            f"recovery failed ({self.last_trigger}): {reason}; last trajectory kept"
            + (
                ""
                if self.active is None
                else " (it is still valid in the C-space, but not a plan from the current state)"
                if still
                else " (it is INVALID in the changed C-space: do not execute it)"
            )
        )
        return result, False

    def active_valid(self) -> bool | None:
        """Whether the last published trajectory's path is valid in the current C-space (memoised)."""
        if self.active is None:
            return None
        key = (id(self.active), self.state)
        if self._valid_memo is not None and self._valid_memo[0] == key:
            return self._valid_memo[1]
        try:
            valid = bool(self.planner.checker.path_valid(self.active.path))
        except MpvError:
            valid = False
        self._valid_memo = (key, valid)
        return valid

    def census_key(self) -> tuple:
        """What a census counts for: the planner, the state and the published trajectory."""
        return (self.planner, self.state, self.active)

    def recovery_json(self, result: RecoveryResult) -> dict[str, Any]:
        """The JSON of a recovery result (``~/query``'s response)."""
        cfg = self.cfg
        initial = self.initial_path if self.initial_path is not None else np.zeros((0, cfg.cspace.dim))
        return result.to_dict(
            cspace=self.planner.cspace,
            resolution=self.planner.checker.resolution,
            obstacles=self.planner.world.to_list(),
            scenario=cfg.scenario_name,
            robot=cfg.robot.name,
            urdf=cfg.urdf,
            initial_path=initial,
            rank_time_s=self.rank_result.time_s if self.rank_result else 0.0,
        )

    # ------------------------------------------------------------------ outputs
    def publish_status(self) -> None:
        """Publish ``~/status`` (:func:`mpv_planner.ros.display.status_entries`)."""
        try:
            self.out.status(mm.create_status(display.status_entries(self), stamp=self.out.stamp()))
        except MpvError as e:
            self.log.error(f"cannot publish status: {e}")

    def publish_markers(self, stop: Callable[[], bool] | None = None) -> bool:
        """Publish ``~/markers`` (:meth:`mpv_planner.ros.display.PathMarkers.message`).

        Returns:
            False when ``stop`` interrupted it, else True (published, or the error logged).
        """
        try:
            msg = self.paths.message(self.planner, self.cfg, self.active, self.out.stamp, stop)
        except MpvError as e:
            self.log.error(f"cannot publish markers: {e}")
            return True
        if msg is None:
            return False
        self.out.markers(msg)
        return True
