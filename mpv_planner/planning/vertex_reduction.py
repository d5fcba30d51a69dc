"""Vertex reduction at the validity guarantee, optionally within a deviation bound: the
detour shortening of local repair.

:func:`reduce_vertices` drops every vertex whose neighbours are joined by a motion valid
at the guarantee (:func:`~.shortcuts.valid_motions`), with a :class:`DeviationBound`
only while the path stays as near the reference as the detour it replaces (both
directions of the Hausdorff distance). :func:`shorten_detour` applies it to a detour of
local repair (docs/design.md, "Recovery": detour shortening). Dropping a vertex never
lengthens the path (triangle inequality) and keeps its ends.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.kernels import deviation
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.distances import distance_to_polyline
from mpv_planner.planning.metrics import densify
from mpv_planner.planning.shortcuts import end_pins, never, valid_motions

__all__ = ["DeviationBound", "reduce_vertices", "shorten_detour"]

_TOL = 1e-12
"""Slack of the deviation comparisons [rad] (the bound is measured the same way)."""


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
        if len(self.reference) >= 2:
            return deviation.motions_forward(
                np.ascontiguousarray(A, dtype=float),
                np.ascontiguousarray(B, dtype=float),
                np.ascontiguousarray(self.reference),
                self.resolution,
                cs.continuous,
            )
        steps = np.maximum(1, np.ceil(cs.distance(A, B) / self.resolution).astype(np.int64))
        offsets = np.concatenate([[0], np.cumsum(steps + 1)[:-1]])
        of = np.repeat(np.arange(len(A)), steps + 1)
        t = (np.arange(of.size) - offsets[of]) / steps[of]
        return np.maximum.reduceat(distance_to_polyline(cs, cs.interpolate(A[of], B[of], t), self.reference), offsets)

    def drop_backward(self, Z: np.ndarray, cand: np.ndarray) -> np.ndarray:
        """(C,) the backward distance of the polyline ``Z`` without its vertex ``cand[c]``
        (interior): the largest distance of a stretch point to what remains."""
        return deviation.drop_backward(
            np.ascontiguousarray(self.stretch_points), np.ascontiguousarray(Z, dtype=float),
            np.ascontiguousarray(cand, dtype=np.int64), self.cs.continuous,
        )  # fmt: skip


def reduce_vertices(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    bound: DeviationBound | None = None,
    pinned: np.ndarray | None = None,
    stop: Callable[[], bool] = never,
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
    pin = end_pins(len(P), pinned) if len(P) else np.zeros(0, dtype=bool)
    known: dict[tuple[int, int], bool] = {}
    while len(idx) >= 3 and not stop():
        Z = P[idx]
        cand = np.flatnonzero(~pin[idx][1:-1]) + 1
        if cand.size == 0:
            break
        A, B = Z[cand - 1], Z[cand + 1]
        ok = np.ones(cand.size, dtype=bool)
        if bound is not None:
            ok &= bound.motions_forward(A, B) <= bound.forward + _TOL
            # dropping vertex c replaces segments c - 1 and c by the new one
            ok &= bound.drop_backward(Z, cand) <= bound.backward + _TOL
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


def shorten_detour(
    detour: np.ndarray,
    checker: CollisionChecker,
    stretch: np.ndarray,
    reference: np.ndarray,
    *,
    stop: Callable[[], bool] = never,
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
    vert: np.ndarray = np.any(
        np.asarray(cs.distance(S[None], X[:, None])) < 1e-9, axis=1
    )  # the reference's own vertices
    return reduce_vertices(X, checker, bound=bound, pinned=vert, stop=stop)
