"""Lower bounds on the distance between two posed convex shapes, by GJK.

Every GJK iterate ``v`` (a point of the Minkowski difference A - B) and its support
point ``w`` along ``-v`` bound the distance from below: each point x of A - B has
``x . v >= w . v``, so ``|x| >= w . v / |v|``. :func:`distance_lb` keeps the best such
bound, so a bound never depends on how far the iteration got; on convergence it is the
distance to within ``_CONVERGED`` (relative). The shapes are those of
:func:`mpv_planner.kernels.gjk.pair_verdict`: a ``MESH`` piece is its convex hull (or
its box), which holds its triangles, so the bound holds for the triangles too.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.codes import SPHERE
from mpv_planner.kernels.gjk import _POINT, _TINY, _reduce, _support

DEPENDS = ("codes.py", "gjk.py")
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "379f5df2c5aef1e6fdb878636ed9a952a7e1746b7ce4d9bbddc2f87f378974c6"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it)."""

ITERATIONS = 64
"""GJK iterations at most per pair; the bound so far is kept when they run out."""
_CONVERGED = 1e-10
"""Relative gap between ``|v|^2`` and ``v . w`` at which ``v`` is the nearest point."""


@njit(**_OPTS)
def distance_lb(a, b, hv, W, idx, enough):
    """A lower bound on the distance between two posed convex shapes [m], 0 when they
    overlap (or the bound is not positive); the iteration stops once the bound reaches
    ``enough`` [m] (``inf``: at convergence), a bound the caller needs no more of.

    Args:
        a, b: the posed shapes, each ``(shape, R, c, h, lo, hi)``: shape code, (3, 3)
            rotation, (3,) centre [m], (3,) half extents [m] and hull vertex range of
            ``hv`` (as :func:`~mpv_planner.kernels.gjk.pair_verdict`).
        hv: (H, 3) hull vertices [m].
        W, idx: (4, 3) float and (3,) int scratch.
        enough: a bound at which to stop [m].

    Notes:
        Gilbert, Johnson and Keerthi (1988); O(k (V_a + V_b)) for k <= ``ITERATIONS``
        iterations and V hull vertices. Spheres run as their centres, their radii
        subtracted from the bound.
    """
    sa, Ra, ca, ha, alo, ahi = a
    sb, Rb, cb, hb, blo, bhi = b
    rs = 0.0
    if sa == SPHERE:
        rs += ha[0]
        sa = _POINT
    if sb == SPHERE:
        rs += hb[0]
        sb = _POINT
    dx, dy, dz = cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]
    if dx * dx + dy * dy + dz * dz < _TINY:
        dx = 1.0
    px, py, pz = _support(sa, Ra, ca, ha, hv, alo, ahi, dx, dy, dz)
    qx, qy, qz = _support(sb, Rb, cb, hb, hv, blo, bhi, -dx, -dy, -dz)
    W[0, 0], W[0, 1], W[0, 2] = px - qx, py - qy, pz - qz
    n = 1
    vx, vy, vz = W[0, 0], W[0, 1], W[0, 2]
    best = 0.0
    for _ in range(ITERATIONS):
        vv = vx * vx + vy * vy + vz * vz
        if vv < _TINY:
            break  # the origin on the simplex: touching or overlapping
        nv = np.sqrt(vv)
        px, py, pz = _support(sa, Ra, ca, ha, hv, alo, ahi, -vx, -vy, -vz)
        qx, qy, qz = _support(sb, Rb, cb, hb, hv, blo, bhi, vx, vy, vz)
        wx, wy, wz = px - qx, py - qy, pz - qz
        vw = vx * wx + vy * wy + vz * wz
        lb = vw / nv - rs
        if lb > best:
            best = lb
            if best >= enough:
                break
        if vv - vw <= _CONVERGED * vv:
            break
        W[n, 0], W[n, 1], W[n, 2] = wx, wy, wz
        n, vx, vy, vz = _reduce(W, n + 1, idx)
        if n == 0 or n == 4:
            break  # degenerate, or the origin inside: no better bound
    return best
