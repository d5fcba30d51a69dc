"""Detours of an invalid stretch of the reference that stay close to it: bends and pulls.

A *bend* shifts the invalid part of a stretch off its obstacle (:func:`bend`); a *pull*
moves the states of a detour towards the stretch it replaces while every motion stays
valid (:func:`pull`). Both check their trial states and motions in a few batches.
"""

from __future__ import annotations

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.distances import nearest_points
from mpv_planner.planning.metrics import densify
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.dedup import merge_repeats

__all__ = ["BEND_SHARE", "bend", "pull"]

_BEND_SAMPLES = 16
"""Offset directions tried per bend radius (each as a single via state and as a shifted copy
of the stretch: 2 x this many candidate detours per radius, checked in one batch)."""
_BEND_LEVELS = 4
"""Bend radii tried after 0: 2, 4, 8, ... checker resolutions, this many."""
BEND_SHARE = 0.5
"""A stretch is bent only when it is at most this share of the reference's length."""
_BEND_CORE = 8
"""States the bent part of a stretch is sampled at (about)."""


_PULL_LEVELS = (1.0, 0.5, 0.25, 0.125)
"""Fractions of the way to its nearest reference point that :func:`pull` tries per state."""
_PULL_PASSES = 3
"""Passes of :func:`pull` at most."""
_PULL_STEPS = 4
"""A detour is subdivided at this many checker resolutions before it is pulled."""


def _dense(cs: ConfigurationSpace, Y: np.ndarray, res: float) -> tuple[np.ndarray, np.ndarray]:
    """The polyline ``Y`` resampled at most ``res`` apart, and the dense index of each vertex."""
    parts, where, k = [], [], 0
    for j in range(len(Y) - 1):
        st = cs.discretize(Y[j], Y[j + 1], res)[:-1]
        where.append(k)
        parts.append(st)
        k += len(st)
    where.append(k)
    parts.append(Y[-1:])
    return np.vstack(parts), np.asarray(where)


def _valid_chain(ctx: RecoveryContext, X: np.ndarray) -> bool:
    """Whether every motion of the chain ``X`` is valid at the resolution and the midpoints (ends checked)."""
    if len(X) < 2:
        return True
    ok = ctx.checker.motions_valid(X[:-1], X[1:], ends_known_valid=True)
    return bool(ok.all() and ctx.checker.midpoints_valid(X[:-1], X[1:]).all())


def bend(ctx: RecoveryContext, Y: np.ndarray, a: int, b: int, seed: int) -> np.ndarray | None:
    """The reference between states ``a`` and ``b`` bent off its obstacle, or None.

    The stretch is resampled at the checker's resolution and its states checked in one
    batch; the bend replaces only the part from two states before its first invalid
    state to two after its last (the reference is followed up to there), sampled at
    a few states, clamped into the changed bounds, and shifted together by an offset
    in the free joints of growing radius (0, then 2, 4, ... checker resolutions); each
    offset also gives the single via state ``midpoint + offset``. The via states of every
    radius, then the motions of the survivors at the resolution and at the midpoints are
    checked in one batch each: the smallest radius with a valid detour wins, the
    shortest detour within it.
    """
    cs, chk = ctx.cspace, ctx.checker
    free = cs.free_index
    rng = np.random.default_rng(seed)
    lo, hi = cs.bounds()
    margin = 1e-6
    D, where = _dense(cs, Y[a : b + 1], chk.resolution)
    bad = np.flatnonzero(~chk.are_valid(D))
    f, last = (int(bad[0]), int(bad[-1])) if bad.size else (1, len(D) - 2)
    i0, i1 = max(f - 2, 0), min(last + 2, len(D) - 1)
    head = np.vstack([Y[a : a + 1 + int(np.searchsorted(where, i0, side="right")) - 1], D[i0 : i0 + 1]])
    tail = np.vstack([D[i1 : i1 + 1], Y[a + int(np.searchsorted(where, i1, side="left")) : b + 1]])
    head, tail = merge_repeats(cs, head), merge_repeats(cs, tail)
    if not (_valid_chain(ctx, head) and _valid_chain(ctx, tail)):
        head, tail, i0, i1 = Y[a : a + 1], Y[b : b + 1], 0, len(D) - 1
    ya, yb = head[-1], tail[0]
    inner = D[i0 + 1 : i1]
    if len(inner) == 0:
        inner = cs.interpolate(ya, yb, 0.5)[None]
    step = max(1, len(inner) // _BEND_CORE)
    core = inner[np.unique(np.r_[np.arange(0, len(inner), step), len(inner) - 1])]
    core = cs.constrain(np.clip(core, lo + margin, np.maximum(hi - margin, lo + margin)))
    mid = cs.interpolate(ya, yb, 0.5)
    if ctx.expired():
        return None
    # every radius at once: the via states of all trial detours in one batch, the motions
    # of the survivors in one more (each batch has a fixed cost of tens of microseconds,
    # and a stretch the small radii do not clear is common)
    radii = np.r_[0.0, 2.0 * chk.resolution * 2.0 ** np.arange(_BEND_LEVELS)]
    counts = np.r_[1, np.full(_BEND_LEVELS, _BEND_SAMPLES)]
    u = rng.standard_normal((int(counts.sum()), free.size))
    u /= np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12)
    offset = np.zeros((len(u), cs.dim))
    offset[:, free] = np.repeat(radii, counts)[:, None] * u
    # the shifted copies of the core (every offset) and the single via states (every offset but 0)
    shifted = np.concatenate(
        [
            np.broadcast_to(ya, (len(offset), 1, cs.dim)),
            core[None] + offset[:, None],
            np.broadcast_to(yb, (len(offset), 1, cs.dim)),
        ],
        axis=1,
    )
    via = np.stack(
        [
            np.broadcast_to(ya, (len(offset) - 1, cs.dim)),
            mid + offset[1:],
            np.broadcast_to(yb, (len(offset) - 1, cs.dim)),
        ],
        axis=1,
    )
    groups = (shifted, via)
    radius = np.r_[np.repeat(radii, counts), np.repeat(radii, counts)[1:]]
    alive = np.ones(len(radius), dtype=bool)
    # one batch of every trial detour's inner states, one of its motions, one of their midpoints
    inner = np.concatenate([g[:, 1:-1].reshape(-1, cs.dim) for g in groups])
    owner = np.concatenate(
        [np.repeat(np.arange(len(g)) + o, g.shape[1] - 2) for g, o in zip(groups, (0, len(shifted)))]
    )
    alive[owner[~chk.are_valid(inner)]] = False
    A = np.concatenate([g[:, :-1].reshape(-1, cs.dim) for g in groups])
    B = np.concatenate([g[:, 1:].reshape(-1, cs.dim) for g in groups])
    seg_owner = np.concatenate(
        [np.repeat(np.arange(len(g)) + o, g.shape[1] - 1) for g, o in zip(groups, (0, len(shifted)))]
    )
    live = np.flatnonzero(alive[seg_owner])
    if live.size:
        alive[seg_owner[live][~chk.motions_valid(A[live], B[live], ends_known_valid=True)]] = False
    live = np.flatnonzero(alive[seg_owner])
    if live.size:
        alive[seg_owner[live][~chk.midpoints_valid(A[live], B[live])]] = False
    good = np.flatnonzero(alive)
    if good.size == 0:
        return None

    def trial(i: int) -> np.ndarray:
        return shifted[i] if i < len(shifted) else via[i - len(shifted)]

    # the smallest radius with a valid detour, the shortest detour of that radius
    best = min(good.tolist(), key=lambda i: (radius[i], cs.path_length(trial(i))))
    return np.vstack([head[:-1], trial(best), tail[1:]])


def _pull_once(ctx: RecoveryContext, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """The detour ``X`` (ends fixed) pulled towards the polyline ``Y`` it replaces.

    ``X`` is first subdivided (segments at most ``_PULL_STEPS`` checker resolutions).
    Every inner state gets the moves to ``t`` of the way to its nearest point of ``Y``
    for every ``t`` of ``_PULL_LEVELS``, all checked in one batch, and takes its largest
    valid one. Every motion of the moved path is then checked in one batch (at the
    resolution, then the midpoints); the states at either end of an invalid motion drop
    to their next valid move (at last to where they were), and only the motions next to
    a dropped state are checked again. A state only moves towards its nearest point of
    ``Y`` (which stays its nearest point), so no state of the detour gets farther from
    ``Y``. A motion between two unmoved states is a part of a motion of ``X``, already
    checked at states at most resolution / 2 apart along it, and is not checked again.

    Notes:
        One batch of ``len(_PULL_LEVELS)`` x states, then at most
        ``2 len(_PULL_LEVELS) + 1`` rounds of two batches over the invalid motions'
        neighbours (usually one round): O(states of X) checks, instead of a batch per
        move size and parity.
    """
    cs, chk = ctx.cspace, ctx.checker
    D = densify(X, _PULL_STEPS * chk.resolution, cs.distance, cs.interpolate)
    k = len(D)
    if k < 3 or ctx.expired():
        return X
    inner = D[1:-1]
    T = nearest_points(cs, Y, inner)
    levels = np.asarray(_PULL_LEVELS)
    L = len(levels)
    C = cs.interpolate(inner[None], T[None], levels[:, None])  # (L, k - 2, n)
    far = np.flatnonzero(cs.distance(inner, T) > 1e-12)
    if far.size == 0:
        return X
    state_ok = np.zeros((L, k - 2), dtype=bool)
    state_ok[:, far] = chk.are_valid(C[:, far].reshape(-1, cs.dim)).reshape(L, far.size)
    # lev[i]: index into levels of the move state i takes; L = stays where it was
    lev = np.full(k - 2, L, dtype=np.int64)
    for i_level in range(L - 1, -1, -1):
        lev[state_ok[i_level]] = i_level
    cols = np.arange(k - 2)

    def states() -> np.ndarray:
        P = D.copy()
        moved = lev < L
        P[1:-1][moved] = C[lev[moved], cols[moved]]
        return P

    # the motions with a moved end; one between unmoved states is part of a motion of X,
    # checked at states at most resolution / 2 apart along it (with the midpoints)
    moved = np.r_[False, lev < L, False]
    todo = np.flatnonzero(moved[:-1] | moved[1:])
    if todo.size == 0:
        return X
    for _ in range(2 * L + 2):
        if ctx.expired():
            return X
        P = states()
        ok = chk.motions_valid(P[todo], P[todo + 1], ends_known_valid=True)
        live = np.flatnonzero(ok)
        if live.size:
            ok[live] = chk.midpoints_valid(P[todo[live]], P[todo[live] + 1])
        bad = todo[~ok]
        if bad.size == 0:
            return merge_repeats(cs, P)
        # the inner states at the ends of every invalid motion (indices into inner)
        ends = np.unique(np.concatenate([bad - 1, bad]))
        ends = ends[(ends >= 0) & (ends < k - 2)]
        ends = ends[lev[ends] < L]
        if ends.size == 0:
            return X  # not reached: every motion checked has a moved end
        for i in ends.tolist():
            nxt = lev[i] + 1
            while nxt < L and not state_ok[nxt, i]:
                nxt += 1
            lev[i] = nxt
        # the motions next to a dropped state: i - 1 -> i and i -> i + 1 in path indices
        todo = np.unique(np.concatenate([ends, ends + 1]))
    return X


def pull(
    ctx: RecoveryContext, X: np.ndarray, Y: np.ndarray, passes: int = _PULL_PASSES, max_length: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The detour ``X`` (ends fixed) pulled towards the polyline ``Y`` it replaces:
    :func:`_pull_once` repeated from where the last pass left the states, at most
    ``passes`` times and while a pass still moves a state.

    Returns:
        ``(pulled, within)``: the detour after every pass, and after the passes before
        the first one that made it longer than both ``X`` and ``max_length``.

    A state that an obstacle kept at a fraction of the way in one pass tries the same
    fractions of the rest of the way in the next, so the passes bring it up to the
    obstacle's boundary. Every state moves, not only those that can decide the Hausdorff
    distance: moving them all also shortens the detour, which keeps it within the cost
    bound of the choice. Pulled towards a winding ``Y`` a detour can grow: ``within``
    stays within ``max_length`` (default: the length of ``Y``) or the length of ``X``,
    so that the repaired reference has a version within the cost bound its caller
    gives whenever the unpulled one was.
    """
    cs = ctx.cspace
    longest = max(cs.path_length(X), cs.path_length(Y) if max_length is None else max_length)
    within, bounded = X, True
    for _ in range(max(1, passes)):
        Z = _pull_once(ctx, X, Y)
        if Z is X:
            break
        X = Z
        # the bounded pull stops at the first pass that makes the detour too long
        bounded = bounded and cs.path_length(Z) <= longest
        if bounded:
            within = Z
        if ctx.expired():
            break
    return X, within
