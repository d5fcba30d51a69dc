"""Circular corner blends of bounded deviation: the geometry a timed path executes.

A piecewise-linear joint path cannot be followed at non-zero speed through a corner
(the velocity direction would jump). Kunz & Stilman replace every corner by a circular
arc tangent to both adjacent segments; the robot then follows a path that is
continuously differentiable in arc length and stops nowhere but at the ends and at the
corners that keep no blend. :func:`blend_corners` builds that path as a sequence of
pieces (straight lines and circular arcs) parameterised by C-space arc length ``s``.

Geometry of the blend at vertex ``q_i`` between unit directions ``y1`` (in) and ``y2``
(out) meeting at angle ``alpha``: the arc starts ``l`` before the vertex on the incoming
segment and ends ``l`` after it on the outgoing one, with

    l = min(|seg_in| / 2, |seg_out| / 2, delta sin(alpha/2) / (1 - cos(alpha/2)))

so its largest distance to the vertex, ``R (1 / cos(alpha/2) - 1)`` with radius
``R = l / tan(alpha/2)``, is at most ``delta`` (the corner's deviation bound), and two
neighbouring blends never overlap. A deviation of 0 (or a reversal, alpha = pi) keeps
the sharp corner and makes it a stop: the parameterisation brings the speed to zero
there. Collinear corners need neither.

The positions of a blended path are in the planner's coordinates (continuous joints
unwrapped, see :func:`mpv_planner.planning.trajectory.unwrap_path`); no coordinate is
wrapped here.

References:
    T. Kunz and M. Stilman, "Time-optimal trajectory generation for path following
    with bounded acceleration and velocity", RSS 2012, Sec. IV (circular blends).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.errors import TrajectoryError

LINE, ARC = 0, 1
"""Piece kinds of a :class:`BlendedPath`."""

COLLINEAR_ANGLE = 1e-9
"""Corners turning by less than this [rad] are passed straight, without blend or stop."""
REVERSAL_ANGLE = math.pi - 1e-6
"""Corners turning by more than this [rad] (reversals) are always stops: no arc fits."""
MIN_BLEND_LENGTH = 1e-9
"""Blends shorter than this on each side [rad] are dropped: the corner becomes a stop."""


@dataclass(frozen=True, eq=False)
class BlendedPath:
    """Lines and circular arcs, continuous in position, parameterised by arc length.

    Piece ``k`` covers ``s`` in ``[start[k], start[k] + length[k]]``. A line runs from
    ``p0[k]`` to ``p1[k]``; an arc has centre ``center[k]``, radius ``radius[k]`` and
    the orthonormal in-plane axes ``ex[k]``, ``ey[k]``: its point at ``sigma`` into the
    piece is ``center + R (cos(sigma/R) ex + sin(sigma/R) ey)``.
    """

    kind: np.ndarray
    """(K,) :data:`LINE` or :data:`ARC` per piece."""
    start: np.ndarray
    """(K,) arc length at the start of each piece [rad]."""
    length: np.ndarray
    """(K,) arc length of each piece [rad], positive."""
    p0: np.ndarray
    """(K, n) start point of each piece [rad or m]."""
    p1: np.ndarray
    """(K, n) end point of each piece [rad or m]."""
    center: np.ndarray
    """(K, n) arc centre (lines: zeros)."""
    radius: np.ndarray
    """(K,) arc radius [rad] (lines: inf)."""
    ex: np.ndarray
    """(K, n) unit vector from the centre to the arc start (lines: zeros)."""
    ey: np.ndarray
    """(K, n) unit tangent at the arc start; the line direction for lines."""
    stop_before: np.ndarray
    """(K,) bool: the speed must be zero at the start of the piece (a sharp corner)."""
    vertices: np.ndarray
    """(m, n) the waypoints the path was blended from (duplicates dropped)."""
    deviations: np.ndarray
    """(m - 2,) largest distance of each blend to its vertex [rad]; 0 for sharp or
    collinear corners."""
    stops: np.ndarray
    """(m - 2,) bool: the interior vertex is a sharp corner where the motion stops."""
    arc_of_corner: np.ndarray
    """(m - 2,) index of the arc piece blending each interior vertex; -1 without blend."""

    @property
    def total_length(self) -> float:
        """Arc length of the whole path [rad]."""
        return float(self.start[-1] + self.length[-1]) if self.kind.size else 0.0

    @property
    def dof(self) -> int:
        """Number of joints n."""
        return int(self.vertices.shape[1])

    def piece_at(self, s: np.ndarray) -> np.ndarray:
        """Index of the piece holding each arc length ``s`` (the later one at a junction)."""
        k = np.searchsorted(self.start, np.asarray(s, dtype=float), side="right") - 1
        return np.clip(k, 0, max(0, self.kind.size - 1))

    def evaluate(self, k: np.ndarray, sigma: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, unit tangent and curvature vector at ``sigma`` into pieces ``k``.

        Args:
            k: (B,) piece indices.
            sigma: (B,) arc length from the start of each piece [rad], in [0, length].

        Returns:
            ``(f, f1, f2)``, each (B, n): the point, df/ds and d2f/ds2.
        """
        k = np.asarray(k, dtype=np.int64).reshape(-1)
        L = self.length[k]
        sigma = np.clip(np.asarray(sigma, dtype=float).reshape(-1), 0.0, L)
        # arc lengths within rounding of a piece's ends are its ends (a vertex is exact)
        snap = 1e-12 * np.maximum(1.0, L)
        sigma = np.where(sigma > L - snap, L, np.where(sigma < snap, 0.0, sigma))
        n = self.dof
        f = np.empty((k.size, n))
        f1 = np.empty((k.size, n))
        f2 = np.zeros((k.size, n))
        line = self.kind[k] == LINE
        if np.any(line):
            kl = k[line]
            t = (sigma[line] / self.length[kl])[:, None]
            # (1 - t) p0 + t p1 hits both ends exactly (a vertex is an exact sample)
            f[line] = (1.0 - t) * self.p0[kl] + t * self.p1[kl]
            f1[line] = self.ey[kl]
        arc = ~line
        if np.any(arc):
            ka = k[arc]
            R = self.radius[ka][:, None]
            th = (sigma[arc][:, None]) / R
            c, s = np.cos(th), np.sin(th)
            f[arc] = self.center[ka] + R * (c * self.ex[ka] + s * self.ey[ka])
            f1[arc] = -s * self.ex[ka] + c * self.ey[ka]
            f2[arc] = -(c * self.ex[ka] + s * self.ey[ka]) / R
        return f, f1, f2

    def positions(self, s: np.ndarray) -> np.ndarray:
        """Points at arc lengths ``s`` (B,) [rad]: (B, n)."""
        s = np.asarray(s, dtype=float).reshape(-1)
        k = self.piece_at(s)
        return self.evaluate(k, s - self.start[k])[0]


def distinct_waypoints(path: np.ndarray, tolerance: float) -> np.ndarray:
    """Waypoints with each one within ``tolerance`` (max-abs) of the previous kept one dropped.

    If the last waypoint is such a near-duplicate, it replaces the previous kept one, so
    the path still ends exactly at the goal.
    """
    q = np.asarray(path, dtype=float)
    kept = [0]
    for k in range(1, q.shape[0]):
        if np.max(np.abs(q[k] - q[kept[-1]])) > tolerance:
            kept.append(k)
    last = q.shape[0] - 1
    if kept[-1] != last and len(kept) > 1 and np.max(np.abs(q[last] - q[kept[-2]])) > tolerance:
        kept[-1] = last
    return q[kept]


def corner_angles(vertices: np.ndarray) -> np.ndarray:
    """Turning angle at every interior vertex (m - 2,) [rad], in [0, pi]."""
    d = np.diff(vertices, axis=0)
    y = d / np.linalg.norm(d, axis=1, keepdims=True)
    cos = np.clip(np.einsum("ij,ij->i", y[:-1], y[1:]), -1.0, 1.0)
    # the half-angle from the chord of the two unit vectors: accurate near 0 and pi
    chord = np.linalg.norm(y[1:] - y[:-1], axis=1)
    return np.where(cos > 0.0, 2.0 * np.arcsin(np.clip(chord / 2.0, 0.0, 1.0)), np.arccos(cos))


def blend_corners(vertices: np.ndarray, max_deviation: np.ndarray | float) -> BlendedPath:
    """The blended path through distinct ``vertices`` with per-corner deviation bounds.

    Args:
        vertices: (m >= 1, n) waypoints, consecutive ones distinct
            (:func:`distinct_waypoints`) [rad or m].
        max_deviation: bound on each blend's distance to its vertex [rad], one value for
            all corners or (m - 2,) values; 0 keeps the sharp corner (a stop).

    Returns:
        The blended path; a single vertex gives a path with no pieces.

    Raises:
        TrajectoryError: a deviation that is negative or not finite, or of the wrong length.

    Notes:
        O(m n) time and memory (Kunz & Stilman, Sec. IV).
    """
    q = np.asarray(vertices, dtype=float)
    m, n = q.shape
    corners = max(0, m - 2)
    dev = np.broadcast_to(np.asarray(max_deviation, dtype=float), (corners,)).copy() if corners else np.zeros(0)
    if np.ndim(max_deviation) and np.size(max_deviation) != corners:
        raise TrajectoryError(f"max_deviation has {np.size(max_deviation)} values for {corners} corners")
    if not np.all(np.isfinite(dev) & (dev >= 0.0)):
        bad = dev[~(np.isfinite(dev) & (dev >= 0.0))][0]
        raise TrajectoryError(f"max_deviation must be finite and >= 0 [rad], got {bad!r}")
    kinds: list[int] = []
    starts: list[float] = []
    lengths: list[float] = []
    p0s: list[np.ndarray] = []
    p1s: list[np.ndarray] = []
    centers: list[np.ndarray] = []
    radii: list[float] = []
    exs: list[np.ndarray] = []
    eys: list[np.ndarray] = []
    stop_flags: list[bool] = []
    zero = np.zeros(n)
    s_now = 0.0
    pending_stop = False  # the start speed is the timing's (follow_path's start_speed)

    def add(kind: int, length: float, a: np.ndarray, b: np.ndarray, c: np.ndarray, R: float, ex, ey) -> None:
        nonlocal s_now, pending_stop
        kinds.append(kind)
        starts.append(s_now)
        lengths.append(length)
        p0s.append(a)
        p1s.append(b)
        centers.append(c)
        radii.append(R)
        exs.append(ex)
        eys.append(ey)
        stop_flags.append(pending_stop)
        pending_stop = False
        s_now += length

    if m < 2:
        empty = np.zeros((0, n))
        return BlendedPath(
            np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0), empty, empty, empty, np.zeros(0),
            empty, empty, np.zeros(0, dtype=bool), q.copy(), np.zeros(0), np.zeros(0, dtype=bool),
            np.zeros(0, dtype=np.int64),
        )  # fmt: skip
    seg = np.diff(q, axis=0)
    seg_len = np.linalg.norm(seg, axis=1)
    y = seg / seg_len[:, None]
    alpha = corner_angles(q)
    deviations = np.zeros(corners)
    stops = np.zeros(corners, dtype=bool)
    arc_of_corner = np.full(corners, -1, dtype=np.int64)
    blend_len = np.zeros(m)  # l at each vertex (0 at the ends and at sharp corners)
    for i in range(1, m - 1):
        a = float(alpha[i - 1])
        if a < COLLINEAR_ANGLE:
            continue
        half = 0.5 * a
        l = 0.0
        if a <= REVERSAL_ANGLE and dev[i - 1] > 0.0:
            # delta sin(a/2) / (1 - cos(a/2)), with 1 - cos(x) = 2 sin^2(x/2) for accuracy
            by_dev = dev[i - 1] * math.sin(half) / (2.0 * math.sin(0.5 * half) ** 2)
            l = min(0.5 * seg_len[i - 1], 0.5 * seg_len[i], by_dev)
        if l < MIN_BLEND_LENGTH:
            stops[i - 1] = True
            continue
        blend_len[i] = l
    point = q[0]
    for i in range(1, m):
        # line from the previous blend's end to this vertex's blend start (or the vertex)
        end = q[i] - blend_len[i] * y[i - 1] if blend_len[i] > 0.0 else q[i]
        if i == m - 1:
            end = q[i]
        length = float(np.linalg.norm(end - point))
        if length > 0.0:
            add(LINE, length, point, end, zero, math.inf, zero, y[i - 1])
        point = end
        if i == m - 1:
            break
        if blend_len[i] > 0.0:
            a = float(alpha[i - 1])
            l = float(blend_len[i])
            R = l / math.tan(0.5 * a)
            bis = y[i] - y[i - 1]
            center = q[i] + bis / np.linalg.norm(bis) * (R / math.cos(0.5 * a))
            ex = point - center
            ey = y[i - 1].copy()
            ex = ex - np.dot(ex, ey) * ey  # exactly orthogonal to the tangent, against rounding
            ex = ex / np.linalg.norm(ex)
            arc_end = q[i] + l * y[i]
            arc_of_corner[i - 1] = len(kinds)
            add(ARC, a * R, point, arc_end, center, R, ex, ey)
            deviations[i - 1] = l * math.tan(0.25 * a)  # R (1 / cos(a/2) - 1), accurately
            point = arc_end
        elif stops[i - 1]:
            pending_stop = True
    return BlendedPath(
        kind=np.array(kinds, dtype=np.int64),
        start=np.array(starts),
        length=np.array(lengths),
        p0=np.array(p0s).reshape(-1, n),
        p1=np.array(p1s).reshape(-1, n),
        center=np.array(centers).reshape(-1, n),
        radius=np.array(radii),
        ex=np.array(exs).reshape(-1, n),
        ey=np.array(eys).reshape(-1, n),
        stop_before=np.array(stop_flags, dtype=bool),
        vertices=q.copy(),
        deviations=deviations,
        stops=stops,
        arc_of_corner=arc_of_corner,
    )


def arc_states(path: BlendedPath, corner: int, step: float) -> np.ndarray:
    """States on the blend of interior vertex ``corner`` (0-based among the m - 2).

    The states are at most ``step`` apart along the arc, ends included, followed by the
    points halfway (in arc length) between consecutive ones: together at most
    ``step / 2`` apart, all exactly on the arc. Empty (0, n) for a corner without blend.
    """
    k = int(path.arc_of_corner[corner])
    if k < 0:
        return np.zeros((0, path.dof))
    L = float(path.length[k])
    count = max(1, int(math.ceil(L / step)))
    sigma = np.linspace(0.0, L, count + 1)
    mids = 0.5 * (sigma[:-1] + sigma[1:])
    ks = np.full(sigma.size + mids.size, k)
    return path.evaluate(ks, np.concatenate([sigma, mids]))[0]


def executed_polyline(path: BlendedPath, step: float) -> np.ndarray:
    """The executed curve as a polyline: lines by their ends, arcs sampled at most ``step`` apart.

    Every state lies exactly on the executed curve; consecutive states are at most
    ``step`` apart along arcs (a chord of an arc of radius R and length ``step`` is
    within ``step^2 / (8 R)`` of it).
    """
    if path.kind.size == 0:
        return path.vertices.copy()
    out = [path.p0[:1]]
    for k in range(path.kind.size):
        if path.kind[k] == ARC:
            count = max(1, int(math.ceil(float(path.length[k]) / step)))
            sigma = np.linspace(0.0, float(path.length[k]), count + 1)[1:]
            out.append(path.evaluate(np.full(sigma.size, k), sigma)[0])
        else:
            out.append(path.p1[k : k + 1])
    return np.concatenate(out)


__all__ = [
    "ARC",
    "LINE",
    "BlendedPath",
    "arc_states",
    "blend_corners",
    "corner_angles",
    "distinct_waypoints",
    "executed_polyline",
]
