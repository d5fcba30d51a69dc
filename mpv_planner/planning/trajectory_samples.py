"""Samples of a timed blended path, dense enough for a controller's interpolation.

A controller such as ``joint_trajectory_controller`` does not see the blended path: it
interpolates between the published samples, with a cubic polynomial per joint when the
samples carry positions and velocities, a quintic when they carry accelerations too.
:func:`sample_profile` places samples so that both interpolations stay within a
distance ``tolerance`` [rad] of the executed curve:

* every knot of the profile (a change of the path acceleration ``u``, a piece boundary)
  is a sample, so no interpolation spans a jump of the acceleration;
* on a line with constant ``u`` the motion is quadratic in time, which a cubic through
  exact positions and velocities reproduces; on an arc of radius R, with angular speed
  ``w`` and angular acceleration ``b = u / R``, the cubic's error is at most
  ``sqrt(2) h^4 / 384 * R (w^4 + 6 w^2 b + 3 b^2)`` (the fourth derivative of the motion,
  a complete Bell polynomial; sqrt(2) for the two in-plane axes) and the quintic's
  ``sqrt(2) h^6 / 46080 * R (w^6 + 15 w^4 b + 45 w^2 b^2 + 15 b^3)``; each is held to
  half the tolerance by the sample spacing ``h``;
* the acceleration of a knot sample is the mean of the accelerations on its two sides,
  off by ``m`` = half their difference from each; a quintic's error from it is at most
  ``h^2 m / 32``, so the samples next to a knot are at most ``sqrt(16 tolerance / m)``
  away from it.

:func:`interpolate` evaluates the controller's interpolation of a sampled trajectory.
"""

from __future__ import annotations

import math

import numpy as np

from mpv_planner.planning.blends import ARC, BlendedPath
from mpv_planner.planning.path_following import PhaseProfile

INTERPOLATION_TOLERANCE = 1e-4
"""Default bound on the distance between the controller's interpolation and the executed curve [rad]."""
_MIN_GAP = 1e-9
"""Samples closer in time than this to the previous one are dropped [s]."""


def _state(path: BlendedPath, prof: PhaseProfile, i: np.ndarray, tau: np.ndarray) -> tuple:
    """Position, velocity and acceleration at ``tau`` seconds into intervals ``i``."""
    v0 = np.sqrt(prof.x0[i])
    u = prof.u[i]
    tau = np.clip(tau, 0.0, prof.dt[i])
    end = tau >= prof.dt[i]  # an interval's end is exact: its speed and arc length as timed
    sd = np.where(end, np.sqrt(prof.x1[i]), np.maximum(0.0, v0 + u * tau))
    s = np.clip(prof.s0[i] + v0 * tau + 0.5 * u * tau * tau, prof.s0[i], prof.s0[i] + prof.ds[i])
    s = np.where(end, prof.s0[i] + prof.ds[i], s)
    k = prof.piece[i]
    f, f1, f2 = path.evaluate(k, s - path.start[k])
    return f, f1 * sd[:, None], f1 * u[:, None] + f2 * (sd * sd)[:, None]


def profile_states(path: BlendedPath, prof: PhaseProfile, times: np.ndarray) -> tuple:
    """Exact position, velocity and acceleration (each (B, n)) at ``times`` [s] in [0, duration]."""
    t = np.asarray(times, dtype=float).reshape(-1)
    i = np.clip(np.searchsorted(prof.t0, t, side="right") - 1, 0, prof.t0.size - 1)
    return _state(path, prof, i, t - prof.t0[i])


def _arc_spacing(path: BlendedPath, prof: PhaseProfile, tolerance: float) -> np.ndarray:
    """Largest sample spacing per interval from the interpolation error bounds [s] (inf on lines)."""
    h = np.full(prof.dt.size, np.inf)
    arc = path.kind[prof.piece] == ARC
    if np.any(arc):
        R = path.radius[prof.piece[arc]]
        w = np.sqrt(np.maximum(prof.x0[arc], prof.x1[arc])) / R
        b = np.abs(prof.u[arc]) / R
        j4 = math.sqrt(2.0) * R * (w**4 + 6 * w**2 * b + 3 * b**2)
        j6 = math.sqrt(2.0) * R * (w**6 + 15 * w**4 * b + 45 * w**2 * b**2 + 15 * b**3)
        with np.errstate(divide="ignore"):
            h4 = (384.0 * 0.5 * tolerance / j4) ** 0.25
            h6 = (46080.0 * 0.5 * tolerance / j6) ** (1.0 / 6.0)
        h[arc] = np.minimum(h4, h6)
    return h


def sample_profile(
    path: BlendedPath,
    prof: PhaseProfile,
    tolerance: float = INTERPOLATION_TOLERANCE,
    samples_per_line: int = 4,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Times, positions, velocities and accelerations of the samples of a timed path.

    Args:
        path: the blended path.
        prof: its timing (:func:`~mpv_planner.planning.path_following.follow_path`).
        tolerance: bound on the controller's interpolation error [rad], positive.
        samples_per_line: extra samples evenly spaced in time over each line piece.

    Returns:
        ``(times (m,), positions (m, n), velocities (m, n), accelerations (m, n))``:
        times strictly increasing from 0; the path's start and end, and every sharp
        corner, are exact samples.

    Notes:
        O(I + m) samples for I profile intervals; O(m n) time and memory.
    """
    I = prof.dt.size
    t_knot = np.concatenate([prof.t0, [prof.duration]])
    # accelerations on both sides of every knot, and their mean at the knot
    _, _, a_right = _state(path, prof, np.arange(I), np.zeros(I))
    _, _, a_left = _state(path, prof, np.arange(I), prof.dt.copy())
    n = path.dof
    left = np.vstack([a_right[:1], a_left])  # the first knot has only its right side
    right = np.vstack([a_right, a_left[-1:]])
    a_knot = 0.5 * (left + right)
    mismatch = 0.5 * np.linalg.norm(right - left, axis=1)
    with np.errstate(divide="ignore"):
        h_knot = np.sqrt(16.0 * tolerance / mismatch)  # h^2 m / 32 <= tolerance / 2
    h_arc = _arc_spacing(path, prof, tolerance)
    extra: list[np.ndarray] = []
    for i in range(I):
        t0, dt = float(prof.t0[i]), float(prof.dt[i])
        h = dt  # spacing of the samples inside the interval
        if math.isfinite(float(h_arc[i])) and dt > float(h_arc[i]):
            count = int(math.ceil(dt / float(h_arc[i])))
            extra.append(t0 + dt * np.arange(1, count) / count)
            h = dt / count
        # the samples next to a knot whose acceleration is a mean come close to it
        if float(h_knot[i]) < h:
            extra.append(np.array([t0 + float(h_knot[i])]))
        if float(h_knot[i + 1]) < h:
            extra.append(np.array([t0 + dt - float(h_knot[i + 1])]))
    if samples_per_line > 0:
        uniform = np.arange(1, samples_per_line + 1) / (samples_per_line + 1)
        for k in np.flatnonzero(path.kind != ARC):
            sel = np.flatnonzero(prof.piece == k)
            ta, tb = float(prof.t0[sel[0]]), float(prof.t0[sel[-1]] + prof.dt[sel[-1]])
            extra.append(ta + (tb - ta) * uniform)
    # knot samples keep their mean acceleration; others take the interval's own state
    t_extra = np.concatenate(extra) if extra else np.zeros(0)
    times = np.concatenate([t_knot, t_extra])
    is_knot = np.concatenate([np.ones(t_knot.size, dtype=bool), np.zeros(t_extra.size, dtype=bool)])
    order = np.lexsort((~is_knot, times))  # at equal times the knot comes first
    times, is_knot = times[order], is_knot[order]
    keep = np.zeros(times.size, dtype=bool)
    last = -math.inf
    for j in range(times.size):
        if times[j] > last + _MIN_GAP:
            keep[j] = True
            last = times[j]
    keep[-1] = True  # the end, exactly
    if times.size > 1 and times[-1] - times[np.flatnonzero(keep[:-1])[-1]] <= _MIN_GAP:
        keep[np.flatnonzero(keep[:-1])[-1]] = False
    times, is_knot = times[keep], is_knot[keep]
    times[-1] = prof.duration
    idx = np.clip(np.searchsorted(prof.t0, times, side="right") - 1, 0, I - 1)
    pos, vel, acc = _state(path, prof, idx, times - prof.t0[idx])
    knot_idx = np.searchsorted(t_knot, times[is_knot])
    knot_idx = np.clip(knot_idx, 0, t_knot.size - 1)
    acc[is_knot] = a_knot[knot_idx]
    # the last knot is the end of the last interval: its state is the interval's end
    end_f, end_v, _ = _state(path, prof, np.array([I - 1]), prof.dt[-1:].copy())
    pos[-1], vel[-1], acc[-1] = end_f[0], end_v[0], a_knot[-1]
    return times - times[0], pos.reshape(-1, n), vel.reshape(-1, n), acc.reshape(-1, n)


def interpolate(
    times: np.ndarray,
    positions: np.ndarray,
    velocities: np.ndarray,
    accelerations: np.ndarray | None,
    at: np.ndarray,
) -> np.ndarray:
    """The controller's interpolation of samples at times ``at``: (B, n) positions.

    Between two samples every joint follows the cubic through their positions and
    velocities (``accelerations`` None) or the quintic through their positions,
    velocities and accelerations, as ``joint_trajectory_controller`` does with
    ``interpolation_method: splines``.
    """
    t = np.asarray(times, dtype=float)
    at = np.clip(np.asarray(at, dtype=float), t[0], t[-1])
    i = np.clip(np.searchsorted(t, at, side="right") - 1, 0, t.size - 2)
    h = (t[i + 1] - t[i])[:, None]
    tau = (at - t[i])[:, None] / h
    p0, p1 = positions[i], positions[i + 1]
    v0, v1 = velocities[i] * h, velocities[i + 1] * h
    if accelerations is None:
        h00 = 2 * tau**3 - 3 * tau**2 + 1
        h10 = tau**3 - 2 * tau**2 + tau
        h01 = -2 * tau**3 + 3 * tau**2
        h11 = tau**3 - tau**2
        return h00 * p0 + h10 * v0 + h01 * p1 + h11 * v1
    a0, a1 = accelerations[i] * h * h, accelerations[i + 1] * h * h
    t3, t4, t5 = tau**3, tau**4, tau**5
    b0 = 1 - 10 * t3 + 15 * t4 - 6 * t5
    b1 = tau - 6 * t3 + 8 * t4 - 3 * t5
    b2 = 0.5 * (tau**2 - 3 * t3 + 3 * t4 - t5)
    b3 = 10 * t3 - 15 * t4 + 6 * t5
    b4 = -4 * t3 + 7 * t4 - 3 * t5
    b5 = 0.5 * (t3 - 2 * t4 + t5)
    return b0 * p0 + b1 * v0 + b2 * a0 + b3 * p1 + b4 * v1 + b5 * a1


__all__ = ["INTERPOLATION_TOLERANCE", "interpolate", "profile_states", "sample_profile"]
