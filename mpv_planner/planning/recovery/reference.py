"""The reference path of a recovery: the path the robot is following, in the changed C-space.

The reference is the active path (the top-ranked path after ranking, or the last path
a recovery returned), projected into the changed C-space with the locked joints held
(Eq. 1). When the recovery starts from the robot's current state, the reference is cut
at the point of its polyline nearest that state: the part before it has been travelled
and is never offered again. :func:`check_reference` then finds every invalid stretch of
the reference (the violated states Q' of Definition 1) in one batched pass.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.collision.records import ValidityLedger, changed_slots, unmoved
from mpv_planner.collision.scope import Scope
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.distances import nearest_point
from mpv_planner.planning.recovery.dedup import SAME_STATE, merge_repeats
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, Roadmap

__all__ = ["Reference", "Violation", "check_reference", "make_reference", "match_nodes"]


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

    def kept_fraction(self, cs: ConfigurationSpace, path: np.ndarray) -> float:
        """Share of the remaining vertices (:attr:`rest`) that ``path`` passes through; NaN when either is empty.

        Notes:
            O(k L n) for k remaining vertices and L path states.
        """
        if len(self.rest) == 0 or len(path) == 0:
            return math.nan
        d = np.stack([cs.distance(path, y) for y in self.rest])
        return float((d.min(axis=1) < SAME_STATE).mean())


def match_nodes(cs: ConfigurationSpace, P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """The node of ``P`` (N, n) each state of ``X`` coincides with, -1 where none."""
    out = np.full(len(X), -1, dtype=np.int64)
    for i, x in enumerate(X):
        d = cs.distance(P, x)
        j = int(np.argmin(d)) if len(d) else -1
        if j >= 0 and d[j] < SAME_STATE:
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
    Y = merge_repeats(cs, cs.constrain(np.atleast_2d(np.asarray(active, dtype=float))))
    i, p = nearest_point(cs, Y, Sa)
    # the nearest point is a vertex when it sits on one: do not repeat it
    rest = Y[i + 1 :] if cs.distance(p, Y[i + 1 if len(Y) > 1 else 0]) < SAME_STATE else np.vstack([p, Y[i + 1 :]])
    if len(Y) == 1:
        rest = Y.copy()
    travelled = Y[: i + 1] if cs.distance(p, Y[i]) >= SAME_STATE else Y[:i]
    states = merge_repeats(cs, np.vstack([Sa[None], rest, Sb[None]]))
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

    def refuse(self, segments: np.ndarray) -> Violation:
        """The same check with the reference segments ``segments`` invalid too (motions the
        recovery's gate did not certify, :mod:`~mpv_planner.planning.recovery.gate`)."""
        seg_ok = self.segment_ok.copy()
        seg_ok[np.asarray(segments, dtype=np.int64)] = False
        return Violation(self.state_ok, seg_ok, _stretches(seg_ok))


def _stretches(seg_ok: np.ndarray) -> tuple[tuple[int, int], ...]:
    """Every maximal run of invalid segments, as ``(last valid state before, first valid state after)``."""
    stretches = []
    j, m1 = 0, len(seg_ok)
    while j < m1:
        if seg_ok[j]:
            j += 1
            continue
        k = j
        while k < m1 and not seg_ok[k]:
            k += 1
        stretches.append((j, k))
        j = k
    return tuple(stretches)


def _known_parts(
    checker: CollisionChecker, ledger: ValidityLedger, Y: np.ndarray, active: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, bool, np.ndarray | None]:
    """Which reference states and segments are states and motions of ``active`` that the
    ledger knows valid under a record covering the checker (unmoved by both C-spaces'
    projections): ``(states, segments, midpoints known, changed obstacles' slots)``."""
    m = len(Y)
    none = (np.zeros(m, dtype=bool), np.zeros(max(m - 1, 0), dtype=bool), False, None)
    known = None if active is None else ledger.path(active)
    if known is None:
        return none
    record, midpoints = known
    slots = changed_slots(record, checker)
    if slots is None:
        return none
    A = np.asarray(active, dtype=float)
    cs = checker.cspace
    fixed = unmoved(record, cs, A) & np.all(record.cspace.constrain(A) == A, axis=1)
    where: dict[bytes, list[int]] = {}
    for i in np.flatnonzero(fixed).tolist():
        where.setdefault(A[i].tobytes(), []).append(i)
    at = [where.get(np.ascontiguousarray(y).tobytes(), []) for y in Y]
    states = np.array([bool(a) for a in at], dtype=bool)
    segments = np.array([any(i + 1 in at[j + 1] for i in at[j]) for j in range(m - 1)], dtype=bool)
    return states, segments, midpoints, slots


def _scope(known: np.ndarray, slots: np.ndarray | None, other: Scope | None = None) -> Scope | None:
    """The scope of a batch whose items ``known`` need only the obstacles ``slots``; the
    other items as ``other`` says (or in full)."""
    if slots is None or not known.any():
        return other
    if other is None:
        return Scope(np.where(known, 0, -1).astype(np.int64), (slots,))
    group = np.where(other.group >= 0, other.group + 1, -1)
    return Scope(np.where(known, 0, group).astype(np.int64), (slots, *other.slots))


def check_reference(
    checker: CollisionChecker, roadmap: Roadmap, ref: Reference, active: np.ndarray | None = None
) -> Violation:
    """Check the whole reference once, in batches: states, then motions, then midpoints.

    States and motions that coincide with roadmap nodes and edges use and update the
    roadmap's marks (shared with the rest of the recovery). Every motion is decided at
    every state (an invalid one usually after a few states, coarse-to-fine), so every
    invalid stretch is found, not just the first. The states and motions of ``active``
    (the path the reference was made from) that the roadmap's ledger knows valid under
    an earlier world, and the marks valid then, are checked only against what changed
    since (:mod:`mpv_planner.collision.records`); the verdicts are the full check's.

    Notes:
        O(states of the reference at the checker's resolution, twice) in 3 batches.
    """
    cs = checker.cspace
    Y, nodes = ref.states, ref.nodes
    m = len(Y)
    known_state, known_seg, known_mid, slots = _known_parts(checker, roadmap.ledger, Y, active)
    state_ok = np.ones(m, dtype=bool)
    on_map = nodes >= 0
    if on_map.any():
        # nodes the path's record covers are decided with it, the rest by their marks
        first = np.flatnonzero(on_map & known_state)
        first = first[roadmap.node_mark[nodes[first]] == UNKNOWN]
        first = first[np.all(Y[first] == cs.constrain(roadmap.nodes[nodes[first]]), axis=1)]
        if first.size and slots is not None:
            first = first[np.unique(nodes[first], return_index=True)[1]]
            ok = checker.are_valid_scoped(Y[first], _scope(np.ones(first.size, dtype=bool), slots))
            roadmap.node_mark[nodes[first]] = np.where(ok, VALID, INVALID)
        state_ok[on_map] = roadmap.mark_nodes(checker, cs, nodes[on_map])
    off = np.flatnonzero(~on_map)
    if off.size:
        scope = _scope(known_state[off], slots)
        state_ok[off] = checker.are_valid(Y[off]) if scope is None else checker.are_valid_scoped(Y[off], scope)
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
        # an edge's record speaks for the segment only when the segment is that motion, bit for bit
        ends = roadmap.edges[np.maximum(eids[rest], 0)] if roadmap.n_edges else np.zeros((rest.size, 2), dtype=int)
        a, b = roadmap.nodes[ends[:, 0]], roadmap.nodes[ends[:, 1]]
        same = np.all(Y[rest] == cs.constrain(a), axis=1) & np.all(Y[rest + 1] == cs.constrain(b), axis=1)
        marks = roadmap.ledger.edge_scope(checker, cs, roadmap.nodes, roadmap.edges, np.where(same, eids[rest], -1))
        scope = _scope(known_seg[rest], slots, marks)
        if scope is None:
            seg_ok[rest] = checker.motions_valid(Y[rest], Y[rest + 1], ends_known_valid=True)
        else:
            seg_ok[rest] = checker.motions_status_scoped(Y[rest], Y[rest + 1], scope, ends_known_valid=True)[0]
        hit = rest[eids[rest] >= 0]
        roadmap.edge_mark[eids[hit]] = np.where(seg_ok[hit], VALID, INVALID)
    fine = np.flatnonzero(seg_ok)
    if fine.size:
        scope = _scope(known_seg[fine], slots if known_mid else None)
        if scope is None:
            seg_ok[fine] = checker.midpoints_valid(Y[fine], Y[fine + 1])
        else:
            seg_ok[fine] = checker.midpoints_valid_scoped(Y[fine], Y[fine + 1], scope)
    return Violation(state_ok, seg_ok, _stretches(seg_ok))
