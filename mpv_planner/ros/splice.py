"""Splicing a new trajectory into a moving robot (``trajectory.replace: splice``).

``joint_trajectory_controller`` drops the running trajectory when a new one arrives. A
new trajectory that starts at rest at the last joint state makes a moving arm jump in
velocity. With ``splice``, when ``/joint_states`` carries velocities and the arm is
moving along the last published trajectory, the node

1. predicts where the arm will be when the new trajectory takes over: the published
   trajectory's state (position and velocity, interpolated as the controller does,
   :func:`trajectory_state`) at ``now + lead``, the lead being twice the measured time
   from a prediction to its publication (:class:`LeadEstimate`, at least
   :data:`MIN_LEAD_S`);
2. recovers from that position;
3. starts the path at the predicted velocity: as it is when the velocity points along
   its first segment, else with a braking segment along the velocity in front of it
   (turning on to the path, or braking to rest and coming back: ``splice_path`` of the
   timing module), the first of these whose motions pass the checks every path passes
   (the gate's certification among them);
   and times it from that velocity (``time_parameterize(..., start_velocity=v)``);
4. stamps the message (``header.stamp``) with the predicted time, so that the
   controller starts it exactly there.

Anything that does not fit (no velocities, the arm at rest or past the trajectory's
end, another set of moving joints, a spliced motion in collision, a timing that fails)
gives the ``stop`` behaviour: the trajectory starts at rest at the joint state, and
the reason is logged.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from mpv_planner.errors import MpvError
from mpv_planner.planning import trajectory as _timing
from mpv_planner.planning.trajectory_planning import splice_path as _splice_path

MIN_LEAD_S = 0.05
"""Default shortest lead of a splice (parameter ``trajectory.splice_lead``): time from the
prediction to the start of the new trajectory [s]."""
LEAD_FACTOR = 2.0
"""The lead is this many times the measured prediction-to-publication time [-]."""
MOVING_SPEED = 1e-6
"""Below this joint speed norm the arm counts as at rest [rad/s]."""


def trajectory_state(times: np.ndarray, q: np.ndarray, v: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity at ``t`` of a trajectory sampled with positions and velocities.

    Cubic Hermite interpolation between samples, as ``joint_trajectory_controller``
    interpolates a trajectory that carries velocities; before the first sample the first
    state, after the last one the last position at rest.

    Args:
        times: (m,) time from start of the samples [s], increasing.
        q: (m, n) positions.
        v: (m, n) velocities.
        t: time from start [s].

    Notes:
        O(log m + n).
    """
    if t <= times[0]:
        return q[0].copy(), v[0].copy()
    if t >= times[-1]:
        return q[-1].copy(), np.zeros_like(v[-1])
    k = int(np.searchsorted(times, t, side="right")) - 1
    h = float(times[k + 1] - times[k])
    s = (t - times[k]) / h
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    d00, d10, d01, d11 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
    pos = h00 * q[k] + h10 * h * v[k] + h01 * q[k + 1] + h11 * h * v[k + 1]
    vel = (d00 * q[k] + d01 * q[k + 1]) / h + d10 * v[k] + d11 * v[k + 1]
    return pos, vel


@dataclass(frozen=True)
class SpliceStart:
    """Where and when a spliced trajectory starts."""

    joint_names: tuple[str, ...]
    """Its joints (those of the running trajectory)."""
    position: np.ndarray
    """Predicted position of those joints [rad or m]."""
    velocity: np.ndarray
    """Predicted velocity [rad/s or m/s]."""
    start_ns: int
    """When the new trajectory starts: its ``header.stamp`` [ns, node clock]."""


def predict(active: Any, velocity_known: bool, now_ns: int, lead_s: float) -> tuple[SpliceStart | None, str]:
    """The state the arm will be in ``lead_s`` from now, following ``active``, or why there is none.

    Args:
        active: the last published trajectory (:class:`~mpv_planner.ros.published.Active`).
        velocity_known: whether the latest joint state carries velocities.
        now_ns: the node clock [ns].
        lead_s: how long until the new trajectory takes over [s].

    Returns:
        ``(start, "")``, or ``(None, reason)`` when the arm is not moving along it.
    """
    if active is None or active.timed is None:
        return None, "no trajectory running"
    if not velocity_known:
        return None, "/joint_states carries no velocities"
    start_ns = now_ns + int(1e9 * lead_s)
    times, q, v = active.timed
    t = (start_ns - active.stamp_ns) / 1e9
    if t >= times[-1]:
        return None, "the running trajectory ends before a new one could take over"
    pos, vel = trajectory_state(times, q, v, max(t, 0.0))
    if float(np.linalg.norm(vel)) < MOVING_SPEED:
        return None, "the arm is at rest"
    return SpliceStart(tuple(active.joint_names), pos, vel, start_ns), ""


def splice_candidates(path: np.ndarray, velocity: np.ndarray, limits: Any) -> list[tuple[str, np.ndarray]]:
    """The ways to start ``path`` (at the predicted position) at ``velocity``, in order of preference.

    ``direct``: the path itself (the velocity already points along its first segment,
    e.g. the recovery kept the running path); ``turn``: a braking segment along the
    velocity, then on to ``path[1]``; ``brake``: brake to rest along the velocity, come
    back, follow the path (``splice_path`` of the timing module).
    """
    return [
        ("direct", np.asarray(path, dtype=float)),
        ("turn", np.asarray(_splice_path(path, velocity, limits), dtype=float)),
        ("brake", np.asarray(_splice_path(path, velocity, limits, brake_only=True), dtype=float)),
    ]


def time_from(path: np.ndarray, limits: Any, velocity: np.ndarray) -> Any:
    """The spliced path timed from ``velocity`` (``time_parameterize(..., start_velocity=...)``)."""
    return _timing.time_parameterize(path, limits, start_velocity=velocity)


class LeadEstimate:
    """How long before the new trajectory takes over a splice is predicted: measured, doubled.

    Args:
        initial_s: the lead before anything is measured [s].
        min_lead_s: the shortest lead [s] (parameter ``trajectory.splice_lead``).
    """

    def __init__(self, initial_s: float = 0.2, min_lead_s: float = MIN_LEAD_S) -> None:  # noqa: D107
        self._measured = initial_s / LEAD_FACTOR
        self.min_lead_s = min_lead_s
        """The shortest lead [s]."""

    def lead_s(self) -> float:
        """The lead to use now [s]."""
        return max(self.min_lead_s, LEAD_FACTOR * self._measured)

    def measured(self, seconds: float) -> None:
        """Record one prediction-to-publication time [s] (a slow one counts at once, fast ones slowly)."""
        self._measured = max(seconds, 0.8 * self._measured + 0.2 * seconds)


def spliced_trajectory(
    result: Any, cspace: Any, checker: Any, limits: Any, start: SpliceStart
) -> tuple[Any, np.ndarray, str]:
    """The recovery path (planned from ``start.position``) spliced and timed from ``start.velocity``.

    Returns:
        ``(trajectory over the result's joints, the executed full-configuration path,
        how it was spliced: direct, turn or brake)``.

    Raises:
        MpvError: the moving joints changed, a spliced motion is invalid in the current
            C-space, or the timing fails (then the caller stops instead).
    """
    names = tuple(result.joint_names)
    if names != start.joint_names:
        raise SpliceError(f"the moving joints changed from {list(start.joint_names)} to {list(names)}")
    wrap = np.array([bool(cspace.continuous[cspace.index(j)]) and j not in cspace.limited for j in names], dtype=bool)
    path = _timing.unwrap_path(np.asarray(result.reduced_path, dtype=float), wrap)
    # a continuous joint may be 2 pi away from the unwrapped running trajectory: shift it there
    turns = np.where(wrap, np.round((start.position - path[0]) / (2 * np.pi)) * 2 * np.pi, 0.0)
    path = path + turns
    if np.max(np.abs(path[0] - start.position)) > 1e-9:
        raise SpliceError("the recovery did not start at the predicted position")
    path[0] = start.position
    why = []
    for how, spliced in splice_candidates(path, start.velocity, limits):
        full = cspace.lift(spliced)
        if not (checker.path_valid(full) and bool(np.all(checker.midpoints_valid(full[:-1], full[1:])))):
            why.append(f"{how}: a spliced motion is not collision-free")
            continue
        # the executed polyline (timed without blends) passes the gate as every path does
        if checker.gate == "certified" and not np.all(checker.certify(full[:-1], full[1:], ends_known_valid=True)):
            why.append(f"{how}: a spliced motion is not certified free")
            continue
        try:
            return time_from(spliced, limits, start.velocity), full, how
        except MpvError as e:  # e.g. direct: the velocity does not point along the first segment
            why.append(f"{how}: {e}")
    raise SpliceError("; ".join(why))


class SpliceError(MpvError):
    """A splice that cannot be made (the trajectory then starts at rest)."""
