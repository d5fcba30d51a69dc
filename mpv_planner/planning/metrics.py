"""Path quality metrics of the paper's Section VI.

All functions work on paths given as configuration arrays ``(L, d)`` [rad or m] and
accept the C-space metric as a broadcasting ``distance(a, b)`` callable (default
Euclidean; pass ``ConfigurationSpace.distance`` to wrap continuous joints). Where the
direction of a segment matters (smoothness) or a segment is densified (Hausdorff), a
``difference(a, b) -> b - a`` / ``interpolate(a, b, t)`` callable plays the same role.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from mpv_planner.errors import ConfigurationError, PlanningError
from mpv_planner.planning.diverse import Distance, euclidean, pairwise_distances

__all__ = [
    "PathMetrics",
    "path_cost",
    "path_nodes",
    "densify",
    "hausdorff",
    "smoothness",
    "min_clearance",
    "reconfigurations",
    "path_metrics",
]

Difference = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""``difference(a, b)``: the displacement ``b - a`` (continuous joints wrapped)."""

Interpolate = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``interpolate(a, b, t)``: ``a + t (b - a)`` for t of shape (k,), returns (k, d); ``a``
and ``b`` are (d,) configurations or (k, d) rows, one per entry of ``t``."""

_MIN_SEGMENT = 1e-12
"""Segments shorter than this [rad or m] count as zero-length in :func:`smoothness`."""


class PathMetrics(NamedTuple):
    """Section VI metrics of one path."""

    cost: float
    """C-space length: sum of distances between consecutive configurations [rad]."""
    nodes: int
    """Number of configurations (path nodes)."""
    hausdorff: float
    """Symmetric Hausdorff distance to the initial path [rad]; NaN without one."""
    clearance: float
    """Minimum clearance along the path [m]; NaN when clearances were not given."""
    smoothness: float
    """Sum of turning angles between consecutive segments [rad]."""
    reconfigurations: int | None
    """``nodes - nodes(initial path)``; None without an initial path."""


def _configs(path: ArrayLike, what: str = "path", allow_empty: bool = True) -> np.ndarray:
    x = np.asarray(path, dtype=np.float64)
    if x.size == 0 and allow_empty:
        return x.reshape(0, x.shape[-1] if x.ndim == 2 else 0)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2:
        raise ConfigurationError(f"{what} must be an (L, d) array of configurations, got shape {x.shape}")
    if len(x) == 0 and not allow_empty:
        raise ConfigurationError(f"{what} must contain at least one configuration")
    if not np.all(np.isfinite(x)):
        raise ConfigurationError(f"{what} contains NaN or infinite coordinates")
    return x


def _linear(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    return a + t[:, None] * (b - a)


def path_cost(path_configs: ArrayLike, distance: Distance | None = None) -> float:
    """Path cost: C-space length of a polyline.

    Args:
        path_configs: ``(L, d)`` configurations [rad or m].
        distance: broadcasting metric; default Euclidean.

    Returns:
        Sum of distances between consecutive configurations [rad or m]; 0 for L < 2.

    Raises:
        ConfigurationError: on a bad shape or non-finite coordinates.
    """
    x = _configs(path_configs)
    if len(x) < 2:
        return 0.0
    return float(np.sum((distance or euclidean)(x[:-1], x[1:])))


def path_nodes(path: Sequence[object] | np.ndarray) -> int:
    """Number of nodes (configurations) of a path given as node ids or configurations."""
    return int(len(path))


def densify(
    path_configs: ArrayLike,
    resolution: float,
    distance: Distance | None = None,
    interpolate: Interpolate | None = None,
) -> np.ndarray:
    """Resample a polyline so that consecutive points are at most ``resolution`` apart.

    Args:
        path_configs: ``(L, d)`` configurations [rad or m].
        resolution: maximum step [rad or m], > 0.
        distance: broadcasting metric; default Euclidean.
        interpolate: ``interpolate(a, b, t)`` over rows (:data:`Interpolate`); default
            linear ``a + t (b - a)``.

    Returns:
        ``(L', d)`` configurations containing every original vertex, in order.

    Raises:
        ConfigurationError: on a bad path or a non-positive resolution.

    Notes:
        O(L') time and memory.
    """
    x = _configs(path_configs)
    res = float(resolution)
    if not (math.isfinite(res) and res > 0):
        raise ConfigurationError(f"resolution must be a finite step > 0, got {resolution}")
    if len(x) < 2:
        return x.copy()
    interp = interpolate or _linear
    seg = np.asarray((distance or euclidean)(x[:-1], x[1:]), dtype=np.float64)
    steps = np.maximum(1, np.ceil(seg / res).astype(np.int64))
    # every segment's points in one interpolation: segment i's k points at j / k, j < k
    seg_of = np.repeat(np.arange(len(steps)), steps)
    first = np.cumsum(steps) - steps
    t = (np.arange(seg_of.size) - first[seg_of]) / steps[seg_of]
    pts = np.asarray(interp(x[seg_of], x[seg_of + 1], t), dtype=np.float64).reshape(seg_of.size, -1)
    return np.concatenate([pts, x[-1:]], axis=0)


def hausdorff(
    P: ArrayLike,
    Q: ArrayLike,
    distance: Distance | None = None,
    resolution: float | None = None,
    interpolate: Interpolate | None = None,
) -> float:
    """Symmetric Hausdorff distance between two paths (the paper's Table III).

    ``max(max_p min_q d(p, q), max_q min_p d(p, q))`` over the vertices of both paths,
    after densifying both polylines at ``resolution`` when it is given (then the value
    approximates the continuous Hausdorff distance of the polylines to within about
    resolution / 2).

    Args:
        P: ``(m, d)`` configurations [rad or m].
        Q: ``(n, d)`` configurations, same d.
        distance: broadcasting metric; default Euclidean.
        resolution: optional densification step [rad or m], > 0.
        interpolate: interpolation for densifying; default linear.

    Returns:
        The distance [rad or m].

    Raises:
        ConfigurationError: on empty paths, NaN, mismatched dimensions or a bad
            resolution.

    Notes:
        O(m' n') for the densified sizes, vectorised. Paper Section VI, [37].
    """
    p = _configs(P, "P", allow_empty=False)
    q = _configs(Q, "Q", allow_empty=False)
    if p.shape[1] != q.shape[1]:
        raise ConfigurationError(f"P and Q must have the same dimension, got {p.shape[1]} and {q.shape[1]}")
    if resolution is not None:
        p = densify(p, resolution, distance, interpolate)
        q = densify(q, resolution, distance, interpolate)
    d = pairwise_distances(p, q, distance)
    return float(max(d.min(axis=1).max(), d.min(axis=0).max()))


def smoothness(path_configs: ArrayLike, difference: Difference | None = None) -> float:
    """Sum of turning angles between consecutive segments.

    Zero-length segments (shorter than 1e-12) are skipped, so a repeated
    configuration does not count as a turn.

    Args:
        path_configs: ``(L, d)`` configurations [rad or m].
        difference: ``difference(a, b) -> b - a`` broadcasting over rows; default plain
            subtraction (pass ``ConfigurationSpace.difference`` to wrap joints).

    Returns:
        Total turning [rad]: 0 for a straight line, pi/2 for a right-angle turn, pi for
        a reversal.

    Raises:
        ConfigurationError: on a bad shape or non-finite coordinates.

    Notes:
        O(L d). The angle between u and v is ``2 atan2(| |v| u - |u| v |, | |v| u + |u| v |)``,
        accurate for angles near 0 and pi (unlike arccos of the cosine).
    """
    x = _configs(path_configs)
    if len(x) < 3:
        return 0.0
    seg = np.asarray(difference(x[:-1], x[1:]) if difference else x[1:] - x[:-1], dtype=np.float64)
    length = np.linalg.norm(seg, axis=1)
    keep = length > _MIN_SEGMENT
    seg, length = seg[keep], length[keep]
    if len(seg) < 2:
        return 0.0
    u, v = seg[:-1], seg[1:]
    lu, lv = length[:-1, None], length[1:, None]
    a = np.linalg.norm(lv * u - lu * v, axis=1)
    b = np.linalg.norm(lv * u + lu * v, axis=1)
    return float(np.sum(2.0 * np.arctan2(a, b)))


def min_clearance(clearances: ArrayLike) -> float:
    """Minimum clearance along a path.

    Args:
        clearances: clearance per path configuration [m] (any shape).

    Returns:
        The minimum [m]; NaN for an empty path (no configuration, no clearance).

    Raises:
        ConfigurationError: when a clearance is NaN.
    """
    c = np.asarray(clearances, dtype=np.float64).reshape(-1)
    if c.size == 0:
        return math.nan
    if np.any(np.isnan(c)):
        raise ConfigurationError("clearances contain NaN")
    return float(c.min())


def reconfigurations(new_path: Sequence[object] | np.ndarray, initial_path: Sequence[object] | np.ndarray) -> int:
    """Reconfigurations of Definition 1 / Table II: ``|nodes(p')| - |nodes(p)|``.

    Args:
        new_path: re-planned path (node ids or configurations).
        initial_path: initial path (node ids or configurations).

    Returns:
        Number of extra nodes (negative when the new path is shorter in nodes).
    """
    return int(len(new_path)) - int(len(initial_path))


def path_metrics(
    path_configs: ArrayLike,
    initial_path: ArrayLike | None = None,
    clearances: ArrayLike | None = None,
    distance: Distance | None = None,
    difference: Difference | None = None,
    resolution: float | None = None,
    interpolate: Interpolate | None = None,
) -> PathMetrics:
    """All Section VI metrics of a path.

    Args:
        path_configs: ``(L, d)`` configurations of the path [rad or m].
        initial_path: optional ``(L0, d)`` configurations of the initial path, for the
            Hausdorff distance and the reconfigurations.
        clearances: optional clearance per configuration of the path [m].
        distance: broadcasting metric; default Euclidean.
        difference: displacement for smoothness; default subtraction.
        resolution: optional densification step for the Hausdorff distance [rad or m].
        interpolate: interpolation for densifying; default linear.

    Returns:
        :class:`PathMetrics`.

    Raises:
        ConfigurationError: on bad configurations (see the individual metrics).
        PlanningError: when the path is empty but an initial path is given.
    """
    x = _configs(path_configs)
    if initial_path is not None:
        x0 = _configs(initial_path, "initial_path")
        if len(x) == 0 or len(x0) == 0:
            raise PlanningError("cannot compare an empty path with the initial path")
        h = hausdorff(x, x0, distance, resolution, interpolate)
        r: int | None = reconfigurations(x, x0)
    else:
        h, r = math.nan, None
    return PathMetrics(
        cost=path_cost(x, distance),
        nodes=path_nodes(x),
        hausdorff=h,
        clearance=min_clearance(clearances) if clearances is not None else math.nan,
        smoothness=smoothness(x, difference),
        reconfigurations=r,
    )
