"""Time parameterisation of a joint path: time-optimal, with bounded corner blends.

A planner returns a piecewise-linear path whose straight segments it has checked. The
robot cannot follow a sharp corner without stopping there, so the timing replaces each
corner by a circular blend whose distance to the vertex is at most ``max_deviation``
(:mod:`mpv_planner.planning.blends`), then follows that blended path as fast as the
per-joint velocity and acceleration limits allow, from rest to rest
(:mod:`mpv_planner.planning.path_following`), and samples the motion densely enough
for a controller's cubic or quintic interpolation
(:mod:`mpv_planner.planning.trajectory_samples`).

``max_deviation = 0`` keeps every corner sharp: the robot stops at every waypoint where
the path turns (collinear waypoints are passed straight) and each segment gets the
fastest synchronised rest-to-rest trapezoid (triangle when short), so the motion stays
exactly on the checked segments. A blend leaves the segments, so a
blended trajectory is only as valid as its blends: time a path with
:func:`mpv_planner.planning.trajectory_planning.plan_trajectory`, which checks every
blend with the collision checker and tightens (or drops) the ones that fail;
:func:`time_parameterize` itself checks nothing.

Continuous joints: :func:`time_parameterize` treats every joint as a line; pass a path
already unwrapped with :func:`unwrap_path` so a continuous joint takes the short way
round (its positions may then leave [-pi, pi]).

This module is core: it imports neither rclpy nor messages.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.errors import TrajectoryError
from mpv_planner.planning.blends import BlendedPath, blend_corners, distinct_waypoints
from mpv_planner.planning.path_following import PhaseProfile, follow_path
from mpv_planner.planning.trajectory_samples import INTERPOLATION_TOLERANCE, profile_states, sample_profile

DUPLICATE_TOLERANCE = 1e-12
"""Waypoints within this max-abs distance [rad or m] of the previous kept one are dropped."""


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
    """Joint positions (m, n) [rad or m] on the executed curve; the first and last
    waypoints and every sharp corner are exact rows."""
    velocities: np.ndarray
    """Joint velocities (m, n) [rad/s or m/s]; zero at the end and at sharp corners."""
    accelerations: np.ndarray
    """Joint accelerations (m, n) [rad/s^2 or m/s^2]; where the path acceleration changes
    (a profile knot) the mean of the values on both sides."""
    duration: float
    """Total duration ``times[-1]`` [s]."""
    geometry: BlendedPath | None = None
    """The executed curve (lines and corner arcs) the samples lie on; None for a
    one-sample trajectory."""
    vertices: int = 0
    """Waypoints of the timed path (after dropping duplicates)."""
    profile: PhaseProfile | None = None
    """The timed progress along :attr:`geometry` the samples are taken from."""

    def __post_init__(self) -> None:
        for name in ("times", "positions", "velocities", "accelerations"):
            arr = np.array(getattr(self, name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "duration", float(self.duration))
        object.__setattr__(self, "vertices", int(self.vertices))

    def states_at(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Exact positions, velocities and accelerations of the motion at ``times`` [s].

        Returns:
            Three (B, n) arrays, from the timed path (not from an interpolation of the
            samples); times outside [0, duration] are clamped.
        """
        t = np.clip(np.asarray(times, dtype=float).reshape(-1), 0.0, self.duration)
        if self.profile is None or self.geometry is None:
            n = self.positions.shape[1]
            return np.repeat(self.positions[:1], t.size, axis=0), np.zeros((t.size, n)), np.zeros((t.size, n))
        return profile_states(self.geometry, self.profile, t)

    @property
    def deviations(self) -> np.ndarray:
        """Largest distance of each corner's blend to its vertex (vertices - 2,) [rad]; 0: sharp."""
        return np.zeros(0) if self.geometry is None else self.geometry.deviations

    @property
    def stops(self) -> int:
        """Interior waypoints where the motion stops (sharp corners)."""
        return 0 if self.geometry is None else int(np.count_nonzero(self.geometry.stops))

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


def _check_samples(samples_per_segment: object) -> int:
    if (
        isinstance(samples_per_segment, bool)
        or not isinstance(samples_per_segment, (int, np.integer))
        or samples_per_segment < 0
    ):
        raise TrajectoryError(f"samples_per_segment must be an int >= 0, got {samples_per_segment!r}")
    return int(samples_per_segment)


def _start_speed(start_velocity: object, geometry: BlendedPath, limits: TimingLimits) -> float:
    """Path speed of a start velocity, which must point along the path's first tangent."""
    try:
        v0 = np.array(start_velocity, dtype=float).reshape(-1)
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"start_velocity must be {limits.dof} numbers, got {start_velocity!r}") from e
    if v0.shape != (limits.dof,) or not np.all(np.isfinite(v0)):
        raise TrajectoryError(f"start_velocity must be {limits.dof} finite numbers, got {start_velocity!r}")
    speed = float(np.linalg.norm(v0))
    if speed == 0.0:
        return 0.0
    if geometry.kind.size == 0:
        raise TrajectoryError(f"a path of one waypoint cannot start at velocity {v0.tolist()}")
    over = np.abs(v0) > limits.max_velocity * (1.0 + 1e-9)
    if np.any(over):
        j = int(np.argmax(over))
        raise TrajectoryError(
            f"start_velocity {v0[j]!r} of joint {j} exceeds its scaled velocity limit {limits.max_velocity[j]!r}"
        )
    y = geometry.ey[0]
    along = float(np.dot(v0, y))
    if along <= 0.0 or np.linalg.norm(v0 - along * y) > 1e-9 * max(1.0, speed):
        raise TrajectoryError(
            f"start_velocity {v0.tolist()} does not point along the path's first segment {y.tolist()}; "
            "splice the path first (mpv_planner.planning.trajectory_planning.splice_path)"
        )
    return along


def time_blended(
    geometry: BlendedPath,
    limits: TimingLimits,
    samples_per_segment: int = 4,
    *,
    start_velocity: np.ndarray | None = None,
    tolerance: float = INTERPOLATION_TOLERANCE,
) -> Trajectory:
    """Time a blended path (:func:`~mpv_planner.planning.blends.blend_corners`) and sample it.

    See :func:`time_parameterize` for the arguments; the geometry is timed as it is.
    """
    n_samples = _check_samples(samples_per_segment)
    if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance > 0.0):
        raise TrajectoryError(f"tolerance must be a positive number [rad], got {tolerance!r}")
    m = int(geometry.vertices.shape[0])
    speed = 0.0 if start_velocity is None else _start_speed(start_velocity, geometry, limits)
    if geometry.kind.size == 0:
        z = np.zeros((1, geometry.dof))
        return Trajectory(np.zeros(1), geometry.vertices[:1].copy(), z, z.copy(), 0.0, None, m, None)
    prof = follow_path(geometry, limits.max_velocity, limits.max_acceleration, start_speed=speed)
    times, pos, vel, acc = sample_profile(geometry, prof, float(tolerance), n_samples)
    if start_velocity is not None:
        vel[0] = np.asarray(start_velocity, dtype=float)  # exactly the given state
    return Trajectory(times, pos, vel, acc, float(times[-1]), geometry, m, prof)


def time_parameterize(
    path: np.ndarray,
    limits: TimingLimits,
    samples_per_segment: int = 4,
    *,
    max_deviation: float = 0.0,
    start_velocity: np.ndarray | None = None,
    tolerance: float = INTERPOLATION_TOLERANCE,
) -> Trajectory:
    """Time a piecewise-linear joint path within velocity and acceleration limits.

    Corners are blended by circular arcs at most ``max_deviation`` from their vertex
    (and at most half of either adjacent segment long); the blended path is followed
    time-optimally (:func:`~mpv_planner.planning.path_following.follow_path`) from
    ``start_velocity`` (rest by default) to rest, every joint within ``limits``.
    With ``max_deviation = 0`` every corner is a stop and every segment gets the
    fastest synchronised rest-to-rest profile: its duration is the max over joints of
    each joint's own rest-to-rest time when one joint binds both bounds (always for a
    one-joint move).

    Waypoints within :data:`DUPLICATE_TOLERANCE` of the previous kept waypoint are
    dropped (if the last one is, it replaces the previous kept waypoint, so the
    trajectory ends exactly at the goal). A single (or all-duplicate) waypoint gives a
    one-sample trajectory at t = 0.

    This function checks no collision: a blend leaves the checked segments. Use
    :func:`mpv_planner.planning.trajectory_planning.plan_trajectory` for a trajectory
    whose executed curve is validated.

    Args:
        path: (m, n) waypoints [rad or m]; continuous joints already unwrapped
            (:func:`unwrap_path`).
        limits: per-joint limits for n joints.
        samples_per_segment: samples evenly spaced in time over each straight piece,
            in addition to the samples the interpolation bound needs (>= 0).
        max_deviation: largest distance of a corner blend to its vertex [rad], >= 0.
        start_velocity: (n,) joint velocity at ``path[0]`` [rad/s or m/s], pointing along
            the first segment and within the limits; None starts at rest.
        tolerance: bound on the distance between a cubic or quintic interpolation of
            the samples and the executed curve [rad].

    Returns:
        The sampled trajectory; its :attr:`Trajectory.geometry` is the executed curve.

    Raises:
        TrajectoryError: for a path that is not (m >= 1, n) finite, a negative
            ``max_deviation``, a ``samples_per_segment`` that is not a non-negative int,
            or a start velocity the path cannot start with.

    Notes:
        O(m n + A n^2) time for A arc intervals (about ``turning angle / ARC_STEP`` per
        corner), see :func:`~mpv_planner.planning.path_following.follow_path`.
    """
    if not isinstance(limits, TimingLimits):
        raise TrajectoryError(f"limits must be TimingLimits, got {type(limits).__name__}")
    _check_samples(samples_per_segment)
    try:
        dev = float(max_deviation)
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"max_deviation must be a number >= 0 [rad], got {max_deviation!r}") from e
    if not (math.isfinite(dev) and dev >= 0.0):
        raise TrajectoryError(f"max_deviation must be a finite number >= 0 [rad], got {max_deviation!r}")
    q = distinct_waypoints(_validate_path(path, limits.dof), DUPLICATE_TOLERANCE)
    geometry = blend_corners(q, dev)
    return time_blended(geometry, limits, samples_per_segment, start_velocity=start_velocity, tolerance=tolerance)


__all__ = [
    "DUPLICATE_TOLERANCE",
    "time_blended",
    "TrajectoryError",
    "TimingLimits",
    "Trajectory",
    "time_parameterize",
    "unwrap_path",
]
