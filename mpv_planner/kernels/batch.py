"""Entry points of the collision kernels: the fused check of a batch on threads
(:func:`check_batch`), on the calling thread (:func:`check_serial`) and of one state
with its bounds (:func:`check_one`), and the broad phase of posed states that collects
the pairs only FCL decides (:func:`broad_phase`).

Each takes the tables packed once per change of world or C-space (``fb, ib, bb, meta``
from :func:`~.layout.pack`) and the order of the tests (learned by the caller, most
often colliding first); each thread allocates or is given its own scratch
(:class:`~.layout.Data`). Compiled once per machine (``cache=True`` keeps the machine
code next to this file) and released from the GIL (``nogil=True``), so a ROS executor
thread keeps running while a check does.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange
from numba.typed import List

from mpv_planner.kernels.broad import broad_range
from mpv_planner.kernels.codes import COLLIDING
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.codes import TRIPLE as _TRIPLE
from mpv_planner.kernels.layout import Data, unpack
from mpv_planner.kernels.pose import LANES, hold

DEPENDS = ("broad.py", "codes.py", "gjk.py", "kinematics.py", "layout.py", "narrow.py", "pose.py")
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "e436b8b09d5d5f03e624e75a17f3a9e9fd3258274b4509d3260cbf8687613485"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it): numba keys the
on-disk cache of a kernel by its own file only, so a change of a module it compiles in
must come with an edit here."""

_ONE = np.ones(1, dtype=np.bool_)
"""The ``todo`` of a single state (a global: numba freezes it into the machine code)."""


@njit(**_OPTS)
def broad_phase(RL, pL, Rw, Cw, Q, fb, ib, bb, meta, order):
    """Collision verdicts of a batch whose poses are given, up to the pairs only FCL can decide.

    For each state, in the order ``order`` of the tests (see
    :func:`~.broad.broad_range`): robot links against obstacles (link sphere against
    the obstacle's box, then each primitive's sphere against it, then the separating
    axis test of the two boxes), and the link pairs checked for self-collision (link
    spheres, link boxes, each primitive's sphere against the other link's box, then
    the pairs of the primitives that reach it: spheres, sphere against box, boxes).
    Every primitive pair of a checked link pair is a checked pair (the allowed set is
    per link pair). A pair of two boxes is decided exactly by the separating-axis test
    without margin; any other surviving pair by GJK (:mod:`.narrow`), and returned for
    FCL when GJK leaves it undecided. A state stops at its first exact collision.
    ``Q`` (B, dof), the robot configurations of the poses, lets the link pairs with
    joint cells skip the primitives spared in the state's cell; an empty (0, 1) array
    skips nothing.

    Args:
        RL, pL, Rw, Cw: (B, links, 3, 3), (B, links, 3), (B, P, 3, 3), (B, P, 3) link
            and primitive poses.
        Q: (B, dof) robot configurations, or an empty (0, 1) array.
        fb, ib, bb, meta: the packed tables (:func:`~.layout.pack`).
        order: (G + K,) the tests in the order to run them.

    Returns:
        ``(colliding, world, pairs, exact)``: (B,) bool; (N, 3) int64 rows (state,
        primitive, obstacle) and (M, 3) rows (state, primitive a, primitive b) for FCL;
        the number of exact tests.

    Notes:
        O(B (G O + K)) for G geometry links, O obstacles and K link pairs, plus the
        primitive pairs of the links that are near; every filter is conservative, so no
        colliding pair is dropped, and the verdicts do not depend on ``order``.
    """
    model, scene = unpack(fb, ib, bb, meta)
    B = RL.shape[0]
    P = Rw.shape[1]
    G = model.glinks.shape[0]
    K = model.lp_ga.shape[0]
    data = Data(
        RL,
        pL,
        Rw,
        Cw,
        np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        np.empty(45),
        np.empty(2 * model.glink_prims.shape[1], dtype=np.int64),
        np.zeros((K, LANES), dtype=np.bool_),
        np.zeros((G, scene.obs_R.shape[0], LANES), dtype=np.bool_),
        np.zeros(G + K, dtype=np.int64),
        np.zeros((G, 3, LANES)),
        np.zeros(B, dtype=np.int8),
        np.full(B, -1, dtype=np.int64),
        List.empty_list(_TRIPLE),
        List.empty_list(_TRIPLE),
    )
    exact = broad_range(0, B, np.ones(B, dtype=np.bool_), Q, False, True, model, scene, order, data)
    colliding = data.status == COLLIDING
    world, pairs = data.world, data.pairs
    world_arr = np.empty((len(world), 3), dtype=np.int64)
    for i in range(len(world)):
        world_arr[i, 0], world_arr[i, 1], world_arr[i, 2] = world[i]
    pair_arr = np.empty((len(pairs), 3), dtype=np.int64)
    for i in range(len(pairs)):
        pair_arr[i, 0], pair_arr[i, 1], pair_arr[i, 2] = pairs[i]
    return colliding, world_arr, pair_arr, exact


@njit(**_OPTS)
def _check_range(lo, hi, Q, model, scene, order, lanes, status, hit_by):
    """The fused check of states ``lo .. hi - 1`` into ``status``, ``hit_by``: one
    thread's :class:`~.layout.Data` of ``lanes`` states (at most the range's), the held
    links' poses copied into it once, then :func:`~.broad.broad_range` in fused mode
    (stopping a state at its first pair for FCL)."""
    P = model.link.shape[0]
    G = model.glinks.shape[0]
    K = model.lp_ga.shape[0]
    n_links = model.n_links
    L = max(1, min(lanes, hi - lo))  # a small batch: buffers of its size
    data = Data(
        np.zeros((L, n_links, 3, 3)),
        np.zeros((L, n_links, 3)),
        np.empty((1, P, 3, 3)),
        np.empty((1, P, 3)),
        np.zeros(P, dtype=np.int64),
        np.zeros(P, dtype=np.int64),
        np.empty(45),
        np.empty(2 * model.glink_prims.shape[1], dtype=np.int64),
        np.zeros((K, L), dtype=np.bool_),
        np.zeros((G, scene.obs_R.shape[0], L), dtype=np.bool_),
        np.zeros(G + K, dtype=np.int64),
        np.zeros((G, 3, L)),
        status,
        hit_by,
        List.empty_list(_TRIPLE),
        List.empty_list(_TRIPLE),
    )
    hold(model, scene, data)
    todo = np.ones(hi, dtype=np.bool_)
    return broad_range(lo, hi, todo, Q, True, False, model, scene, order, data)


@njit(parallel=True, **_OPTS)
def check_batch(Q, fb, ib, bb, meta, order, lanes, n_chunks):
    """Forward kinematics, primitive poses and broad phase of a batch in one pass, on threads.

    The batch ``Q`` (B, dof) is split into ``n_chunks`` contiguous chunks run in
    parallel (numba's thread pool; ``n_chunks`` 1 runs on the calling thread only, with
    no launch cost beyond a call). Each chunk runs in blocks of ``lanes`` states laid
    out as a structure of arrays (:func:`~.broad.broad_range`, fused; ``lanes`` < 2:
    one state at a time): forward kinematics of the block's states, of the links no
    held joint chain fixes (the scene's held links are posed once); then per state the
    tests in ``order``, each test's bounding-sphere screen computed for the whole block
    at once by the first state that reaches it, a primitive's pose only when a test
    reaches it, and an exit at the first collision; no batch-sized pose array is
    written. A state with a pair only FCL can decide stops there as ``UNDECIDED``: the
    caller runs :func:`broad_phase` on those few states to collect their pairs.

    Returns:
        ``(status, exact, hit_by)``: (B,) int8 ``FREE`` / ``COLLIDING`` / ``UNDECIDED``,
        the number of exact tests, and (B,) int64 the id of the test that found each
        collision (-1 for none), from which a caller counts how often each test collides.

    Notes:
        O(B (J + G O + K)) work over ``n_chunks`` threads plus the primitive poses and
        pairs of the links that are near; one parallel launch (20-30 µs on a small
        machine) per call when ``n_chunks`` > 1.
    """
    B = Q.shape[0]
    status = np.zeros(B, dtype=np.int8)
    hit_by = np.full(B, -1, dtype=np.int64)
    exact = np.zeros(n_chunks, dtype=np.int64)
    size = (B + n_chunks - 1) // n_chunks
    for c in prange(n_chunks):
        # unpacked per chunk: numba's parallel loops take arrays in, not named tuples
        model, scene = unpack(fb, ib, bb, meta)
        exact[c] = _check_range(c * size, min(B, (c + 1) * size), Q, model, scene, order, lanes, status, hit_by)
    return status, exact.sum(), hit_by


@njit(**_OPTS)
def check_serial(Q, fb, ib, bb, meta, order, lanes, status, hit_by):
    """:func:`check_batch` on the calling thread (``lanes`` states per block), into the
    caller's ``status`` and ``hit_by`` ((B,) int8 and int64, written for every state): a
    small check pays one compiled call and no output arrays.

    Returns:
        The number of exact tests.
    """
    model, scene = unpack(fb, ib, bb, meta)
    B = Q.shape[0]
    for s in range(B):
        hit_by[s] = -1
    return _check_range(0, B, Q, model, scene, order, lanes, status, hit_by)


@njit(**_OPTS)
def check_one(q, fb, ib, bb, meta, order, work, iwork):
    """One full configuration ``q`` (n,): finite, inside the bounds, then the fused check.

    The tables come packed (:func:`~.layout.pack`); the bounds are those of
    :func:`~mpv_planner.kernels.search.within_bounds` (the scene's ``lo``, ``hi``
    widened by ``tol``, the ``wrap`` columns compared after wrapping to [-pi, pi)), and
    ``q`` is written into the columns ``robot_index`` of the robot configuration.
    ``work`` (``12 (L + P) + 3 G + 45`` floats, L links, P primitives, G geometry links,
    then the robot configuration (1, dof), its non-planning joints at their reference
    values) and ``iwork`` (``2 P + 2 W`` int64, W the most primitives of a link, then
    the verdict and the test that found a collision) are the state's
    :class:`~.layout.Data` and outputs (:func:`~.layout.one_buffers`,
    :func:`~.layout.one_views`), kept by the caller between calls: a call allocates
    nothing, and numba unboxes eight arrays (about 0.2 µs each).

    Returns:
        -1 for a non-finite value, -2 outside the bounds (verdict and test not
        written), else the number of exact tests, with the verdict and the test written
        (:func:`~.layout.one_views`).
    """
    model, scene = unpack(fb, ib, bb, meta)
    n_links = model.n_links
    P = model.link.shape[0]
    G = model.glinks.shape[0]
    W = model.glink_prims.shape[1]
    base = 12 * n_links + 12 * P + 45 + 3 * G  # work: poses, scratch, Clb, then qr
    qr = work[base:].reshape((1, work.shape[0] - base))
    status = iwork[iwork.shape[0] - 2 : iwork.shape[0] - 1].view(np.int8)[:1]
    hit_by = iwork[iwork.shape[0] - 1 :]
    robot_index, lo, hi, wrap, tol = scene.robot_index, scene.lo, scene.hi, scene.wrap, scene.tol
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
    none = iwork[:0]  # a block of one state reads no block screens
    data = Data(
        work[: 9 * n_links].reshape((1, n_links, 3, 3)),
        work[9 * n_links : 12 * n_links].reshape((1, n_links, 3)),
        work[12 * n_links : 12 * n_links + 9 * P].reshape((1, P, 3, 3)),
        work[12 * n_links + 9 * P : 12 * n_links + 12 * P].reshape((1, P, 3)),
        iwork[:P],
        iwork[P : 2 * P],
        work[12 * n_links + 12 * P : 12 * n_links + 12 * P + 45],
        iwork[2 * P : 2 * P + 2 * W],
        none.view(np.bool_).reshape((0, 1)),
        none.view(np.bool_).reshape((0, 0, 1)),
        none,
        work[12 * n_links + 12 * P + 45 : base].reshape((G, 3, 1)),
        status,
        hit_by,
        List.empty_list(_TRIPLE),  # unused without collect
        List.empty_list(_TRIPLE),
    )
    hold(model, scene, data)
    return broad_range(0, 1, _ONE, qr, True, False, model, scene, order, data)
