"""Compiled deviation bounds of the vertex reduction (:mod:`mpv_planner.planning.vertex_reduction`):
how far a polyline gets from the reference, and how far the replaced stretch gets from
it, when one of its vertices is dropped, for every candidate vertex in one call.

Distances are those of :func:`~.search.polyline_nearest` (its point-segment distance,
continuous joints along the shorter arc), and the densified motions' points are the
C-space's interpolation to the bit (:meth:`~mpv_planner.model.cspace.ConfigurationSpace.interpolate`,
the steps from numpy's pairwise length), so the forward values equal those of
densifying and measuring in numpy.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.search import _segment_distance, pairwise_sum

__all__ = ["motions_forward", "drop_backward"]

DEPENDS = ("codes.py", "search.py")
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "24261c2073d0b095352c1a23f04378ea0379180d3ed1f069ff66c70de15d1809"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it)."""


@njit(**_OPTS)
def _to_polyline(P, Y, wrap, pair):
    """Distance of the point ``P[0]`` to the polyline ``Y`` (m >= 2)."""
    best = np.inf
    for j in range(Y.shape[0] - 1):
        d, _ = _segment_distance(P, 0, Y, j, wrap, pair)
        if d < best:
            best = d
    return best


@njit(**_OPTS)
def motions_forward(A, B, Y, res, wrap):
    """(C,) the largest distance to the polyline ``Y`` (m >= 2) of the motion A[c] -> B[c]
    densified at ``res``: its points at fractions j / s, j = 0..s, s = max(1, ceil(length / res)).

    Notes:
        O(sum of the motions' points x m x n).
    """
    C, n = A.shape
    two_pi = 2.0 * np.pi
    out = np.empty(C)
    d = np.empty(n)
    sq = np.empty(n)
    P = np.empty((1, n))
    pair = np.empty((2, n))
    for c in range(C):
        for i in range(n):
            x = B[c, i] - A[c, i]
            if wrap[i]:
                x = (x + np.pi) % two_pi - np.pi
            d[i] = x
            sq[i] = x * x
        s = max(1, np.int64(np.ceil(np.sqrt(pairwise_sum(sq)) / res)))
        worst = 0.0
        for j in range(s + 1):
            t = j / s
            for i in range(n):
                x = A[c, i] + t * d[i]
                if wrap[i]:
                    x = (x + np.pi) % two_pi - np.pi
                P[0, i] = x
            dist = _to_polyline(P, Y, wrap, pair)
            if dist > worst or j == 0:
                worst = dist
        out[c] = worst
    return out


@njit(**_OPTS)
def drop_backward(S, Z, cand, wrap):
    """(C,) for each vertex ``cand[c]`` of the polyline ``Z`` (interior), the largest
    distance of a point of ``S`` (K, n) to ``Z`` without that vertex.

    Dropping vertex v replaces the segments v - 1 and v by the segment Z[v - 1] -> Z[v + 1]:
    a point's distance is then the least of its distances to the segments before v - 1,
    to those from v + 1 on, and to the new one (prefix and suffix minima per point).

    Notes:
        O(K (m + C) n) for m vertices of ``Z`` and C candidates.
    """
    K, n = S.shape
    m = Z.shape[0]
    C = cand.shape[0]
    pair = np.empty((2, n))
    two = np.empty((2, n))
    out = np.zeros(C)
    row = np.empty(m - 1)
    pre = np.empty(m)  # pre[s]: least over segments < s
    suf = np.empty(m)  # suf[s]: least over segments >= s
    for k in range(K):
        for j in range(m - 1):
            row[j], _ = _segment_distance(S, k, Z, j, wrap, pair)
        pre[0] = np.inf
        for s in range(1, m):
            pre[s] = min(pre[s - 1], row[s - 1])
        suf[m - 1] = np.inf
        for s in range(m - 2, -1, -1):
            suf[s] = min(suf[s + 1], row[s])
        for c in range(C):
            v = cand[c]
            for i in range(n):
                two[0, i] = Z[v - 1, i]
                two[1, i] = Z[v + 1, i]
            new, _ = _segment_distance(S, k, two, 0, wrap, pair)
            least = min(min(pre[v - 1], suf[v + 1]), new)
            if least > out[c] or k == 0:
                out[c] = least
    return out
