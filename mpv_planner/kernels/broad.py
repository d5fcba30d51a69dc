"""Broad phase of the collision kernels: the tests of a range of states, in blocks laid
out as a structure of arrays, with their bounding-sphere screens computed for a whole
block at once, each primitive's pose computed only when a test reaches it, and an exit
at a state's first collision.

A test is a geometry link against the world (id ``g < G``) or a link pair for
self-collision (id ``G + k``); its surviving primitive pairs go to the narrow phase
(:mod:`.narrow`). Every filter is conservative (a primitive lies inside its bounding
sphere and its box), so no colliding pair is dropped and the verdicts do not depend on
the order of the tests.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import COLLIDING, FREE, UNDECIDED  # noqa: F401
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.narrow import obb_overlap, prim_obstacle, prim_pair, sphere_reaches_box
from mpv_planner.kernels.pose import centre, column, fk_block, rotation

DEPENDS = ("codes.py", "gjk.py", "kinematics.py", "layout.py", "narrow.py", "pose.py")
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "dd9136f10666e1d952632d512bc1b415d2fe53c8c586eabc89d8edd780609df9"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it): numba keys the
on-disk cache of a kernel by its own file only, so a change of a module it compiles in
must come with an edit here."""


@njit(inline="always", **_OPTS)
def cell_of(k, s, Q, model):
    """Row of ``cell_live`` for link pair ``k`` and configuration ``Q[s]``: the joint cell
    the values of the joints between its links fall in
    (:mod:`mpv_planner.collision.joint_cells`); -1 outside the pair's grid."""
    cell_n, cell_q, cell_lo, cell_w = model.cell_n, model.cell_q, model.cell_lo, model.cell_w
    idx = 0
    for ax in range(2):
        v = Q[s, cell_q[k, ax]]
        if model.cell_wrap[k, ax]:
            v = (v + np.pi) % (2.0 * np.pi) - np.pi
        x = (v - cell_lo[k, ax]) / cell_w[k, ax]
        if not (x >= 0.0 and x < cell_n[k, ax]):
            return -1
        idx = idx * cell_n[k, ax] + int(x)
    return model.cell_off[k] + idx


@njit(inline="always", **_OPTS)
def near_pair(k, model, margin, Clb, near):
    """``near[k, lane]``: whether link pair k's bounding spheres reach each other, for
    every lane of the block (the unlaned pass's test, the same arithmetic), in one loop
    over contiguous columns without a branch, which compiles to SIMD instructions."""
    ga = model.lp_ga[k]
    gb = model.lp_gb[k]
    reach = model.glink_r[ga] + model.glink_r[gb] + margin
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
def near_world(g, model, scene, Clb, nearw):
    """``nearw[g, o, lane]``: whether link g's bounding sphere reaches obstacle o's box,
    for every obstacle and lane of the block (:func:`~.narrow.sphere_reaches_box`'s
    arithmetic, vectorised over the lanes)."""
    r = model.glink_r[g] + scene.margin
    r2 = r * r
    obs_R, obs_c, obs_half = scene.obs_R, scene.obs_c, scene.obs_half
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
def broad_range(lo, hi, todo, Q, fused, collect, model, scene, order, data):
    """The broad phase of states ``lo .. hi - 1`` with ``todo`` set (see
    :func:`~.batch.broad_phase`), tables ``model``, ``scene`` (:mod:`.layout`), tests in
    the order ``order``, one thread's ``data``.

    Two modes. Unfused (``fused`` False): the poses of state ``s`` are given in
    ``data.RL[s]``, ``pL[s]``, ``Rw[s]``, ``Cw[s]`` (``cready``, ``rready`` all zero).
    Fused: ``RL``, ``pL`` hold a block of states, ``Rw``, ``Cw`` one state (index 0);
    each block's forward kinematics runs here from ``Q``, skipping the links the scene
    holds (posed once by the caller), and a primitive's centre and rotation are
    computed only when a test first needs them (``cready[m]``, ``rready[m]``: the
    state stamp they were computed for; :data:`~.pose.READY` for a held link's).

    The tests of a state run in the order ``order`` (ids ``g < G``: geometry link g
    against the world; ``G + k``: link pair k for self-collision), so that the tests
    that collide most often come first and a colliding state stops after a few.

    Writes ``data.status[s]``: ``FREE``, ``COLLIDING`` or ``UNDECIDED`` (pairs left that
    only FCL decides, no exact collision found), and ``data.hit_by[s]``: the id of the
    test that found the collision (-1 for none). With ``collect`` the undecided pairs
    are appended to ``data.world`` and ``data.pairs`` (and dropped again for a state
    that turns out colliding); without, a state stops undecided at its first such pair
    (a caller collects them in a second pass).

    States go in blocks of L (``Clb`` (G, 3, L); ``near`` (K, L), ``nearw`` (G, O, L)
    bools; ``seen`` (G + K,) int64; the last three are not read, and may be empty, when
    L = 1), laid out across lanes, a structure of arrays: state ``s`` is lane
    ``(s - lo) % L`` of its block. At a block's start its poses are read (fused:
    :func:`~.pose.fk_block` poses its states into lanes of ``RL``, ``pL``) and each
    link's bounding-sphere centre goes into the column ``Clb[g, :, lane]``
    (:func:`~.pose.column`). Then each state runs its tests and stops at its first
    collision; the first state of the block to reach a test computes that test's
    bounding-sphere screen for the whole block at once (:func:`near_pair`,
    :func:`near_world`: loops over the lanes without a branch, SIMD instructions), and
    every later state reads its answer (``seen``: the block each test's screen was
    computed for). With L = 1 (:func:`~.batch.check_one`) each test runs its screen
    directly: for one state the bookkeeping costs more than it saves.

    Returns:
        The number of exact tests.

    Notes:
        O((hi - lo) (J + G O + K)) plus the primitive pairs of the links that are near,
        for J joints, G geometry links, O obstacles and K link pairs.
    """
    G = model.glinks.shape[0]
    O = scene.obs_R.shape[0]
    W = model.glink_prims.shape[1]
    T = order.shape[0]
    glink_r, glink_prims, prim_radius = model.glink_r, model.glink_prims, model.prim_radius
    glink_box_c, glink_box_h = model.glink_box_c, model.glink_box_h
    obs_R, obs_c, obs_half = scene.obs_R, scene.obs_c, scene.obs_half
    margin = scene.margin
    sat_margin = scene.sat_margin
    RL, pL, Cw, cready, rready = data.RL, data.pL, data.Cw, data.cready, data.rready
    cell_live = model.cell_live
    world, pairs = data.world, data.pairs
    exact = 0
    # scratch, from the caller's buffers (allocating it per call would cost a small
    # robot's whole check)
    work = data.work
    sR = work[:9].reshape((3, 3))
    sA = work[9:18].reshape((3, 3))
    A = work[18:27].reshape((3, 3))
    Rot = work[27:36].reshape((3, 3))
    st = work[36:39]
    ca = work[39:42]
    cb = work[42:45]
    near_a = data.iwork[:W]
    near_b = data.iwork[W : 2 * W]
    Clb = data.Clb
    L = Clb.shape[2]
    stamp = 0
    block = 0  # the block's stamp in ``seen``
    first = 0  # index in RL, pL of the block's first state
    n = 0  # states in the block
    if L > 1:
        data.seen[:] = 0
    for s in range(lo, hi):
        lane = (s - lo) % L
        if lane == 0:
            block += 1
            n = min(hi, s + L) - s
            first = 0 if fused else s
            if fused:
                fk_block(s, s + n, Q, model, scene, data, A, Rot)
            for g in range(G):
                column(g, model, data, first, n)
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
                if not scene.glink_world[g]:
                    continue
                if L > 1 and data.seen[test] != block:
                    near_world(g, model, scene, Clb, data.nearw)
                    data.seen[test] = block
                for o in range(O):
                    if stop:
                        break
                    if L == 1:
                        # one state: the screen's test itself (its bookkeeping would cost more)
                        if not sphere_reaches_box(Clb[g, :, 0], glink_r[g] + margin, obs_R[o], obs_c[o], obs_half[o]):
                            continue
                    elif not data.nearw[g, o, lane]:
                        continue  # the link's bounding sphere misses the obstacle
                    for w in range(W):
                        m = glink_prims[g, w]
                        if m < 0:
                            break
                        if cready[m] < stamp:
                            centre(m, sb, model, data, sp)
                            cready[m] = stamp
                        if not sphere_reaches_box(Cw[sp, m], prim_radius[m] + margin, obs_R[o], obs_c[o], obs_half[o]):
                            continue
                        if rready[m] < stamp:
                            rotation(m, sb, model, data, sp)
                            rready[m] = stamp
                        verdict, e = prim_obstacle(m, o, model, scene, data, sp, sR, sA, st)
                        exact += e
                        if verdict == COLLIDING:
                            hit = stop = True
                            break
                        if verdict == UNDECIDED:
                            pending = True
                            if not collect:
                                stop = True
                                break
                            world.append((s, m, o))
            else:
                # ---- link pair k for self-collision
                k = test - G
                if not scene.lp_active[k]:
                    continue
                ga = model.lp_ga[k]
                gb = model.lp_gb[k]
                if L == 1:
                    dx = Clb[ga, 0, 0] - Clb[gb, 0, 0]
                    dy = Clb[ga, 1, 0] - Clb[gb, 1, 0]
                    dz = Clb[ga, 2, 0] - Clb[gb, 2, 0]
                    reach = glink_r[ga] + glink_r[gb] + margin
                    if dx * dx + dy * dy + dz * dz > reach * reach:
                        continue
                else:
                    if data.seen[test] != block:
                        near_pair(k, model, margin, Clb, data.near)
                        data.seen[test] = block
                    if not data.near[k, lane]:
                        continue  # the links' bounding spheres are apart
                ci = -1
                if model.cell_n[k, 0] > 0 and Q.shape[0] > 0:
                    ci = cell_of(k, s, Q, model)
                    if ci >= 0 and not cell_live[ci, 2 * W]:
                        continue  # the joints between the two links are in a cell where they are apart
                la = model.glinks[ga]
                lb = model.glinks[gb]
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
                if not obb_overlap(Ra, ca, glink_box_h[ga], Rb, cb, glink_box_h[gb], sat_margin, sR, sA, st):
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
                        centre(a, sb, model, data, sp)
                        cready[a] = stamp
                    if sphere_reaches_box(Cw[sp, a], prim_radius[a] + margin, Rb, cb, glink_box_h[gb]):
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
                        centre(b, sb, model, data, sp)
                        cready[b] = stamp
                    if sphere_reaches_box(Cw[sp, b], prim_radius[b] + margin, Ra, ca, glink_box_h[ga]):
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
                            rotation(a, sb, model, data, sp)
                            rready[a] = stamp
                        if rready[b] < stamp:
                            rotation(b, sb, model, data, sp)
                            rready[b] = stamp
                        verdict, e = prim_pair(a, b, model, scene, data, sp, sR, sA, st)
                        exact += e
                        if verdict == COLLIDING:
                            hit = stop = True
                            break
                        if verdict == UNDECIDED:
                            pending = True
                            if not collect:
                                stop = True
                                break
                            pairs.append((s, a, b))
            if hit:
                data.hit_by[s] = test
        if hit:
            data.status[s] = COLLIDING
            # an exact collision decides the state: FCL need not see its pairs
            while len(world) > nw:
                world.pop()
            while len(pairs) > npairs:
                pairs.pop()
        else:
            data.status[s] = UNDECIDED if pending else FREE
    return exact
