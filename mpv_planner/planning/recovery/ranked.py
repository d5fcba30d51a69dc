"""The ``ranked`` stage: the first ranked path that survives the change, joined to the ends.

A ranked path is projected into the changed C-space and validated lazily in batches
(its nodes first, then its edges, stopping at the first invalid one), used only after
the last node it shares with the travelled part of the reference, and joined to S_a and
S_b by valid straight motions to its nearest reachable vertices. The census counts the
ranked paths valid in the changed C-space (Theorem 1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.dedup import SAME_STATE
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome
from mpv_planner.planning.roadmap import INVALID, VALID

__all__ = ["RankedSet", "RankedStage", "census", "first_valid_ranked"]


@dataclass
class RankedSet:
    """The ranked coarsely diverse paths as recovery consumes them."""

    paths: list[np.ndarray]
    """Node-index paths in rank order."""
    edge_ids: list[np.ndarray]
    """Roadmap edge ids of each path, in rank order."""
    initial_nodes: int = 0
    """Nodes of the initial (top-ranked) path, for reconfigurations."""

    def __len__(self) -> int:
        return len(self.paths)


def _attach(ctx: RecoveryContext, x: np.ndarray, cand: np.ndarray) -> int | None:
    """Index into ``cand`` of the nearest candidate vertex reachable from ``x`` by a valid motion."""
    rm, cs = ctx.roadmap, ctx.cspace
    P = cs.constrain(rm.nodes[cand])
    d = cs.distance(P, x)
    order = np.argsort(d, kind="stable")[: ctx.connect]
    if d[order[0]] < SAME_STATE:
        return int(order[0])
    # x (S_a or S_b) was checked on entry and the path's nodes before attaching
    ok = ctx.checker.motions_valid(np.repeat(x[None], len(order), axis=0), P[order], ends_known_valid=True)
    hit = np.flatnonzero(ok)
    return int(order[hit[0]]) if hit.size else None


def _with_ends(ctx: RecoveryContext, core: np.ndarray) -> np.ndarray:
    """[S_a] + core + [S_b], leaving out an end that ``core`` already starts or ends at."""
    parts = [core]
    if ctx.cspace.distance(core[0], ctx.Sa) >= SAME_STATE:
        parts.insert(0, ctx.Sa[None])
    if ctx.cspace.distance(core[-1], ctx.Sb) >= SAME_STATE:
        parts.append(ctx.Sb[None])
    return np.vstack(parts)


def _assemble(
    ctx: RecoveryContext, node_path: np.ndarray, edge_ids: np.ndarray
) -> tuple[np.ndarray, np.ndarray] | None:
    """[S_a] + path[ia..ib] + [S_b] for the nearest reachable attachment vertices.

    Returns:
        The path and, per segment, the roadmap edge it runs along (-1 for an
        attachment to S_a or S_b); None when S_a or S_b reaches no path vertex.
    """
    ia = _attach(ctx, ctx.Sa, node_path)
    if ia is None:
        return None
    ib_rel = _attach(ctx, ctx.Sb, node_path[ia:])
    if ib_rel is None:
        return None
    ib = ia + ib_rel
    core = ctx.cspace.constrain(ctx.roadmap.nodes[node_path[ia : ib + 1]])
    head = [-1] * int(ctx.cspace.distance(core[0], ctx.Sa) >= SAME_STATE)  # as _with_ends adds them
    tail = [-1] * int(ctx.cspace.distance(core[-1], ctx.Sb) >= SAME_STATE)
    return _with_ends(ctx, core), np.concatenate([head, np.asarray(edge_ids)[ia:ib], tail]).astype(np.int64)


def _verified(ctx: RecoveryContext, path: np.ndarray, segment_edges: np.ndarray) -> bool:
    """Final check of a found path at twice the checker's resolution (the midpoints
    between the states already checked); roadmap edges that fail it are marked invalid
    so the search does not offer them again.

    ``segment_edges`` are the roadmap edges of the path's segments (-1: not an edge).
    """
    ok = ctx.checker.midpoints_valid(path[:-1], path[1:])
    bad = segment_edges[~ok]
    ctx.roadmap.edge_mark[bad[bad >= 0]] = INVALID
    return bool(ok.all())


def _after_travelled(p: np.ndarray, e: np.ndarray, travelled: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The part of a ranked path after the last node it shares with the travelled part."""
    hit = np.flatnonzero(np.isin(p, travelled))
    if hit.size == 0:
        return p, e
    cut = int(hit[-1]) + 1
    return p[cut:], e[cut:]


def first_valid_ranked(
    ctx: RecoveryContext, ranked: RankedSet, travelled: np.ndarray
) -> tuple[np.ndarray | None, int, str]:
    """The first ranked path valid in the changed C-space, joined to S_a and S_b.

    A ranked path is used only after the last node it shares with the travelled part
    of the reference, so it never leads the robot back over it.
    """
    rm = ctx.roadmap
    n = len(ranked)
    start, group = 0, 1
    while start < n:
        if ctx.expired():
            return None, -1, "query time limit reached while validating ranked paths"
        # the top path alone first (the common case after a small change is that it
        # survives), then all the others in one batch: a batch has a fixed cost that
        # dominates a few paths' nodes
        stop = min(n, start + group)
        parts = [_after_travelled(ranked.paths[r], ranked.edge_ids[r], travelled) for r in range(start, stop)]
        rm.mark_nodes(ctx.checker, ctx.cspace, np.concatenate([p for p, _ in parts]))
        for rank in range(start, stop):
            p, e = parts[rank - start]
            ctx.attempts += 1
            if p.size == 0:
                continue
            if np.any(rm.node_mark[p] != VALID) or np.any(rm.edge_mark[e] == INVALID):
                continue
            if not rm.mark_edges(ctx.checker, ctx.cspace, e, stop_at_first_invalid=True).all():
                continue
            found = _assemble(ctx, p, e)
            if found is not None and _verified(ctx, *found):
                return found[0], rank, f"ranked path {rank} is valid in the changed C-space"
        start, group = stop, n
    return None, -1, f"all {n} ranked paths are invalid in the changed C-space"


def census(ctx: RecoveryContext, ranked: RankedSet) -> tuple[int, int]:
    """(valid paths, valid distinct nodes) of the ranked set in the changed C-space, batched."""
    rm = ctx.roadmap
    allp = np.unique(np.concatenate(ranked.paths)) if len(ranked) else np.zeros(0, dtype=int)
    rm.mark_nodes(ctx.checker, ctx.cspace, allp)
    node_ok = rm.node_mark == VALID
    cand = [i for i, p in enumerate(ranked.paths) if node_ok[p].all()]
    if cand:
        alle = np.unique(np.concatenate([ranked.edge_ids[i] for i in cand]))
        if alle.size:
            rm.mark_edges(ctx.checker, ctx.cspace, alle)
    edge_ok = rm.edge_mark == VALID
    valid = sum(1 for i in cand if edge_ok[ranked.edge_ids[i]].all())
    return valid, int(node_ok[allp].sum())


class RankedStage:
    """The first ranked path valid in the changed C-space (:func:`first_valid_ranked`).

    Notes:
        O(sum over the examined paths of their states), usually only the first valid path.
    """

    name = "ranked"

    def __init__(self, ranked: RankedSet) -> None:
        self.ranked = ranked

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate] = ()) -> StageOutcome:
        """The surviving ranked path as a candidate (with its rank), and why."""
        path, rank, why = first_valid_ranked(ctx, self.ranked, ctx.ref.travelled_nodes)
        note = f"ranked: {why}"
        if path is None:
            return StageOutcome((), note)
        return StageOutcome((Candidate(self.name, path, ctx.cspace.path_length(path), math.nan, rank),), note)
