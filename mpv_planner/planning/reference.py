"""The reference path of a recovery: the path the robot is following, in the changed C-space.

The reference is the active path (the top-ranked path after ranking, or the last path
a recovery returned), projected into the changed C-space with the locked joints held
(Eq. 1). When the recovery starts from the robot's current state, the reference is cut
at the point of its polyline nearest that state: the part before it has been travelled
and is never offered again. :func:`check_reference` then finds every invalid stretch of
the reference (the violated states Q' of Definition 1) in one batched pass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.kernels import search as kernels
from mpv_planner.model.cspace import ConfigurationSpace, wrap_angle
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, Roadmap

_SAME = 1e-9
"""Two configurations closer than this [rad] are the same state."""


@dataclass(frozen=True)
class Reference:
    """The reference of one recovery query, from the query start to its goal."""

    states: np.ndarray
    """(m, n) full configurations, locked joints held: the query start, the rest of the
    reference from its nearest point, and the query goal when the reference ends elsewhere."""
    rest: np.ndarray
    """(k, n) the rest of the reference from its nearest point to its end: what the
    deviation of a recovery is measured against."""
    travelled: np.ndarray
    """(t, n) the reference vertices before the nearest point (already travelled)."""
    nodes: np.ndarray
    """(m,) the roadmap node each state coincides with, -1 where none."""
    travelled_nodes: np.ndarray
    """Roadmap nodes the travelled part passes through (never offered to a search)."""


def _polyline_nearest(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> tuple[np.ndarray, ...]:
    """:func:`kernels.polyline_nearest` of ``X`` (K, n) and ``Y`` (m >= 2, n) in ``cs``'s metric."""
    return kernels.polyline_nearest(
        np.ascontiguousarray(X, dtype=float), np.ascontiguousarray(Y, dtype=float), cs.continuous
    )


def _points(cs: ConfigurationSpace, Y: np.ndarray, seg: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The points at parameters ``t`` of the segments Y[seg] -> Y[seg + 1], continuous joints wrapped."""
    out = Y[seg] + t[:, None] * cs.difference(Y[seg], Y[seg + 1])
    if np.any(cs.continuous):
        out[:, cs.continuous] = wrap_angle(out[:, cs.continuous])
    return out


def distance_to_polyline(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Distance [rad] of each configuration of ``X`` (K, n) to the polyline ``Y`` (m, n).

    Continuous joints are measured along the shorter arc, as the checker moves.

    Notes:
        O(K m n), compiled (:func:`kernels.polyline_nearest`).
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    Y = np.atleast_2d(np.asarray(Y, dtype=float))
    if len(Y) == 1:
        return cs.distance(X, Y[0])
    return _polyline_nearest(cs, X, Y)[0]


def directed_hausdorff(cs: ConfigurationSpace, X: np.ndarray, Y: np.ndarray) -> float:
    """``max over x in X of the distance of x to the polyline Y`` [rad].

    Notes:
        O(K m n) at worst, compiled (:func:`kernels.directed_hausdorff`: a row's scan
        stops at the first segment nearer than the running maximum).
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    Y = np.atleast_2d(np.asarray(Y, dtype=float))
    if len(Y) == 1:
        return float(cs.distance(X, Y[0]).max())
    return float(kernels.directed_hausdorff(np.ascontiguousarray(X), np.ascontiguousarray(Y), cs.continuous))


def nearest_point(cs: ConfigurationSpace, Y: np.ndarray, x: np.ndarray) -> tuple[int, np.ndarray]:
    """The point of the polyline ``Y`` nearest ``x``: ``(i, p)`` with p on segment Y[i] -> Y[i + 1].

    Ties go to the earliest segment. A one-state polyline gives ``(0, Y[0])``.
    """
    if len(Y) == 1:
        return 0, Y[0].copy()
    _, seg, t = _polyline_nearest(cs, np.asarray(x, dtype=float)[None], Y)
    return int(seg[0]), _points(cs, Y, seg, t)[0]


def nearest_points(cs: ConfigurationSpace, Y: np.ndarray, X: np.ndarray) -> np.ndarray:
    """(K, n) the point of the polyline ``Y`` nearest each configuration of ``X`` (K, n).

    :func:`nearest_point` of every row at once (same ties: the earliest segment).

    Notes:
        O(K m n) for m states of ``Y``, compiled.
    """
    X = np.atleast_2d(np.asarray(X, dtype=float))
    if len(Y) == 1:
        return np.repeat(Y[:1], len(X), axis=0)
    _, seg, t = _polyline_nearest(cs, X, Y)
    return _points(cs, Y, seg, t)


def _dedup(X: np.ndarray, cs: ConfigurationSpace) -> np.ndarray:
    """``X`` without consecutive repeated states."""
    if len(X) < 2:
        return X
    keep = np.concatenate([[True], cs.distance(X[:-1], X[1:]) >= _SAME])
    return X[keep]


def match_nodes(cs: ConfigurationSpace, P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """The node of ``P`` (N, n) each state of ``X`` coincides with, -1 where none."""
    out = np.full(len(X), -1, dtype=np.int64)
    for i, x in enumerate(X):
        d = cs.distance(P, x)
        j = int(np.argmin(d)) if len(d) else -1
        if j >= 0 and d[j] < _SAME:
            out[i] = j
    return out


def make_reference(
    cs: ConfigurationSpace, active: np.ndarray, Sa: np.ndarray, Sb: np.ndarray, P: np.ndarray
) -> Reference:
    """The reference of a query from ``Sa`` to ``Sb`` (both projected).

    Args:
        cs: the changed C-space.
        active: (L, n) the active path, full configurations (projected here).
        Sa, Sb: projected start and goal.
        P: (N, n) the roadmap's nodes, projected.

    Notes:
        O(L n) for the nearest point and O(L N n) to match states to roadmap nodes.
    """
    Y = _dedup(cs.constrain(np.atleast_2d(np.asarray(active, dtype=float))), cs)
    i, p = nearest_point(cs, Y, Sa)
    # the nearest point is a vertex when it sits on one: do not repeat it
    rest = Y[i + 1 :] if cs.distance(p, Y[i + 1 if len(Y) > 1 else 0]) < _SAME else np.vstack([p, Y[i + 1 :]])
    if len(Y) == 1:
        rest = Y.copy()
    travelled = Y[: i + 1] if cs.distance(p, Y[i]) >= _SAME else Y[:i]
    states = _dedup(np.vstack([Sa[None], rest, Sb[None]]), cs)
    nodes = match_nodes(cs, P, states)
    tnodes = match_nodes(cs, P, travelled) if len(travelled) else np.zeros(0, dtype=np.int64)
    # the query start is allowed even when it coincides with a travelled vertex
    tnodes = tnodes[(tnodes >= 0) & (tnodes != nodes[0])]
    return Reference(states, rest, travelled, nodes, np.unique(tnodes))


@dataclass(frozen=True)
class Violation:
    """Which parts of the reference are valid in the changed C-space."""

    state_ok: np.ndarray
    """(m,) bool per reference state."""
    segment_ok: np.ndarray
    """(m - 1,) bool per reference segment: both ends valid, every state at the
    checker's resolution valid, and every midpoint between them valid."""
    stretches: tuple[tuple[int, int], ...]
    """Every maximal run of invalid segments, as ``(a, b)``: the last valid state
    before it and the first valid state after it (indices into the states)."""

    @property
    def violated_states(self) -> int:
        """Reference states found invalid (|Q'|)."""
        return int((~self.state_ok).sum())


def check_reference(checker: CollisionChecker, roadmap: Roadmap, ref: Reference) -> Violation:
    """Check the whole reference once, in batches: states, then motions, then midpoints.

    States and motions that coincide with roadmap nodes and edges use and update the
    roadmap's marks (shared with the rest of the recovery). Every motion is decided at
    every state (an invalid one usually after a few states, coarse-to-fine), so every
    invalid stretch is found, not just the first.

    Notes:
        O(states of the reference at the checker's resolution, twice) in 3 batches.
    """
    cs = checker.cspace
    Y, nodes = ref.states, ref.nodes
    m = len(Y)
    state_ok = np.ones(m, dtype=bool)
    on_map = nodes >= 0
    if on_map.any():
        state_ok[on_map] = roadmap.mark_nodes(checker, cs, nodes[on_map])
    off = np.flatnonzero(~on_map)
    if off.size:
        state_ok[off] = checker.are_valid(Y[off])
    seg_ok = state_ok[:-1] & state_ok[1:]
    if m < 2:
        return Violation(state_ok, seg_ok, ())
    lookup = roadmap.edge_lookup()
    eids = np.array(
        [
            lookup.get((int(nodes[j]), int(nodes[j + 1])), -1) if on_map[j] and on_map[j + 1] else -1
            for j in range(m - 1)
        ],
        dtype=np.int64,
    )
    todo = np.flatnonzero(seg_ok)
    mark = np.where(eids[todo] >= 0, roadmap.edge_mark[np.maximum(eids[todo], 0)], UNKNOWN)
    seg_ok[todo[mark == INVALID]] = False
    rest = todo[mark == UNKNOWN]
    if rest.size:
        seg_ok[rest] = checker.motions_valid(Y[rest], Y[rest + 1], ends_known_valid=True)
        hit = rest[eids[rest] >= 0]
        roadmap.edge_mark[eids[hit]] = np.where(seg_ok[hit], VALID, INVALID)
    fine = np.flatnonzero(seg_ok)
    if fine.size:
        seg_ok[fine] = checker.midpoints_valid(Y[fine], Y[fine + 1])
    stretches = []
    j = 0
    while j < m - 1:
        if seg_ok[j]:
            j += 1
            continue
        k = j
        while k < m - 1 and not seg_ok[k]:
            k += 1
        stretches.append((j, k))
        j = k
    return Violation(state_ok, seg_ok, tuple(stretches))
