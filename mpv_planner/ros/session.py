"""The planning state the node serves: configuration, planner, inputs, recovery and outputs.

A :class:`PlannerSession` holds everything the ``mpv_planner`` node knows (robot,
scenario, parameters, the :class:`~mpv_planner.planning.planner.MPVPlanner`, the last
published trajectory, what the last recovery said) and does the work behind every
callback, under one re-entrant lock (:attr:`PlannerSession.lock`). It publishes through
an :class:`Outputs` bundle of callables, so it holds no rclpy publisher, subscription
or timer; the node (:mod:`mpv_planner.ros.node`) wires those. The parts around it see
it through narrow views: the status through a frozen
:class:`~mpv_planner.ros.status.StatusSnapshot`, the change worker and the census
through the protocols :class:`~mpv_planner.ros.worker.WorkerSession` and
:class:`~mpv_planner.ros.census.CensusSession`.

Safety: a trajectory is published only when its path is valid in the current C-space
and passed the checker's gate (``recover()`` checks every motion at the resolution and
the midpoints, and by default certifies every motion, before it returns a path; the
blends and splice segments are checked and certified the same way). When recovery fails the last
trajectory is left as it is and ``~/status`` reports an ERROR.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np
from builtin_interfaces.msg import Time

import mpv_msgs_py as mm
from mpv_planner.errors import MpvError
from mpv_planner.model.changes import Change, HoldJoints, LockJoint, apply_changes
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.trajectory_settings import TrajectorySettings
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.planning.trajectory_planning import timed_path, urdf_timing_limits
from mpv_planner.ros import display, splice, status
from mpv_planner.ros.joint_state import JointStateTracker
from mpv_planner.ros.params import (
    check_endpoints,
    check_parameter,
    choose_start,
    configuration_vector,
    effective_settings,
    effective_trajectory,
    load_configuration,
)
from mpv_planner.ros.published import Active, Outputs
from mpv_planner.ros.worker import Edit, describe_changes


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
        self.joint_states = JointStateTracker()
        """The robot's latest joint state."""
        self.joint_states.set_in_force(self.planner.cspace)
        self.rank_held: dict[str, float] | None = None
        """The values the ranking holds the joints outside the planning group at (None: no ranking)."""
        self.qos_problems: dict[str, str] = {}
        """Input publishers that cannot be heard, per topic: one sentence naming the policy."""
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
        self.census_owed = False
        """Whether the change worker owes the census of the last publication (with the markers)."""
        """Whether ``~/markers`` must be redrawn (after a query) by the change worker."""
        self._valid_memo: tuple[Any, bool] | None = None
        self.lead = splice.LeadEstimate()
        """Lead of a splice: how long from a prediction to the new trajectory's start."""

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
        return self.joint_states.position()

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

    def trajectory_settings(self) -> TrajectorySettings:
        """How trajectories are timed: the scenario's ``trajectory`` group, with the ``trajectory.*`` parameters set."""
        return effective_trajectory(self.cfg.trajectory, self.values)

    def lock_reference(self) -> np.ndarray | None:
        """The configuration a lock without a position holds: joint state, else ranking/query start."""
        js = self.current_joint_state()
        if js is not None:
            return js
        if self.planner.start is not None:
            return self.planner.start
        return self.start()[0]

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
            changes = ed.changes
            if ed.hold_latest:  # the held joints moved: their latest values, read now
                held = self.joint_states.take_drift(cspace)
                if not held or ed.generation != self.generation:
                    continue  # back where they are held, or read for another robot (its values are in force)
                changes = [HoldJoints(tuple(sorted(held.items())))]
            if ed.error is None and ed.generation != self.generation:
                ed.error = "the robot or scenario was reconfigured after the message arrived; dropped"
            if ed.error is not None:
                self.log.warn(f"rejected {ed.source} message: {ed.error}")
                self.set_input(ed.source, False, ed.error)
                continue
            if changes:
                try:
                    resolved = [
                        LockJoint(c.joint, float(np.asarray(current)[cspace.index(c.joint)]))
                        if isinstance(c, LockJoint) and c.value is None and current is not None
                        else c
                        for c in changes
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
            self.joint_states.set_in_force(p.cspace)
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
        t_predicted = time.perf_counter()
        spliced = self._splice_start(start) if self.values.get("trajectory.replace") == "splice" else None
        try:
            result = p.recover(start if spliced is None else spliced[1], goal, census=census)
        except MpvError as e:
            return self._recovery_failed(None, f"{e} (start from {src})")
        self.last_result = result
        if not result.success:
            return self._recovery_failed(result, result.reason)
        # no second check here: recover() returns a path only after validating every
        # motion of it in this C-space (at the resolution and the midpoints) and passing
        # the checker's gate (every motion certified, by default), under the same lock; a
        # failed check is method "failed" above. timed_path certifies the blends too.
        timing = self.trajectory_settings()
        executed = np.asarray(result.path, dtype=float)
        stamp: Time | None = None  # a splice starts at the predicted time; else now, once timed
        try:
            traj = None
            if spliced is not None:
                try:
                    limits = urdf_timing_limits(self.cfg.robot, result.joint_names, timing)
                    traj, executed, how = splice.spliced_trajectory(result, p.cspace, p.checker, limits, spliced[0])
                    lead_ms = 1e-6 * (spliced[0].start_ns - self.out.clock_ns())
                    if lead_ms <= 0.0:  # its start has passed: the arm is no longer where it begins
                        self.lead.measured(time.perf_counter() - t_predicted)
                        raise splice.SpliceError(
                            f"it would be published {-lead_ms:.0f} ms after its start (the lead is now "
                            f"{1e3 * self.lead.lead_s():.0f} ms; parameter trajectory.splice_lead sets the shortest)"
                        )
                    self.log.info(f"spliced ({how}): the trajectory takes over in {lead_ms:.0f} ms")
                    stamp = Time(sec=spliced[0].start_ns // 1_000_000_000, nanosec=spliced[0].start_ns % 1_000_000_000)
                except MpvError as e:  # the arm stops and starts again instead
                    self.log.warn(f"splice refused: {e}; the trajectory starts at rest")
                    result = p.recover(start, goal, census=census)
                    self.last_result = result
                    if not result.success:
                        return self._recovery_failed(result, result.reason)
                    executed = np.asarray(result.path, dtype=float)
            if traj is None:
                traj = timed_path(p.checker, result.reduced_path, timing, p.cspace)
            msg = mm.create_joint_trajectory(
                result.joint_names,
                traj.positions,
                traj.times,
                traj.velocities,
                frame_id=self.cfg.world_frame,
                stamp=stamp if stamp is not None else self.out.stamp(),
            )
        except MpvError as e:
            return self._recovery_failed(result, f"cannot time the path: {e}")
        self.out.trajectory(msg)
        if spliced is not None:
            self.lead.measured(time.perf_counter() - t_predicted)
        stamp_ns = int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)
        self.recovery_error = ""
        self.state += 1
        self.active = Active(
            executed.copy(),
            tuple(result.joint_names),
            len(traj.times),
            float(traj.duration),
            result.method,
            int(result.path_rank),
            stamp_ns,
            dict(self.applied),
            (np.asarray(traj.times), np.asarray(traj.positions), np.asarray(traj.velocities)),
            int(traj.vertices),
        )
        self._valid_memo = ((id(self.active), self.state), True)  # recover() checked it: no recheck
        since = "" if received is None else f", {1e3 * (time.perf_counter() - received):.1f} ms after the input arrived"
        self.log.info(
            f"published trajectory ({trigger}): {result.method}, {result.nodes} nodes, cost {result.cost:.3f}, "
            f"{len(traj.times)} points through {traj.vertices} vertices, {traj.duration:.2f} s; "
            f"recovery {1e3 * result.time_s:.1f} ms{since}"
        )
        return result, True

    def _splice_start(self, start: np.ndarray) -> tuple[splice.SpliceStart, np.ndarray] | None:
        """The predicted splice state and the full start configuration it gives, or None (logged why)."""
        js = self.joint_states.latest()
        self.lead.min_lead_s = float(self.values.get("trajectory.splice_lead", splice.MIN_LEAD_S))
        now_ns = self.out.clock_ns()
        predicted, why = splice.predict(
            self.active, js is not None and js.velocity is not None, now_ns, self.lead.lead_s()
        )
        if predicted is None:
            self.log.info(f"no splice: {why}; the trajectory starts at rest")
            return None
        cs = self.planner.cspace
        q = np.asarray(start, dtype=float).copy()
        for name, value in zip(predicted.joint_names, predicted.position):
            q[cs.index(name)] = value
        return predicted, q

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
        ) | {
            "held_joints": self.planner.cspace.held_joints(),
            "padding": self.planner.checker.settings.padding,
        }

    # ------------------------------------------------------------------ outputs
    def snapshot(self) -> status.StatusSnapshot:
        """What ``~/status`` reports now (caller holds :attr:`lock`)."""
        p, cfg = self.planner, self.cfg
        cs = p.cspace
        return status.StatusSnapshot(
            rank_result=self.rank_result,
            ranked=p.is_ranked,
            ranking=self.ranking,
            cache_note=self.cache_note,
            scenario_name=cfg.scenario_name,
            robot_name=cfg.robot.name,
            world_frame=cfg.world_frame,
            obstacles=tuple(p.world.names),
            locked=dict(cs.locked),
            limited={j: (float(v[0]), float(v[1])) for j, v in cs.limited.items()},
            free_joints=tuple(cs.free_joints),
            query_time_limit=p.time_limit,
            padding=p.checker.settings.padding,
            held=cs.held_joints(),
            held_measured=self.joint_states.measured_held(cs),
            held_ranked=None if self.rank_held is None else dict(self.rank_held),
            held_tolerance=float(self.values.get("joint_states.held_tolerance", 0.0)),
            held_continuous=frozenset(j for j, lim in cs.held_limits.items() if lim is None),
            applied=dict(self.applied),
            last_apply_s=self.last_apply_s,
            last_apply_parts=dict(self.last_apply_parts),
            last_batch=self.last_batch,
            joint_state_entry=self.joint_states.entry,
            has_joint_state=self.joint_states.latest() is not None,
            last_result=self.last_result,
            last_census=self.last_census,
            last_trigger=self.last_trigger,
            recovery_error=self.recovery_error,
            recoveries=self.recoveries,
            active=self.active,
            active_valid=self.active_valid(),
            dropped=self.dropped,
            input_entry=self.input_entry,
            qos_problems=tuple(self.qos_problems[t] for t in sorted(self.qos_problems)),
        )

    def publish_status(self) -> None:
        """Publish ``~/status`` (:func:`mpv_planner.ros.status.status_entries`) and pass it to ``/diagnostics``."""
        try:
            entries = status.status_entries(self.snapshot())
            self.out.status(mm.create_status(entries, stamp=self.out.stamp()))
        except MpvError as e:
            self.log.error(f"cannot publish status: {e}")
            return
        self.out.diagnostics(entries)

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
