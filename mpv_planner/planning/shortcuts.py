"""Shortcut passes at the validity guarantee: furthest-vertex shortcuts, partial
shortcuts, vertex averaging.

Pure functions over a valid path and the checker of the C-space it is valid in. Every
motion of a returned path is either a motion of the input or was checked as that motion
(same two ends) by :meth:`CollisionChecker.motions_valid` (states at most ``resolution``
apart) and :meth:`CollisionChecker.midpoints_valid` (the states halfway between them):
:func:`valid_motions`; every state that is not a state of the input was checked by
:meth:`CollisionChecker.are_valid`. Every pass only takes a change that does not
lengthen the path in its metric (:mod:`.path_metric`: the C-space length by default, or
the velocity-weighted time), and keeps its ends; locked joints keep their values: every new state
interpolates between states that hold them.

* :func:`furthest_shortcut`: from each kept vertex, the straight motion to the furthest
  later vertex that is valid (one batch per kept vertex);
* :func:`partial_shortcuts`: Geraerts and Overmars' partial shortcut over a random subset
  of the free joints (Hauser's generalisation): between two points of the path those
  joints move linearly along the path's arc length, the others follow the path;
* :func:`straighten_joints`: the slow joints' back and forth taken out: a joint whose
  travel exceeds its net displacement moves linearly over a range of vertices (a
  partial shortcut of that joint alone, between vertices), the whole path first, then
  halves of what fails;
* :func:`smooth`: vertex averaging, each interior vertex moved towards the midpoint of
  its neighbours (as far as a validated move allows).

The vertex reduction (:mod:`.vertex_reduction`) and the chain of passes of a ranked
path (:mod:`.path_shortening`) build on them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.planning.path_metric import PathMetric, length_metric, path_metric

__all__ = [
    "MIN_GAIN",
    "never",
    "end_pins",
    "valid_motions",
    "chains_valid",
    "furthest_shortcut",
    "partial_shortcuts",
    "straighten_joints",
    "smooth",
]

MIN_GAIN = 1e-9
"""A change must shorten the path by more than this [rad] (vertex drops excepted: they never lengthen it)."""
_PARTIAL_ROUNDS = 6
"""Rounds of one block of partial shortcuts (each one batch of proposals)."""
_PARTIAL_PROPOSALS = 24
"""Partial shortcuts proposed per round (only a non-overlapping subset is checked)."""
_PARTIAL_STALL = 6
"""Rounds in a row without a partial shortcut taken after which the partial pass stops."""
_FURTHEST_CHUNK = 2
"""Targets of the furthest-vertex shortcut checked in its first batch from a vertex (then
twice as many per batch)."""
_STRAIGHTEN_JOINTS = 3
"""Joints :func:`straighten_joints` works on: those whose excess travel costs the most time."""
_STRAIGHTEN_SHARE = 0.1
"""A joint is straightened only when its excess is more than this share of the path's
time at the velocity limits (the sum over segments of the slowest joint's time)."""
_STRAIGHTEN_DEPTH = 3
"""Halvings of a vertex range whose straightened version is invalid."""
_STRAIGHTEN_PASSES = 3
"""Descents per joint, while the last one moved a vertex."""
_STRAIGHTEN_LEVELS = (1.0, 0.5, 0.25)
"""Fractions of the way to the linear profile a range tries (the largest valid one is taken)."""
_SMOOTH_PASSES = 3
"""Passes of vertex averaging (each two batches: odd, then even vertices)."""
_SMOOTH_LEVELS = (1.0, 0.5, 0.25)
"""Fractions of the way to its neighbours' midpoint a vertex tries per pass."""


def never() -> bool:
    """A ``stop`` that never stops."""
    return False


def valid_motions(
    checker: CollisionChecker, A: np.ndarray, B: np.ndarray, *, ends_known_valid: bool = True
) -> np.ndarray:
    """(E,) whether each motion A[i] -> B[i] is valid at the guarantee: every state at most
    ``resolution`` apart, then the midpoints of the survivors (two batches)."""
    if len(A) == 0:
        return np.zeros(0, dtype=bool)
    ok = checker.motions_valid(A, B, ends_known_valid=ends_known_valid)
    live = np.flatnonzero(ok)
    if live.size:
        ok[live] = checker.midpoints_valid(A[live], B[live])
    return ok


def chains_valid(checker: CollisionChecker, chains: Sequence[np.ndarray]) -> np.ndarray:
    """(C,) whether each chain (a polyline whose ends are valid states) has valid interior
    states and motions valid at the guarantee: the states of all chains in one batch, then
    the motions of the chains whose states are valid, then their midpoints."""
    ok = np.ones(len(chains), dtype=bool)
    if not chains:
        return ok
    states = np.vstack([ch[1:-1] for ch in chains])
    owner = np.concatenate([np.full(len(ch) - 2, n) for n, ch in enumerate(chains)])
    ok[owner[~checker.are_valid(states)]] = False
    live = np.flatnonzero(ok).tolist()
    if live:
        A = np.vstack([chains[n][:-1] for n in live])
        B = np.vstack([chains[n][1:] for n in live])
        mown = np.concatenate([np.full(len(chains[n]) - 1, n) for n in live])
        ok[mown[~valid_motions(checker, A, B)]] = False
    return ok


def end_pins(L: int, pinned: np.ndarray | None) -> np.ndarray:
    """(L,) bool: vertices that must stay (the ends always)."""
    pin = np.zeros(L, dtype=bool) if pinned is None else np.asarray(pinned, dtype=bool).copy()
    pin[[0, L - 1]] = True
    return pin


def furthest_shortcut(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    pinned: np.ndarray | None = None,
    stop: Callable[[], bool] = never,
) -> np.ndarray:
    """The path with, from each kept vertex, a straight motion to the furthest later vertex.

    From vertex i the motions to every later vertex up to the next pinned one are checked
    at the guarantee, the furthest first, in chunks of growing size (``_FURTHEST_CHUNK``,
    then twice as many, ...); the furthest valid one is taken, else the motion to
    i + 1 as it is (a motion of the input). Deterministic.

    Args:
        path: (L, n) configurations, valid at the guarantee.
        checker: checker of the C-space it is valid in.
        pinned: optional (L,) bool, vertices never jumped over.
        stop: says when to stop: the rest of the path is then kept as it is.

    Returns:
        A subsequence of ``path`` with the same ends.

    Notes:
        O(L log L) batches; O(L^2) motions at worst (each checked coarse-to-fine, so an
        invalid one usually stops after a few states); a valid motion nearer than the
        chunk that holds the furthest valid one is not checked. A kept vertex's furthest valid
        motion makes the path no longer (triangle inequality).
    """
    P = np.asarray(path, dtype=float)
    L = len(P)
    if L < 3:
        return P.copy()
    pin = end_pins(L, pinned)
    nxt = np.flatnonzero(pin)
    keep, i = [0], 0
    while i < L - 1:
        hi = int(nxt[np.searchsorted(nxt, i, side="right")])
        j = i + 1
        # i + 1 too: a motion of the input is taken as it is only when nothing is valid
        # (a roadmap edge, checked at the resolution, may fail at the midpoints)
        js = np.arange(hi, i, -1)
        size = _FURTHEST_CHUNK
        while js.size and not stop():
            # the furthest targets first, in growing chunks: the furthest valid motion is
            # in the first chunk holding a valid one, and the nearer motions (valid
            # mostly, each checked at every state) are never checked
            head, js = js[:size], js[size:]
            size *= 2
            hit = np.flatnonzero(valid_motions(checker, np.repeat(P[i][None], head.size, axis=0), P[head]))
            if hit.size:
                j = int(head[hit[0]])
                break
        keep.append(j)
        i = j
    return P[keep]


def partial_shortcuts(
    path: np.ndarray,
    checker: CollisionChecker,
    rng: np.random.Generator,
    *,
    rounds: int = _PARTIAL_ROUNDS,
    proposals: int = _PARTIAL_PROPOSALS,
    stop: Callable[[], bool] = never,
    metric: PathMetric | None = None,
) -> np.ndarray:
    """Partial shortcuts: between two points of the path, a subset of the joints moves linearly.

    A proposal draws two arc-length positions s < t and a non-empty subset J of the free
    joints (one joint half the time). Between the points p(s) and p(t) the joints of J
    are replaced by their linear interpolation in arc length, the others keep the
    path's values, so the vertices strictly between stay (moved in J) and p(s), p(t)
    are added. Of a round's proposals that shorten the path, the ones that do not overlap
    a proposal saving more are checked in three batches (new states, motions,
    midpoints) and the valid ones taken. The pass stops after ``rounds`` rounds or
    ``_PARTIAL_STALL`` rounds in a row without a shortcut taken.

    Args:
        path: (L, n) configurations, valid at the guarantee.
        checker: checker of the C-space it is valid in.
        rng: the proposals' source (seeded: deterministic).
        rounds, proposals: rounds made and proposals per round.
        stop: says when to stop (read before every round).
        metric: what "shorten" means (default the C-space length); the proposals are
            drawn along the C-space arc length either way.

    Returns:
        (L', n) the shortened path, same ends.

    Notes:
        O(rounds) x three batches over about the path's states at the checker's resolution
        (the checked chains do not overlap), plus O(proposals x L n) to build them. Geraerts and
        Overmars, "Creating high-quality paths for motion planning", IJRR 2007 (partial
        shortcut); Hauser and Ng-Thow-Hing, ICRA 2010 (subsets of joints).
    """
    cs = checker.cspace
    cost = metric or length_metric(cs)
    P = np.asarray(path, dtype=float).copy()
    free = np.asarray(cs.free_index, dtype=np.int64)
    if free.size == 0:
        return P
    stall = 0
    for _ in range(rounds):
        if len(P) < 3 or stop():
            break
        seg = cs.distance(P[:-1], P[1:])
        c = np.concatenate([[0.0], np.cumsum(seg)])
        total = float(c[-1])
        if total <= 0:
            break
        props = []
        for _p in range(proposals):
            s, t = np.sort(rng.uniform(0.0, total, size=2))
            i = int(np.searchsorted(c, s, side="right"))  # first vertex after s
            k = int(np.searchsorted(c, t, side="left")) - 1  # last vertex before t
            if i > k or i < 1 or k > len(P) - 2:
                continue
            if rng.random() < 0.5:
                J = free[[int(rng.integers(free.size))]]
            else:
                J = free[rng.random(free.size) < 0.5]
                if J.size == 0:
                    J = free[[int(rng.integers(free.size))]]
            pa = cs.interpolate(P[i - 1], P[i], (s - c[i - 1]) / max(seg[i - 1], 1e-300))
            pb = cs.interpolate(P[k], P[k + 1], (t - c[k]) / max(seg[k], 1e-300))
            Q = P[i : k + 1].copy()
            line = cs.interpolate(pa, pb, (c[i : k + 1] - s) / (t - s))
            Q[:, J] = line[:, J]
            chain = np.vstack([P[i - 1], pa, Q, pb, P[k + 1]])
            gain = cost.length(P[i - 1 : k + 2]) - cost.length(chain)
            if gain > MIN_GAIN:
                props.append((i, k, chain, gain))
        # the proposals that do not overlap an earlier one (a chain runs from P[i - 1] to
        # P[k + 1]: its segments must not touch another's); only those are checked, so a
        # round checks about the path's own length in states at most. Drawn order, not
        # the length saved: the longest-saving proposals are the likeliest to collide
        used = np.zeros(len(P), dtype=bool)
        chosen = []
        for n in range(len(props)):
            i, k = props[n][0], props[n][1]
            if not used[i - 1 : k + 2].any():
                used[i - 1 : k + 2] = True
                chosen.append(props[n])
        props = chosen
        taken: list[int] = []
        if props:
            taken = np.flatnonzero(chains_valid(checker, [ch for _, _, ch, _ in props])).tolist()
        stall = 0 if taken else stall + 1
        if stall >= _PARTIAL_STALL:
            break
        if not taken:
            continue
        parts, prev = [], 0
        for n in sorted(taken, key=lambda n: props[n][0]):
            i, k, chain, _ = props[n]
            parts.append(P[prev : i - 1])
            parts.append(chain[:-1])
            prev = k + 1
        parts.append(P[prev:])
        P = np.vstack([p for p in parts if len(p)])
    return P


def straighten_joints(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    most: int = _STRAIGHTEN_JOINTS,
    depth: int = _STRAIGHTEN_DEPTH,
    stop: Callable[[], bool] = never,
) -> np.ndarray:
    """The path with its slow joints' back and forth taken out where that stays valid.

    A free joint's *excess* is the time its travel along the path takes beyond its net
    displacement, at its URDF velocity limit; the robot waits for it, whatever the other
    joints do (the PR2's torso lifts at 0.013 m/s). For the ``most`` joints of largest
    excess whose excess is more than ``_STRAIGHTEN_SHARE`` of the path's time at the
    limits, in that order: over a range of vertices a..b the joint's values at the
    vertices strictly between move all, half or a quarter of the way to the linear
    interpolation of its values at a and b along the path's arc length (a partial
    shortcut of that joint alone, with no new vertex); the whole path first, then the
    two halves of each range whose whole move is invalid, ``depth`` times (and the
    descent again, ``_STRAIGHTEN_PASSES`` times at most, while it moves a vertex). A range takes
    its largest move whose states and motions are valid at the guarantee (one batch
    each per level) and that neither lengthens the path nor makes it slower in the
    velocity-weighted metric (:mod:`.path_metric`).

    Args:
        path: (L, n) configurations, valid at the guarantee.
        checker: checker of the C-space it is valid in (its robot gives the velocity limits).
        most: joints worked on.
        depth: halvings of a failing range.
        stop: says when to stop (read before every level).

    Returns:
        (L, n) the path, same vertices count and ends.

    Notes:
        O(most x passes x depth) levels of three batches, each over at most three times the path's
        states at the checker's resolution (a level's ranges do not overlap). Geraerts and Overmars,
        IJRR 2007 (partial shortcut), with the range and the joint chosen by the time
        the joint costs.
    """
    cs = checker.cspace
    P = np.asarray(path, dtype=float).copy()
    L = len(P)
    free = np.asarray(cs.free_index, dtype=np.int64)
    if L < 3 or free.size == 0:
        return P
    length, slow = length_metric(cs), path_metric("time", checker.robot, cs)
    w = np.asarray(slow.weights)[free]
    steps = np.abs(cs.difference(P[:-1], P[1:]))[:, free]
    excess = (steps.sum(axis=0) - np.abs(cs.difference(P[0], P[-1]))[free]) * w
    cruise = float(np.sum(np.max(steps * w, axis=1)))
    # a joint whose excess is a small share of the path's time at the limits is not what the robot waits for
    order = [int(free[k]) for k in np.argsort(-excess, kind="stable")[:most] if excess[k] > _STRAIGHTEN_SHARE * cruise]

    def descend(j: int) -> bool:
        """One descent over joint j's ranges, the whole path first; whether it moved a vertex."""
        moved = False
        ranges = [(0, L - 1)]
        for _ in range(depth + 1):
            if not ranges or stop():
                break
            c = np.concatenate([[0.0], np.cumsum(cs.distance(P[:-1], P[1:]))])
            props = []
            for a, b in ranges:
                if b - a < 2 or c[b] <= c[a]:
                    continue
                old = P[a : b + 1]
                line = cs.interpolate(P[a], P[b], (c[a + 1 : b] - c[a]) / (c[b] - c[a]))[:, j]
                for f in _STRAIGHTEN_LEVELS:
                    Q = old.copy()
                    Q[1:-1, j] = old[1:-1, j] + f * (line - old[1:-1, j])
                    if slow.length(Q) < slow.length(old) - MIN_GAIN and length.length(Q) <= length.length(old):
                        props.append((a, b, f, Q))
            if not props:
                break
            ok = chains_valid(checker, [Q for *_, Q in props])
            best: dict[tuple[int, int], tuple[float, np.ndarray]] = {}
            tried: set[tuple[int, int]] = set()
            for n, (a, b, f, Q) in enumerate(props):
                tried.add((a, b))
                if ok[n] and f > best.get((a, b), (0.0, Q))[0]:
                    best[a, b] = (f, Q)
            ranges = []
            for a, b in sorted(tried):
                f, Q = best.get((a, b), (0.0, P[a : b + 1]))
                if f > 0.0:
                    P[a : b + 1] = Q
                    moved = True
                if f < 1.0:  # the whole of it was not valid: its halves next
                    mid = (a + b) // 2
                    ranges += [(a, mid), (mid, b)]
        return moved

    for j in order:
        for _ in range(_STRAIGHTEN_PASSES):  # a move can make a wider range straight next time
            if not descend(j):
                break
    return P


def smooth(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    passes: int = _SMOOTH_PASSES,
    levels: Sequence[float] = _SMOOTH_LEVELS,
    stop: Callable[[], bool] = never,
    metric: PathMetric | None = None,
) -> np.ndarray:
    """Vertex averaging: each interior vertex moved towards the midpoint of its neighbours.

    Odd vertices, then even ones (so that a vertex's neighbours do not move with it):
    every vertex tries each fraction of ``levels`` of the way to its neighbours'
    midpoint, the moves that shorten the path are checked in batches (states, motions to
    both neighbours, their midpoints), and each vertex takes its largest valid move.
    Moving a vertex towards the midpoint of its neighbours never lengthens the path (the
    length through it is convex in its position, in any ``metric``: a weighted norm);
    only moves that shorten it in ``metric`` (default the C-space length) are taken.

    Notes:
        ``passes`` x 2 x three batches over at most ``len(levels)`` x L states and twice
        as many motions.
    """
    cs = checker.cspace
    dist = (metric or length_metric(cs)).segments
    P = np.asarray(path, dtype=float).copy()
    lv = np.asarray(levels, dtype=float)
    for _ in range(passes):
        moved = False
        for parity in (1, 2):
            if len(P) < 3 or stop():
                return P
            m = np.arange(parity, len(P) - 1, 2)
            if m.size == 0:
                continue
            u, v, w = P[m - 1], P[m], P[m + 1]
            mid = cs.interpolate(u, w, 0.5)
            C = cs.interpolate(v[None], mid[None], lv[:, None])  # (levels, M, n)
            before = dist(u, v) + dist(v, w)
            gain = before[None] - dist(u[None], C) - dist(C, w[None])
            ok = gain > MIN_GAIN
            if not ok.any():
                continue
            li, mi = np.nonzero(ok)
            good = checker.are_valid(C[li, mi])
            li, mi = li[good], mi[good]
            if li.size:
                both = valid_motions(checker, np.vstack([u[mi], C[li, mi]]), np.vstack([C[li, mi], w[mi]]))
                sel = both[: li.size] & both[li.size :]
                li, mi = li[sel], mi[sel]
            ok[:] = False
            ok[li, mi] = True
            for col in np.flatnonzero(ok.any(axis=0)):
                P[m[col]] = C[int(np.argmax(ok[:, col])), col]  # the largest valid fraction
                moved = True
        if not moved:
            break
    return P
