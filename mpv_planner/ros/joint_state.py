"""The robot's latest joint state as the node keeps it: position, velocity, held joints, its verdict.

``/joint_states`` carries the planning joints (the start of a query, the position of a
lock without one), the joints outside the planning group (a gripper's fingers: the
node holds them at their measured values, :mod:`mpv_planner.ros.held`) and often joints
of other robots (named on ``~/status``, otherwise ignored).
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import numpy as np

import mpv_msgs_py as mm
from mpv_planner.errors import MpvError
from mpv_planner.model.cspace import ConfigurationSpace, held_value, wrap_angle

MAX_UNKNOWN = 32
"""Most names of joints the URDF does not have that ``~/status`` lists (the count goes on)."""


@dataclass(frozen=True)
class JointStateSample:
    """One accepted ``/joint_states`` message over the C-space's joints."""

    position: np.ndarray
    """Full configuration [rad or m]."""
    velocity: np.ndarray | None
    """Velocity of every C-space joint [rad/s or m/s]; None when the message carries none."""
    received: float
    """When it arrived [s, ``time.perf_counter``]."""


class JointStateTracker:
    """The latest accepted joint state, the held joints' values and the ``joint_states`` status entry.

    Thread-safe: joint states come at 100+ Hz on their own callback group while the
    planner reads them under its own lock, so this keeps a lock of its own.

    The held joints (the robot's movable joints outside the planning group) are kept by
    name, from whichever message names them (an arm driver and a gripper driver may
    publish apart); a value outside the joint's limits is not used and is reported.
    :meth:`drifted` compares them with the values the planner holds (:meth:`set_in_force`).
    """

    def __init__(self) -> None:  # noqa: D107 - documented on the class
        self._lock = threading.Lock()
        self._sample: JointStateSample | None = None
        self._planning: tuple[str, str, tuple[str, ...]] = ("OK", "no joint state received yet", ())
        """The last verdict on the planning joints: level, message, the joints outside their limits."""
        self._measured: dict[str, float] = {}
        self._refused: dict[str, str] = {}
        self._unknown: list[str] = []
        self._unknown_count = 0
        self._in_force: dict[str, float] = {}
        self._continuous: frozenset[str] = frozenset()
        self._pending = False
        self.entry = mm.status_entry("joint_states", "OK", "no joint state received yet", joints=[])
        """The ``joint_states`` status entry."""

    def forget(self) -> None:
        """Drop what depends on the robot (a new robot or scenario).

        The measured held values stay: they are kept by joint name, and checked against
        the new robot's limits when used (:meth:`measured_held`).
        """
        with self._lock:
            self._sample = None
            self._refused.clear()
            self._unknown.clear()
            self._unknown_count = 0
            self._pending = False
            self._planning = ("OK", "no joint state received yet", ())
            self.entry = self._entry()

    def latest(self) -> JointStateSample | None:
        """The latest accepted sample, or None."""
        with self._lock:
            return self._sample

    def position(self) -> np.ndarray | None:
        """A copy of the latest accepted configuration, or None."""
        s = self.latest()
        return None if s is None else s.position.copy()

    def received(self, parts: mm.JointStateParts | None, cspace: ConfigurationSpace, error: str = "") -> bool:
        """Record a joint state (``parts``) or its rejection (``error``).

        A state outside the current joint limits is kept (it is where the robot is) and
        reported as a WARN naming the joints; a held joint's value outside its limits is
        not used and reported as a WARN naming the joint, the value and the limits;
        names the URDF does not have are reported as a WARN; a rejected message as an
        ERROR. A message without planning joints leaves their verdict as it was.

        Returns:
            Whether the status entry changed (then ``~/status`` is owed).
        """
        with self._lock:
            if parts is None:
                self._planning = ("ERROR", f"rejected: {error}", ())
            else:
                if parts.position is not None:
                    q = np.asarray(parts.position, dtype=float)
                    self._sample = JointStateSample(q, parts.velocity, time.perf_counter())
                    out = tuple(cspace.out_of_bounds_joints(q))
                    why = f"joints {', '.join(out)} outside their current limits: no valid plan starts here"
                    self._planning = ("WARN", why, out) if out else ("OK", "ok", ())
                for j, v in parts.held.items():
                    if j not in cspace.held_limits:
                        continue
                    try:
                        self._measured[j] = held_value(j, v, cspace.held_limits[j])
                    except MpvError as e:
                        self._refused[j] = f"{e}: not used"
                        continue
                    self._refused.pop(j, None)
                for n in parts.unknown:
                    if n not in self._unknown:
                        self._unknown_count += 1
                        if len(self._unknown) < MAX_UNKNOWN:
                            self._unknown.append(n)
            entry = self._entry()
            changed = entry != self.entry
            self.entry = entry
            return changed

    def _entry(self) -> mm.StatusEntry:
        level, message, out = self._planning
        parts = [] if level == "OK" and (self._refused or self._unknown) else [message]
        if self._refused:
            parts.append("; ".join(self._refused[j] for j in sorted(self._refused)))
        if self._unknown:
            more = self._unknown_count - len(self._unknown)
            names = ", ".join(self._unknown) + (f" and {more} more" if more > 0 else "")
            parts.append(f"joints the URDF does not have, ignored: {names}")
        if level == "OK" and (self._refused or self._unknown):
            level = "WARN"
        return mm.status_entry(
            "joint_states",
            level,
            "; ".join(parts),
            joints=list(out),
            refused=sorted(self._refused),
            unknown=list(self._unknown),
        )

    # ------------------------------------------------------------------ held joints
    def measured_held(self, cspace: ConfigurationSpace) -> dict[str, float]:
        """The latest usable ``/joint_states`` value of each joint ``cspace`` holds (those measured).

        Checked again against ``cspace``'s limits of the held joints (a value kept for
        another robot of the same joint names may be outside this one's).
        """
        with self._lock:
            measured = dict(self._measured)
        out: dict[str, float] = {}
        for j, v in measured.items():
            if j in cspace.held_limits:
                try:
                    out[j] = held_value(j, v, cspace.held_limits[j])
                except MpvError:
                    continue
        return out

    def set_in_force(self, cspace: ConfigurationSpace) -> None:
        """The planner's C-space now: the values it holds the joints outside the planning group at."""
        with self._lock:
            self._in_force = cspace.held_joints()
            self._continuous = frozenset(j for j, lim in cspace.held_limits.items() if lim is None)

    def drifted(self, tolerance: float) -> bool:
        """Whether a measured held value is more than ``tolerance`` from the value in force.

        True only once until :meth:`take_drift` (or :meth:`clear_pending`): the change it
        asks for is queued once, and reads the latest values when it is applied.

        Args:
            tolerance: the largest difference left alone [rad or m] (continuous joints
                compared the short way round).
        """
        with self._lock:
            if self._pending:
                return False
            for j, v in self._measured.items():
                held = self._in_force.get(j)
                d = v - held if held is not None else 0.0
                if j in self._continuous:
                    d = float(wrap_angle(d))  # the short way round, as the checker interpolates
                if abs(d) > tolerance:
                    self._pending = True
                    return True
            return False

    def drift_pending(self) -> bool:
        """Whether a held-joint change is queued and not yet applied."""
        with self._lock:
            return self._pending

    def clear_pending(self) -> None:
        """The queued held-joint change is gone (applied, dropped, or the worker stopped)."""
        with self._lock:
            self._pending = False

    def take_drift(self, cspace: ConfigurationSpace) -> dict[str, float]:
        """The latest measured values of the held joints that differ from ``cspace``'s (clears the pending change)."""
        self.clear_pending()
        held = cspace.held_joints()
        return {j: v for j, v in self.measured_held(cspace).items() if j in held and v != held[j]}
