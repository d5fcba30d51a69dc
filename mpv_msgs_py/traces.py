"""Path traces as ``visualization_msgs/MarkerArray`` (``~/markers``), for RViz and Foxglove.

One LINE_STRIP per end-effector trace in namespace ``ranked_paths`` (id = rank), the
active path again, thicker and green, in namespace ``active_path`` (id = its rank),
preceded by a DELETEALL so stale traces vanish.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point
from visualization_msgs.msg import Marker, MarkerArray

from mpv_msgs_py.markers import color, delete_all_marker, header_marker
from mpv_planner.errors import MessageError

RANKED_PATHS_NS = "ranked_paths"
"""Default marker namespace of ranked path traces."""
ACTIVE_PATH_NS = "active_path"
"""Marker namespace of the active path trace."""
RANKED_PATH_WIDTH = 0.004
"""Line width of ranked path traces [m]."""
ACTIVE_PATH_WIDTH = 0.012
"""Line width of the active path trace [m]."""
ACTIVE_PATH_COLOR = (0.1, 0.9, 0.2, 1.0)
"""RGBA of the active path trace."""


def _trace(trace: object, k: int) -> np.ndarray:
    try:
        arr = np.array(trace, dtype=float)
    except (TypeError, ValueError) as e:
        raise MessageError(f"trace {k} must be an (m, 3) array of numbers") from e
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.shape[0] < 1:
        raise MessageError(f"trace {k} must have shape (m >= 1, 3), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise MessageError(f"trace {k} must be finite")
    return arr


def simplify_trace(trace: Sequence[Sequence[float]] | np.ndarray, tolerance: float) -> np.ndarray:
    """The trace with the points dropped that a LINE_STRIP does not need (Ramer-Douglas-Peucker).

    Keeps the first and the last point and, recursively, the point farthest from the
    segment between two kept points while it is more than ``tolerance`` away, so every
    dropped point lies within ``tolerance`` of the simplified polyline. Path traces are
    densified for forward kinematics, not for drawing: most of their points sit on
    nearly straight stretches, and every point costs a ``Point`` message to build and
    to serialise on each ``~/markers`` publication.

    Args:
        trace: (m >= 1, 3) positions [m].
        tolerance: largest distance [m] of a dropped point from the result; 0 drops
            only points exactly on the line between their kept neighbours.

    Returns:
        The kept points, in order, as a new (k, 3) array (k <= m).

    Raises:
        MessageError: a trace that is not (m >= 1, 3) finite, or a negative or
            non-finite tolerance.
    """
    pts = _trace(trace, 0)
    if (
        isinstance(tolerance, bool)
        or not isinstance(tolerance, (int, float, np.floating, np.integer))
        or not math.isfinite(tolerance)
        or tolerance < 0
    ):
        raise MessageError(f"trace tolerance must be a finite number >= 0 [m], got {tolerance!r}")
    n = len(pts)
    keep = np.zeros(n, dtype=bool)
    keep[[0, -1]] = True
    every = np.arange(n)
    while n > 2:
        # All segments between kept points at once (one pass per recursion level): a
        # point-by-point recursion costs ~20 small numpy calls per kept point.
        kept = np.flatnonzero(keep)
        seg = np.minimum(np.searchsorted(kept, every, side="right") - 1, len(kept) - 2)
        a = pts[kept[seg]]
        ab = pts[kept[seg + 1]] - a
        rel = pts - a
        den = np.einsum("ij,ij->i", ab, ab)
        t = np.clip(np.einsum("ij,ij->i", rel, ab) / np.where(den > 0.0, den, 1.0), 0.0, 1.0)
        dist = np.linalg.norm(rel - t[:, None] * ab, axis=1)
        dist[keep] = -1.0
        order = np.lexsort((-dist, seg))  # per segment, farthest point first
        first = np.ones(n, dtype=bool)
        first[1:] = seg[order][1:] != seg[order][:-1]
        farthest = order[first]
        split = farthest[dist[farthest] > tolerance]
        if split.size == 0:
            break
        keep[split] = True
    return pts[keep]


def _rank_color(k: int, count: int) -> tuple[float, float, float, float]:
    """Best rank blue, worst grey-violet."""
    f = 0.0 if count <= 1 else k / (count - 1)
    return (0.2 + 0.4 * f, 0.4 - 0.1 * f, 1.0 - 0.4 * f, 0.8 - 0.4 * f)


def _line_strip(
    frame: str,
    stamp: Time | None,
    ns: str,
    id: int,
    points: np.ndarray,  # noqa: A002
    width: float,
    rgba: Sequence[float],
) -> Marker:
    m = header_marker(frame, stamp)
    m.ns, m.id = ns, int(id)
    m.type = Marker.LINE_STRIP
    m.action = Marker.ADD
    m.scale.x = float(width)
    m.color = color(rgba)
    m.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in points]
    return m


def create_path_markers(
    traces: Sequence[np.ndarray],
    frame: str,
    active: int | None = None,
    ns: str = RANKED_PATHS_NS,
    stamp: Time | None = None,
) -> MarkerArray:
    """End-effector traces of ranked paths as LINE_STRIP markers.

    The array starts with a DELETEALL marker (so traces of an earlier, longer ranking
    vanish), then one LINE_STRIP per trace in namespace ``ns`` with id = rank
    (thin, coloured from blue for rank 0 to grey for the last), then, if ``active`` is
    given, that trace again in namespace ``"active_path"`` with id = its rank, thicker
    and green.

    Args:
        traces: per ranked path, the (m, 3) end-effector positions [m] in ``frame``.
        frame: ``header.frame_id``.
        active: rank (index into ``traces``) of the path being executed, or None.
        ns: namespace of the ranked traces (must differ from ``"active_path"``).
        stamp: header stamp; None gives a zero stamp.

    Returns:
        The array.

    Raises:
        MessageError: for a trace that is not (m >= 1, 3) finite, an ``active`` index
            out of range, or ``ns`` equal to ``"active_path"``.
    """
    arrays = [_trace(t, k) for k, t in enumerate(traces)]
    if ns == ACTIVE_PATH_NS or not isinstance(ns, str):
        raise MessageError(f"ranked path namespace must be a string other than {ACTIVE_PATH_NS!r}, got {ns!r}")
    if active is not None and (
        isinstance(active, bool) or not isinstance(active, (int, np.integer)) or not 0 <= active < len(arrays)
    ):
        raise MessageError(f"active path must be None or a rank in [0, {len(arrays) - 1}], got {active!r}")
    markers = [delete_all_marker(frame, stamp)]
    for k, pts in enumerate(arrays):
        markers.append(_line_strip(frame, stamp, ns, k, pts, RANKED_PATH_WIDTH, _rank_color(k, len(arrays))))
    if active is not None:
        a = int(active)
        markers.append(_line_strip(frame, stamp, ACTIVE_PATH_NS, a, arrays[a], ACTIVE_PATH_WIDTH, ACTIVE_PATH_COLOR))
    out = MarkerArray()
    out.markers = markers
    return out


def _points(m: Marker) -> np.ndarray:
    return np.array([[p.x, p.y, p.z] for p in m.points], dtype=float).reshape(len(m.points), 3)


def read_path_markers(msg: MarkerArray, ns: str = RANKED_PATHS_NS) -> list[np.ndarray]:
    """The ranked traces of a :func:`create_path_markers` array, in id (rank) order.

    Markers of other namespaces (``"active_path"``), DELETE/DELETEALL markers and
    other types are skipped.

    Args:
        msg: the array.
        ns: namespace of the ranked traces.

    Returns:
        One (m, 3) array per LINE_STRIP in ``ns``, sorted by id.

    Raises:
        MessageError: if an id appears twice in ``ns``.
    """
    found: dict[int, np.ndarray] = {}
    for m in msg.markers:
        if m.ns == ns and m.action == Marker.ADD and m.type == Marker.LINE_STRIP:
            if m.id in found:
                raise MessageError(f"path marker (ns={ns!r}, id={m.id}) appears twice")
            found[m.id] = _points(m)
    return [found[i] for i in sorted(found)]


def read_active_path(msg: MarkerArray) -> tuple[int, np.ndarray] | None:
    """The active trace of a :func:`create_path_markers` array.

    Args:
        msg: the array.

    Returns:
        ``(rank, (m, 3) trace)`` of the LINE_STRIP in namespace ``"active_path"``
        (the last one if several), or None when there is none.
    """
    result = None
    for m in msg.markers:
        if m.ns == ACTIVE_PATH_NS and m.action == Marker.ADD and m.type == Marker.LINE_STRIP:
            result = (int(m.id), _points(m))
    return result


__all__ = [
    "ACTIVE_PATH_COLOR",
    "ACTIVE_PATH_NS",
    "ACTIVE_PATH_WIDTH",
    "RANKED_PATHS_NS",
    "RANKED_PATH_WIDTH",
    "create_path_markers",
    "read_active_path",
    "read_path_markers",
    "simplify_trace",
]
