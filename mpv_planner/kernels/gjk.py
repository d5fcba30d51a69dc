"""Exact narrow phase of two convex shapes in the compiled kernels: the
Gilbert–Johnson–Keerthi (GJK) distance algorithm on their support functions.

The shapes are those of the kernels' tables (:mod:`mpv_planner.kernels.codes`), each
posed by a rotation ``R`` (its columns are the shape's axes in the world) and a centre
``c``: a box of half extents ``h``; a sphere of radius ``h[0]``; a cylinder of radius
``h[0]`` and half length ``h[2]`` along its local z axis; a convex hull given by its
vertices ``hv[lo:hi]`` in the shape's frame (a mesh piece's hull, code ``MESH`` or
``HULL``; a mesh piece without hull vertices is its bounding box ``h``).

:func:`pair_verdict` answers with a certificate only, so a verdict never depends on
how well the iteration went:

- ``FREE``: a direction ``n`` along which the two projections are more than ``margin``
  apart (the support points give the exact extent of each shape along ``n``);
- ``COLLIDING``: four points of the Minkowski difference A - B whose tetrahedron holds
  the origin deeper than ``margin`` inside every face, so the shapes overlap by at least
  ``margin``; with a sphere (GJK runs on its centre), a point of the difference nearer
  the origin than the radii less ``margin``. Only for shapes that are their own true
  geometry (box, sphere, cylinder, ``HULL``): the hull of a ``MESH`` piece covers its
  triangles, and when hulls overlap the triangles decide (FCL);
- ``UNDECIDED`` otherwise: shapes within ``margin`` of touching, a degenerate simplex,
  or the iteration cap. The caller then asks FCL.

Numba caches a kernel's machine code keyed by its own file only: a kernel of
:mod:`.broad` or :mod:`.batch` that inlines these functions is not recompiled when
this file changes. Those modules therefore record the SHA-256 digest of the modules
they compile in (``DEPENDS_DIGEST``), and ``test/test_kernels.py`` fails until it is
updated, which edits them and so invalidates their cache.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import COLLIDING, CYLINDER, FREE, HULL, MESH, SPHERE, UNDECIDED
from mpv_planner.kernels.codes import OPTS as _OPTS

MAX_ITERATIONS = 48
"""GJK iterations before a pair is left undecided (polytopes converge in a few; curved
shapes near touching converge slowly, and those go to FCL)."""
_TINY = 1e-24
"""Squared length below which a vector counts as zero [m^2]."""
_POINT = -1
"""Shape code of a sphere's centre: GJK runs on the centre and the radius is added to the
distance, as Gilbert and Johnson suggest for spheres. On the ball itself every simplex
lies in the plane of the first two directions and the centre, through the origin
(no tetrahedron ever encloses it)."""
_CONVERGED = 1e-10
"""Relative progress of |v|^2 below which GJK has found the closest point."""


@njit(inline="always", **_OPTS)
def _support(shape, R, c, h, hv, lo, hi, dx, dy, dz):
    """The point of a posed shape farthest along the world direction d (any length);
    ``_POINT`` is a sphere's centre (:func:`pair_verdict` adds the radius)."""
    if shape == _POINT:
        return c[0], c[1], c[2]
    # the direction in the shape's frame
    lx = R[0, 0] * dx + R[1, 0] * dy + R[2, 0] * dz
    ly = R[0, 1] * dx + R[1, 1] * dy + R[2, 1] * dz
    lz = R[0, 2] * dx + R[1, 2] * dy + R[2, 2] * dz
    if shape == CYLINDER:
        rho = np.sqrt(lx * lx + ly * ly)
        if rho * rho < _TINY:
            px = py = 0.0
        else:
            px = h[0] * lx / rho
            py = h[0] * ly / rho
        pz = h[2] if lz >= 0.0 else -h[2]
    elif (shape == MESH or shape == HULL) and hi > lo:
        best = lo
        top = lx * hv[lo, 0] + ly * hv[lo, 1] + lz * hv[lo, 2]
        for v in range(lo + 1, hi):
            x = lx * hv[v, 0] + ly * hv[v, 1] + lz * hv[v, 2]
            if x > top:
                top = x
                best = v
        px, py, pz = hv[best, 0], hv[best, 1], hv[best, 2]
    else:  # a box (or a mesh piece's bounding box)
        px = h[0] if lx >= 0.0 else -h[0]
        py = h[1] if ly >= 0.0 else -h[1]
        pz = h[2] if lz >= 0.0 else -h[2]
    return (
        c[0] + R[0, 0] * px + R[0, 1] * py + R[0, 2] * pz,
        c[1] + R[1, 0] * px + R[1, 1] * py + R[1, 2] * pz,
        c[2] + R[2, 0] * px + R[2, 1] * py + R[2, 2] * pz,
    )


@njit(**_OPTS)
def _closest_on_triangle(ax, ay, az, bx, by, bz, cx, cy, cz):
    """The point of triangle abc nearest the origin, and which vertices span the
    feature it lies on (bit 0: a, 1: b, 2: c); mask 0 for a degenerate triangle.

    Voronoi-region tests of Ericson, Real-Time Collision Detection (2005), 5.1.5.
    """
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    d1 = -(abx * ax + aby * ay + abz * az)
    d2 = -(acx * ax + acy * ay + acz * az)
    if d1 <= 0.0 and d2 <= 0.0:
        return ax, ay, az, 1
    d3 = -(abx * bx + aby * by + abz * bz)
    d4 = -(acx * bx + acy * by + acz * bz)
    if d3 >= 0.0 and d4 <= d3:
        return bx, by, bz, 2
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        t = d1 / (d1 - d3)
        return ax + t * abx, ay + t * aby, az + t * abz, 3
    d5 = -(abx * cx + aby * cy + abz * cz)
    d6 = -(acx * cx + acy * cy + acz * cz)
    if d6 >= 0.0 and d5 <= d6:
        return cx, cy, cz, 4
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        t = d2 / (d2 - d6)
        return ax + t * acx, ay + t * acy, az + t * acz, 5
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and d4 - d3 >= 0.0 and d5 - d6 >= 0.0:
        t = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return bx + t * (cx - bx), by + t * (cy - by), bz + t * (cz - bz), 6
    den = va + vb + vc
    if not den > 1e-300:  # collinear vertices (or NaN): no face to project on
        return 0.0, 0.0, 0.0, 0
    v = vb / den
    w = vc / den
    return ax + abx * v + acx * w, ay + aby * v + acy * w, az + abz * v + acz * w, 7


@njit(**_OPTS)
def _outside(W, i, j, k, m):
    """Whether the origin lies strictly on the other side of the plane of face (i, j, k)
    than vertex m; -1 when the tetrahedron is flat."""
    ux, uy, uz = W[j, 0] - W[i, 0], W[j, 1] - W[i, 1], W[j, 2] - W[i, 2]
    vx, vy, vz = W[k, 0] - W[i, 0], W[k, 1] - W[i, 1], W[k, 2] - W[i, 2]
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    so = -(nx * W[i, 0] + ny * W[i, 1] + nz * W[i, 2])
    sm = nx * (W[m, 0] - W[i, 0]) + ny * (W[m, 1] - W[i, 1]) + nz * (W[m, 2] - W[i, 2])
    if sm * sm <= 1e-24 * (nx * nx + ny * ny + nz * nz) * max(1e-300, ux * ux + uy * uy + uz * uz):
        return -1
    return 1 if so * sm < 0.0 else 0


@njit(**_OPTS)
def _keep(W, n, mask, idx):
    """Keep the simplex vertices ``idx[b]`` whose bit ``b`` is set in ``mask``, in order;
    returns their number."""
    m = 0
    for b in range(n):
        if mask & (1 << b):
            i = idx[b]
            if i != m:
                W[m, 0], W[m, 1], W[m, 2] = W[i, 0], W[i, 1], W[i, 2]
            m += 1
    return m


@njit(**_OPTS)
def _reduce(W, n, idx):
    """Replace the simplex ``W[:n]`` by the smallest face holding its point nearest the
    origin; returns ``(n, vx, vy, vz)`` (that point), ``n = 4`` with the origin inside,
    ``n = 0`` for a degenerate simplex. ``idx`` is (3,) int scratch."""
    if n == 1:
        return 1, W[0, 0], W[0, 1], W[0, 2]
    if n == 2:
        ex, ey, ez = W[1, 0] - W[0, 0], W[1, 1] - W[0, 1], W[1, 2] - W[0, 2]
        ee = ex * ex + ey * ey + ez * ez
        t = -(W[0, 0] * ex + W[0, 1] * ey + W[0, 2] * ez) / ee if ee > _TINY else 1.0
        if t >= 1.0:
            W[0, 0], W[0, 1], W[0, 2] = W[1, 0], W[1, 1], W[1, 2]
            return 1, W[0, 0], W[0, 1], W[0, 2]
        if t <= 0.0:
            return 1, W[0, 0], W[0, 1], W[0, 2]
        return 2, W[0, 0] + t * ex, W[0, 1] + t * ey, W[0, 2] + t * ez
    if n == 3:
        vx, vy, vz, mask = _closest_on_triangle(
            W[0, 0], W[0, 1], W[0, 2], W[1, 0], W[1, 1], W[1, 2], W[2, 0], W[2, 1], W[2, 2]
        )
        if mask == 0:
            return 0, 0.0, 0.0, 0.0
        idx[0], idx[1], idx[2] = 0, 1, 2
        return _keep(W, 3, mask, idx), vx, vy, vz
    # a tetrahedron: the nearest point of the faces the origin lies outside of (Ericson 5.1.6)
    best = np.inf
    bx = by = bz = 0.0
    bmask = 0
    bf = -1
    inside = True
    for f in range(4):
        i, j, k = (f + 1) % 4, (f + 2) % 4, (f + 3) % 4
        out = _outside(W, i, j, k, f)
        if out < 0:
            return 0, 0.0, 0.0, 0.0
        if out == 0:
            continue
        inside = False
        vx, vy, vz, mask = _closest_on_triangle(
            W[i, 0], W[i, 1], W[i, 2], W[j, 0], W[j, 1], W[j, 2], W[k, 0], W[k, 1], W[k, 2]
        )
        if mask == 0:
            return 0, 0.0, 0.0, 0.0
        d = vx * vx + vy * vy + vz * vz
        if d < best:
            best, bx, by, bz, bmask, bf = d, vx, vy, vz, mask, f
    if inside:
        return 4, 0.0, 0.0, 0.0
    idx[0], idx[1], idx[2] = (bf + 1) % 4, (bf + 2) % 4, (bf + 3) % 4
    # _keep copies in increasing target order: sort the kept indices first
    if idx[0] > idx[1]:
        idx[0], idx[1] = idx[1], idx[0]
        bmask = (bmask & 4) | ((bmask & 1) << 1) | ((bmask & 2) >> 1)
    if idx[1] > idx[2]:
        idx[1], idx[2] = idx[2], idx[1]
        bmask = (bmask & 1) | ((bmask & 2) << 1) | ((bmask & 4) >> 1)
    if idx[0] > idx[1]:
        idx[0], idx[1] = idx[1], idx[0]
        bmask = (bmask & 4) | ((bmask & 1) << 1) | ((bmask & 2) >> 1)
    return _keep(W, 3, bmask, idx), bx, by, bz


@njit(**_OPTS)
def _deep_inside(W, depth):
    """Whether the origin lies inside the tetrahedron ``W`` at least ``depth`` from the
    plane of every face."""
    for f in range(4):
        i, j, k = (f + 1) % 4, (f + 2) % 4, (f + 3) % 4
        ux, uy, uz = W[j, 0] - W[i, 0], W[j, 1] - W[i, 1], W[j, 2] - W[i, 2]
        vx, vy, vz = W[k, 0] - W[i, 0], W[k, 1] - W[i, 1], W[k, 2] - W[i, 2]
        nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        nn = np.sqrt(nx * nx + ny * ny + nz * nz)
        if not nn > 0.0:
            return False
        so = -(nx * W[i, 0] + ny * W[i, 1] + nz * W[i, 2]) / nn
        sm = (nx * (W[f, 0] - W[i, 0]) + ny * (W[f, 1] - W[i, 1]) + nz * (W[f, 2] - W[i, 2])) / nn
        # the origin on the side of vertex f, at least depth from the face
        if sm > 0.0:
            if so < depth:
                return False
        elif -so < depth:
            return False
    return True


@njit(**_OPTS)
def pair_verdict(a, b, hv, margin):
    """``FREE``, ``COLLIDING`` or ``UNDECIDED`` for two posed convex shapes (see the module).

    Args:
        a, b: the posed shapes, each ``(shape, R, c, h, lo, hi)``: the shape code
            (``BOX``, ``SPHERE``, ``CYLINDER``, ``MESH``, ``HULL``), the (3, 3) rotation,
            the (3,) centre [m], the (3,) half extents [m] and the range of its hull
            vertices ``hv[lo:hi]`` (empty for the primitives).
        hv: (H, 3) hull vertices of every mesh piece, each in its piece's frame [m].
        margin: separation above which the pair is free, and overlap above which it
            collides [m].

    Returns:
        The verdict code.

    Notes:
        Gilbert, Johnson and Keerthi, "A fast procedure for computing the distance
        between complex objects in three-dimensional space", IEEE J. Robotics and
        Automation 4(2), 1988; the subalgorithm is the Voronoi-region closest point of
        Ericson (2005). O(k (V_a + V_b)) for k <= ``MAX_ITERATIONS`` iterations and
        V hull vertices (one support point each per iteration), O(k) for primitives.
    """
    sa, Ra, ca, ha, alo, ahi = a
    sb, Rb, cb, hb, blo, bhi = b
    exact = sa != MESH and sb != MESH
    rs = 0.0  # the spheres' radii: GJK runs on their centres
    if sa == SPHERE:
        rs += ha[0]
        sa = _POINT
    if sb == SPHERE:
        rs += hb[0]
        sb = _POINT
    W = np.empty((4, 3))
    idx = np.empty(3, dtype=np.int64)
    # a first point of A - B, along the line between the centres tilted by about 27
    # degrees: along the line itself, two spheres (a sphere and a cylinder on its axis)
    # give a first segment through the origin, which leaves GJK no direction
    dx, dy, dz = cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]
    if dx * dx + dy * dy + dz * dz < _TINY:
        dx = 1.0
    ax, ay, az = abs(dx), abs(dy), abs(dz)
    if ax <= ay and ax <= az:  # d x e for the axis e of d's smallest component
        tx, ty, tz = 0.0, dz, -dy
    elif ay <= az:
        tx, ty, tz = -dz, 0.0, dx
    else:
        tx, ty, tz = dy, -dx, 0.0
    dx, dy, dz = dx + 0.5 * tx, dy + 0.5 * ty, dz + 0.5 * tz
    px, py, pz = _support(sa, Ra, ca, ha, hv, alo, ahi, dx, dy, dz)
    qx, qy, qz = _support(sb, Rb, cb, hb, hv, blo, bhi, -dx, -dy, -dz)
    W[0, 0], W[0, 1], W[0, 2] = px - qx, py - qy, pz - qz
    n = 1
    vx, vy, vz = W[0, 0], W[0, 1], W[0, 2]
    for _ in range(MAX_ITERATIONS):
        vv = vx * vx + vy * vy + vz * vz
        nv = np.sqrt(vv)
        if exact and nv < rs - margin:
            return COLLIDING  # v is a point of A - B: the centre(s) are nearer than the radii
        if vv < _TINY:
            return UNDECIDED  # the origin on a face of the simplex: touching, or no direction left
        # support of A - B along -v: A's farthest point along -v minus B's along v
        px, py, pz = _support(sa, Ra, ca, ha, hv, alo, ahi, -vx, -vy, -vz)
        qx, qy, qz = _support(sb, Rb, cb, hb, hv, blo, bhi, vx, vy, vz)
        wx, wy, wz = px - qx, py - qy, pz - qz
        vw = vx * wx + vy * wy + vz * wz
        if vw > (rs + margin) * nv:
            return FREE  # every point x of A - B has x . v >= w . v > (radii + margin) |v|
        if vv - vw <= _CONVERGED * vv:
            return UNDECIDED  # v is the nearest point: the shapes are within margin of touching
        W[n, 0], W[n, 1], W[n, 2] = wx, wy, wz
        n, vx, vy, vz = _reduce(W, n + 1, idx)
        if n == 0:
            return UNDECIDED
        if n == 4:
            if exact and (rs > margin or _deep_inside(W, margin)):
                return COLLIDING
            return UNDECIDED
    return UNDECIDED
