"""The robot's latest joint state as the node keeps it: position, velocity, when it came, its verdict."""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import numpy as np

import mpv_msgs_py as mm
from mpv_planner.model.cspace import ConfigurationSpace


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
    """The latest accepted joint state and the ``joint_states`` status entry (thread-safe).

    Joint states come at 100+ Hz on their own callback group; the planner reads the
    latest one under its own lock, so this keeps a lock of its own.
    """

    def __init__(self) -> None:  # noqa: D107 - documented on the class
        self._lock = threading.Lock()
        self._sample: JointStateSample | None = None
        self.entry = mm.status_entry("joint_states", "OK", "no joint state received yet", joints=[])
        """The ``joint_states`` status entry."""

    def forget(self) -> None:
        """Drop the state (a new robot)."""
        with self._lock:
            self._sample = None

    def latest(self) -> JointStateSample | None:
        """The latest accepted sample, or None."""
        with self._lock:
            return self._sample

    def position(self) -> np.ndarray | None:
        """A copy of the latest accepted configuration, or None."""
        s = self.latest()
        return None if s is None else s.position.copy()

    def received(
        self,
        q: np.ndarray | None,
        cspace: ConfigurationSpace,
        error: str = "",
        velocity: np.ndarray | None = None,
    ) -> bool:
        """Record a joint state (``q``, optionally ``velocity``) or its rejection (``error``).

        A state outside the current joint limits is kept (it is where the robot is) and
        reported as a WARN naming the joints; a rejected message as an ERROR.

        Returns:
            Whether the status entry changed (then ``~/status`` is owed).
        """
        if q is None:
            entry = mm.status_entry("joint_states", "ERROR", f"rejected: {error}", joints=[], reason=error)
        else:
            sample = JointStateSample(np.asarray(q, dtype=float), velocity, time.perf_counter())
            with self._lock:
                self._sample = sample
            out = cspace.out_of_bounds_joints(q)
            if out:
                entry = mm.status_entry(
                    "joint_states",
                    "WARN",
                    f"joints {', '.join(out)} outside their current limits: no valid plan starts here",
                    joints=out,
                )
            else:
                entry = mm.status_entry("joint_states", "OK", "ok", joints=[])
        changed = entry != self.entry
        self.entry = entry
        return changed
