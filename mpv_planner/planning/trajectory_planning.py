"""Validated trajectories: timing whose executed curve the collision checker has checked.

:func:`plan_trajectory` is the entry point that turns a checked joint path into the
trajectory a robot executes. The corner blends of the timing
(:mod:`mpv_planner.planning.blends`) leave the checked segments, so every blend is
checked on its own, exactly on the arc, at states at most ``r`` apart plus the points
halfway between them (``r`` the checker's resolution: the guarantee a returned path
gets). A blend that fails is tightened, its deviation halved up to
``max_tightenings`` times; a corner whose blend still fails keeps its sharp vertex and
the motion stops there. The straight pieces lie on the path's segments, which are
checked too unless the caller says they already are. Under the checker's certified gate
(:attr:`~mpv_planner.model.settings.CheckerSettings.gate`) every arc is also certified:
densified into chords at most ``r`` long and within the interpolation tolerance (1e-4
rad) of the arc, each chord proven free at every configuration on it; the splice
segments and a caller's unchecked segments are certified too. Once timed, the straight
motions between consecutive samples that meet an arc and leave it by more than half
the interpolation tolerance (the samples are spaced for a spline's error, and a chord
between two of them can be milliradians off the arc) are checked the same way: what a
controller that joins the samples linearly executes; a corner with a failing one is
tightened and the path timed again.

:func:`splice_path` prepares a path for a start at non-zero velocity (the robot's
measured velocity when a new trajectory replaces the one it is executing): the motion
first continues along that velocity, far enough to brake to rest within the limits, and
then blends into the path.

:func:`timed_path` is how every part of the package times a checked path for the robot
(the node's ``~/trajectory``, ``mpv recover``, ``mpv demo``, the benchmarks): the URDF
velocity limits of the free joints (:func:`urdf_timing_limits`) and the
:class:`~mpv_planner.model.trajectory_settings.TrajectorySettings` of the scenario or the
node, through :func:`plan_trajectory`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from mpv_planner.errors import TrajectoryError
from mpv_planner.model.trajectory_settings import DEFAULT_MAX_DEVIATION, TrajectorySettings
from mpv_planner.planning.blends import ARC, BlendedPath, arc_states, blend_corners, distinct_waypoints
from mpv_planner.planning.trajectory import (
    DUPLICATE_TOLERANCE,
    TimingLimits,
    Trajectory,
    _validate_path,
    time_blended,
    unwrap_path,
)
from mpv_planner.planning.trajectory_samples import INTERPOLATION_TOLERANCE

MAX_TIGHTENINGS = 4
"""Halvings of a failing blend's deviation before its corner becomes a stop."""
SPLICE_MARGIN = 1.02
"""The braking segment of a splice is this many times twice the stopping distance long [-]."""
MIN_SPLICE_LENGTH = 1e-6
"""Shortest braking segment of a splice [rad]."""


def _number(value: object, what: str, ok, valid: str) -> float:
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as e:
        raise TrajectoryError(f"{what} must be {valid}, got {value!r}") from e
    if not (math.isfinite(x) and ok(x)):
        raise TrajectoryError(f"{what} must be {valid}, got {value!r}")
    return x


def splice_path(
    path: np.ndarray, start_velocity: np.ndarray, limits: TimingLimits, brake_only: bool = False
) -> np.ndarray:
    """The path with a braking segment along ``start_velocity`` put in front of it.

    The robot at ``path[0]`` moving at ``v0 = start_velocity`` cannot turn onto the path
    at once. The spliced path goes from ``path[0]`` straight along ``v0`` for
    ``SPLICE_MARGIN`` times twice the stopping distance ``|v0|^2 / (2 U)`` (``U`` the
    largest path deceleration the limits allow along ``v0``), then to ``path[1]``: the
    corner there is blended like any other, and even with no blend the robot can stop
    before it. With ``brake_only`` it goes just the stopping distance along ``v0``,
    stops, comes back to ``path[0]`` (the braking segment reversed) and follows the path.

    Args:
        path: (m >= 1, n) waypoints, ``path[0]`` the robot's position [rad or m].
        start_velocity: (n,) the robot's velocity [rad/s or m/s], within the limits.
        limits: the timing limits.
        brake_only: stop and come back instead of turning straight to ``path[1]``.

    Returns:
        The spliced (k, n) waypoints (``path`` itself when ``v0`` is zero).

    Raises:
        TrajectoryError: a bad path or velocity.
    """
    q = _validate_path(path, limits.dof)
    v0 = np.asarray(start_velocity, dtype=float).reshape(-1)
    if v0.shape != (limits.dof,) or not np.all(np.isfinite(v0)):
        raise TrajectoryError(f"start_velocity must be {limits.dof} finite numbers, got {start_velocity!r}")
    speed = float(np.linalg.norm(v0))
    if speed == 0.0:
        return q
    y = v0 / speed
    moving = np.abs(y) > 0.0
    U = float(np.min(limits.max_acceleration[moving] / np.abs(y[moving])))
    stop = speed * speed / (2.0 * U)
    if brake_only:
        brake = q[0] + max(MIN_SPLICE_LENGTH, SPLICE_MARGIN * stop) * y
        return np.vstack([q[:1], brake, q])
    turn = q[0] + max(MIN_SPLICE_LENGTH, 2.0 * SPLICE_MARGIN * stop) * y
    return np.vstack([q[:1], turn, q[1:]])


def free_continuous_mask(cspace) -> np.ndarray:
    """(n_free,) True for the free joints that wrap (continuous and not range-limited)."""
    return np.array(
        [bool(cspace.continuous[cspace.index(j)]) and j not in cspace.limited for j in cspace.free_joints], dtype=bool
    )


def _gated(checker) -> bool:
    """Whether the checker's gate asks for certified motions its own checks do not give."""
    return getattr(checker, "gate", "sampled") == "certified"


def _segments_valid(checker, cspace, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Validity of straight motions A[i] -> B[i] (reduced) at states r apart and their
    midpoints, and certified when the checker's gate asks for it."""
    if len(A) == 0:
        return np.zeros(0, dtype=bool)
    FA, FB = cspace.lift(A), cspace.lift(B)
    ok = checker.motions_valid(FA, FB)
    if np.any(ok):
        idx = np.flatnonzero(ok)
        ok[idx] = checker.midpoints_valid(FA[idx], FB[idx])
    if _gated(checker) and np.any(ok):
        idx = np.flatnonzero(ok)
        ok[idx] = checker.certify(FA[idx], FB[idx], ends_known_valid=True)
    return ok


def _failing_blends(geometry: BlendedPath, checker, cspace) -> np.ndarray:
    """Interior corners whose blend has an invalid state (all checked in one batch); under
    a certified gate also those whose arc is not certified (:func:`_arcs_certified`)."""
    corners = np.flatnonzero(geometry.arc_of_corner >= 0)
    if corners.size == 0:
        return corners
    parts = [arc_states(geometry, int(c), checker.resolution) for c in corners]
    valid = checker.are_valid(cspace.lift(np.concatenate(parts)))
    ends = np.cumsum([len(p) for p in parts])
    ok = np.logical_and.reduceat(valid, ends - np.array([len(p) for p in parts]))
    if _gated(checker) and np.any(ok):
        ok[ok] = _arcs_certified(geometry, corners[ok], checker, cspace)
    return corners[~ok]


def _arcs_certified(geometry: BlendedPath, corners: np.ndarray, checker, cspace) -> np.ndarray:
    """Whether each corner's arc, densified, has every chord certified free: (k,) bool.

    The arc (radius R, length L) is cut into chords at most ``r`` long and short enough
    that the arc is within :data:`INTERPOLATION_TOLERANCE` of them (sagitta
    ``R (1 - cos(phi / 2))`` for a chord turning by ``phi``): the polyline proven free at
    every configuration, the arc within the same distance of it as the controller's
    interpolation is of the arc. One batch of the chords of every arc.
    """
    r = checker.resolution
    A, B, owner = [], [], []
    for i, c in enumerate(corners.tolist()):
        k = int(geometry.arc_of_corner[c])
        L, R = float(geometry.length[k]), float(geometry.radius[k])
        turn = 2.0 * math.acos(max(-1.0, 1.0 - INTERPOLATION_TOLERANCE / R))  # largest chord turn
        count = max(1, int(math.ceil(L / r)), int(math.ceil(L / (R * turn))))
        pts = cspace.lift(geometry.evaluate(np.full(count + 1, k), np.linspace(0.0, L, count + 1))[0])
        A.append(pts[:-1])
        B.append(pts[1:])
        owner.append(np.full(count, i))
    proven = checker.certify(np.concatenate(A), np.concatenate(B), ends_known_valid=True)
    ok = np.ones(len(corners), dtype=bool)
    np.logical_and.at(ok, np.concatenate(owner), proven)
    return ok


def validated_geometry(
    vertices: np.ndarray,
    checker,
    cspace,
    max_deviation: float,
    max_tightenings: int = MAX_TIGHTENINGS,
) -> BlendedPath:
    """The blended path through ``vertices`` with every blend valid in ``checker``.

    A failing blend's deviation is halved (from the deviation it had) until it passes,
    at most ``max_tightenings`` times; then its corner is left sharp (a stop). Only
    the arcs are checked here.

    Notes:
        O(T A / r) state checks for A blended corners of total arc length A and T
        tightening rounds (at most ``max_tightenings + 1``, usually 1).
    """
    m = len(vertices)
    dev = np.full(max(0, m - 2), float(max_deviation))
    tries = np.zeros(dev.size, dtype=np.int64)
    return _tightened(vertices, checker, cspace, dev, tries, max_tightenings)


def _tightened(
    vertices: np.ndarray, checker, cspace, dev: np.ndarray, tries: np.ndarray, max_tightenings: int
) -> BlendedPath:
    """:func:`validated_geometry` from the corner deviations ``dev`` and tightening counts
    ``tries`` (both updated in place)."""
    while True:
        geometry = blend_corners(vertices, dev)
        bad = _failing_blends(geometry, checker, cspace)
        if bad.size == 0:
            return geometry
        _tighten(geometry, bad, dev, tries, max_tightenings)


def _tighten(geometry: BlendedPath, bad: np.ndarray, dev: np.ndarray, tries: np.ndarray, max_tightenings: int) -> None:
    """Halve the deviation of the corners ``bad`` (from what they had), or make them sharp
    once they have been tightened ``max_tightenings`` times."""
    tries[bad] += 1
    dev[bad] = np.where(tries[bad] > max_tightenings, 0.0, 0.5 * geometry.deviations[bad])


def _failing_chords(traj: Trajectory, checker, cspace, tolerance: float) -> np.ndarray:
    """Interior corners with a straight motion between two consecutive samples of
    ``traj`` on their arc that is not valid at r and the midpoints (and certified under a
    certified gate): what a controller that interpolates the samples linearly executes.

    A chord between two samples on one line piece lies on a segment of the path (checked
    already). The samples of an arc are spaced for a cubic or quintic interpolation
    within ``tolerance`` of it, so a chord between two of them can leave the arc by more
    (its sagitta, up to a few milliradians): a chord that meets an arc and is farther than
    ``tolerance / 2`` from it at the middle of its time is checked itself (one batch of
    them all); the others stay within the tolerance the arc's own check allows for.
    """
    g, prof = traj.geometry, traj.profile
    if g is None or prof is None or len(traj.times) < 2 or not np.any(g.arc_of_corner >= 0):
        return np.zeros(0, dtype=np.int64)
    interval = np.clip(np.searchsorted(prof.t0, traj.times, side="right") - 1, 0, prof.t0.size - 1)
    piece = prof.piece[interval]
    is_arc = np.r_[0, np.cumsum(g.kind == ARC)]  # arcs among pieces < k: is_arc[k]
    first, last = piece[:-1], piece[1:]
    meets = is_arc[last + 1] - is_arc[first] > 0  # an arc among the pieces first..last
    P = traj.positions
    mid = traj.states_at(0.5 * (traj.times[:-1] + traj.times[1:]))[0]
    sagitta = np.linalg.norm(mid - 0.5 * (P[:-1] + P[1:]), axis=1)
    chords = np.flatnonzero(meets & (sagitta > 0.5 * tolerance))
    if chords.size == 0:
        return np.zeros(0, dtype=np.int64)
    ok = _segments_valid(checker, cspace, P[chords], P[chords + 1])
    corner_of = np.full(g.kind.size, -1, dtype=np.int64)
    corners = np.flatnonzero(g.arc_of_corner >= 0)
    corner_of[g.arc_of_corner[corners]] = corners
    bad: set[int] = set()
    for c in chords[~ok].tolist():
        for k in range(int(first[c]), int(last[c]) + 1):
            if corner_of[k] >= 0:
                bad.add(int(corner_of[k]))
    return np.array(sorted(bad), dtype=np.int64)


def plan_trajectory(
    path: np.ndarray,
    limits: TimingLimits,
    checker,
    cspace=None,
    *,
    max_deviation: float = DEFAULT_MAX_DEVIATION,
    start_velocity: np.ndarray | None = None,
    segments_known_valid: bool = False,
    samples_per_segment: int = 4,
    tolerance: float = INTERPOLATION_TOLERANCE,
    max_tightenings: int = MAX_TIGHTENINGS,
) -> Trajectory:
    """The time-optimal trajectory along ``path`` whose executed curve is valid in ``checker``.

    Continuous joints are unwrapped (:func:`~mpv_planner.planning.trajectory.unwrap_path`),
    corners blended at most ``max_deviation`` from their vertex, every blend checked and
    tightened or dropped (:func:`validated_geometry`), and the result timed
    time-optimally within ``limits`` (:func:`~mpv_planner.planning.trajectory.time_blended`),
    sampled so a controller's cubic or quintic interpolation stays within ``tolerance``
    of the checked curve.

    Args:
        path: (m >= 1, n_free) waypoints over the free joints of ``cspace``
            (``cspace.free_joints``, the columns of a result's ``reduced_path``) [rad or m].
        limits: timing limits of those joints.
        checker: the :class:`~mpv_planner.collision.checker.CollisionChecker` of the
            C-space the trajectory is for.
        cspace: that C-space (default ``checker.cspace``): locked joints are held at their values.
        max_deviation: largest distance of a blend to its vertex [rad], >= 0; 0 stops at
            every vertex.
        start_velocity: (n_free,) the robot's velocity at ``path[0]`` [rad/s or m/s]; the
            path is spliced (:func:`splice_path`) so the trajectory starts with it. None:
            start at rest.
        segments_known_valid: the caller has checked every segment of ``path`` at the
            checker's guarantee (a path returned by the planner); only new geometry
            (blends, splice segments) is checked.
        samples_per_segment: extra samples per straight piece (see ``time_parameterize``).
        tolerance: bound on the controller's interpolation error [rad].
        max_tightenings: halvings of a failing blend before its corner stops.

    Returns:
        The trajectory; ``geometry`` is the checked executed curve.

    Raises:
        TrajectoryError: a bad argument, an invalid segment of ``path`` (when not known
            valid), or a start velocity along which the robot cannot even brake validly.
    """
    cs = checker.cspace if cspace is None else cspace
    dev = _number(max_deviation, "max_deviation", lambda x: x >= 0.0, "a number >= 0 [rad]")
    q = _validate_path(path, limits.dof)
    if q.shape[1] != cs.reduced_dim:
        raise TrajectoryError(
            f"path has {q.shape[1]} joints per waypoint; the C-space has {cs.reduced_dim} free joints "
            f"({', '.join(cs.free_joints)})"
        )
    q = distinct_waypoints(unwrap_path(q, free_continuous_mask(cs)), DUPLICATE_TOLERANCE)
    if not segments_known_valid and len(q) > 1:
        ok = _segments_valid(checker, cs, q[:-1], q[1:])
        if not np.all(ok):
            k = int(np.argmin(ok))
            raise TrajectoryError(f"segment {k} of the path (waypoint {k} to {k + 1}) is not valid in this C-space")
    v0 = None if start_velocity is None else np.asarray(start_velocity, dtype=float).reshape(-1)
    if v0 is not None and float(np.linalg.norm(v0)) > 0.0:
        spliced = splice_path(q, v0, limits, brake_only=len(q) == 1)
        if len(q) == 1 or not np.all(_segments_valid(checker, cs, spliced[:2], spliced[1:3])):
            spliced = splice_path(q, v0, limits, brake_only=True)
            if not _segments_valid(checker, cs, spliced[:1], spliced[1:2])[0]:
                raise TrajectoryError(
                    f"cannot brake validly from velocity {v0.tolist()} at {q[0].tolist()}: the braking motion "
                    "collides or leaves the joint bounds"
                )
        q = distinct_waypoints(spliced, DUPLICATE_TOLERANCE)
    deviation = np.full(max(0, len(q) - 2), dev)
    tries = np.zeros(deviation.size, dtype=np.int64)
    while True:
        geometry = _tightened(q, checker, cs, deviation, tries, max_tightenings)
        traj = time_blended(geometry, limits, samples_per_segment, start_velocity=v0, tolerance=tolerance)
        bad = _failing_chords(traj, checker, cs, tolerance)
        if bad.size == 0:
            return traj
        # the samples a controller may join by straight motions cut into an obstacle
        _tighten(geometry, bad, deviation, tries, max_tightenings)


def urdf_timing_limits(robot, joint_names: Sequence[str], settings: TrajectorySettings) -> TimingLimits:
    """Timing limits of ``joint_names``: their URDF velocity limits and the ``settings``.

    Args:
        robot: the :class:`~mpv_planner.model.robot.RobotModel`.
        joint_names: the joints, in the order of the path's columns.
        settings: velocity scaling and acceleration limit.

    Raises:
        MpvError: an unknown joint, or no joints.
    """
    idx = [robot.joint_index(j) for j in joint_names]
    vel = np.asarray(robot.velocity_limits, dtype=float)[idx]
    return TimingLimits(vel, np.full(len(idx), settings.acceleration_limit), velocity_scaling=settings.velocity_scaling)


def timed_path(
    checker, reduced_path: np.ndarray, settings: TrajectorySettings | None = None, cspace=None
) -> Trajectory:
    """The validated trajectory of a checked path over the free joints of ``cspace``.

    Velocity limits are the robot's URDF limits of the free joints; scaling, acceleration
    limit and corner deviation are those of ``settings`` (default ``TrajectorySettings()``).
    The path's segments are taken as checked (a planner's returned path); the blends are
    checked by ``checker``.

    Args:
        checker: the collision checker of the C-space the path is valid in.
        reduced_path: (m, n_free) waypoints over ``cspace.free_joints`` [rad or m].
        settings: how to time it.
        cspace: that C-space (default ``checker.cspace``).

    Raises:
        MpvError: no free joint, or the path cannot be timed.
    """
    s = settings or TrajectorySettings()
    cs = checker.cspace if cspace is None else cspace
    return plan_trajectory(
        np.asarray(reduced_path, dtype=float),
        urdf_timing_limits(checker.robot, cs.free_joints, s),
        checker,
        cs,
        max_deviation=s.max_deviation,
        segments_known_valid=True,
    )


__all__ = [
    "DEFAULT_MAX_DEVIATION",
    "MAX_TIGHTENINGS",
    "TrajectorySettings",
    "free_continuous_mask",
    "plan_trajectory",
    "splice_path",
    "timed_path",
    "urdf_timing_limits",
    "validated_geometry",
]
