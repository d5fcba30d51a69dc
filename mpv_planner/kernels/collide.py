"""Compiled (numba) kernels: the collision broad phase, and the fused check of a batch
(forward kinematics, primitive poses and broad phase in one pass per state) on threads.

A batch of one state through numpy costs a few hundred microseconds of array
overhead (forward kinematics alone runs two small products per joint), and recovery
and the OMPL planners check many small batches. These kernels do the same arithmetic
per state in compiled loops: forward kinematics over the joint table, primitive
poses, and the conservative filters and exact box–box tests of
:class:`~mpv_planner.collision.checker.CollisionChecker`. Every other pair that
survives the filters goes through GJK (:func:`mpv_planner.kernels.gjk.pair_verdict`),
which decides primitives and hull-model mesh pieces exactly; the pairs it leaves
undecided (within a micrometre of touching, or a triangle-model mesh piece whose hull
overlaps) are left for FCL (the ``pending = True`` sites of :func:`_broad_range`).

:func:`check_batch` (threads) and :func:`check_serial` (the calling thread) check
blocks of states laid out as a structure of arrays (:data:`LANES` by default): forward
kinematics of the block for the links the locks leave free (held links are posed once
per change of the C-space), each test's bounding-sphere screen for the whole block at
once (SIMD over its states), then per state a primitive's pose only when a test
reaches it, the tests in an order the caller learns (most often colliding first), an
exit at the first collision, and no batch-sized pose array.
:func:`broad_phase` runs the same tests on poses computed beforehand and collects the
pairs for FCL.

Compiled once per machine (``cache=True`` keeps the machine code next to this file)
and released from the GIL (``nogil=True``), so a ROS executor thread keeps running
while a check does.

The module is about 1500 lines: the broad phase's range loop and the helpers it
inlines are one kernel, kept in one file because numba's on-disk cache of a kernel is
invalidated by changes to its own file only, not to functions it calls from other
files; and the formatter writes each of the kernels' fifty-odd table arguments on a
line of its own. :func:`check_one` is the single-state entry (bounds and check in one
call, its tables packed into four buffers by :func:`pack_one`).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange
from numba.typed import List

from mpv_planner.errors import MpvError
from mpv_planner.kernels.codes import BOX, COLLIDING, CYLINDER, FREE, MESH, SPHERE, UNDECIDED  # noqa: F401
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.codes import TRIPLE as _TRIPLE
from mpv_planner.kernels.gjk import pair_verdict
from mpv_planner.kernels.kinematics import _fk_state

_GJK_DIGEST = "406383c5a905adb5de7adea9135c6f0f6ef4e8942436095fa46e80945127beac"
"""SHA-256 of ``gjk.py``, whose functions the kernels here inline: numba's cache of this
file's kernels is keyed by this file only, so a change of ``gjk.py`` must come with an
edit here (``test/test_gjk.py`` checks the digest)."""


@njit(inline="always", **_OPTS)
def _obb_overlap(Ra, ca, ha, Rb, cb, hb, margin, R, A, t):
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
def _sphere_reaches_box(c, r, Rb, cb, hb):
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
def _vertex_inside(hv, lo, hi, R, c, shape, Ro, co, ho, margin):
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


_ONE = np.ones(1, dtype=np.bool_)
"""The ``todo`` of a single state (a global: numba freezes it into the machine code)."""


@njit(inline="always", **_OPTS)
def _cell(k, s, Q, cell_n, cell_q, cell_lo, cell_w, cell_wrap, cell_off):
    """Row of ``cell_live`` for link pair ``k`` and configuration ``Q[s]``: the joint cell
    the values of the joints between its links fall in
    (:mod:`mpv_planner.collision.joint_cells`); -1 outside the pair's grid."""
    idx = 0
    for ax in range(2):
        v = Q[s, cell_q[k, ax]]
        if cell_wrap[k, ax]:
            v = (v + np.pi) % (2.0 * np.pi) - np.pi
        x = (v - cell_lo[k, ax]) / cell_w[k, ax]
        if not (x >= 0.0 and x < cell_n[k, ax]):
            return -1
        idx = idx * cell_n[k, ax] + int(x)
    return cell_off[k] + idx


_READY = 1 << 62
"""Stamp of a primitive pose that is valid for every state (a held link's, or one the
caller computed): the lazy poses of :func:`_broad_range` are recomputed when their stamp
is below the current state's."""


@njit(inline="always", **_OPTS)
def _centre(m, sb, RL, pL, link, op, Cw, sp):
    """Centre of primitive ``m`` in the world, from its link's pose in state buffer
    ``sb``, into ``Cw[sp, m]``."""
    li = link[m]
    for r in range(3):
        Cw[sp, m, r] = (
            pL[sb, li, r] + RL[sb, li, r, 0] * op[m, 0] + RL[sb, li, r, 1] * op[m, 1] + RL[sb, li, r, 2] * op[m, 2]
        )


@njit(inline="always", **_OPTS)
def _rotation(m, sb, RL, link, oR, Rw, sp):
    """Rotation of primitive ``m`` in the world, from its link's pose in state buffer
    ``sb``, into ``Rw[sp, m]``."""
    li = link[m]
    for r in range(3):
        for c in range(3):
            Rw[sp, m, r, c] = (
                RL[sb, li, r, 0] * oR[m, 0, c] + RL[sb, li, r, 1] * oR[m, 1, c] + RL[sb, li, r, 2] * oR[m, 2, c]
            )


LANES = 32
"""Default states per block of the batch kernels (:func:`_broad_range`): eight AVX2
registers of doubles per column of a block's bounding-sphere centres. Measured
against 4, 8, 16 and 64 (docs/performance.md): 4 and 8 gain little or lose, 16 to 64
gain alike."""


@njit(inline="always", **_OPTS)
def _fk_block(lo, hi, Q, parent, child, kind, jR, jp, axis, qidx, qmul, qoff, held_link, RL, pL, A, Rot):
    """Forward kinematics of the block of states ``lo .. hi - 1``, state ``lo + b`` into
    lane ``b`` of ``RL``, ``pL`` (lanes past ``hi - lo`` keep an earlier block's poses,
    which are never read)."""
    for b in range(hi - lo):
        _fk_state(b, lo + b, Q, parent, child, kind, jR, jp, axis, qidx, qmul, qoff, held_link, RL, pL, A, Rot)


@njit(inline="always", **_OPTS)
def _column(g, glinks, glink_c, RL, pL, first, n, Clb):
    """Geometry link g's bounding-sphere centre in the ``n`` states of the block (poses
    ``RL[first + lane]``, ``pL[first + lane]``): the column ``Clb[g, :, lane]``."""
    li = glinks[g]
    c0 = glink_c[g, 0]
    c1 = glink_c[g, 1]
    c2 = glink_c[g, 2]
    for b in range(n):
        i = first + b
        for r in range(3):
            Clb[g, r, b] = pL[i, li, r] + RL[i, li, r, 0] * c0 + RL[i, li, r, 1] * c1 + RL[i, li, r, 2] * c2


@njit(inline="always", **_OPTS)
def _near_pair(k, lp_ga, lp_gb, glink_r, margin, Clb, near):
    """``near[k, lane]``: whether link pair k's bounding spheres reach each other, for
    every lane of the block (the unlaned pass's test, the same arithmetic), in one loop
    over contiguous columns without a branch, which compiles to SIMD instructions."""
    ga = lp_ga[k]
    gb = lp_gb[k]
    reach = glink_r[ga] + glink_r[gb] + margin
    r2 = reach * reach
    xa = Clb[ga, 0]
    ya = Clb[ga, 1]
    za = Clb[ga, 2]
    xb = Clb[gb, 0]
    yb = Clb[gb, 1]
    zb = Clb[gb, 2]
    out = near[k]
    for b in range(out.shape[0]):
        dx = xa[b] - xb[b]
        dy = ya[b] - yb[b]
        dz = za[b] - zb[b]
        out[b] = not (dx * dx + dy * dy + dz * dz > r2)


@njit(inline="always", **_OPTS)
def _near_world(g, glink_r, margin, obs_R, obs_c, obs_half, Clb, nearw):
    """``nearw[g, o, lane]``: whether link g's bounding sphere reaches obstacle o's box,
    for every obstacle and lane of the block (:func:`_sphere_reaches_box`'s arithmetic,
    vectorised over the lanes)."""
    r2 = (glink_r[g] + margin) * (glink_r[g] + margin)
    x = Clb[g, 0]
    y = Clb[g, 1]
    z = Clb[g, 2]
    for o in range(obs_R.shape[0]):
        Ro = obs_R[o]
        out = nearw[g, o]
        for b in range(out.shape[0]):
            d0 = x[b] - obs_c[o, 0]
            d1 = y[b] - obs_c[o, 1]
            d2 = z[b] - obs_c[o, 2]
            acc = 0.0
            for i in range(3):
                e = abs(Ro[0, i] * d0 + Ro[1, i] * d1 + Ro[2, i] * d2) - obs_half[o, i]
                acc += e * e if e > 0.0 else 0.0
            out[b] = acc <= r2


@njit(**_OPTS)
def _broad_range(
    lo,
    hi,
    todo,
    Q,
    parent,
    child,
    kind,
    jR,
    jp,
    axis,
    qidx,
    qmul,
    qoff,
    held_link,
    fused,
    RL,
    pL,
    Rw,
    Cw,
    cready,
    rready,
    link,
    oR,
    op,
    prim_half,
    prim_radius,
    prim_shape,
    hull_v,
    hull_off,
    glinks,
    glink_c,
    glink_r,
    glink_box_c,
    glink_box_h,
    glink_prims,
    glink_world,
    obs_R,
    obs_c,
    obs_half,
    obs_shape,
    lp_ga,
    lp_gb,
    lp_active,
    cell_n,
    cell_q,
    cell_lo,
    cell_w,
    cell_wrap,
    cell_off,
    cell_live,
    order,
    margin,
    sat_margin,
    world,
    pairs,
    collect,
    status,
    hit_by,
    work,
    iwork,
    near,
    nearw,
    seen,
    Clb,
):
    """The broad phase of states ``lo .. hi - 1`` with ``todo`` set (see :func:`broad_phase`).

    Two modes. Unfused (``fused`` False): the poses of state ``s`` are given in
    ``RL[s]``, ``pL[s]``, ``Rw[s]``, ``Cw[s]`` (``cready``, ``rready`` all zero). Fused:
    ``RL``, ``pL``, ``Rw``, ``Cw`` hold one state (index 0); each state's forward
    kinematics runs here from ``Q[s]``, skipping the links with ``held_link`` set
    (posed once by the caller), and a primitive's centre and rotation are computed only
    when a test first needs them (``cready[m]``, ``rready[m]``: the state stamp they
    were computed for; ``_READY`` for a held link's).

    The tests of a state run in the order ``order`` (ids ``g < G``: geometry link g
    against the world; ``G + k``: link pair k for self-collision), so that the tests
    that collide most often come first and a colliding state stops after a few.

    Writes ``status[s]``: ``FREE``, ``COLLIDING`` or ``UNDECIDED`` (pairs left that only
    FCL decides, no exact collision found), and ``hit_by[s]``: the id of the test that
    found the collision (-1 for none). With ``collect`` the undecided pairs are appended
    to ``world`` and ``pairs`` (and dropped again for a state that turns out colliding);
    without, a state stops undecided at its first such pair (a caller collects them in
    a second pass). One call per range, not per state: a call passes some fifty arrays,
    which costs a youBot state's whole broad phase.

    States go in blocks of L (``Clb`` (G, 3, L); ``near`` (K, L), ``nearw`` (G, O, L)
    bools; ``seen`` (G + K,) int64; the last three are not read, and may be empty, when
    L = 1), laid out across lanes, a structure of arrays:
    state ``s`` is lane ``(s - lo) % L`` of its block. At a block's start its poses are
    read (fused: :func:`_fk_block` poses its states into lanes of ``RL``, ``pL``) and
    each link's bounding-sphere centre goes into the column ``Clb[g, :, lane]``
    (:func:`_column`). Then each state runs its tests and stops at its first
    collision; the first state of the block to reach a test computes that test's
    bounding-sphere screen for the whole block at once (:func:`_near_pair`,
    :func:`_near_world`: loops over the lanes without a branch, SIMD instructions),
    and every later state reads its answer (``seen``: the block each test's screen was
    computed for). A block whose states all collide early screens only the tests they
    reached. With L = 1 (:func:`check_one`) each test runs its screen directly: for one
    state the bookkeeping costs more than it saves.

    Returns:
        The number of exact box–box tests.
    """
    G = glinks.shape[0]
    O = obs_R.shape[0]
    W = glink_prims.shape[1]
    T = order.shape[0]
    exact = 0
    # scratch, from the caller's buffers (allocating it per call would cost a small
    # robot's whole check)
    sR = work[:9].reshape((3, 3))
    sA = work[9:18].reshape((3, 3))
    A = work[18:27].reshape((3, 3))
    Rot = work[27:36].reshape((3, 3))
    st = work[36:39]
    ca = work[39:42]
    cb = work[42:45]
    near_a = iwork[:W]
    near_b = iwork[W : 2 * W]
    L = Clb.shape[2]
    stamp = 0
    block = 0  # the block's stamp in ``seen``
    first = 0  # index in RL, pL of the block's first state
    n = 0  # states in the block
    if L > 1:
        seen[:] = 0
    for s in range(lo, hi):
        lane = (s - lo) % L
        if lane == 0:
            block += 1
            n = min(hi, s + L) - s
            first = 0 if fused else s
            if fused:
                _fk_block(s, s + n, Q, parent, child, kind, jR, jp, axis, qidx, qmul, qoff, held_link, RL, pL, A, Rot)
            for g in range(G):
                _column(g, glinks, glink_c, RL, pL, first, n, Clb)
        if not todo[s]:
            continue
        sb = first + lane  # the state's index in RL, pL
        sp = 0 if fused else s  # and in Rw, Cw: one state's buffers when fused
        if fused:
            stamp += 1
        nw = len(world)
        npairs = len(pairs)
        hit = False
        pending = False  # a pair left for FCL
        stop = False  # hit, or pending without collect
        for t in range(T):
            if stop:
                break
            test = order[t]
            if test < G:
                # ---- geometry link g against the world
                g = test
                if not glink_world[g]:
                    continue
                if L > 1 and seen[test] != block:
                    _near_world(g, glink_r, margin, obs_R, obs_c, obs_half, Clb, nearw)
                    seen[test] = block
                for o in range(O):
                    if stop:
                        break
                    if L == 1:
                        # one state: the screen's test itself (its bookkeeping would cost more)
                        if not _sphere_reaches_box(Clb[g, :, 0], glink_r[g] + margin, obs_R[o], obs_c[o], obs_half[o]):
                            continue
                    elif not nearw[g, o, lane]:
                        continue  # the link's bounding sphere misses the obstacle
                    for w in range(W):
                        m = glink_prims[g, w]
                        if m < 0:
                            break
                        if cready[m] < stamp:
                            _centre(m, sb, RL, pL, link, op, Cw, sp)
                            cready[m] = stamp
                        if not _sphere_reaches_box(Cw[sp, m], prim_radius[m] + margin, obs_R[o], obs_c[o], obs_half[o]):
                            continue
                        if rready[m] < stamp:
                            _rotation(m, sb, RL, link, oR, Rw, sp)
                            rready[m] = stamp
                        if prim_shape[m] == BOX and obs_shape[o] == BOX:
                            # two boxes: the separating-axis test without margin is exact
                            exact += 1
                            if _obb_overlap(
                                Rw[sp, m], Cw[sp, m], prim_half[m], obs_R[o], obs_c[o], obs_half[o], 0.0, sR, sA, st
                            ):
                                hit = stop = True
                                break
                            continue
                        if not _obb_overlap(
                            Rw[sp, m], Cw[sp, m], prim_half[m], obs_R[o], obs_c[o], obs_half[o], sat_margin, sR, sA, st
                        ):
                            continue
                        verdict = pair_verdict(
                            prim_shape[m],
                            Rw[sp, m],
                            Cw[sp, m],
                            prim_half[m],
                            hull_off[m],
                            hull_off[m + 1],
                            obs_shape[o],
                            obs_R[o],
                            obs_c[o],
                            obs_half[o],
                            0,
                            0,
                            hull_v,
                            sat_margin,
                        )
                        if verdict == COLLIDING:
                            exact += 1
                            hit = stop = True
                            break
                        if verdict == UNDECIDED:
                            if prim_shape[m] == MESH and _vertex_inside(
                                hull_v,
                                hull_off[m],
                                hull_off[m + 1],
                                Rw[sp, m],
                                Cw[sp, m],
                                obs_shape[o],
                                obs_R[o],
                                obs_c[o],
                                obs_half[o],
                                sat_margin,
                            ):
                                exact += 1
                                hit = stop = True
                                break
                            pending = True
                            if not collect:
                                stop = True
                                break
                            world.append((s, m, o))
            else:
                # ---- link pair k for self-collision
                k = test - G
                if not lp_active[k]:
                    continue
                ga = lp_ga[k]
                gb = lp_gb[k]
                if L == 1:
                    dx = Clb[ga, 0, 0] - Clb[gb, 0, 0]
                    dy = Clb[ga, 1, 0] - Clb[gb, 1, 0]
                    dz = Clb[ga, 2, 0] - Clb[gb, 2, 0]
                    reach = glink_r[ga] + glink_r[gb] + margin
                    if dx * dx + dy * dy + dz * dz > reach * reach:
                        continue
                else:
                    if seen[test] != block:
                        _near_pair(k, lp_ga, lp_gb, glink_r, margin, Clb, near)
                        seen[test] = block
                    if not near[k, lane]:
                        continue  # the links' bounding spheres are apart
                ci = -1
                if cell_n[k, 0] > 0 and Q.shape[0] > 0:
                    ci = _cell(k, s, Q, cell_n, cell_q, cell_lo, cell_w, cell_wrap, cell_off)
                    if ci >= 0 and not cell_live[ci, 2 * W]:
                        continue  # the joints between the two links are in a cell where they are apart
                la = glinks[ga]
                lb = glinks[gb]
                Ra = RL[sb, la]
                Rb = RL[sb, lb]
                for r in range(3):
                    ca[r] = (
                        pL[sb, la, r]
                        + Ra[r, 0] * glink_box_c[ga, 0]
                        + Ra[r, 1] * glink_box_c[ga, 1]
                        + Ra[r, 2] * glink_box_c[ga, 2]
                    )
                    cb[r] = (
                        pL[sb, lb, r]
                        + Rb[r, 0] * glink_box_c[gb, 0]
                        + Rb[r, 1] * glink_box_c[gb, 1]
                        + Rb[r, 2] * glink_box_c[gb, 2]
                    )
                if not _obb_overlap(Ra, ca, glink_box_h[ga], Rb, cb, glink_box_h[gb], sat_margin, sR, sA, st):
                    continue
                # primitives of each link that reach the other link's box, then their pairs
                # (the two loops are written out: as one inlined helper they
                # measured 4-10% slower on the PR2, and this is the innermost hot path)
                na = 0
                for w in range(W):
                    a = glink_prims[ga, w]
                    if a < 0:
                        break
                    if ci >= 0 and not cell_live[ci, w]:
                        continue  # every pair of a is apart in this cell
                    if cready[a] < stamp:
                        _centre(a, sb, RL, pL, link, op, Cw, sp)
                        cready[a] = stamp
                    if _sphere_reaches_box(Cw[sp, a], prim_radius[a] + margin, Rb, cb, glink_box_h[gb]):
                        near_a[na] = a
                        na += 1
                if na == 0:
                    continue
                nb = 0
                for w in range(W):
                    b = glink_prims[gb, w]
                    if b < 0:
                        break
                    if ci >= 0 and not cell_live[ci, W + w]:
                        continue
                    if cready[b] < stamp:
                        _centre(b, sb, RL, pL, link, op, Cw, sp)
                        cready[b] = stamp
                    if _sphere_reaches_box(Cw[sp, b], prim_radius[b] + margin, Ra, ca, glink_box_h[ga]):
                        near_b[nb] = b
                        nb += 1
                for ia in range(na):
                    if stop:
                        break
                    a = near_a[ia]
                    for ib in range(nb):
                        b = near_b[ib]
                        dx = Cw[sp, a, 0] - Cw[sp, b, 0]
                        dy = Cw[sp, a, 1] - Cw[sp, b, 1]
                        dz = Cw[sp, a, 2] - Cw[sp, b, 2]
                        reach = prim_radius[a] + prim_radius[b] + margin
                        if dx * dx + dy * dy + dz * dz > reach * reach:
                            continue
                        if rready[a] < stamp:
                            _rotation(a, sb, RL, link, oR, Rw, sp)
                            rready[a] = stamp
                        if rready[b] < stamp:
                            _rotation(b, sb, RL, link, oR, Rw, sp)
                            rready[b] = stamp
                        # each one's sphere against the other's box: a few operations that
                        # spare most pairs the 15-axis test
                        if not _sphere_reaches_box(
                            Cw[sp, a], prim_radius[a] + margin, Rw[sp, b], Cw[sp, b], prim_half[b]
                        ):
                            continue
                        if not _sphere_reaches_box(
                            Cw[sp, b], prim_radius[b] + margin, Rw[sp, a], Cw[sp, a], prim_half[a]
                        ):
                            continue
                        if prim_shape[a] == BOX and prim_shape[b] == BOX:
                            # two boxes: the separating-axis test without margin is exact
                            exact += 1
                            if _obb_overlap(
                                Rw[sp, a], Cw[sp, a], prim_half[a], Rw[sp, b], Cw[sp, b], prim_half[b], 0.0, sR, sA, st
                            ):
                                hit = stop = True
                                break
                            continue
                        if not _obb_overlap(
                            Rw[sp, a],
                            Cw[sp, a],
                            prim_half[a],
                            Rw[sp, b],
                            Cw[sp, b],
                            prim_half[b],
                            sat_margin,
                            sR,
                            sA,
                            st,
                        ):
                            continue
                        verdict = pair_verdict(
                            prim_shape[a],
                            Rw[sp, a],
                            Cw[sp, a],
                            prim_half[a],
                            hull_off[a],
                            hull_off[a + 1],
                            prim_shape[b],
                            Rw[sp, b],
                            Cw[sp, b],
                            prim_half[b],
                            hull_off[b],
                            hull_off[b + 1],
                            hull_v,
                            sat_margin,
                        )
                        if verdict == COLLIDING:
                            exact += 1
                            hit = stop = True
                            break
                        if verdict == UNDECIDED:
                            pending = True
                            if not collect:
                                stop = True
                                break
                            pairs.append((s, a, b))
            if hit:
                hit_by[s] = test
        if hit:
            status[s] = COLLIDING
            # an exact collision decides the state: FCL need not see its pairs
            while len(world) > nw:
                world.pop()
            while len(pairs) > npairs:
                pairs.pop()
        else:
            status[s] = UNDECIDED if pending else FREE
    return exact


@njit(**_OPTS)
def broad_phase(
    RL,
    pL,
    Rw,
    Cw,
    todo,
    Q,
    prim_half,
    prim_radius,
    prim_shape,
    hull_v,
    hull_off,
    glinks,
    glink_c,
    glink_r,
    glink_box_c,
    glink_box_h,
    glink_prims,
    glink_world,
    obs_R,
    obs_c,
    obs_half,
    obs_shape,
    lp_ga,
    lp_gb,
    lp_active,
    cell_n,
    cell_q,
    cell_lo,
    cell_w,
    cell_wrap,
    cell_off,
    cell_live,
    order,
    margin,
    sat_margin,
):
    """Collision verdicts of a batch whose poses are given, up to the pairs only FCL can decide.

    For each state (``todo`` True), in the order ``order`` of the tests (see
    :func:`_broad_range`): robot links against obstacles (link sphere against the
    obstacle's box, then each primitive's sphere against it, then the separating axis
    test of the two boxes), and the link pairs checked for self-collision (link
    spheres, link boxes, each primitive's sphere against the other link's box, then
    the pairs of the primitives that reach it: spheres, sphere against box, boxes).
    Every primitive pair of a checked link pair is a checked pair (the allowed set is
    per link pair). A pair of two boxes is decided exactly by the separating-axis test
    without margin; any other surviving pair by GJK
    (:func:`~mpv_planner.kernels.gjk.pair_verdict`), and returned for FCL when GJK
    leaves it undecided; a mesh piece (``MESH``) whose hull overlaps is first tested
    for a hull vertex inside the obstacle. A state stops at its first exact collision.
    ``Q`` (B, dof), the robot configurations of the poses, lets the link pairs with
    joint cells skip the primitives spared in the state's cell; an empty (0, 1) array
    skips nothing.

    Returns:
        ``(colliding, world, pairs, exact)``: (B,) bool; (N, 3) int64 rows (state,
        primitive, obstacle) and (M, 3) rows (state, primitive a, primitive b) for FCL;
        the number of exact box–box tests.

    Notes:
        O(B (G O + K)) for G geometry links, O obstacles and K link pairs, plus the
        primitive pairs of the links that are near; every filter is conservative (a
        primitive lies inside its bounding sphere and its box), so no colliding pair
        is dropped, and the verdicts do not depend on ``order``.
    """
    B = RL.shape[0]
    P = Rw.shape[1]
    world = List.empty_list(_TRIPLE)
    pairs = List.empty_list(_TRIPLE)
    status = np.zeros(B, dtype=np.int8)
    hit_by = np.full(B, -1, dtype=np.int64)
    none_i = np.zeros(0, dtype=np.int64)
    none_m = np.zeros((0, 3))
    exact = _broad_range(
        0,
        B,
        todo,
        Q,
        none_i,
        none_i,
        none_i,
        np.zeros((0, 3, 3)),
        none_m,
        none_m,
        none_i,
        np.zeros(0),
        np.zeros(0),
        np.zeros(0, dtype=np.bool_),
        False,
        RL,
        pL,
        Rw,
        Cw,
        np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        none_i,
        np.zeros((0, 3, 3)),
        none_m,
        prim_half,
        prim_radius,
        prim_shape,
        hull_v,
        hull_off,
        glinks,
        glink_c,
        glink_r,
        glink_box_c,
        glink_box_h,
        glink_prims,
        glink_world,
        obs_R,
        obs_c,
        obs_half,
        obs_shape,
        lp_ga,
        lp_gb,
        lp_active,
        cell_n,
        cell_q,
        cell_lo,
        cell_w,
        cell_wrap,
        cell_off,
        cell_live,
        order,
        margin,
        sat_margin,
        world,
        pairs,
        True,
        status,
        hit_by,
        np.empty(45),
        np.empty(2 * glink_prims.shape[1], dtype=np.int64),
        np.zeros((lp_ga.shape[0], LANES), dtype=np.bool_),
        np.zeros((glinks.shape[0], obs_R.shape[0], LANES), dtype=np.bool_),
        np.zeros(glinks.shape[0] + lp_ga.shape[0], dtype=np.int64),
        np.zeros((glinks.shape[0], 3, LANES)),
    )
    colliding = status == COLLIDING
    world_arr = np.empty((len(world), 3), dtype=np.int64)
    for i in range(len(world)):
        world_arr[i, 0], world_arr[i, 1], world_arr[i, 2] = world[i]
    pair_arr = np.empty((len(pairs), 3), dtype=np.int64)
    for i in range(len(pairs)):
        pair_arr[i, 0], pair_arr[i, 1], pair_arr[i, 2] = pairs[i]
    return colliding, world_arr, pair_arr, exact


@njit(inline="always", **_OPTS)
def _hold(n_links, link, held_link, held_RL, held_pL, held_Rw, held_Cw, RL, pL, Rw, Cw, cready, rready):
    """Copy the held links' poses (and their primitives') into every lane of the state
    buffers, and mark every other primitive's pose as not computed."""
    for li in range(n_links):
        if held_link[li]:
            for b in range(RL.shape[0]):
                RL[b, li] = held_RL[li]
                pL[b, li] = held_pL[li]
    for m in range(link.shape[0]):
        if held_link[link[m]]:
            for b in range(Rw.shape[0]):
                Rw[b, m] = held_Rw[m]
                Cw[b, m] = held_Cw[m]
            cready[m] = _READY
            rready[m] = _READY
        else:
            cready[m] = 0
            rready[m] = 0


@njit(**_OPTS)
def _check_range(
    lo,
    hi,
    todo,
    Q,
    parent,
    child,
    kind,
    jR,
    jp,
    axis,
    qidx,
    qmul,
    qoff,
    n_links,
    link,
    oR,
    op,
    held_link,
    held_RL,
    held_pL,
    held_Rw,
    held_Cw,
    prim_half,
    prim_radius,
    prim_shape,
    hull_v,
    hull_off,
    glinks,
    glink_c,
    glink_r,
    glink_box_c,
    glink_box_h,
    glink_prims,
    glink_world,
    obs_R,
    obs_c,
    obs_half,
    obs_shape,
    lp_ga,
    lp_gb,
    lp_active,
    cell_n,
    cell_q,
    cell_lo,
    cell_w,
    cell_wrap,
    cell_off,
    cell_live,
    order,
    margin,
    sat_margin,
    lanes,
    status,
    hit_by,
):
    """The fused check of states ``lo .. hi - 1``: buffers of ``lanes`` states (at most
    the range's), the held links' poses copied into each once, then
    :func:`_broad_range` in fused mode (stopping a state at its first pair for FCL)."""
    P = link.shape[0]
    L = max(1, min(lanes, hi - lo))  # a small batch: buffers of its size
    RL = np.zeros((L, n_links, 3, 3))
    pL = np.zeros((L, n_links, 3))
    Rw = np.empty((1, P, 3, 3))
    Cw = np.empty((1, P, 3))
    cready = np.zeros(P, dtype=np.int64)
    rready = np.zeros(P, dtype=np.int64)
    _hold(n_links, link, held_link, held_RL, held_pL, held_Rw, held_Cw, RL, pL, Rw, Cw, cready, rready)
    world = List.empty_list(_TRIPLE)
    pairs = List.empty_list(_TRIPLE)
    return _broad_range(
        lo,
        hi,
        todo,
        Q,
        parent,
        child,
        kind,
        jR,
        jp,
        axis,
        qidx,
        qmul,
        qoff,
        held_link,
        True,
        RL,
        pL,
        Rw,
        Cw,
        cready,
        rready,
        link,
        oR,
        op,
        prim_half,
        prim_radius,
        prim_shape,
        hull_v,
        hull_off,
        glinks,
        glink_c,
        glink_r,
        glink_box_c,
        glink_box_h,
        glink_prims,
        glink_world,
        obs_R,
        obs_c,
        obs_half,
        obs_shape,
        lp_ga,
        lp_gb,
        lp_active,
        cell_n,
        cell_q,
        cell_lo,
        cell_w,
        cell_wrap,
        cell_off,
        cell_live,
        order,
        margin,
        sat_margin,
        world,
        pairs,
        False,
        status,
        hit_by,
        np.empty(45),
        np.empty(2 * glink_prims.shape[1], dtype=np.int64),
        np.zeros((lp_ga.shape[0], L), dtype=np.bool_),
        np.zeros((glinks.shape[0], obs_R.shape[0], L), dtype=np.bool_),
        np.zeros(glinks.shape[0] + lp_ga.shape[0], dtype=np.int64),
        np.zeros((glinks.shape[0], 3, L)),
    )


@njit(parallel=True, **_OPTS)
def check_batch(
    Q,
    parent,
    child,
    kind,
    jR,
    jp,
    axis,
    qidx,
    qmul,
    qoff,
    n_links,
    link,
    oR,
    op,
    held_link,
    held_RL,
    held_pL,
    held_Rw,
    held_Cw,
    prim_half,
    prim_radius,
    prim_shape,
    hull_v,
    hull_off,
    glinks,
    glink_c,
    glink_r,
    glink_box_c,
    glink_box_h,
    glink_prims,
    glink_world,
    obs_R,
    obs_c,
    obs_half,
    obs_shape,
    lp_ga,
    lp_gb,
    lp_active,
    cell_n,
    cell_q,
    cell_lo,
    cell_w,
    cell_wrap,
    cell_off,
    cell_live,
    order,
    margin,
    sat_margin,
    lanes,
    n_chunks,
):
    """Forward kinematics, primitive poses and broad phase of a batch in one pass, on threads.

    The batch is split into ``n_chunks`` contiguous chunks run in parallel (numba's
    thread pool; ``n_chunks`` 1 runs on the calling thread only, with no launch cost
    beyond a call). Each chunk runs in blocks of ``lanes`` states laid out as a
    structure of arrays (:func:`_broad_range`, fused with lanes; ``lanes`` < 2: one
    state at a time): forward kinematics of the block's states, of the links no held
    joint chain fixes (``held_link``: links whose pose no free joint changes, posed
    once from ``held_RL``, ``held_pL`` and their primitives from ``held_Rw``,
    ``held_Cw``); then per state the tests in ``order``, each test's bounding-sphere
    screen computed for the whole block at once by the first state that reaches it, a
    primitive's pose only when a test reaches it, and an exit at the first collision;
    no batch-sized pose array is written. A state with a pair only FCL can decide
    stops there as ``UNDECIDED``: the caller runs :func:`broad_phase` on those few
    states to collect their pairs.

    Returns:
        ``(status, exact, hit_by)``: (B,) int8 ``FREE`` / ``COLLIDING`` / ``UNDECIDED``,
        the number of exact box–box tests, and (B,) int64 the id of the test that
        found each collision (-1 for none; see :func:`_broad_range`), from which a
        caller counts how often each test collides.

    Notes:
        O(B (J + G O + K)) work over ``n_chunks`` threads plus the primitive poses and
        pairs of the links that are near; one parallel launch (20-30 µs on a small
        machine) per call when ``n_chunks`` > 1.
    """
    B = Q.shape[0]
    status = np.zeros(B, dtype=np.int8)
    hit_by = np.full(B, -1, dtype=np.int64)
    todo = np.ones(B, dtype=np.bool_)
    exact = np.zeros(n_chunks, dtype=np.int64)
    size = (B + n_chunks - 1) // n_chunks
    for c in prange(n_chunks):
        exact[c] = _check_range(
            c * size,
            min(B, (c + 1) * size),
            todo,
            Q,
            parent,
            child,
            kind,
            jR,
            jp,
            axis,
            qidx,
            qmul,
            qoff,
            n_links,
            link,
            oR,
            op,
            held_link,
            held_RL,
            held_pL,
            held_Rw,
            held_Cw,
            prim_half,
            prim_radius,
            prim_shape,
            hull_v,
            hull_off,
            glinks,
            glink_c,
            glink_r,
            glink_box_c,
            glink_box_h,
            glink_prims,
            glink_world,
            obs_R,
            obs_c,
            obs_half,
            obs_shape,
            lp_ga,
            lp_gb,
            lp_active,
            cell_n,
            cell_q,
            cell_lo,
            cell_w,
            cell_wrap,
            cell_off,
            cell_live,
            order,
            margin,
            sat_margin,
            lanes,
            status,
            hit_by,
        )
    return status, exact.sum(), hit_by


@njit(**_OPTS)
def check_serial(
    Q,
    parent,
    child,
    kind,
    jR,
    jp,
    axis,
    qidx,
    qmul,
    qoff,
    n_links,
    link,
    oR,
    op,
    held_link,
    held_RL,
    held_pL,
    held_Rw,
    held_Cw,
    prim_half,
    prim_radius,
    prim_shape,
    hull_v,
    hull_off,
    glinks,
    glink_c,
    glink_r,
    glink_box_c,
    glink_box_h,
    glink_prims,
    glink_world,
    obs_R,
    obs_c,
    obs_half,
    obs_shape,
    lp_ga,
    lp_gb,
    lp_active,
    cell_n,
    cell_q,
    cell_lo,
    cell_w,
    cell_wrap,
    cell_off,
    cell_live,
    order,
    margin,
    sat_margin,
    lanes,
    status,
    hit_by,
):
    """:func:`check_batch` on the calling thread (``lanes`` states per block), into the
    caller's ``status`` and ``hit_by`` ((B,) int8 and int64, written for every state): a
    small check pays one compiled call and no output arrays.

    Returns:
        The number of exact box–box tests.
    """
    B = Q.shape[0]
    for s in range(B):
        hit_by[s] = -1
    return _check_range(
        0,
        B,
        np.ones(B, dtype=np.bool_),
        Q,
        parent,
        child,
        kind,
        jR,
        jp,
        axis,
        qidx,
        qmul,
        qoff,
        n_links,
        link,
        oR,
        op,
        held_link,
        held_RL,
        held_pL,
        held_Rw,
        held_Cw,
        prim_half,
        prim_radius,
        prim_shape,
        hull_v,
        hull_off,
        glinks,
        glink_c,
        glink_r,
        glink_box_c,
        glink_box_h,
        glink_prims,
        glink_world,
        obs_R,
        obs_c,
        obs_half,
        obs_shape,
        lp_ga,
        lp_gb,
        lp_active,
        cell_n,
        cell_q,
        cell_lo,
        cell_w,
        cell_wrap,
        cell_off,
        cell_live,
        order,
        margin,
        sat_margin,
        lanes,
        status,
        hit_by,
    )


ONE_SLOTS = (
    "i1 robot_index",
    "f1 lo",
    "f1 hi",
    "b1 wrap",
    "f0 tol",
    "i1 parent",
    "i1 child",
    "i1 kind",
    "f3 jR",
    "f2 jp",
    "f2 axis",
    "i1 qidx",
    "f1 qmul",
    "f1 qoff",
    "i0 n_links",
    "i1 link",
    "f3 oR",
    "f2 op",
    "b1 held_link",
    "f3 held_RL",
    "f2 held_pL",
    "f3 held_Rw",
    "f2 held_Cw",
    "f2 prim_half",
    "f1 prim_radius",
    "i1 prim_shape",
    "f2 hull_v",
    "i1 hull_off",
    "i1 glinks",
    "f2 glink_c",
    "f1 glink_r",
    "f2 glink_box_c",
    "f2 glink_box_h",
    "i2 glink_prims",
    "b1 glink_world",
    "f3 obs_R",
    "f2 obs_c",
    "f2 obs_half",
    "i1 obs_shape",
    "i1 lp_ga",
    "i1 lp_gb",
    "b1 lp_active",
    "i2 cell_n",
    "i2 cell_q",
    "f2 cell_lo",
    "f2 cell_w",
    "b2 cell_wrap",
    "i1 cell_off",
    "b2 cell_live",
    "i1 order",
    "f0 margin",
    "f0 sat_margin",
)
"""The arguments :func:`check_one` reads from its packed buffers, in order: buffer
(``f`` float64, ``i`` int64, ``b`` bool) and number of dimensions (0 for a scalar),
then the name, as :func:`check_serial` takes them (with the bounds first)."""


def pack_one(values) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The packed buffers of :func:`check_one` from the values of :data:`ONE_SLOTS`.

    A compiled call unboxes each array argument (a few hundred nanoseconds each): one
    state's check through fifty arguments costs several times what the check of a
    small robot does, so the single-state entry takes four buffers and a table of
    where each argument lies in them.

    Returns:
        ``(fbuf, ibuf, bbuf, meta)``: float64, int64 and bool buffers, and (K, 4) int64
        rows (offset, shape...) per slot.
    """
    if len(values) != len(ONE_SLOTS):
        raise MpvError(f"pack_one takes {len(ONE_SLOTS)} values, got {len(values)}")
    parts: dict[str, list[np.ndarray]] = {"f": [], "i": [], "b": []}
    size = {"f": 0, "i": 0, "b": 0}
    dtype = {"f": np.float64, "i": np.int64, "b": np.bool_}
    meta = np.zeros((len(ONE_SLOTS), 4), dtype=np.int64)
    for k, (slot, v) in enumerate(zip(ONE_SLOTS, values)):
        kind, ndim = slot[0], int(slot[1])
        a: np.ndarray = np.asarray(v, dtype=dtype[kind])
        if a.ndim != ndim:
            raise MpvError(f"{slot.split()[1]} has {a.ndim} dimensions, {ndim} expected")
        meta[k, 0] = size[kind]
        meta[k, 1 : 1 + ndim] = a.shape
        flat = a.reshape(-1)
        parts[kind].append(flat)
        size[kind] += flat.size
    bufs = [np.ascontiguousarray(np.concatenate(parts[c])) if parts[c] else np.zeros(0, dtype=dtype[c]) for c in "fib"]
    return bufs[0], bufs[1], bufs[2], meta


def one_buffers(n_links: int, n_prims: int, n_glinks: int, width: int, dof: int) -> tuple[np.ndarray, np.ndarray]:
    """The work buffers of :func:`check_one`: ``(work, iwork)`` (see :func:`one_views` for
    the caller's views of the robot configuration, verdict and test in them)."""
    return (
        np.zeros(12 * (n_links + n_prims) + 3 * n_glinks + 45 + dof),
        np.zeros(2 * n_prims + 2 * width + 2, dtype=np.int64),
    )


def one_views(work: np.ndarray, iwork: np.ndarray, dof: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Views of :func:`check_one`'s buffers: the robot configuration (1, dof) it checks (its
    non-planning joints are the caller's to set), and the verdict (1,) int8 and the test
    that found a collision (1,) int64 it writes."""
    return work[work.shape[0] - dof :].reshape(1, dof), iwork[-2:-1].view(np.int8)[:1], iwork[-1:]


@njit(inline="always", **_OPTS)
def _s(buf, meta, k):
    return buf[meta[k, 0]]


@njit(inline="always", **_OPTS)
def _v1(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1]]


@njit(inline="always", **_OPTS)
def _v2(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1] * meta[k, 2]].reshape((meta[k, 1], meta[k, 2]))


@njit(inline="always", **_OPTS)
def _v3(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1] * meta[k, 2] * meta[k, 3]].reshape((meta[k, 1], meta[k, 2], meta[k, 3]))


@njit(**_OPTS)
def check_one(q, fb, ib, bb, meta, work, iwork):
    """One full configuration ``q`` (n,): finite, inside the bounds, then :func:`check_serial`.

    The tables come packed (:func:`pack_one`, slots :data:`ONE_SLOTS`): the bounds are
    those of :func:`~mpv_planner.kernels.search.within_bounds` (``lo``, ``hi`` widened
    by ``tol``, the ``wrap`` columns compared after wrapping to [-pi, pi)). ``qr`` (1,
    dof) is the robot configuration buffer, its non-planning joints at their reference
    values: ``q`` is written into its columns ``robot_index``. ``work`` (``12 (L + P) +
    3 G + 45`` floats, L links, P primitives, G geometry links, zeros at first, then the
    robot configuration ``qr`` (1, dof), its non-planning joints at their reference
    values) and ``iwork`` (``2 P + 2 W`` int64, W the most primitives of a link, then
    the verdict and the test that found a collision) are the state's buffers and outputs
    (:func:`one_buffers`, :func:`one_views`), kept by the caller between calls: a call
    allocates nothing, and numba unboxes seven arrays (about 0.2 µs each).

    Returns:
        -1 for a non-finite value, -2 outside the bounds (verdict and test not
        written), else the number of exact box-box tests, with the verdict and the test
        written (:func:`one_views`).
    """
    n_links = _s(ib, meta, 14)
    link = _v1(ib, meta, 15)
    P = link.shape[0]
    G = _v1(ib, meta, 28).shape[0]
    W = _v2(ib, meta, 33).shape[1]
    base = 12 * n_links + 12 * P + 45 + 3 * G  # work: poses, scratch, Clb, then qr
    qr = work[base:].reshape((1, work.shape[0] - base))
    status = iwork[iwork.shape[0] - 2 : iwork.shape[0] - 1].view(np.int8)[:1]
    hit_by = iwork[iwork.shape[0] - 1 :]
    robot_index = _v1(ib, meta, 0)
    lo = _v1(fb, meta, 1)
    hi = _v1(fb, meta, 2)
    wrap = _v1(bb, meta, 3)
    tol = _s(fb, meta, 4)
    two_pi = 2.0 * np.pi
    n = q.shape[0]
    for i in range(n):
        if not np.isfinite(q[i]):
            return -1
    for i in range(n):
        x = q[i]
        if wrap[i]:
            x = (x + np.pi) % two_pi - np.pi
        if not (x >= lo[i] - tol and x <= hi[i] + tol):
            return -2
    for i in range(n):
        qr[0, robot_index[i]] = q[i]
    hit_by[0] = -1
    held_link = _v1(bb, meta, 18)
    none = iwork[:0]  # a block of one state reads no block screens
    RL = work[: 9 * n_links].reshape((1, n_links, 3, 3))
    pL = work[9 * n_links : 12 * n_links].reshape((1, n_links, 3))
    Rw = work[12 * n_links : 12 * n_links + 9 * P].reshape((1, P, 3, 3))
    Cw = work[12 * n_links + 9 * P : 12 * n_links + 12 * P].reshape((1, P, 3))
    cready = iwork[:P]
    rready = iwork[P : 2 * P]
    _hold(
        n_links,
        link,
        held_link,
        _v3(fb, meta, 19),
        _v2(fb, meta, 20),
        _v3(fb, meta, 21),
        _v2(fb, meta, 22),
        RL,
        pL,
        Rw,
        Cw,
        cready,
        rready,
    )
    return _broad_range(
        0,
        1,
        _ONE,
        qr,
        _v1(ib, meta, 5),
        _v1(ib, meta, 6),
        _v1(ib, meta, 7),
        _v3(fb, meta, 8),
        _v2(fb, meta, 9),
        _v2(fb, meta, 10),
        _v1(ib, meta, 11),
        _v1(fb, meta, 12),
        _v1(fb, meta, 13),
        held_link,
        True,
        RL,
        pL,
        Rw,
        Cw,
        cready,
        rready,
        link,
        _v3(fb, meta, 16),
        _v2(fb, meta, 17),
        _v2(fb, meta, 23),
        _v1(fb, meta, 24),
        _v1(ib, meta, 25),
        _v2(fb, meta, 26),
        _v1(ib, meta, 27),
        _v1(ib, meta, 28),
        _v2(fb, meta, 29),
        _v1(fb, meta, 30),
        _v2(fb, meta, 31),
        _v2(fb, meta, 32),
        _v2(ib, meta, 33),
        _v1(bb, meta, 34),
        _v3(fb, meta, 35),
        _v2(fb, meta, 36),
        _v2(fb, meta, 37),
        _v1(ib, meta, 38),
        _v1(ib, meta, 39),
        _v1(ib, meta, 40),
        _v1(bb, meta, 41),
        _v2(ib, meta, 42),
        _v2(ib, meta, 43),
        _v2(fb, meta, 44),
        _v2(fb, meta, 45),
        _v2(bb, meta, 46),
        _v1(ib, meta, 47),
        _v2(bb, meta, 48),
        _v1(ib, meta, 49),
        _s(fb, meta, 50),
        _s(fb, meta, 51),
        List.empty_list(_TRIPLE),  # unused without collect (passing lists in costs more)
        List.empty_list(_TRIPLE),
        False,
        status,
        hit_by,
        work[12 * n_links + 12 * P : 12 * n_links + 12 * P + 45],
        iwork[2 * P : 2 * P + 2 * W],
        none.view(np.bool_).reshape((0, 1)),
        none.view(np.bool_).reshape((0, 0, 1)),
        none,
        work[12 * n_links + 12 * P + 45 : base].reshape((G, 3, 1)),
    )
