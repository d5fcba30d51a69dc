"""Local repair: the reference with each invalid stretch replaced by a detour close to it.

For each invalid stretch of the reference (:class:`~mpv_planner.planning.reference.Violation`)
a detour is searched through the roadmap from the last valid reference state before
the stretch to the first valid one after it (:func:`~mpv_planner.planning.repair.lazy_route`,
edges weighted by their length plus a penalty for their distance from the reference).
When no detour exists, the re-join points are widened along the reference (1, 2, 4, ...
states each way, merging with neighbouring stretches) until one does or the whole
reference has been replaced. The rest of the reference is kept as it is.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from mpv_planner.planning.metrics import densify
from mpv_planner.planning.reference import Reference, Violation, distance_to_polyline, nearest_points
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
    offset also gives the single via state ``midpoint + offset``. States, then motions
    at the resolution and at the midpoints are checked in one batch per radius: the
    smallest radius with a valid detour wins, the shortest detour within it.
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
    for level in range(_BEND_LEVELS + 1):
        if q.expired():
            return None
        radius = 0.0 if level == 0 else 2.0 * chk.resolution * 2 ** (level - 1)
        k = 1 if level == 0 else _BEND_SAMPLES
        u = rng.standard_normal((k, free.size))
        u /= np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12)
        offset = np.zeros((k, cs.dim))
        offset[:, free] = radius * u
        paths = [np.vstack([ya, core + o, yb]) for o in offset]
        if level:
            paths += [np.stack([ya, mid + o, yb]) for o in offset]
        vias = np.concatenate([p[1:-1] for p in paths])
        owner = np.concatenate([np.full(len(p) - 2, i) for i, p in enumerate(paths)])
        vok = chk.are_valid(vias)
        alive = np.ones(len(paths), dtype=bool)
        alive[owner[~vok]] = False
        idx = np.flatnonzero(alive)
        if idx.size == 0:
            continue
        A = np.concatenate([paths[i][:-1] for i in idx])
        B = np.concatenate([paths[i][1:] for i in idx])
        seg_owner = np.concatenate([np.full(len(paths[i]) - 1, i) for i in idx])
        mok = chk.motions_valid(A, B, ends_known_valid=True)
        alive[seg_owner[~mok]] = False
        keep = np.flatnonzero(alive[seg_owner])
        if keep.size:
            fine = chk.midpoints_valid(A[keep], B[keep])
            alive[seg_owner[keep][~fine]] = False
        good = np.flatnonzero(alive)
        if good.size:
            best = min(good, key=lambda i: cs.path_length(paths[i]))
            return np.vstack([head[:-1], paths[best], tail[1:]])
    return None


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
    from mpv_planner.baselines.ompl_bridge import plan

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


def pull(q: Query, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """The detour ``X`` (ends fixed) pulled towards the polyline ``Y`` it replaces.

    ``X`` is first subdivided (segments at most ``_PULL_STEPS`` checker resolutions).
    Every inner state gets the moves to ``t`` of the way to its nearest point of ``Y``
    for every ``t`` of ``_PULL_LEVELS``, all checked in one batch, and takes its largest
    valid one. Every motion of the moved path is then checked in one batch (at the
    resolution, then the midpoints); the states at either end of an invalid motion drop
    to their next valid move (at last to where they were), and only the motions next to
    a dropped state are checked again. A state only moves towards its nearest point of
    ``Y`` (which stays its nearest point), so no state of the detour gets farther from
    ``Y``. When a motion between two unmoved states fails (the subdivision put states
    between the checked ones of ``X``), ``X`` is returned as it was.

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
    state_ok = chk.are_valid(C.reshape(-1, cs.dim)).reshape(L, k - 2)
    # lev[i]: index into levels of the move state i takes; L = stays where it was
    lev = np.full(k - 2, L, dtype=np.int64)
    far = cs.distance(inner, T) >= 1e-12
    for i_level in range(L - 1, -1, -1):
        lev[state_ok[i_level] & far] = i_level
    cols = np.arange(k - 2)

    def states() -> np.ndarray:
        P = D.copy()
        moved = lev < L
        P[1:-1][moved] = C[lev[moved], cols[moved]]
        return P

    todo = np.arange(k - 1)  # every motion once: the subdivision's states are new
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
            return X  # an invalid motion between unmoved states
        for i in ends.tolist():
            nxt = lev[i] + 1
            while nxt < L and not state_ok[nxt, i]:
                nxt += 1
            lev[i] = nxt
        # the motions next to a dropped state: i - 1 -> i and i -> i + 1 in path indices
        todo = np.unique(np.concatenate([ends, ends + 1]))
    return X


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
) -> tuple[np.ndarray | None, str, int]:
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

    Returns:
        ``(path, reason, widenings)``: the repaired path (None when no detour exists
        even around the whole reference, or time ran out), why, and how many times a
        re-join point was moved.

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
    done: list[tuple[int, int, np.ndarray]] = []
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
                done.append((a, b, path))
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
                done.append((a, b, pull(q, path, Y[a : b + 1]) if plan_detours else path))
                break
            if q.expired() or (a == 0 and b == m - 1):
                return None, f"no detour for reference states {a}..{b}: {why}", widenings
            # widen both re-join points, merging the stretches and detours they reach
            widenings += 1
            a, b = max(0, a - step), min(m - 1, b + step)
            step *= 2
            while done and a <= done[-1][1]:
                a = min(a, done.pop()[0])
            while pending and pending[0][0] <= b:
                b = max(b, pending.pop(0)[1])
    parts, prev = [], 0
    for a, b, path in done:
        parts.append(Y[prev:a])
        parts.append(path)
        prev = b + 1
    parts.append(Y[prev:])
    n = len(done)
    return (
        np.vstack([p for p in parts if len(p)]),
        f"{len(violation.stretches)} invalid stretch(es) of the reference replaced by {n} detour(s)",
        widenings,
    )
