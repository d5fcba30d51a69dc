"""Local repair: the reference with each invalid stretch replaced by a detour close to it.

For each invalid stretch of the reference (:class:`~mpv_planner.planning.reference.Violation`)
a detour is searched through the roadmap from the last valid reference state before
the stretch to the first valid one after it (:func:`~mpv_planner.planning.repair.lazy_route`,
edges weighted by their length plus a penalty for their distance from the reference).
When no detour exists, the re-join points are widened along the reference (1, 2, 4, ...
states each way, merging with neighbouring stretches) until one does or the whole
reference has been replaced. The rest of the reference is kept as it is. Every detour
is shortened before it is spliced in (:func:`~mpv_planner.planning.path_shortening.shorten_detour`:
the vertices it does not need dropped, no farther from the reference).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from mpv_planner.planning.metrics import densify
from mpv_planner.planning.path_shortening import shorten_detour
from mpv_planner.planning.reference import (
    Reference,
    Violation,
    distance_to_polyline,
    nearest_points,
)
from mpv_planner.planning.repair import Query, lazy_route

_BEND_SAMPLES = 16
"""Offset directions tried per bend radius (each as a single via state and as a shifted copy
of the stretch: 2 x this many candidate detours per radius, checked in one batch)."""
_BEND_LEVELS = 4
"""Bend radii tried after 0: 2, 4, 8, ... checker resolutions, this many."""
_PLAN_TIME = 0.2
"""Time budget of the complete planner for one stretch's detour [s]."""
_PLAN_RANGE_STEPS = 10
"""Tree extension length of that planner, in checker resolutions."""
_PULL_LEVELS = (1.0, 0.5, 0.25, 0.125)
"""Fractions of the way to its nearest reference point that :func:`pull` tries per state."""
_PULL_PASSES = 3
"""Passes of :func:`pull` at most."""
_PULL_STEPS = 4
"""A detour is subdivided at this many checker resolutions before it is pulled."""
_BEND_SHARE = 0.5
"""A stretch is bent only when it is at most this share of the reference's length."""
_BEND_CORE = 8

"""States the bent part of a stretch is sampled at (about)."""


def _dense(cs: Any, Y: np.ndarray, res: float) -> tuple[np.ndarray, np.ndarray]:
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


def _valid_chain(q: Query, X: np.ndarray) -> bool:
    """Whether every motion of the chain ``X`` is valid at the resolution and the midpoints (ends checked)."""
    if len(X) < 2:
        return True
    ok = q.checker.motions_valid(X[:-1], X[1:], ends_known_valid=True)
    return bool(ok.all() and q.checker.midpoints_valid(X[:-1], X[1:]).all())


def _bend(q: Query, Y: np.ndarray, a: int, b: int, seed: int) -> np.ndarray | None:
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
    cs, chk = q.cspace, q.checker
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
    head, tail = _dedup_states(cs, head), _dedup_states(cs, tail)
    if not (_valid_chain(q, head) and _valid_chain(q, tail)):
        head, tail, i0, i1 = Y[a : a + 1], Y[b : b + 1], 0, len(D) - 1
    ya, yb = head[-1], tail[0]
    inner = D[i0 + 1 : i1]
    if len(inner) == 0:
        inner = cs.interpolate(ya, yb, 0.5)[None]
    step = max(1, len(inner) // _BEND_CORE)
    core = inner[np.unique(np.r_[np.arange(0, len(inner), step), len(inner) - 1])]
    core = cs.constrain(np.clip(core, lo + margin, np.maximum(hi - margin, lo + margin)))
    mid = cs.interpolate(ya, yb, 0.5)
    if q.expired():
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


def shortcut(q: Query, X: np.ndarray) -> np.ndarray:
    """Greedy validated shortcuts of the path ``X``: from each kept state, the farthest
    later state reachable by one valid motion (at the resolution and the midpoints).

    Notes:
        One batch of motions per kept state: O(k) batches for k states. A shortcut
        replaces a polyline by the straight motion between two of its states.
    """
    out = [X[0]]
    i = 0
    while i < len(X) - 1:
        if q.expired():
            return np.vstack([np.array(out), X[i + 1 :]])
        js = np.arange(len(X) - 1, i + 1, -1)
        cand = js[q.checker.motions_valid(np.repeat(X[i][None], js.size, axis=0), X[js], ends_known_valid=True)]
        if cand.size:
            cand = cand[q.checker.midpoints_valid(np.repeat(X[i][None], cand.size, axis=0), X[cand])]
        i = int(cand[0]) if cand.size else i + 1
        out.append(X[i])
    return np.array(out)


def _planned(q: Query, ya: np.ndarray, yb: np.ndarray, seed: int) -> np.ndarray | None:
    """A detour ``ya -> yb`` by the complete planner (RRTConnect at a range of a few
    checker resolutions, at most ``_PLAN_TIME`` seconds), shortcut; None when it finds none."""
    from mpv_planner.ompl.bridge import plan

    budget = min(_PLAN_TIME, q.deadline - time.perf_counter())
    if budget <= 0:
        return None
    step = _PLAN_RANGE_STEPS * q.checker.resolution
    res = plan(q.checker, ya, yb, planner="RRTConnect", time_limit=budget, seed=seed, range=step)
    if not res.success:
        return None
    X = _dedup_states(q.cspace, q.cspace.constrain(res.path))
    if len(X) > 1 and not q.checker.midpoints_valid(X[:-1], X[1:]).all():
        return None
    return shortcut(q, X)


def _pull_once(q: Query, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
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
    cs, chk = q.cspace, q.checker
    D = densify(X, _PULL_STEPS * chk.resolution, cs.distance, cs.interpolate)
    k = len(D)
    if k < 3 or q.expired():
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
        if q.expired():
            return X
        P = states()
        ok = chk.motions_valid(P[todo], P[todo + 1], ends_known_valid=True)
        live = np.flatnonzero(ok)
        if live.size:
            ok[live] = chk.midpoints_valid(P[todo[live]], P[todo[live] + 1])
        bad = todo[~ok]
        if bad.size == 0:
            return _dedup_states(cs, P)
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
    q: Query, X: np.ndarray, Y: np.ndarray, passes: int = _PULL_PASSES, max_length: float | None = None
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
    cs = q.cspace
    longest = max(cs.path_length(X), cs.path_length(Y) if max_length is None else max_length)
    within, bounded = X, True
    for _ in range(max(1, passes)):
        Z = _pull_once(q, X, Y)
        if Z is X:
            break
        X = Z
        # the bounded pull stops at the first pass that makes the detour too long
        bounded = bounded and cs.path_length(Z) <= longest
        if bounded:
            within = Z
        if q.expired():
            break
    return X, within


def _dedup_states(cs: Any, X: np.ndarray) -> np.ndarray:
    if len(X) < 2:
        return X
    return X[np.concatenate([[True], cs.distance(X[:-1], X[1:]) >= 1e-12])]


def node_offsets(q: Query, ref: Reference) -> np.ndarray:
    """(N,) distance of every projected roadmap node from the reference polyline [rad]."""
    return distance_to_polyline(q.cspace, q.P, ref.states)


def local_repair(
    q: Query,
    ref: Reference,
    violation: Violation,
    *,
    penalty: float,
    offsets: Callable[[], np.ndarray],
    allowed: np.ndarray,
    bend: bool = True,
    plan_detours: bool = True,
    max_cost: float = math.inf,
) -> tuple[np.ndarray | None, str, int, np.ndarray | None]:
    """The reference with every invalid stretch replaced by a detour.

    Args:
        q: the query.
        ref: the reference (its states from the query start to the goal).
        violation: its check (:func:`~mpv_planner.planning.reference.check_reference`).
        penalty: weight of the distance from the reference in the detour search [1/rad].
        offsets: returns :func:`node_offsets` of the reference (called once, when a
            roadmap detour is first searched).
        allowed: (N,) bool, roadmap nodes a detour may use (not the travelled part).
        bend: first try a bend of the stretch (:func:`_bend`: its invalid part shifted
            off the obstacle) before searching the roadmap for a detour.
        plan_detours: when no bend serves, ask the complete planner for a detour
            between the same re-join points (:func:`_planned`) before searching the
            roadmap, and pull every detour towards the stretch it replaces (:func:`pull`).
        max_cost: the cost the repaired reference should stay within [rad]: each of the
            k stretches' pulled detours may be longer than the stretch (or than the
            unpulled detour) by at most 1/k of what the reference leaves of it.

    Returns:
        ``(path, reason, widenings, within)``: the repaired path (None when no detour
        exists even around the whole reference, or time ran out), why, how many times a
        re-join point was moved, and the repaired path with each detour pulled only as
        far as ``max_cost`` allows (the same as ``path`` when that limit never bound;
        None with ``path``).

    Notes:
        One :func:`lazy_route` per stretch and widening: O(log m) searches per stretch
        at worst for m reference states. Reference states other than the two re-join
        points are not offered to a detour, so the path never passes a reference state
        twice. Paper: Definition 1 (keep the reference's vertices where they are valid).
    """
    Y, nodes = ref.states, ref.nodes
    m = len(Y)
    total = q.cspace.path_length(Y)
    node_off: np.ndarray | None = None
    pending = list(violation.stretches)
    slack = max(0.0, max_cost - total) / max(1, len(pending)) if math.isfinite(max_cost) else math.inf
    done: list[tuple[int, int, np.ndarray, np.ndarray]] = []
    widenings = 0
    while pending:
        a, b = pending.pop(0)
        step = 1
        why = ""
        while True:
            ok = allowed.copy()
            outside = nodes[np.r_[0:a, b + 1 : m]]
            ok[outside[outside >= 0]] = False
            for end in (a, b):
                if nodes[end] >= 0:
                    ok[nodes[end]] = True
            # a bend only where the stretch is a minor part of the reference: a stretch
            # that long is rarely bent off its obstacles by one shift, and the batch of
            # trial motions costs about as much as the roadmap search
            short = q.cspace.path_length(Y[a : b + 1]) <= _BEND_SHARE * total
            path = _bend(q, Y, a, b, seed=a * 7919 + b) if bend and short else None
            if path is not None:
                path = shorten_detour(path, q.checker, Y[a : b + 1], Y, stop=q.expired)
                done.append((a, b, path, path))
                break
            if path is None:
                if node_off is None:
                    node_off = offsets()
                ends_off = distance_to_polyline(q.cspace, Y[[a, b]], Y)
                path, why = lazy_route(
                    q,
                    Y[a],
                    Y[b],
                    allowed=ok,
                    penalty=penalty,
                    node_offset=node_off,
                    offset_a=ends_off[0],
                    offset_b=ends_off[1],
                )
            if path is None and step == 1 and plan_detours and not q.expired():
                # no roadmap detour: the complete planner between the same re-join points
                path = _planned(q, Y[a], Y[b], seed=a * 7919 + b)
            if path is not None:
                alt = path
                if plan_detours:
                    stretch = Y[a : b + 1]
                    path, alt = pull(q, path, stretch, max_length=q.cspace.path_length(stretch) + slack)
                # without the vertices it does not need (the subdivision of the pull among them)
                reduced = shorten_detour(path, q.checker, Y[a : b + 1], Y, stop=q.expired)
                alt = reduced if alt is path else shorten_detour(alt, q.checker, Y[a : b + 1], Y, stop=q.expired)
                done.append((a, b, reduced, alt))
                break
            if q.expired() or (a == 0 and b == m - 1):
                return None, f"no detour for reference states {a}..{b}: {why}", widenings, None
            # widen both re-join points, merging the stretches and detours they reach
            widenings += 1
            a, b = max(0, a - step), min(m - 1, b + step)
            step *= 2
            while done and a <= done[-1][1]:
                a = min(a, done.pop()[0])
            while pending and pending[0][0] <= b:
                b = max(b, pending.pop(0)[1])

    def assemble(bounded: bool) -> np.ndarray:
        parts: list[np.ndarray] = []
        prev = 0
        for a, b, pulled, within in done:
            parts.append(Y[prev:a])
            parts.append(within if bounded else pulled)
            prev = b + 1
        parts.append(Y[prev:])
        return np.vstack([p for p in parts if len(p)])

    return (
        assemble(False),
        f"{len(violation.stretches)} invalid stretch(es) of the reference replaced by {len(done)} detour(s)",
        widenings,
        assemble(True),
    )
