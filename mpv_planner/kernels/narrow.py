"""Narrow phase of the collision kernels, per pair of primitive kinds: exact box–box
separating-axis tests, a mesh piece's hull vertex inside an obstacle, and GJK
(:func:`mpv_planner.kernels.gjk.pair_verdict`) on every other pair of convex shapes.

:func:`prim_obstacle` and :func:`prim_pair` decide one posed pair of the broad phase
(:mod:`.broad`) after its bounding-sphere screens; they return the verdict and the
number of exact tests made. A pair they leave ``UNDECIDED`` (shapes within a
micrometre of touching, or a triangle-model mesh piece whose hull overlaps) is FCL's.
"""

from __future__ import annotations

from numba import njit

from mpv_planner.kernels.codes import BOX, COLLIDING, CYLINDER, FREE, MESH, SPHERE, UNDECIDED  # noqa: F401
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.gjk import pair_verdict


@njit(inline="always", **_OPTS)
def obb_overlap(Ra, ca, ha, Rb, cb, hb, margin, R, A, t):
    """Separating-axis test of two oriented boxes (Gottschalk et al., OBBTree, 1996).

    False when one of the 15 axes separates the boxes by more than ``margin``.
    ``R``, ``A`` (3, 3) and ``t`` (3,) are scratch space (allocating them per call
    would cost more than the test).
    """
    d0 = cb[0] - ca[0]
    d1 = cb[1] - ca[1]
    d2 = cb[2] - ca[2]
    for i in range(3):
        t[i] = Ra[0, i] * d0 + Ra[1, i] * d1 + Ra[2, i] * d2
        for j in range(3):
            R[i, j] = Ra[0, i] * Rb[0, j] + Ra[1, i] * Rb[1, j] + Ra[2, i] * Rb[2, j]
            A[i, j] = abs(R[i, j]) + 1e-9
    for i in range(3):
        if abs(t[i]) > ha[i] + A[i, 0] * hb[0] + A[i, 1] * hb[1] + A[i, 2] * hb[2] + margin:
            return False
    for j in range(3):
        tb = t[0] * R[0, j] + t[1] * R[1, j] + t[2] * R[2, j]
        if abs(tb) > ha[0] * A[0, j] + ha[1] * A[1, j] + ha[2] * A[2, j] + hb[j] + margin:
            return False
    for i in range(3):
        i1 = (i + 1) % 3
        i2 = (i + 2) % 3
        for j in range(3):
            j1 = (j + 1) % 3
            j2 = (j + 2) % 3
            lhs = abs(t[i2] * R[i1, j] - t[i1] * R[i2, j])
            rhs = ha[i1] * A[i2, j] + ha[i2] * A[i1, j] + hb[j1] * A[i, j2] + hb[j2] * A[i, j1] + margin
            if lhs > rhs:
                return False
    return True


@njit(inline="always", **_OPTS)
def sphere_reaches_box(c, r, Rb, cb, hb):
    """Whether a sphere (centre c, radius r) reaches the oriented box (Rb, cb, hb)."""
    d0 = c[0] - cb[0]
    d1 = c[1] - cb[1]
    d2 = c[2] - cb[2]
    acc = 0.0
    for i in range(3):
        x = abs(Rb[0, i] * d0 + Rb[1, i] * d1 + Rb[2, i] * d2) - hb[i]
        if x > 0.0:
            acc += x * x
    return acc <= r * r


@njit(**_OPTS)
def vertex_inside(hv, lo, hi, R, c, shape, Ro, co, ho, margin):
    """Whether a hull vertex of a mesh piece (pose R, c) lies deeper than ``margin``
    inside an obstacle: then the triangles at that vertex cross the obstacle, an exact
    collision."""
    for v in range(lo, hi):
        # the vertex in the world, then in the obstacle's frame
        wx = c[0] + R[0, 0] * hv[v, 0] + R[0, 1] * hv[v, 1] + R[0, 2] * hv[v, 2] - co[0]
        wy = c[1] + R[1, 0] * hv[v, 0] + R[1, 1] * hv[v, 1] + R[1, 2] * hv[v, 2] - co[1]
        wz = c[2] + R[2, 0] * hv[v, 0] + R[2, 1] * hv[v, 1] + R[2, 2] * hv[v, 2] - co[2]
        x = Ro[0, 0] * wx + Ro[1, 0] * wy + Ro[2, 0] * wz
        y = Ro[0, 1] * wx + Ro[1, 1] * wy + Ro[2, 1] * wz
        z = Ro[0, 2] * wx + Ro[1, 2] * wy + Ro[2, 2] * wz
        if shape == SPHERE:
            inside = x * x + y * y + z * z < (ho[0] - margin) ** 2 and ho[0] > margin
        elif shape == CYLINDER:
            inside = x * x + y * y < (ho[0] - margin) ** 2 and ho[0] > margin and abs(z) < ho[2] - margin
        else:
            inside = abs(x) < ho[0] - margin and abs(y) < ho[1] - margin and abs(z) < ho[2] - margin
        if inside:
            return True
    return False


@njit(inline="always", **_OPTS)
def prim_obstacle(m, o, model, scene, data, sp, sR, sA, st):
    """Primitive ``m`` (posed in ``data.Rw[sp]``, ``data.Cw[sp]``) against obstacle ``o``.

    Two boxes: the separating-axis test without margin, exact. Otherwise the test with
    the filter margin, then GJK; a mesh piece GJK leaves undecided is tested for a hull
    vertex inside the obstacle. ``sR``, ``sA``, ``st``: the box test's scratch.

    Returns:
        ``(verdict, exact)``: ``FREE``, ``COLLIDING`` or ``UNDECIDED`` (FCL's), and the
        number of exact tests that decided it (0 or 1).
    """
    Rm = data.Rw[sp, m]
    cm = data.Cw[sp, m]
    shape = model.prim_shape[m]
    if shape == BOX and scene.obs_shape[o] == BOX:
        # two boxes: the separating-axis test without margin is exact
        if obb_overlap(Rm, cm, model.prim_half[m], scene.obs_R[o], scene.obs_c[o], scene.obs_half[o], 0.0, sR, sA, st):
            return COLLIDING, 1
        return FREE, 1
    margin = scene.sat_margin
    if not obb_overlap(
        Rm, cm, model.prim_half[m], scene.obs_R[o], scene.obs_c[o], scene.obs_half[o], margin, sR, sA, st
    ):
        return FREE, 0
    hv = model.hull_v
    lo = model.hull_off[m]
    hi = model.hull_off[m + 1]
    verdict = pair_verdict(
        (shape, Rm, cm, model.prim_half[m], lo, hi),
        (scene.obs_shape[o], scene.obs_R[o], scene.obs_c[o], scene.obs_half[o], 0, 0),
        hv,
        margin,
    )
    if verdict == COLLIDING:
        return COLLIDING, 1
    if verdict == UNDECIDED:
        if shape == MESH and vertex_inside(
            hv, lo, hi, Rm, cm, scene.obs_shape[o], scene.obs_R[o], scene.obs_c[o], scene.obs_half[o], margin
        ):
            return COLLIDING, 1
        return UNDECIDED, 0
    return FREE, 0


@njit(inline="always", **_OPTS)
def prim_pair(a, b, model, scene, data, sp, sR, sA, st):
    """Primitives ``a`` and ``b`` of two links (posed in ``data.Rw[sp]``, ``data.Cw[sp]``)
    whose bounding spheres reach each other.

    Each one's sphere against the other's box first (a few operations that spare most
    pairs the 15-axis test); then as :func:`prim_obstacle`: two boxes exactly, any
    other pair by the box test with margin and GJK.

    Returns:
        ``(verdict, exact)`` as :func:`prim_obstacle`.
    """
    Rw, Cw = data.Rw, data.Cw
    half, radius, shape = model.prim_half, model.prim_radius, model.prim_shape
    margin = scene.margin
    if not sphere_reaches_box(Cw[sp, a], radius[a] + margin, Rw[sp, b], Cw[sp, b], half[b]):
        return FREE, 0
    if not sphere_reaches_box(Cw[sp, b], radius[b] + margin, Rw[sp, a], Cw[sp, a], half[a]):
        return FREE, 0
    if shape[a] == BOX and shape[b] == BOX:
        # two boxes: the separating-axis test without margin is exact
        if obb_overlap(Rw[sp, a], Cw[sp, a], half[a], Rw[sp, b], Cw[sp, b], half[b], 0.0, sR, sA, st):
            return COLLIDING, 1
        return FREE, 1
    sat = scene.sat_margin
    if not obb_overlap(Rw[sp, a], Cw[sp, a], half[a], Rw[sp, b], Cw[sp, b], half[b], sat, sR, sA, st):
        return FREE, 0
    hoff = model.hull_off
    verdict = pair_verdict(
        (shape[a], Rw[sp, a], Cw[sp, a], half[a], hoff[a], hoff[a + 1]),
        (shape[b], Rw[sp, b], Cw[sp, b], half[b], hoff[b], hoff[b + 1]),
        model.hull_v,
        sat,
    )
    if verdict == COLLIDING:
        return COLLIDING, 1
    return verdict, 0
