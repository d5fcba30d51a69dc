"""Certified motions: per state a lower bound on the distance of every collision test
(a geometry link against the obstacles, a link pair it may hit), per motion an upper
bound on how far any point of the test's links travels, and bisection until every test
is proven free over the motion (Schwarzer, Saha and Latombe, "Adaptive dynamic
collision checking for single and multiple articulated robots in complex
environments", IEEE T-RO 21(3), 2005).

A test whose links travel at most ``lam`` (relative to each other, for a link pair)
between two states with distance bounds ``d0`` and ``d1`` cannot meet on the motion
when ``lam < d0 + d1``: at a fraction ``s`` of it the links have moved at most
``s lam`` from the first state and ``(1 - s) lam`` from the second, and contact would
need both to reach their distance. With a padding ``p`` the bounds are ``d - p``.
Without padding, a link pair whose joint cells are apart wherever a segment goes is
proven on it (:func:`segment_cells`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.distance import distance_lb
from mpv_planner.kernels.kinematics import _fk_state, _primitive_state
from mpv_planner.kernels.layout import unpack

DEPENDS = ("codes.py", "distance.py", "gjk.py", "kinematics.py", "layout.py")
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "b4b5a745a4e6314387763d55204dd2b39fdb8731899c1e58613edd9a2898b191"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it)."""


@njit(inline="always", **_OPTS)
def _point_box(c, Rb, cb, hb):
    """Distance from point ``c`` to the oriented box (Rb, cb, hb) [m]."""
    d0 = c[0] - cb[0]
    d1 = c[1] - cb[1]
    d2 = c[2] - cb[2]
    acc = 0.0
    for i in range(3):
        x = abs(Rb[0, i] * d0 + Rb[1, i] * d1 + Rb[2, i] * d2) - hb[i]
        if x > 0.0:
            acc += x * x
    return np.sqrt(acc)


@njit(inline="always", **_OPTS)
def _pose(q, model, pose, held, A, Rot):
    """Link and primitive poses of robot configuration ``q`` (1, dof) into index 0 of
    ``pose`` (:func:`test_distances`)."""
    m = model
    RL, pL, Rw, Cw = pose
    _fk_state(0, 0, q, m, held, RL, pL, A, Rot)
    _primitive_state(0, RL, pL, m.link, m.oR, m.op, Rw, Cw)


@njit(**_OPTS)
def test_distances(model, scene, pose, need, cap, spare, out, W, idx):
    """``out[t]``: a lower bound on test t's distance in the posed state, for the tests
    with ``need[t]``, clipped to ``cap[t]`` (a bound at least ``cap[t]`` is all a caller
    needs) [m].

    ``pose``: ``(RL, pL, Rw, Cw)``, the state's link rotations (1, L, 3, 3) and
    positions (1, L, 3) and its primitives' (1, P, 3, 3), (1, P, 3); ``W``, ``idx``:
    (4, 3) float and (3,) int scratch of GJK.

    Far pairs take their bound from the bounding spheres (a link's, then each
    primitive's, against an obstacle's box or the other link's sphere); the pairs whose
    sphere bound is below the cap get GJK's (:func:`~.distance.distance_lb`, stopped
    once it reaches the test's bound so far). ``spare``: (K, 2 W) bool, per link pair
    the primitives left out (of its first link, then its second, as ``cell_live``), or
    (K, 0) for none. Test ids
    as the broad phase's: ``g < G`` geometry link g against the obstacles, ``G + k``
    link pair k.

    Notes:
        O(G O + K) sphere bounds plus GJK on the primitive pairs they leave near.
    """
    RL, pL, Rw, Cw = pose
    G = model.glinks.shape[0]
    O = scene.obs_R.shape[0]
    P = model.glink_prims.shape[1]
    glink_prims, prim_radius, prim_shape, prim_half = (
        model.glink_prims,
        model.prim_radius,
        model.prim_shape,
        model.prim_half,
    )
    hoff, hv = model.hull_off, model.hull_v
    obs_R, obs_c, obs_half, obs_shape = scene.obs_R, scene.obs_c, scene.obs_half, scene.obs_shape
    c = np.empty(3)
    c2 = np.empty(3)
    for t in range(need.shape[0]):
        if not need[t]:
            continue
        d = cap[t]
        if t < G:
            li = model.glinks[t]
            for r in range(3):
                c[r] = pL[0, li, r]
                for k in range(3):
                    c[r] += RL[0, li, r, k] * model.glink_c[t, k]
            for o in range(O):
                if _point_box(c, obs_R[o], obs_c[o], obs_half[o]) - model.glink_r[t] >= d:
                    continue
                for w in range(P):
                    m = glink_prims[t, w]
                    if m < 0:
                        break
                    if _point_box(Cw[0, m], obs_R[o], obs_c[o], obs_half[o]) - prim_radius[m] >= d:
                        continue
                    lb = distance_lb(
                        (prim_shape[m], Rw[0, m], Cw[0, m], prim_half[m], hoff[m], hoff[m + 1]),
                        (obs_shape[o], obs_R[o], obs_c[o], obs_half[o], 0, 0),
                        hv,
                        W,
                        idx,
                        d,
                    )
                    if lb < d:
                        d = lb
        else:
            k = t - G
            ga = model.lp_ga[k]
            gb = model.lp_gb[k]
            la = model.glinks[ga]
            lb_ = model.glinks[gb]
            for r in range(3):
                c[r] = pL[0, la, r]
                c2[r] = pL[0, lb_, r]
                for j in range(3):
                    c[r] += RL[0, la, r, j] * model.glink_c[ga, j]
                    c2[r] += RL[0, lb_, r, j] * model.glink_c[gb, j]
            gap = np.sqrt((c[0] - c2[0]) ** 2 + (c[1] - c2[1]) ** 2 + (c[2] - c2[2]) ** 2)
            if gap - model.glink_r[ga] - model.glink_r[gb] < d:
                masked = spare.shape[1] > 0
                for wa in range(P):
                    a = glink_prims[ga, wa]
                    if a < 0:
                        break
                    if masked and spare[k, wa]:
                        continue
                    for wb in range(P):
                        b = glink_prims[gb, wb]
                        if b < 0:
                            break
                        if masked and spare[k, P + wb]:
                            continue
                        ca, cb = Cw[0, a], Cw[0, b]
                        gap = np.sqrt((ca[0] - cb[0]) ** 2 + (ca[1] - cb[1]) ** 2 + (ca[2] - cb[2]) ** 2)
                        if gap - prim_radius[a] - prim_radius[b] >= d:
                            continue
                        lb = distance_lb(
                            (prim_shape[a], Rw[0, a], ca, prim_half[a], hoff[a], hoff[a + 1]),
                            (prim_shape[b], Rw[0, b], cb, prim_half[b], hoff[b], hoff[b + 1]),
                            hv,
                            W,
                            idx,
                            d,
                        )
                        if lb < d:
                            d = lb
        out[t] = d if d > 0.0 else 0.0


_EDGE_CELLS = 1e-9
"""Widening [cells] of a segment's cell range, so that rounding at a cell's edge never
leaves out the cell on the other side."""


@njit(inline="always", **_OPTS)
def segment_cells(k, A, D, e, s0, s1, model, live_out):
    """What link pair ``k``'s joint cells prove on the motion ``A[e] + s D[e]`` for s in
    [s0, s1] (:mod:`mpv_planner.collision.joint_cells`): 0 when every cell of its grid
    the segment meets is apart (the links cannot touch on it), 1 when some is not, -1
    when nothing is proven (no grid, the segment leaves it or crosses the seam of a
    continuous joint). With ``live_out`` (a (2 W,) bool row, else size 0) and 1, the
    primitives live in some cell met are set in it (as ``cell_live``'s columns); the
    others are apart from the other link on the whole segment.

    The two joints' values move on a straight segment of the grid: its columns are
    walked, and in each the rows the segment's part spans, widened by
    :data:`_EDGE_CELLS`: a superset of the cells it meets.

    Notes:
        O(cells met), at most the cells of the grid.
    """
    n0 = model.cell_n[k, 0]
    n1 = model.cell_n[k, 1]
    if n0 == 0:
        return -1
    xa = 0.0
    xb = 0.0
    ya = 0.0
    yb = 0.0
    for ax in range(2):
        i = model.cell_q[k, ax]
        v0 = A[e, i] + s0 * D[e, i]
        v1 = A[e, i] + s1 * D[e, i]
        if model.cell_wrap[k, ax]:
            w0 = (v0 + np.pi) % (2.0 * np.pi) - np.pi
            v1 = w0 + (v1 - v0)
            v0 = w0
            if not (v1 >= -np.pi and v1 < np.pi):
                return -1  # across the seam: the wrapped values jump
        x0 = (v0 - model.cell_lo[k, ax]) / model.cell_w[k, ax]
        x1 = (v1 - model.cell_lo[k, ax]) / model.cell_w[k, ax]
        n = n0 if ax == 0 else n1
        if not (min(x0, x1) >= 0.0 and max(x0, x1) < n):
            return -1  # outside the grid nothing is proven
        if ax == 0:
            xa, xb = x0, x1
        else:
            ya, yb = x0, x1
    live = model.cell_live
    W2 = live.shape[1] - 1
    base = model.cell_off[k]
    found = 0
    c_lo = max(0, int(np.floor(min(xa, xb) - _EDGE_CELLS)))
    c_hi = min(n0 - 1, int(np.floor(max(xa, xb) + _EDGE_CELLS)))
    for c in range(c_lo, c_hi + 1):
        u0 = 0.0
        u1 = 1.0
        if xb != xa:  # the part of the segment in column c, as fractions of it
            ua = (c - _EDGE_CELLS - xa) / (xb - xa)
            ub = (c + 1 + _EDGE_CELLS - xa) / (xb - xa)
            u0 = max(0.0, min(ua, ub))
            u1 = min(1.0, max(ua, ub))
        y0 = ya + u0 * (yb - ya)
        y1 = ya + u1 * (yb - ya)
        r_lo = max(0, int(np.floor(min(y0, y1) - _EDGE_CELLS)))
        r_hi = min(n1 - 1, int(np.floor(max(y0, y1) + _EDGE_CELLS)))
        for r in range(r_lo, r_hi + 1):
            row = base + c * n1 + r
            if live[row, W2]:
                if live_out.shape[0] == 0:
                    return 1
                if found == 0:
                    live_out[:] = False
                found = 1
                for w in range(W2):
                    live_out[w] = live_out[w] or live[row, w]
    return found


@njit(inline="always", **_OPTS)
def _active(model, scene):
    """The tests whose verdict can change: links against a non-empty world, link pairs
    not proven free in the C-space (the scene's masks)."""
    G = model.glinks.shape[0]
    K = model.lp_ga.shape[0]
    act = np.zeros(G + K, dtype=np.bool_)
    if scene.obs_R.shape[0] > 0:
        for g in range(G):
            act[g] = scene.glink_world[g]
    for k in range(K):
        act[G + k] = scene.lp_active[k]
    return act


@njit(**_OPTS)
def states_clear(Q, fb, ib, bb, meta, padding):
    """Whether each robot configuration of ``Q`` (B, dof) keeps every test's distance
    bound above ``padding`` [m] (the padded validity of a state)."""
    model, scene = unpack(fb, ib, bb, meta)
    B = Q.shape[0]
    L = model.n_links
    P = model.link.shape[0]
    act = _active(model, scene)
    T = act.shape[0]
    cap = np.full(T, padding + 1.0)
    spare = np.zeros((T - model.glinks.shape[0], 0), dtype=np.bool_)
    dist = np.empty(T)
    RL = np.zeros((1, L, 3, 3))
    pL = np.zeros((1, L, 3))
    Rw = np.empty((1, P, 3, 3))
    Cw = np.empty((1, P, 3))
    pose = (RL, pL, Rw, Cw)
    held = np.zeros(L, dtype=np.bool_)
    A, Rot, W = np.empty((3, 3)), np.empty((3, 3)), np.empty((4, 3))
    idx = np.empty(3, dtype=np.int64)
    out = np.ones(B, dtype=np.bool_)
    for s in range(B):
        _pose(Q[s : s + 1], model, pose, held, A, Rot)
        test_distances(model, scene, pose, act, cap, spare, dist, W, idx)
        for t in range(T):
            if act[t] and not dist[t] > padding:
                out[s] = False
                break
    return out


@njit(**_OPTS)
def certify_motions(A, D, fb, ib, bb, meta, travel, padding, max_states, leave):
    """Whether each straight motion ``A[e] + s D[e]``, s in [0, 1], of robot
    configurations is proven to keep every test's distance above ``padding``.

    Args:
        A, D: (E, dof) start configurations and displacements (robot joints).
        fb, ib, bb, meta: the packed tables (:func:`~.layout.pack`).
        travel: (G + K, dof) per test and joint, how far any point of the test's links
            moves (relative to each other, for a link pair) per unit of the joint [m].
        padding: the distance every state keeps [m].
        max_states: most states evaluated per motion; a motion that needs more is not
            certified.
        leave: (G + K,) bool, the tests left to the caller (not checked here).

    Returns:
        ``(certified, states, culprit)``: (E,) bool, (E,) int64 the states evaluated,
        and (E,) int64 per motion not certified the test whose bound was not above the
        padding (-1 for none: certified, or more than ``max_states`` needed).

    Notes:
        Per motion: without padding, the link pairs whose joint cells prove them apart
        on the motion are dropped, and the primitives every crossed cell spares left
        out (:func:`segment_cells`); the end states' bounds (:func:`test_distances`,
        the first clipped to the motion's travel, the second to what the first leaves
        of it), then for each segment the tests with ``lam (s1 - s0) >= (d0 - p) + (d1
        - p)`` and not proven by their cells on it are bisected, the midpoint's bounds
        clipped to what the segment's ends leave of its halves' travel; a state whose
        bound is not above ``p`` (a collision, contact, or a pair GJK cannot separate)
        fails the motion.
        O(states (G O + K + near pairs)); far from obstacles a motion costs its two end
        states.
    """
    model, scene = unpack(fb, ib, bb, meta)
    E, dof = A.shape
    L = model.n_links
    P = model.link.shape[0]
    act = _active(model, scene)
    T = act.shape[0]
    G = model.glinks.shape[0]
    cells = padding <= 0.0  # the cells prove separation, not a padding
    W2 = model.cell_live.shape[1] - 1
    spare = np.zeros((T - G, W2), dtype=np.bool_)  # per link pair, its primitives apart on the motion
    row = np.empty(W2, dtype=np.bool_)
    no_row = np.empty(0, dtype=np.bool_)
    S = max(2, max_states)
    dist = np.empty((S + 1, T))
    needs = np.empty((S + 1, T), dtype=np.bool_)
    stack_s = np.empty((S + 2, 2))
    stack_r = np.empty((S + 2, 3), dtype=np.int64)
    lam = np.empty(T)
    cap = np.empty(T)
    q = np.empty((1, dof))
    RL = np.zeros((1, L, 3, 3))
    pL = np.zeros((1, L, 3))
    Rw = np.empty((1, P, 3, 3))
    Cw = np.empty((1, P, 3))
    pose = (RL, pL, Rw, Cw)
    held = np.zeros(L, dtype=np.bool_)
    Am, Rot, W = np.empty((3, 3)), np.empty((3, 3)), np.empty((4, 3))
    idx = np.empty(3, dtype=np.int64)
    certified = np.zeros(E, dtype=np.bool_)
    states = np.zeros(E, dtype=np.int64)
    culprit = np.full(E, -1, dtype=np.int64)
    for e in range(E):
        for t in range(T):
            x = 0.0
            for i in range(dof):
                if D[e, i] != 0.0:
                    x += travel[t, i] * abs(D[e, i])
            lam[t] = x
            cap[t] = x + padding + 1e-9  # a bound this large proves the test with any free other end
        for t in range(T):  # the root segment's tests
            needs[S, t] = act[t] and not leave[t]
        spare[:, :] = False
        if cells:  # link pairs their joint cells prove apart on the whole motion, or some of their primitives
            for t in range(G, T):
                if act[t]:
                    found = segment_cells(t - G, A, D, e, 0.0, 1.0, model, row)
                    if found == 0:
                        needs[S, t] = False
                    elif found == 1:
                        for w in range(row.shape[0]):
                            spare[t - G, w] = not row[w]
        ok = True
        used = 0
        for end in range(2):
            if end == 1:  # the second end needs only what the first leaves of the travel
                for t in range(T):
                    cap[t] = max(lam[t] - dist[0, t] + 2.0 * padding, padding) + 1e-9
            for i in range(dof):
                q[0, i] = A[e, i] + end * D[e, i]
            _pose(q, model, pose, held, Am, Rot)
            test_distances(model, scene, pose, needs[S], cap, spare, dist[end], W, idx)
            used += 1
            for t in range(T):
                if needs[S, t] and not dist[end, t] > padding:
                    ok = False
                    culprit[e] = t
        top = 0
        if ok:
            stack_s[0, 0], stack_s[0, 1] = 0.0, 1.0
            stack_r[0, 0], stack_r[0, 1], stack_r[0, 2] = 0, 1, S
            top = 1
        while ok and top > 0:
            top -= 1
            s0, s1 = stack_s[top, 0], stack_s[top, 1]
            r0, r1, rn = stack_r[top, 0], stack_r[top, 1], stack_r[top, 2]
            span = s1 - s0
            if used >= S:
                ok = False
                break
            rm = used  # the midpoint's row, and its children's tests
            any_open = False
            for t in range(T):
                op = needs[rn, t] and not (lam[t] * span < (dist[r0, t] - padding) + (dist[r1, t] - padding))
                if op and cells and t >= G and rn != S:  # the root's segment was tried
                    op = segment_cells(t - G, A, D, e, s0, s1, model, no_row) != 0
                needs[rm, t] = op
                any_open = any_open or op
            if not any_open:
                continue
            sm = 0.5 * (s0 + s1)
            for t in range(T):  # the halves need bounds up to what their other ends leave of their travel
                cap[t] = max(0.5 * span * lam[t] - min(dist[r0, t], dist[r1, t]) + 2.0 * padding, padding) + 1e-9
            for i in range(dof):
                q[0, i] = A[e, i] + sm * D[e, i]
            _pose(q, model, pose, held, Am, Rot)
            test_distances(model, scene, pose, needs[rm], cap, spare, dist[rm], W, idx)
            used += 1
            for t in range(T):
                if needs[rm, t] and not dist[rm, t] > padding:
                    ok = False
                    culprit[e] = t
                    break
            if not ok or top + 2 > S + 2:
                ok = False
                break
            stack_s[top, 0], stack_s[top, 1] = sm, s1
            stack_r[top, 0], stack_r[top, 1], stack_r[top, 2] = rm, r1, rm
            stack_s[top + 1, 0], stack_s[top + 1, 1] = s0, sm
            stack_r[top + 1, 0], stack_r[top + 1, 1], stack_r[top + 1, 2] = r0, rm, rm
            top += 2
        certified[e] = ok
        states[e] = used
    return certified, states, culprit
