"""The fallback of a recovery: a complete planner from OMPL, optionally seeded from the roadmap.

When no candidate survives (the ranked set died and the roadmap repair found no route,
typically because the start's and the goal's parts of the masked roadmap are
disconnected), a tree planner solves the query in the reduced C-space, its range
scaled to the checker's resolution (:func:`fallback_range`), called again while budget
is left when its path fails the check at the midpoints.

Seeded (setting ``fallback.seeded``), its trees grow from more than the two ends: from
the start and every valid roadmap node the start reaches through motions known valid,
and towards a goal region made of the goal and every valid roadmap node that reaches
the goal the same way (:func:`~mpv_planner.ompl.bridge.plan_between`). The
planner then only has to bridge the gap between the two parts of the roadmap; the
roadmap routes from the start to the node the planner leaves from, and from the node
it arrives at to the goal, are spliced around its path. It is off by default: on the
bundled problems where the fallback runs it is not faster than trees from the two ends
alone at the scaled range, and the spliced roadmap routes make the path longer.

"Known valid" means: roadmap nodes and edges whose marks are ``VALID`` in the changed
C-space (checked earlier in the query, every state at the checker's resolution), and
the straight motions that join the start or the goal to its nearest valid nodes,
checked here in one batch at the resolution. The planner's path passed
:meth:`CollisionChecker.path_valid`; the spliced path is returned only after the
midpoints of all its motions passed too (:meth:`CollisionChecker.midpoints_valid`).
Locked joints are held in every state.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from mpv_planner.model.settings import FallbackSettings
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.deadline import Deadline
from mpv_planner.planning.recovery.dedup import merge_repeats
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome
from mpv_planner.planning.roadmap import INVALID, VALID

__all__ = ["RANGE_STEPS", "FallbackStage", "Seeds", "fallback", "fallback_range", "roadmap_seeds", "seeded_fallback"]

RANGE_STEPS = 10
"""Fallback range when not set: this many checker resolutions (one motion check of the
tree is then about this many states, whatever the dimension)."""
_ATTACH = 8
"""Nearest usable roadmap nodes the start or the goal is joined to (one batch)."""
_MAX_SEEDS = 256
"""Most roadmap nodes offered to the planner on each side (nearest the other end first)."""
_ATTEMPTS = 4
"""Most planner calls of one fallback (a path failing the midpoints is planned again)."""


def fallback_range(ctx: RecoveryContext, setting: float | None) -> float:
    """Tree extension length of the fallback [rad]: the setting, or when it is None
    ``RANGE_STEPS`` checker resolutions (never more than OMPL's default of a fifth of the
    reduced space's diagonal)."""
    if setting is not None:
        return float(setting)
    lo, hi = ctx.cspace.reduced_bounds()
    extent = float(np.linalg.norm(hi - lo)) if len(lo) else 1.0
    res = ctx.checker.resolution
    return float(min(RANGE_STEPS * res, 0.2 * extent)) or res


@dataclass(frozen=True)
class Seeds:
    """Roadmap nodes reachable from one end of the query by motions known valid."""

    nodes: np.ndarray
    """(s,) roadmap node ids, nearest the other end first."""
    parent: np.ndarray
    """(N,) predecessor of each roadmap node on its route towards the end (-9999 at the
    node the end is joined to, or for nodes not reached)."""

    def route(self, node: int) -> list[int]:
        """Roadmap nodes from ``node`` to the node the end is joined to, inclusive."""
        out = [int(node)]
        while self.parent[out[-1]] >= 0:
            out.append(int(self.parent[out[-1]]))
        return out


def roadmap_seeds(ctx: RecoveryContext, x: np.ndarray, other: np.ndarray, allowed: np.ndarray | None = None) -> Seeds:
    """The valid roadmap nodes that ``x`` reaches through motions known valid.

    ``x`` is joined to its ``_ATTACH`` nearest usable nodes (their unknown marks are
    decided in one batch) by straight motions checked in one batch at the checker's
    resolution (their midpoints are checked with the path that uses them); from the
    joined nodes a multi-source Dijkstra runs over the roadmap edges marked ``VALID``
    between ``VALID`` nodes.

    Args:
        ctx: the recovery context.
        x: (n,) the end (projected, valid).
        other: (n,) the other end: seeds are ordered by their distance from it.
        allowed: optional (N,) bool: nodes that may be used (the travelled part not).

    Returns:
        :class:`Seeds`, at most ``_MAX_SEEDS`` nodes.

    Notes:
        One node batch and one motion batch of ``_ATTACH`` motions, then O(E log N) for
        the Dijkstra.
    """
    rm, cs = ctx.roadmap, ctx.cspace
    N = rm.n_nodes
    usable = rm.node_mark != INVALID
    if allowed is not None:
        usable = usable & allowed
    cand = np.flatnonzero(usable)
    none = Seeds(np.zeros(0, dtype=np.int64), np.full(N, -9999, dtype=np.int64))
    if cand.size == 0:
        return none
    near = cand[np.argsort(cs.distance(ctx.P[cand], x), kind="stable")[:_ATTACH]]
    near = near[rm.mark_nodes(ctx.checker, cs, near)]
    if near.size == 0:
        return none
    # at the checker's resolution only: the midpoints of the one joining motion a
    # spliced path uses are checked with the rest of that path
    ok, _ = ctx.checker.motions_status(np.repeat(x[None], near.size, axis=0), ctx.P[near], ends_known_valid=True)
    joined = near[ok]
    if joined.size == 0:
        return none
    good = (rm.node_mark == VALID) & usable
    e = rm.edges
    keep = (rm.edge_mark == VALID) & good[e[:, 0]] & good[e[:, 1]] if len(e) else np.zeros(0, dtype=bool)
    # a virtual source joined to every joined node by its motion's length
    src = N
    rows = np.concatenate([e[keep, 0], e[keep, 1], np.full(joined.size, src)])
    cols = np.concatenate([e[keep, 1], e[keep, 0], joined])
    w = np.concatenate([ctx.lengths[keep], ctx.lengths[keep], cs.distance(ctx.P[joined], x)])
    G = coo_matrix((np.maximum(w, 1e-12), (rows, cols)), shape=(N + 1, N + 1)).tocsr()
    dist, pred = dijkstra(G, directed=True, indices=src, return_predecessors=True)
    reached = np.flatnonzero(np.isfinite(dist[:N]))
    order = np.argsort(cs.distance(ctx.P[reached], other), kind="stable")[:_MAX_SEEDS]
    parent = np.asarray(pred[:N], dtype=np.int64).copy()
    parent[parent == src] = -9999  # the joined nodes end their routes
    return Seeds(reached[order], parent)


def seeded_fallback(
    ctx: RecoveryContext,
    planner: str,
    time_limit: float,
    step: float,
    seed: int,
    allowed: np.ndarray | None = None,
) -> tuple[np.ndarray | None, str]:
    """The fallback planner from the start's part of the roadmap to the goal's.

    Args:
        ctx: the recovery context (its marks tell which roadmap motions are known valid).
        planner: OMPL planner name.
        time_limit: planner budget [s] (the seeds' few batches come on top).
        step: tree extension length [rad].
        seed: OMPL seed.
        allowed: optional (N,) bool: roadmap nodes the path may use.

    Returns:
        ``(path, reason)``: the spliced (k, n) path, valid at the checker's resolution
        and at the midpoints, or None; and what happened.
    """
    from mpv_planner.ompl.bridge import plan_between

    cs = ctx.cspace
    sa = roadmap_seeds(ctx, ctx.Sa, ctx.Sb, allowed)
    sb = roadmap_seeds(ctx, ctx.Sb, ctx.Sa, allowed)
    starts = np.vstack([ctx.Sa[None], ctx.P[sa.nodes]])
    goals = np.vstack([ctx.Sb[None], ctx.P[sb.nodes]])
    res = plan_between(ctx.checker, starts, goals, planner=planner, time_limit=time_limit, seed=seed, range=step)
    what = f"{planner} (range {step:.3f} rad, seeded from {sa.nodes.size} + {sb.nodes.size} roadmap nodes)"
    if not res.result.success:
        return None, f"{what}: {res.result.status}"
    head = [ctx.Sa[None]]
    if res.start_index > 0:
        head.append(ctx.P[sa.route(int(sa.nodes[res.start_index - 1]))[::-1]])
    tail = []
    if res.goal_index > 0:
        tail.append(ctx.P[sb.route(int(sb.nodes[res.goal_index - 1]))])
    tail.append(ctx.Sb[None])
    path = merge_repeats(cs, cs.constrain(np.vstack([*head, res.result.path, *tail])))
    # every motion of it is valid at the resolution already (the joining motions and the
    # roadmap edges by their marks, the planner's path by plan_between); the midpoints
    # of all of them are checked here
    if not ctx.checker.midpoints_valid(path[:-1], path[1:]).all():
        return None, f"{what}: the spliced path failed the check at the midpoints"
    return path, f"{what} found a path and joined it to the roadmap"


def fallback(
    ctx: RecoveryContext,
    settings: FallbackSettings,
    time_limit: float,
    allowed: np.ndarray | None = None,
) -> tuple[np.ndarray | None, str]:
    """The fallback of a recovery: :func:`seeded_fallback`, or the planner from the start
    to the goal alone (``seeded=False``), called again (reseeded, ``seed + attempt``) with
    the budget left when its path fails the midpoints, at most ``_ATTEMPTS`` times.

    Args:
        ctx: the recovery context.
        planner: OMPL planner name.
        time_limit: budget of all the planner calls [s].
        range_setting: tree extension length [rad]; 0 for :func:`fallback_range`'s default.
        seed: OMPL seed.
        allowed: optional (N,) bool: roadmap nodes a seeded path may use.
        seeded: seed the trees from the roadmap.

    Returns:
        ``(path, reason)``: a (k, n) path valid at the checker's resolution and at the
        midpoints, or None; and what happened.
    """
    planner, seed, seeded = settings.planner, ctx.seed, settings.seeded
    step = fallback_range(ctx, settings.range)
    deadline = Deadline.after(time_limit)
    notes: list[str] = []
    path: np.ndarray | None = None
    # a planner path can pass every state at the resolution and still fail at a
    # midpoint (a thin obstacle in a narrow passage): plan again, reseeded, while
    # budget is left
    for attempt in range(_ATTEMPTS):
        left = deadline.remaining()
        if left <= 0:
            break
        path, why = _once(ctx, planner, left, step, seed + attempt, allowed, seeded)
        notes.append(why)
        if path is not None:
            break
    if not notes:
        return None, "no time left for the fallback planner"
    return path, "; ".join(notes) if len(notes) < 3 else f"{notes[0]}; ...; {notes[-1]} ({len(notes)} attempts)"


def _once(
    ctx: RecoveryContext,
    planner: str,
    time_limit: float,
    step: float,
    seed: int,
    allowed: np.ndarray | None,
    seeded: bool,
) -> tuple[np.ndarray | None, str]:
    """One planner call of :func:`fallback`."""
    if seeded:
        return seeded_fallback(ctx, planner, time_limit, step, seed, allowed)
    from mpv_planner.ompl.bridge import plan

    res = plan(ctx.checker, ctx.Sa, ctx.Sb, planner=planner, time_limit=time_limit, seed=seed, range=step)
    what = f"{planner} (range {step:.3f} rad)"
    if not res.success:
        return None, f"{what}: {res.status}"
    if not ctx.checker.midpoints_valid(res.path[:-1], res.path[1:]).all():
        return None, f"the {what} path failed the check at the midpoints"
    return res.path, f"{what} found a path in the reduced C-space"


class FallbackStage:
    """A complete planner from OMPL in the reduced C-space (:func:`fallback`), within the
    fallback's budget and the query's deadline.

    Notes:
        The planner's own complexity; at most ``_ATTEMPTS`` calls.
    """

    name = "fallback"

    def __init__(self, settings: FallbackSettings) -> None:
        self.settings = settings

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate] = ()) -> StageOutcome:
        """The planner's path as a candidate, or why there is none."""
        budget = ctx.deadline.budget(self.settings.time_limit)
        if not budget > 0:
            return StageOutcome((), "no time left for the fallback planner")
        path, why = fallback(ctx, self.settings, budget, ctx.allowed)
        if path is None:
            return StageOutcome((), why)
        return StageOutcome((Candidate(self.name, path, ctx.cspace.path_length(path), math.nan),), why)
