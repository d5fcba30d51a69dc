"""Path shortening at the validity guarantee: shortcuts, partial shortcuts, smoothing, vertex reduction.

Pure functions over a valid path and the checker of the C-space it is valid in. Every
motion of a returned path is either a motion of the input or was checked as that motion
(same two ends) by :meth:`CollisionChecker.motions_valid` (states at most ``resolution``
apart) and :meth:`CollisionChecker.midpoints_valid` (the states halfway between them),
and every state that is not a state of the input was checked by
:meth:`CollisionChecker.are_valid`. A path valid at that guarantee gives a path valid
at it, with the same endpoints; a roadmap path (its edges checked at the resolution
only) gives a path whose motions are all valid at the guarantee except the roadmap
edges kept because no valid motion replaces them. Every step only takes a change that does
not lengthen the path, so the C-space length never increases. Locked joints keep their
values: every new state interpolates between states that hold them.

Steps (docs/design.md, "Ranking" and "Recovery"):

* :func:`furthest_shortcut`: from each kept vertex, the straight motion to the furthest
  later vertex that is valid (one batch per kept vertex);
* :func:`partial_shortcuts`: Geraerts and Overmars' partial shortcut over a random subset
  of the free joints (Hauser's generalisation): between two points of the path those
  joints move linearly along the path's arc length, the others follow the path;
* :func:`smooth`: vertex averaging, each interior vertex moved towards the midpoint of
  its neighbours (as far as a validated move allows);
* :func:`reduce_vertices`: vertices dropped while the motion between their neighbours is
  valid, optionally within a deviation bound (:class:`DeviationBound`) — the detour
  shortening of local repair (:func:`shorten_detour`).

:func:`shorten_path` chains them into versions of a ranked path (raw, shortcut, partial,
smoothed); :func:`distinct_versions` keeps a set of ranked paths pairwise distinct by the
Fréchet test of the diverse paths.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.kernels.search import discrete_frechet
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.distances import distance_to_polyline, segment_distances
from mpv_planner.planning.metrics import densify

__all__ = [
    "DeviationBound",
    "valid_motions",
    "furthest_shortcut",
    "partial_shortcuts",
    "smooth",
    "reduce_vertices",
    "shorten_path",
    "shorten_detour",
    "frechet",
    "distinct_versions",
    "shorten_ranked_paths",
]

_MIN_GAIN = 1e-9
"""A change must shorten the path by more than this [rad] (vertex drops excepted: they never lengthen it)."""
_PARTIAL_ROUNDS = 6
"""Rounds of one block of partial shortcuts (each one batch of proposals)."""
_PARTIAL_BLOCKS = 4
"""Blocks of partial shortcuts, each followed by a vertex reduction, at most."""
_PARTIAL_PROPOSALS = 24
"""Partial shortcuts proposed per round (only a non-overlapping subset is checked)."""
_PARTIAL_STALL = 6
"""Rounds in a row without a partial shortcut taken after which the partial pass stops."""
_FURTHEST_CHUNK = 2
"""Targets of the furthest-vertex shortcut checked in its first batch from a vertex (then
twice as many per batch)."""
_SMOOTH_PASSES = 3
"""Passes of vertex averaging (each two batches: odd, then even vertices)."""
_SMOOTH_LEVELS = (1.0, 0.5, 0.25)
"""Fractions of the way to its neighbours' midpoint a vertex tries per pass."""
_FRECHET_STEPS = 4
"""The Fréchet test resamples both paths at ``tau`` / this."""
_TOP_WORK = 5
"""The top-ranked path's shortening stops once it has checked this many times the states
of the roadmap path at the checker's resolution (a count, so the result does not depend
on the machine's speed)."""
_TOL = 1e-12
"""Slack of the deviation comparisons [rad] (the bound is measured the same way)."""


def _never() -> bool:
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


@dataclass
class DeviationBound:
    """How far a detour may be from the reference: no farther than the detour it replaces.

    Both directions of the symmetric Hausdorff distance are bounded, each by its value
    on the original detour ``X`` (polylines densified at ``resolution``, as recovery
    measures deviation):

    * ``forward``: the largest distance of a point of the detour to the reference ``Y``;
    * ``backward``: the largest distance of a point of the replaced stretch ``S`` to the
      detour.
    """

    cs: ConfigurationSpace
    reference: np.ndarray
    """(m, n) the reference polyline Y."""
    stretch_points: np.ndarray
    """(K, n) the replaced stretch S, densified."""
    resolution: float
    """Densification step [rad]."""
    forward: float = math.inf
    """Bound of the forward distance [rad]."""
    backward: float = math.inf
    """Bound of the backward distance [rad]."""

    @classmethod
    def of(
        cls, cs: ConfigurationSpace, detour: np.ndarray, stretch: np.ndarray, reference: np.ndarray, resolution: float
    ) -> DeviationBound:
        """The bound set by ``detour`` replacing ``stretch`` of ``reference``."""
        pts = densify(stretch, resolution, cs.distance, cs.interpolate)
        b = cls(cs, np.asarray(reference, dtype=float), pts, float(resolution))
        b.forward, b.backward = b.measure(detour)
        return b

    def measure(self, path: np.ndarray) -> tuple[float, float]:
        """(forward, backward) deviation of ``path`` [rad]."""
        cs = self.cs
        fwd = float(
            distance_to_polyline(cs, densify(path, self.resolution, cs.distance, cs.interpolate), self.reference).max()
        )
        bwd = float(distance_to_polyline(cs, self.stretch_points, path).max()) if len(path) > 1 else math.inf
        return fwd, bwd

    def motions_forward(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """(C,) the largest distance of the densified motions A[c] -> B[c] to the reference."""
        cs = self.cs
        steps = np.maximum(1, np.ceil(cs.distance(A, B) / self.resolution).astype(np.int64))
        offsets = np.concatenate([[0], np.cumsum(steps + 1)[:-1]])
        of = np.repeat(np.arange(len(A)), steps + 1)
        t = (np.arange(of.size) - offsets[of]) / steps[of]
        return np.maximum.reduceat(distance_to_polyline(cs, cs.interpolate(A[of], B[of], t), self.reference), offsets)

    def table(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """(K, S) distance of each stretch point to each segment A[s] -> B[s]."""
        return segment_distances(self.cs, self.stretch_points, A, B)


def _pins(L: int, pinned: np.ndarray | None) -> np.ndarray:
    """(L,) bool: vertices that must stay (the ends always)."""
    pin = np.zeros(L, dtype=bool) if pinned is None else np.asarray(pinned, dtype=bool).copy()
    pin[[0, L - 1]] = True
    return pin


def furthest_shortcut(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    pinned: np.ndarray | None = None,
    stop: Callable[[], bool] = _never,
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
    pin = _pins(L, pinned)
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


def reduce_vertices(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    bound: DeviationBound | None = None,
    pinned: np.ndarray | None = None,
    stop: Callable[[], bool] = _never,
) -> np.ndarray:
    """The path with every vertex dropped that need not be there.

    A vertex v (neither end nor pinned) is dropped when the motion between its
    neighbours is valid at the guarantee and, with a ``bound``, the path without v stays
    within both deviation bounds. Each round checks every interior vertex's neighbour
    motion in one batch (motions already decided are remembered), drops a set of
    non-adjacent vertices (largest length saved first) and repeats until no vertex can
    be dropped. On return every interior unpinned vertex is needed: dropping it makes a
    motion invalid or takes the path out of the bound.

    Args:
        path: (L, n) configurations, valid at the guarantee.
        checker: checker of the C-space it is valid in.
        bound: optional deviation bound (the path itself should be within it).
        pinned: optional (L,) bool, vertices kept whatever.
        stop: says when to stop: the path is then returned as it is.

    Returns:
        A subsequence of ``path`` with the same ends.

    Notes:
        A round costs two checker batches over at most L motions and, with a bound,
        O(K L n) for K densified stretch points; rounds halve a run of removable
        vertices at least, so O(log L) rounds for subdivision runs, at most L.
    """
    P = np.asarray(path, dtype=float)
    cs = checker.cspace
    idx = np.arange(len(P))
    pin = _pins(len(P), pinned) if len(P) else np.zeros(0, dtype=bool)
    known: dict[tuple[int, int], bool] = {}
    while len(idx) >= 3 and not stop():
        Z = P[idx]
        cand = np.flatnonzero(~pin[idx][1:-1]) + 1
        if cand.size == 0:
            break
        A, B = Z[cand - 1], Z[cand + 1]
        ok = np.ones(cand.size, dtype=bool)
        back = np.zeros(cand.size)
        if bound is not None:
            ok &= bound.motions_forward(A, B) <= bound.forward + _TOL
            T = bound.table(Z[:-1], Z[1:])  # (K, m - 1)
            big = np.full((len(T), 1), np.inf)
            pre = np.minimum.accumulate(np.hstack([big, T]), axis=1)  # pre[:, s] = min over cols < s
            suf = np.minimum.accumulate(np.hstack([T, big])[:, ::-1], axis=1)[:, ::-1]  # suf[:, s] = min over cols >= s
            new = bound.table(A, B)
            # dropping vertex c replaces segments c - 1 and c by the new one
            back = np.minimum(np.minimum(pre[:, cand - 1], suf[:, cand + 1]), new).max(axis=0)
            ok &= back <= bound.backward + _TOL
        pairs = [(int(idx[c - 1]), int(idx[c + 1])) for c in cand]
        unknown = [k for k in np.flatnonzero(ok) if pairs[k] not in known]
        if unknown:
            u = np.asarray(unknown)
            res = valid_motions(checker, A[u], B[u])
            for k, r in zip(unknown, res.tolist()):
                known[pairs[k]] = r
        ok &= np.array([known.get(p, False) for p in pairs], dtype=bool)
        if not ok.any():
            break
        gain = cs.distance(A, Z[cand]) + cs.distance(Z[cand], B) - cs.distance(A, B)
        chosen: list[int] = []
        taken = np.zeros(len(Z), dtype=bool)
        for k in np.flatnonzero(ok)[np.argsort(-gain[ok], kind="stable")]:
            c = int(cand[k])
            if taken[c - 1] or taken[c + 1]:
                continue
            taken[c] = True
            chosen.append(c)
        if bound is not None and len(chosen) > 1:
            rest = np.ones(len(Z), dtype=bool)
            rest[chosen] = False
            if bound.measure(Z[rest])[1] > bound.backward + _TOL:
                chosen = chosen[:1]  # drops judged one by one interact: take the best alone
        keep = np.ones(len(idx), dtype=bool)
        keep[chosen] = False
        idx = idx[keep]
    return P[idx]


def partial_shortcuts(
    path: np.ndarray,
    checker: CollisionChecker,
    rng: np.random.Generator,
    *,
    rounds: int = _PARTIAL_ROUNDS,
    proposals: int = _PARTIAL_PROPOSALS,
    stop: Callable[[], bool] = _never,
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

    Returns:
        (L', n) the shortened path, same ends.

    Notes:
        O(rounds) x three batches over about the path's states at the checker's resolution
        (the checked chains do not overlap), plus O(proposals x L n) to build them. Geraerts and
        Overmars, "Creating high-quality paths for motion planning", IJRR 2007 (partial
        shortcut); Hauser and Ng-Thow-Hing, ICRA 2010 (subsets of joints).
    """
    cs = checker.cspace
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
            gain = cs.path_length(P[i - 1 : k + 2]) - cs.path_length(chain)
            if gain > _MIN_GAIN:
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
            # the new states, then the motions of the chains whose states are valid, then their midpoints
            states = np.vstack([ch[1:-1] for _, _, ch, _ in props])
            owner = np.concatenate([np.full(len(ch) - 2, n) for n, (_, _, ch, _) in enumerate(props)])
            alive = np.ones(len(props), dtype=bool)
            alive[owner[~checker.are_valid(states)]] = False
            live = np.flatnonzero(alive)
            if live.size:
                A = np.vstack([props[n][2][:-1] for n in live])
                B = np.vstack([props[n][2][1:] for n in live])
                mown = np.concatenate([np.full(len(props[n][2]) - 1, n) for n in live])
                alive[mown[~valid_motions(checker, A, B)]] = False
            taken = np.flatnonzero(alive).tolist()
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


def smooth(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    passes: int = _SMOOTH_PASSES,
    levels: Sequence[float] = _SMOOTH_LEVELS,
    stop: Callable[[], bool] = _never,
) -> np.ndarray:
    """Vertex averaging: each interior vertex moved towards the midpoint of its neighbours.

    Odd vertices, then even ones (so that a vertex's neighbours do not move with it):
    every vertex tries each fraction of ``levels`` of the way to its neighbours'
    midpoint, the moves that shorten the path are checked in batches (states, motions to
    both neighbours, their midpoints), and each vertex takes its largest valid move.
    Moving a vertex towards the midpoint of its neighbours never lengthens the path (the
    length through it is convex in its position); only moves that shorten it are taken.

    Notes:
        ``passes`` x 2 x three batches over at most ``len(levels)`` x L states and twice
        as many motions.
    """
    cs = checker.cspace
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
            before = cs.distance(u, v) + cs.distance(v, w)
            gain = before[None] - cs.distance(u[None], C) - cs.distance(C, w[None])
            ok = gain > _MIN_GAIN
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


def shorten_path(
    path: np.ndarray,
    checker: CollisionChecker,
    rng: np.random.Generator,
    *,
    stop: Callable[[], bool] = _never,
    full: bool = True,
) -> list[np.ndarray]:
    """Versions of a valid path, each shorter than the one before (or the same).

    ``[raw, shortcut, partial, smoothed]``: the input; its :func:`furthest_shortcut`;
    that with blocks of :func:`partial_shortcuts`, each followed by a vertex reduction
    (at most ``_PARTIAL_BLOCKS``, while a block shortens the path); that smoothed
    (:func:`smooth`) and reduced again (:func:`reduce_vertices`); with ``full`` False
    only ``[raw, shortcut]``. Every version is valid
    at the guarantee with the same ends; a version cut by ``stop`` is the previous
    one's best so far.

    Notes:
        The sum of the four steps' costs, dominated by the furthest-vertex batches
        (O(L) batches, O(L^2) motions) and the partial rounds.
    """
    raw = np.asarray(path, dtype=float)
    L = checker.cspace.path_length
    out = [raw]
    a = furthest_shortcut(raw, checker, stop=stop)
    out.append(a)
    if not full:
        return out
    b = a
    for _ in range(_PARTIAL_BLOCKS):
        # partial shortcuts add two vertices each: reduce between blocks, so that the
        # next proposals span few vertices
        c = reduce_vertices(partial_shortcuts(b, checker, rng, stop=stop), checker, stop=stop)
        if not L(c) < L(b) - _MIN_GAIN:
            break
        b = c
    out.append(b)
    c = reduce_vertices(smooth(b, checker, stop=stop), checker, stop=stop)
    out.append(c if L(c) <= L(b) else b)
    return out


def shorten_detour(
    detour: np.ndarray,
    checker: CollisionChecker,
    stretch: np.ndarray,
    reference: np.ndarray,
    *,
    stop: Callable[[], bool] = _never,
) -> np.ndarray:
    """A local detour without the vertices it does not need, no farther from the reference.

    Vertices of the detour that are states of the reference stay (the robot keeps the
    reference's vertices where they are valid, Definition 1); every other interior vertex
    is dropped by :func:`reduce_vertices` while the motion between its neighbours is
    valid at the guarantee and the detour stays within the :class:`DeviationBound` of the
    detour it replaces (both directions of the Hausdorff distance to the stretch and the
    reference). The detour's length never increases, so a detour within a cost bound
    stays within it.

    Args:
        detour: (k, n) the detour, valid at the guarantee, from the stretch's first
            state to its last.
        checker: checker of the changed C-space.
        stretch: (s, n) the reference states it replaces (ends included).
        reference: (m, n) the whole reference polyline.
        stop: says when to stop: the detour is then returned as it is.

    Notes:
        O(log k) rounds of two batches for subdivided detours, at most k; O(K k n) per
        round for K densified stretch points (:func:`reduce_vertices`).
    """
    X = np.asarray(detour, dtype=float)
    if len(X) < 3:
        return X
    cs = checker.cspace
    bound = DeviationBound.of(cs, X, stretch, reference, checker.resolution)
    S = np.asarray(stretch, dtype=float)
    vert = np.array([bool(np.any(cs.distance(S, x) < 1e-9)) for x in X])  # the reference's own vertices
    return reduce_vertices(X, checker, bound=bound, pinned=vert, stop=stop)


def frechet(cs: ConfigurationSpace, A: np.ndarray, B: np.ndarray, step: float) -> float:
    """Discrete Fréchet distance of two polylines resampled at most ``step`` apart [rad].

    Within ``step`` / 2 of the continuous Fréchet distance of the polylines, so paths
    with different vertex counts compare by their geometry.

    Notes:
        O(m k n) for resampled sizes m, k (compiled).
    """
    a = np.ascontiguousarray(densify(A, step, cs.distance, cs.interpolate))
    b = np.ascontiguousarray(densify(B, step, cs.distance, cs.interpolate))
    return float(discrete_frechet(a, b, cs.continuous))


def distinct_versions(cs: ConfigurationSpace, versions: Sequence[Sequence[np.ndarray]], tau: float) -> list[int]:
    """Per ranked path, the most shortened version that keeps the set pairwise distinct.

    Paths are taken in rank order, each from its raw version (index 0); path i moves to
    the highest version whose :func:`frechet` distance (at ``tau`` / 4) to the current
    version of every other path is above ``tau``, or, for a pair whose raw versions were
    already at most ``tau`` apart by this test, no smaller than the raw pair's. Each move
    keeps that invariant for every pair, so the final set holds it and a higher-ranked
    path is shortened first.

    Args:
        cs: the C-space of the paths.
        versions: per ranked path (rank order) its versions, raw first.
        tau: the diverse paths' Fréchet threshold [rad].

    Returns:
        The version index chosen per path.

    Notes:
        O(n^2 V) Fréchet tests for n paths of V versions at most, each O(m k n).
    """
    n = len(versions)
    step = max(float(tau) / _FRECHET_STEPS, 1e-3)
    dense: dict[tuple[int, int], np.ndarray] = {}

    def pts(i: int, v: int) -> np.ndarray:
        if (i, v) not in dense:
            dense[i, v] = np.ascontiguousarray(densify(versions[i][v], step, cs.distance, cs.interpolate))
        return dense[i, v]

    def fd(i: int, v: int, j: int, w: int) -> float:
        return float(discrete_frechet(pts(i, v), pts(j, w), cs.continuous))

    raw: dict[tuple[int, int], float] = {}  # the raw pairs' distances, when needed
    level = [0] * n
    for i in range(n):
        for v in range(len(versions[i]) - 1, 0, -1):
            ok = True
            for j in range(n):
                if j == i:
                    continue
                f = fd(i, v, j, level[j])
                if f > tau:
                    continue
                key = (min(i, j), max(i, j))
                if key not in raw:
                    raw[key] = fd(i, 0, j, 0)
                if not (raw[key] <= tau and f >= raw[key]):
                    ok = False
                    break
            if ok:
                level[i] = v
                break
    return level


def shorten_ranked_paths(
    paths: Sequence[np.ndarray],
    checker: CollisionChecker,
    tau: float,
    *,
    rng: np.random.Generator,
    time_limit: float,
) -> tuple[list[np.ndarray], list[int]]:
    """The top-ranked path shortened inside its corridor, the set kept pairwise distinct.

    The top-ranked path (the one the robot follows) gets every :func:`shorten_path`
    version, until it has checked ``_TOP_WORK`` times its roadmap path's states at the
    checker's resolution. The other ranked paths keep their roadmap polylines: recovery
    follows only the active path as geometry, and searches the others as roadmap paths
    (the ``ranked`` stage validates them lazily on the roadmap's marks and returns the
    roadmap path), so their shortening would cost rank time (about a shortcut pass's
    checks per path, seconds on a mesh robot) for display only. ``time_limit`` is a
    safety cap: a shortening it cuts keeps what it has so far (then the result depends
    on the machine's speed). :func:`distinct_versions` then picks the most shortened
    version of the top path that keeps it distinct from every other path by the
    Fréchet test at ``tau``.

    Args:
        paths: the ranked roadmap paths (full configurations), rank order.
        checker: checker of the ranking C-space.
        tau: the diverse paths' Fréchet threshold [rad].
        rng: the partial shortcuts' source (seeded: deterministic).
        time_limit: safety cap [s].

    Returns:
        ``(shortened, levels)``: the chosen version per path and its index (0 = raw,
        1 = furthest-vertex shortcut, 2 = with partial shortcuts, 3 = smoothed; 0 for
        every path but the first).

    Notes:
        :func:`shorten_path` of the top path, bounded by its work cap (O(``_TOP_WORK``
        m) states checked for m states of its roadmap path), plus :func:`distinct_versions`
        (O(n V) Fréchet tests for n paths).
    """
    deadline = time.perf_counter() + float(time_limit)

    def late() -> bool:
        return time.perf_counter() >= deadline

    versions: list[list[np.ndarray]] = [[np.asarray(p, dtype=float)] for p in paths]
    if versions:
        raw = versions[0][0]
        cs = checker.cspace
        cap = checker.stats.states + _TOP_WORK * int(math.ceil(cs.path_length(raw) / checker.resolution) + len(raw))

        def stop() -> bool:
            return late() or checker.stats.states >= cap

        versions[0] = shorten_path(raw, checker, rng, stop=stop)
    levels = distinct_versions(checker.cspace, versions, tau)
    return [v[k] for v, k in zip(versions, levels)], levels
