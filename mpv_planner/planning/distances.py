"""Distances between a path and a reference polyline in the C-space metric, each once.

Continuous joints are measured along the shorter arc, as the checker moves. Every
distance here runs in the compiled kernels of :mod:`mpv_planner.kernels.search`; the
paper's Section VI metrics between vertex sets (:func:`mpv_planner.planning.metrics.hausdorff`)
are the measures of the experiments, not of recovery.
"""

from __future__ import annotations

import numpy as np

from mpv_planner.kernels import search as kernels
from mpv_planner.model.cspace import ConfigurationSpace, wrap_angle
from mpv_planner.planning.metrics import densify

__all__ = [
    "FRECHET_STEPS",
    "directed_hausdorff",
    "distance_to_polyline",
    "frechet",
    "nearest_point",
    "nearest_points",
    "path_deviation",
    "resampled_frechet",
    "segment_distances",
]

FRECHET_STEPS = 4
"""The Fréchet distance of a recovery is taken between the paths resampled at this many
checker resolutions (coarser than the deviation's: the Fréchet table is quadratic)."""


def _rows(X: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(np.atleast_2d(np.asarray(X, dtype=float)))


def _polyline_nearest(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> tuple[np.ndarray, ...]:
    """:func:`kernels.polyline_nearest` of ``X`` (K, n) and ``Y`` (m >= 2, n) in ``cs``'s metric."""
    return kernels.polyline_nearest(_rows(X), _rows(Y), cs.continuous)


def _points(cs: ConfigurationSpace, Y: np.ndarray, seg: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The points at parameters ``t`` of the segments Y[seg] -> Y[seg + 1], continuous joints wrapped."""
    out = Y[seg] + t[:, None] * cs.difference(Y[seg], Y[seg + 1])
    if np.any(cs.continuous):
        out[:, cs.continuous] = wrap_angle(out[:, cs.continuous])
    return out


def distance_to_polyline(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Distance [rad] of each configuration of ``X`` (K, n) to the polyline ``Y`` (m, n).

    Notes:
        O(K m n), compiled (:func:`kernels.polyline_nearest`).
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    Y = np.atleast_2d(np.asarray(Y, dtype=float))
    if len(Y) == 1:
        return cs.distance(X, Y[0])
    return _polyline_nearest(cs, X, Y)[0]


def directed_hausdorff(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> float:
    """``max over x in X of the distance of x to the polyline Y`` [rad].

    Notes:
        O(K m n) at worst, compiled (:func:`kernels.directed_hausdorff`: a row's scan
        stops at the first segment nearer than the running maximum). Minimum and
        maximum are exact in floating point, so the value is the largest entry of
        :func:`distance_to_polyline` bit for bit.
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    Y = np.atleast_2d(np.asarray(Y, dtype=float))
    if len(Y) == 1:
        return float(cs.distance(X, Y[0]).max())
    return float(kernels.directed_hausdorff(_rows(X), _rows(Y), cs.continuous))


def path_deviation(cs: ConfigurationSpace, path: np.ndarray, reference: np.ndarray, resolution: float) -> float:
    """Symmetric Hausdorff distance between two polylines [rad]: the deviation of a recovery.

    Each polyline is densified at ``resolution`` and measured against the other one's
    segments, so the value is within resolution / 2 of the continuous Hausdorff
    distance of the polylines.

    Notes:
        O((m' k + k' m) n) for densified sizes m', k' and vertex counts m, k, instead of
        O(m' k' n) between the densified point sets.
    """
    a = directed_hausdorff(cs, densify(path, resolution, cs.distance, cs.interpolate), reference)
    return max(a, directed_hausdorff(cs, densify(reference, resolution, cs.distance, cs.interpolate), path))


def resampled_frechet(cs: ConfigurationSpace, A: np.ndarray, B: np.ndarray, step: float) -> float:
    """Discrete Fréchet distance [rad] of two polylines resampled at most ``step`` apart.

    Within ``step`` / 2 of the continuous Fréchet distance of the polylines, so paths
    with different vertex counts compare by their geometry.

    Notes:
        O(m' k' n) time, O(k') memory for resampled sizes m', k', compiled
        (:func:`kernels.discrete_frechet`, Eiter and Mannila).
    """
    return float(
        kernels.discrete_frechet(
            _rows(densify(A, step, cs.distance, cs.interpolate)),
            _rows(densify(B, step, cs.distance, cs.interpolate)),
            cs.continuous,
        )
    )


def frechet(cs: ConfigurationSpace, path: np.ndarray, reference: np.ndarray, resolution: float) -> float:
    """Discrete Fréchet distance [rad] of two polylines, both resampled at
    :data:`FRECHET_STEPS` times ``resolution`` (:func:`resampled_frechet`): the Fréchet
    distance of a recovery."""
    return resampled_frechet(cs, path, reference, FRECHET_STEPS * resolution)


def nearest_point(cs: ConfigurationSpace, Y: np.ndarray, x: np.ndarray) -> tuple[int, np.ndarray]:
    """The point of the polyline ``Y`` nearest ``x``: ``(i, p)`` with p on segment Y[i] -> Y[i + 1].

    Ties go to the earliest segment. A one-state polyline gives ``(0, Y[0])``.
    """
    if len(Y) == 1:
        return 0, Y[0].copy()
    _, seg, t = _polyline_nearest(cs, np.asarray(x, dtype=float)[None], Y)
    return int(seg[0]), _points(cs, Y, seg, t)[0]


def nearest_points(cs: ConfigurationSpace, Y: np.ndarray, X: np.ndarray) -> np.ndarray:
    """(K, n) the point of the polyline ``Y`` nearest each configuration of ``X`` (K, n).

    :func:`nearest_point` of every row at once (same ties: the earliest segment).

    Notes:
        O(K m n) for m states of ``Y``, compiled.
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    if len(Y) == 1:
        return np.repeat(Y[:1], len(X), axis=0)
    _, seg, t = _polyline_nearest(cs, X, Y)
    return _points(cs, Y, seg, t)


_BLOCK = 1 << 20
"""Point-segment pairs x dimension :func:`segment_distances` evaluates at once (bounded memory)."""


def segment_distances(cs: ConfigurationSpace, X: np.ndarray, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """(K, S) distance [rad] of every point of ``X`` (K, n) to every segment A[s] -> B[s].

    Continuous joints are measured along the shorter arc, as the checker moves.

    Notes:
        O(K S n) time, evaluated in blocks of at most ``_BLOCK`` point-segment-joint
        triples.
    """
    D = cs.difference(A, B)
    dd = np.einsum("ij,ij->i", D, D)
    out = np.empty((len(X), len(A)))
    step = max(1, _BLOCK // max(1, len(A) * X.shape[1]))
    for s in range(0, len(X), step):
        V = cs.difference(A[None, :, :], X[s : s + step, None, :])
        t = np.where(dd > 0, np.einsum("ksn,sn->ks", V, D) / np.where(dd > 0, dd, 1.0), 0.0)
        t = np.clip(t, 0.0, 1.0)
        out[s : s + step] = np.linalg.norm(V - t[..., None] * D[None], axis=-1)
    return out
