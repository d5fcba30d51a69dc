"""Time parameterisation of a piecewise-linear joint path.

The planner collision-checks exactly the straight segments between consecutive
waypoints, so the timing must not change the geometry: no spline is fitted through
the waypoints (it would cut corners into unchecked space). Instead every segment is
traversed with its own rest-to-rest, synchronised trapezoidal velocity profile
(triangular when the segment is short): all joints follow the same normalised
progress ``s(t)`` in [0, 1], ``q(t) = q_k + s(t) (q_{k+1} - q_k)``, so the motion
stays on the segment, and the robot stops at every waypoint.

Samples: each segment contributes its end waypoint, the profile's phase switch points
(end of acceleration, start of deceleration) and ``samples_per_segment`` points evenly
spaced in time. Between two consecutive samples the acceleration is constant, so a
controller that interpolates positions and velocities with cubic polynomials (as
``joint_trajectory_controller`` does) reproduces the profile exactly, and any
interpolation that is linear in the per-joint boundary data stays on the segment.

Continuous joints: :func:`time_parameterize` treats every joint as a line; pass a path
already unwrapped with :func:`unwrap_path` so a continuous joint takes the short way
round (its positions may then leave [-pi, pi]).

This module is core: it imports neither rclpy nor messages.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.errors import MpvError

DUPLICATE_TOLERANCE = 1e-12
"""Waypoints within this max-abs distance [rad or m] of the previous kept one are dropped."""

_MIN_GAP_FRACTION = 1e-6
"""Even samples closer than this fraction of the segment duration to a switch point or a
waypoint are dropped (finite differences over such gaps would be rounding noise)."""


class TrajectoryError(MpvError):
    """Bad timing limits or a bad path for time parameterisation."""


def _positive_finite_vector(value: object, what: str) -> np.ndarray:
    try:
        arr = np.array(value, dtype=float).reshape(-1)
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"{what} must be numbers, got {value!r}") from e
    if arr.size == 0:
        raise TrajectoryError(f"{what} must have at least one value")
    bad = ~(np.isfinite(arr) & (arr > 0.0))
    if np.any(bad):
        i = int(np.argmax(bad))
        raise TrajectoryError(f"{what} must be positive and finite, got {arr[i]!r} at index {i}")
    arr.setflags(write=False)
    return arr


def _scaling(value: object, what: str) -> float:
    try:
        s = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"{what} must be a number in (0, 1], got {value!r}") from e
    if not (math.isfinite(s) and 0.0 < s <= 1.0):
        raise TrajectoryError(f"{what} must be in (0, 1], got {value!r}")
    return s


@dataclass(frozen=True, eq=False)
class TimingLimits:
    """Per-joint velocity and acceleration limits and their scaling.

    Construction validates and stores read-only float arrays.

    Raises:
        TrajectoryError: for a non-positive or non-finite limit, arrays of different
            lengths, or a scaling outside (0, 1].
    """

    velocity: np.ndarray
    """Maximum speed per joint (n,) [rad/s or m/s], positive finite."""
    acceleration: np.ndarray
    """Maximum acceleration per joint (n,) [rad/s^2 or m/s^2], positive finite."""
    velocity_scaling: float = 1.0
    """Factor in (0, 1] applied to every velocity limit [-]."""
    acceleration_scaling: float = 1.0
    """Factor in (0, 1] applied to every acceleration limit [-]."""

    def __post_init__(self) -> None:
        v = _positive_finite_vector(self.velocity, "velocity limits")
        a = _positive_finite_vector(self.acceleration, "acceleration limits")
        if v.size != a.size:
            raise TrajectoryError(
                f"velocity limits ({v.size} joints) and acceleration limits ({a.size} joints) must have the same length"
            )
        object.__setattr__(self, "velocity", v)
        object.__setattr__(self, "acceleration", a)
        object.__setattr__(self, "velocity_scaling", _scaling(self.velocity_scaling, "velocity_scaling"))
        object.__setattr__(self, "acceleration_scaling", _scaling(self.acceleration_scaling, "acceleration_scaling"))

    @property
    def dof(self) -> int:
        """Number of joints n."""
        return int(self.velocity.size)

    @property
    def max_velocity(self) -> np.ndarray:
        """Scaled velocity limits (n,) [rad/s or m/s]."""
        return self.velocity * self.velocity_scaling

    @property
    def max_acceleration(self) -> np.ndarray:
        """Scaled acceleration limits (n,) [rad/s^2 or m/s^2]."""
        return self.acceleration * self.acceleration_scaling


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A sampled, timed joint trajectory (arrays read-only)."""

    times: np.ndarray
    """Time from start of each sample (m,) [s], strictly increasing, ``times[0] == 0``."""
    positions: np.ndarray
    """Joint positions (m, n) [rad or m]; every waypoint of the path is one exact row."""
    velocities: np.ndarray
    """Joint velocities (m, n) [rad/s or m/s]; zero at every waypoint."""
    accelerations: np.ndarray
    """Joint accelerations (m, n) [rad/s^2 or m/s^2] of the profile phase that starts at the
    sample; zero at waypoints (where the direction changes, so no value would suit both
    adjacent segments)."""
    duration: float
    """Total duration ``times[-1]`` [s]."""

    def __post_init__(self) -> None:
        for name in ("times", "positions", "velocities", "accelerations"):
            arr = np.array(getattr(self, name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "duration", float(self.duration))

    def __len__(self) -> int:
        return int(self.times.size)


def _validate_path(path: object, dof: int | None) -> np.ndarray:
    try:
        q = np.array(path, dtype=float)
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"path must be an (m, n) array of numbers, got {path!r}") from e
    if q.ndim != 2 or q.shape[0] < 1:
        raise TrajectoryError(f"path must have shape (m >= 1, n), got {q.shape}")
    if dof is not None and q.shape[1] != dof:
        raise TrajectoryError(f"path has {q.shape[1]} joints per waypoint but the limits have {dof}")
    if not np.all(np.isfinite(q)):
        k, j = (int(i) for i in np.argwhere(~np.isfinite(q))[0])
        raise TrajectoryError(f"path must be finite, got {q[k, j]!r} at waypoint {k}, joint {j}")
    return q


def unwrap_path(path: np.ndarray, continuous_mask: np.ndarray) -> np.ndarray:
    """Make consecutive steps of continuous joints the shortest arc.

    For each joint with ``continuous_mask`` True, every waypoint after the first is
    shifted by a multiple of 2 pi so that its difference to the previous waypoint lies
    in [-pi, pi] (``numpy.unwrap``). Other joints are unchanged.

    Args:
        path: (m, n) waypoints [rad or m].
        continuous_mask: (n,) booleans, True for continuous (unbounded revolute) joints.

    Returns:
        A new (m, n) array.

    Raises:
        TrajectoryError: for a bad path or a mask of the wrong length.
    """
    q = _validate_path(path, None)
    mask = np.asarray(continuous_mask)
    if mask.shape != (q.shape[1],) or not (mask.dtype == bool or np.issubdtype(mask.dtype, np.integer)):
        raise TrajectoryError(f"continuous_mask must be {q.shape[1]} booleans, got {continuous_mask!r}")
    mask = mask.astype(bool)
    out = q.copy()
    if np.any(mask) and q.shape[0] > 1:
        out[:, mask] = np.unwrap(q[:, mask], axis=0)
    return out


def _profile(dabs: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> tuple[float, float, float, float, float]:
    """Fastest rest-to-rest profile of the progress s in [0, 1] for one segment.

    Returns (T, t_acc, t_cruise, v_peak, A): duration, acceleration (= deceleration)
    phase length, cruise phase length [s], peak ds/dt [1/s], ds^2/dt^2 [1/s^2].
    """
    moving = dabs > 0.0
    vs = float(np.min(vmax[moving] / dabs[moving]))  # ds/dt bound: |d_i| s' <= v_i
    acc = float(np.min(amax[moving] / dabs[moving]))  # ds^2/dt^2 bound: |d_i| s'' <= a_i
    if vs * vs < acc:  # trapezoid: reaches the velocity bound
        t_acc = vs / acc
        t_cruise = max(0.0, 1.0 / vs - t_acc)
        v_peak = vs
    else:  # triangle: accelerate to the middle, decelerate
        t_acc = 1.0 / math.sqrt(acc)
        t_cruise = 0.0
        v_peak = acc * t_acc
    return 2.0 * t_acc + t_cruise, t_acc, t_cruise, v_peak, acc


_ACCEL, _CRUISE, _DECEL = 0, 1, 2


def _phase_of(tau: float, t_acc: float, t_cruise: float) -> tuple[int, float]:
    """(phase, time since the phase started) of local time tau; a switch point starts the later phase."""
    if tau < t_acc:
        return _ACCEL, tau
    if tau < t_acc + t_cruise:
        return _CRUISE, tau - t_acc
    return _DECEL, tau - (t_acc + t_cruise)


def _progress(phase: int, u: float, t_acc: float, v_peak: float, acc: float) -> tuple[float, float, float]:
    """(s, ds/dt, d2s/dt2) at time u into ``phase``; the acceleration is that of the phase.

    Working from the phase start (not from the segment end) keeps values at switch
    points exact when the segment is long; ds/dt is capped at the peak against rounding.
    """
    if phase == _ACCEL:
        return 0.5 * acc * u * u, min(acc * u, v_peak), acc
    if phase == _CRUISE:
        return 0.5 * acc * t_acc * t_acc + v_peak * u, v_peak, 0.0
    r = t_acc - u
    return 1.0 - 0.5 * acc * r * r, min(acc * r, v_peak), -acc


def time_parameterize(path: np.ndarray, limits: TimingLimits, samples_per_segment: int = 4) -> Trajectory:
    """Time a piecewise-linear joint path within velocity and acceleration limits.

    Each segment ``d = q_{k+1} - q_k`` gets the fastest rest-to-rest profile of the
    shared progress ``s`` with ``|d_i| s' <= v_i`` and ``|d_i| s'' <= a_i`` for every
    joint (v, a scaled by ``limits``): trapezoidal, or triangular when the segment is
    too short to reach the speed bound. Its duration is at least the max over joints
    of each joint's own rest-to-rest time, and equals it when one joint binds both
    bounds (always for a one-joint move).

    Waypoints within :data:`DUPLICATE_TOLERANCE` of the previous kept waypoint are
    dropped (if the last one is, it replaces the previous kept waypoint, so the
    trajectory ends exactly at the goal), so times are strictly increasing; every
    kept waypoint is one exact sample, at rest. A single (or all-duplicate) waypoint
    gives a one-sample trajectory at t = 0.

    Args:
        path: (m, n) waypoints [rad or m]; continuous joints already unwrapped
            (:func:`unwrap_path`).
        limits: per-joint limits for n joints.
        samples_per_segment: samples evenly spaced in time inside each segment, in
            addition to its waypoints and its phase switch points (>= 0).

    Returns:
        The sampled trajectory.

    Raises:
        TrajectoryError: for a path that is not (m >= 1, n) finite, a
            ``samples_per_segment`` that is not a non-negative int, or a segment too
            short to be timed at float resolution.

    Notes:
        Complexity O(m n (samples_per_segment + 3)) time and memory.

        Rest-to-rest: stopping at every waypoint is what keeps the motion exactly on
        the collision-checked segments; blending through a corner at non-zero speed
        necessarily leaves the polyline. The price is time, not safety: paths from
        the planner have few waypoints after shortcutting.
    """
    if not isinstance(limits, TimingLimits):
        raise TrajectoryError(f"limits must be TimingLimits, got {type(limits).__name__}")
    if (
        isinstance(samples_per_segment, bool)
        or not isinstance(samples_per_segment, (int, np.integer))
        or samples_per_segment < 0
    ):
        raise TrajectoryError(f"samples_per_segment must be an int >= 0, got {samples_per_segment!r}")
    q = _validate_path(path, limits.dof)
    n = q.shape[1]

    kept = [0]
    for k in range(1, q.shape[0]):
        if np.max(np.abs(q[k] - q[kept[-1]])) > DUPLICATE_TOLERANCE:
            kept.append(k)
    last = q.shape[0] - 1
    if kept[-1] != last and len(kept) > 1 and np.max(np.abs(q[last] - q[kept[-2]])) > DUPLICATE_TOLERANCE:
        kept[-1] = last  # end exactly at the goal, not at its near-duplicate
    wps = q[kept]

    vmax, amax = limits.max_velocity, limits.max_acceleration
    uniform = np.arange(1, int(samples_per_segment) + 1) / (int(samples_per_segment) + 1)
    times = [0.0]
    pos = [wps[0].copy()]
    vel = [np.zeros(n)]
    accs = [np.zeros(n)]
    t0 = 0.0
    for k in range(wps.shape[0] - 1):
        a, b = wps[k], wps[k + 1]
        d = b - a
        T, t_acc, t_cruise, v_peak, acc = _profile(np.abs(d), vmax, amax)
        t_end = t0 + T
        if not t_end > times[-1]:
            raise TrajectoryError(f"segment {k} (duration {T!r} s) is too short to be timed after {t0!r} s")
        # Switch points are always kept (dropping one would join two phases in one
        # interval); even samples too close to a switch point or a waypoint are not.
        min_gap = _MIN_GAP_FRACTION * T
        switches = [(t_acc, _CRUISE if t_cruise > 0.0 else _DECEL, 0.0)]
        if t_cruise > 0.0:
            switches.append((t_acc + t_cruise, _DECEL, 0.0))
        samples = [w for w in switches if w[0] < T]
        for tau in uniform * T:
            if min_gap < tau < T - min_gap and all(abs(tau - w[0]) > min_gap for w in switches):
                samples.append((tau, *_phase_of(tau, t_acc, t_cruise)))
        for tau, phase, u in sorted(samples):
            t = t0 + tau
            if not times[-1] < t < t_end:  # below float resolution of the absolute time
                continue
            s, sd, sdd = _progress(phase, u, t_acc, v_peak, acc)
            times.append(t)
            pos.append(a + s * d)
            vel.append(sd * d + 0.0)  # + 0.0 turns -0.0 into 0.0
            accs.append(sdd * d + 0.0)
        times.append(t_end)
        pos.append(b.copy())
        vel.append(np.zeros(n))
        accs.append(np.zeros(n))
        t0 = t_end
    return Trajectory(
        times=np.array(times),
        positions=np.array(pos).reshape(len(pos), n),
        velocities=np.array(vel).reshape(len(vel), n),
        accelerations=np.array(accs).reshape(len(accs), n),
        duration=times[-1],
    )


__all__ = [
    "DUPLICATE_TOLERANCE",
    "TrajectoryError",
    "TimingLimits",
    "Trajectory",
    "time_parameterize",
    "unwrap_path",
]
