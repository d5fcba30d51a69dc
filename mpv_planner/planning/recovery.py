"""Algorithm 2 with minimal violation: repair the path the robot follows only where it breaks.

Order of work:

1. **reference**: the active path (the top-ranked path, or the last path a recovery
   returned) is projected into the changed C-space with the locked joints held (Eq. 1)
   and, when the query starts from the robot's current state, cut at the point of it
   nearest that state (:mod:`mpv_planner.planning.reference`);
2. **violation**: every state and motion of the reference is checked once, in batches,
   at the checker's resolution and at the midpoints between those states; when none is
   invalid the reference is the recovery (method ``kept``);
3. **candidates**: the reference with each invalid stretch replaced by a detour close to
   it (``local``, :mod:`mpv_planner.planning.local_repair`; a second ``local`` when
   pulling the detours towards a winding reference made them longer than the
   reference's cost bound allows: the same detours pulled only as far as keeps it); the
   first ranked path that survives the change (``ranked``; projected, validated lazily in batches, nodes
   first, joined to S_a and S_b by valid straight motions); and the shortest path
   through the roadmap with the invalid marks masked (``repaired``; searched only when
   the local repair failed, replaced more than half of the reference or costs more than
   the bound allows, and then only while it can be within the cost bound). Marks are
   shared by all three;
4. **choice**: among the candidates whose cost is at most ``cost_bound`` times the
   cheapest (or the reference's own cost, when that is more), the one with the smallest
   deviation (symmetric Hausdorff distance) from the reference
   (:mod:`mpv_planner.planning.selection`);
5. **fallback**: when there is no candidate, a complete planner from OMPL in the reduced
   C-space, its range scaled to the checker's resolution, within the query time limit,
   optionally with its trees grown from the parts of the roadmap the start and the goal
   reach (:mod:`mpv_planner.planning.fallback`);
6. **shortcut** (optional, ``shortcut_time > 0``): the chosen path (not a ``kept`` one)
   is shortened by valid straight motions that do not take it farther from the
   reference (:mod:`mpv_planner.planning.shortcut`); ``deviation`` and ``frechet`` are
   those of the returned path.

What is checked before a path is returned: every state of the path, and every motion
between consecutive states at states at most ``resolution`` apart and at the midpoints
between them (``kept``, ``local``, ``ranked``, ``repaired``: each motion when it was
first validated, then every state again at the end); a ``fallback`` path (the
planner's, spliced with roadmap routes when seeded) with
:meth:`CollisionChecker.path_valid` (every motion at ``resolution``) plus the midpoints.
Locked joints are held at their values in every state. A path that fails the final
check is never returned (method ``failed``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import PlanningError
from mpv_planner.kernels.search import discrete_frechet
from mpv_planner.planning.fallback import fallback
from mpv_planner.planning.local_repair import local_repair, node_offsets
from mpv_planner.planning.metrics import densify
from mpv_planner.planning.reference import Reference, check_reference, directed_hausdorff, make_reference
from mpv_planner.planning.repair import Query, lazy_route
from mpv_planner.planning.result import METHODS, RecoveryResult
from mpv_planner.planning.roadmap import INVALID, VALID, Roadmap
from mpv_planner.planning.selection import Candidate, choose
from mpv_planner.planning.shortcut import shortcut

__all__ = ["METHODS", "RankedSet", "RecoveryResult", "recover", "theorem1_log_bound"]

_FRECHET_STEPS = 4
"""The Fréchet distance is taken between the paths resampled at this many checker resolutions."""


def theorem1_log_bound(m: int, r: int) -> float:
    """Natural log of Theorem 1's bound r (m - r)! r! / m!; -inf when undefined (r <= 0 or m <= r)."""
    if r <= 0 or m <= r:
        return -math.inf
    return math.log(r) + math.lgamma(m - r + 1) + math.lgamma(r + 1) - math.lgamma(m + 1)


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


def _attach(q: Query, x: np.ndarray, cand: np.ndarray) -> int | None:
    """Index into ``cand`` of the nearest candidate vertex reachable from ``x`` by a valid motion."""
    rm, cs = q.roadmap, q.cspace
    P = cs.constrain(rm.nodes[cand])
    d = cs.distance(P, x)
    order = np.argsort(d, kind="stable")[: q.connect]
    if d[order[0]] < 1e-12:
        return int(order[0])
    # x (S_a or S_b) was checked on entry and the path's nodes before attaching
    ok = q.checker.motions_valid(np.repeat(x[None], len(order), axis=0), P[order], ends_known_valid=True)
    hit = np.flatnonzero(ok)
    return int(order[hit[0]]) if hit.size else None


def _with_ends(q: Query, core: np.ndarray) -> np.ndarray:
    """[S_a] + core + [S_b], leaving out an end that ``core`` already starts or ends at."""
    parts = [core]
    if q.cspace.distance(core[0], q.Sa) >= 1e-12:
        parts.insert(0, q.Sa[None])
    if q.cspace.distance(core[-1], q.Sb) >= 1e-12:
        parts.append(q.Sb[None])
    return np.vstack(parts)


def _assemble(q: Query, node_path: np.ndarray, edge_ids: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """[S_a] + path[ia..ib] + [S_b] for the nearest reachable attachment vertices.

    Returns:
        The path and, per segment, the roadmap edge it runs along (-1 for an
        attachment to S_a or S_b); None when S_a or S_b reaches no path vertex.
    """
    ia = _attach(q, q.Sa, node_path)
    if ia is None:
        return None
    ib_rel = _attach(q, q.Sb, node_path[ia:])
    if ib_rel is None:
        return None
    ib = ia + ib_rel
    core = q.cspace.constrain(q.roadmap.nodes[node_path[ia : ib + 1]])
    head = [-1] * int(q.cspace.distance(core[0], q.Sa) >= 1e-12)  # as _with_ends adds them
    tail = [-1] * int(q.cspace.distance(core[-1], q.Sb) >= 1e-12)
    return _with_ends(q, core), np.concatenate([head, np.asarray(edge_ids)[ia:ib], tail]).astype(np.int64)


def _verified(q: Query, path: np.ndarray, segment_edges: np.ndarray) -> bool:
    """Final check of a found path at twice the checker's resolution (the midpoints
    between the states already checked); roadmap edges that fail it are marked invalid
    so the search does not offer them again.

    ``segment_edges`` are the roadmap edges of the path's segments (-1: not an edge).
    """
    ok = q.checker.midpoints_valid(path[:-1], path[1:])
    bad = segment_edges[~ok]
    q.roadmap.edge_mark[bad[bad >= 0]] = INVALID
    return bool(ok.all())


def _after_travelled(p: np.ndarray, e: np.ndarray, travelled: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The part of a ranked path after the last node it shares with the travelled part."""
    hit = np.flatnonzero(np.isin(p, travelled))
    if hit.size == 0:
        return p, e
    cut = int(hit[-1]) + 1
    return p[cut:], e[cut:]


def _try_ranked(q: Query, ranked: RankedSet, travelled: np.ndarray) -> tuple[np.ndarray | None, int, str]:
    """The first ranked path valid in the changed C-space, joined to S_a and S_b.

    A ranked path is used only after the last node it shares with the travelled part
    of the reference, so it never leads the robot back over it.
    """
    rm = q.roadmap
    n = len(ranked)
    start, group = 0, 1
    while start < n:
        if q.expired():
            return None, -1, "query time limit reached while validating ranked paths"
        # the top path alone first (the common case after a small change is that it
        # survives), then all the others in one batch: a batch has a fixed cost that
        # dominates a few paths' nodes
        stop = min(n, start + group)
        parts = [_after_travelled(ranked.paths[r], ranked.edge_ids[r], travelled) for r in range(start, stop)]
        rm.mark_nodes(q.checker, q.cspace, np.concatenate([p for p, _ in parts]))
        for rank in range(start, stop):
            p, e = parts[rank - start]
            q.attempts += 1
            if p.size == 0:
                continue
            if np.any(rm.node_mark[p] != VALID) or np.any(rm.edge_mark[e] == INVALID):
                continue
            if not rm.mark_edges(q.checker, q.cspace, e, stop_at_first_invalid=True).all():
                continue
            found = _assemble(q, p, e)
            if found is not None and _verified(q, *found):
                return found[0], rank, f"ranked path {rank} is valid in the changed C-space"
        start, group = stop, n
    return None, -1, f"all {n} ranked paths are invalid in the changed C-space"


def _census(q: Query, ranked: RankedSet) -> tuple[int, int]:
    """(valid paths, valid distinct nodes) of the ranked set in the changed C-space, batched."""
    rm = q.roadmap
    allp = np.unique(np.concatenate(ranked.paths)) if len(ranked) else np.zeros(0, dtype=int)
    rm.mark_nodes(q.checker, q.cspace, allp)
    node_ok = rm.node_mark == VALID
    cand = [i for i, p in enumerate(ranked.paths) if node_ok[p].all()]
    if cand:
        alle = np.unique(np.concatenate([ranked.edge_ids[i] for i in cand]))
        if alle.size:
            rm.mark_edges(q.checker, q.cspace, alle)
    edge_ok = rm.edge_mark == VALID
    valid = sum(1 for i in cand if edge_ok[ranked.edge_ids[i]].all())
    return valid, int(node_ok[allp].sum())


def _deviation(checker: CollisionChecker, path: np.ndarray, ref: Reference) -> float:
    """Symmetric Hausdorff distance of ``path`` to the rest of the reference [rad].

    Each polyline is densified at the checker's resolution and measured against the
    other one's segments, so the value is within resolution / 2 of the continuous
    Hausdorff distance of the polylines, at O((m' k + k' m) n) instead of O(m' k' n) for
    densified sizes m', k' and vertex counts m, k.
    """
    cs = checker.cspace
    res = checker.resolution
    rest = ref.rest
    a = directed_hausdorff(cs, densify(path, res, cs.distance, cs.interpolate), rest)
    return max(a, directed_hausdorff(cs, densify(rest, res, cs.distance, cs.interpolate), path))


def _kept_fraction(cs: Any, path: np.ndarray, ref: Reference) -> float:
    """Share of the reference's remaining vertices that ``path`` passes through."""
    if len(ref.rest) == 0 or len(path) == 0:
        return math.nan
    d = np.stack([cs.distance(path, y) for y in ref.rest])
    return float((d.min(axis=1) < 1e-9).mean())


def _global_needed(
    cands: list[Candidate], bound: float, floor: float, local: np.ndarray | None, ref: Reference, cs: Any
) -> bool:
    """Whether the global repair can change the choice enough to be searched.

    It is skipped when the local repair succeeded, keeps at least half of the
    reference's states and costs at most ``bound`` times the reference: then no path can
    put it out of the bound, and the shortest path through the roadmap, which ignores
    the reference, is not expected to be closer to it.
    """
    if local is None:
        return True
    cost = cs.path_length(local)
    return cost > bound * floor or _kept_fraction(cs, local, ref) < 0.5


def _cheaper(cs: Any, a: np.ndarray | None, b: np.ndarray | None) -> np.ndarray | None:
    """The shorter of two paths (either may be None)."""
    if a is None or b is None:
        return a if b is None else b
    return a if cs.path_length(a) <= cs.path_length(b) else b


def recover(
    roadmap: Roadmap,
    ranked: RankedSet,
    checker: CollisionChecker,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    reference: np.ndarray | None = None,
    time_limit: float | None = None,
    connect_neighbours: int = 10,
    fallback_planner: str | None = "RRTConnect",
    fallback_time_limit: float = 5.0,
    fallback_range: float = 0.0,
    fallback_seeded: bool = False,
    detour_penalty: float = 2.0,
    cost_bound: float = 1.5,
    seed: int = 1,
    census: bool = True,
    shortcut_time: float = 0.0,
) -> RecoveryResult:
    """Algorithm 2 with minimal violation: a valid path from ``start`` to ``goal`` in the
    checker's (changed) C-space, as close to the reference as the cost bound allows.

    Args:
        roadmap: the roadmap; its marks must belong to the checker's C-space (reset them
            to ``UNKNOWN`` after every change).
        ranked: the ranked paths (Algorithm 1).
        checker: collision checker of the changed C-space.
        start, goal: full configurations; projected (locked joints set to their values).
        reference: (L, n) the path the robot follows (full configurations); None for the
            top-ranked path. Cut at its point nearest ``start``.
        time_limit: wall-clock limit of the whole query [s]; None for none.
        connect_neighbours: path vertices tried when connecting S_a and S_b.
        fallback_planner: OMPL planner name, or None for no fallback.
        fallback_time_limit: budget of the fallback planner [s] (capped by the time limit).
        fallback_range: tree extension length of the fallback [rad]; 0 for
            :data:`~mpv_planner.planning.fallback.RANGE_STEPS` checker resolutions.
        fallback_seeded: grow the fallback's trees from the roadmap nodes the start and
            the goal reach by motions known valid (:mod:`mpv_planner.planning.fallback`);
            False for trees from the start and the goal alone.
        detour_penalty: weight of the distance from the reference in the detour search [1/rad].
        cost_bound: the choice keeps candidates costing at most this times the cheapest (>= 1).
        seed: seed of the fallback planner.
        census: after the path is found, count the valid ranked paths for ``valid_paths``,
            ``feasible`` and Theorem 1 (timed separately, in ``census_time_s``).
        shortcut_time: budget of the shortcut pass over the chosen path [s] (capped by
            the time limit); 0 for none.

    Returns:
        A :class:`RecoveryResult`; ``method == "failed"`` with a reason when no valid path
        was found.

    Raises:
        PlanningError: the projected start or goal is invalid in the changed C-space.

    Notes:
        Reference check: O(states of the reference) in three batches. Local repair: one
        lazy search per invalid stretch (more when its re-join points widen), A* over
        the roadmap, O(E log N) per round. Ranked stage: O(sum over examined paths of
        their states), usually only the first valid path. Global repair: the same lazy
        search from S_a to S_b, stopped once its lower bound leaves the cost bound.
        Paper: Definition 1, Algorithm 2 and Theorem 1.
    """
    t0 = time.perf_counter()
    cs = checker.cspace
    checks0 = checker.stats.states
    Sa = cs.constrain(cs.check_full(start, "start"))
    Sb = cs.constrain(cs.check_full(goal, "goal"))
    ends_ok = checker.are_valid(np.stack([Sa, Sb]))
    for what, x, ok in (("start", Sa, ends_ok[0]), ("goal", Sb, ends_ok[1])):
        if not ok:
            raise PlanningError(f"{what} is invalid in the changed C-space: {checker.explain(x)}")
    deadline = t0 + time_limit if time_limit else math.inf
    q = Query(roadmap, checker, cs, Sa, Sb, max(1, int(connect_neighbours)), deadline)
    active = roadmap.nodes[ranked.paths[0]] if reference is None else np.asarray(reference, dtype=float)
    ref = make_reference(cs, active, Sa, Sb, q.P)
    violation = check_reference(checker, roadmap, ref)
    path: np.ndarray | None = None
    method, rank, reason = "failed", -1, ""
    summaries: tuple[dict[str, Any], ...] = ()
    margin = math.nan
    deviation = math.nan
    if not violation.stretches:
        path, method = ref.states, "kept"
        reason = "the reference is valid in the changed C-space"
    else:
        reason = f"{len(violation.stretches)} invalid stretch(es) of the reference ({violation.violated_states} states)"
        allowed = np.ones(roadmap.n_nodes, dtype=bool)
        allowed[ref.travelled_nodes] = False
        cands: list[Candidate] = []
        notes: list[str] = []
        local, why, _, within = local_repair(
            q,
            ref,
            violation,
            penalty=detour_penalty,
            offsets=lambda: node_offsets(q, ref),
            allowed=allowed,
            max_cost=cost_bound * cs.path_length(ref.states),
        )
        notes.append(f"local: {why}")
        if local is not None:
            cands.append(Candidate("local", local, cs.path_length(local), math.nan))
            if within is not None and within is not local and not np.array_equal(within, local):
                # the detours pulled only as far as keeps the reference's cost bound: in
                # the choice when the fully pulled ones are too long
                cands.append(Candidate("local", within, cs.path_length(within), math.nan))
        if not q.expired():
            rp, rrank, why = _try_ranked(q, ranked, ref.travelled_nodes)
            notes.append(f"ranked: {why}")
            if rp is not None:
                cands.append(Candidate("ranked", rp, cs.path_length(rp), math.nan, rrank))
        floor = cs.path_length(ref.states)
        if not q.expired() and _global_needed(cands, cost_bound, floor, _cheaper(cs, local, within), ref, cs):
            # the shortest path matters only when it can be within the bound of the others
            cap = cost_bound * max(min(c.cost for c in cands), floor) if cands else math.inf
            gp, why = lazy_route(q, Sa, Sb, allowed=allowed, cost_cap=cap)
            notes.append(f"repaired: {why}")
            if gp is not None:
                cands.append(Candidate("repaired", gp, cs.path_length(gp), math.nan))
        elif not q.expired():
            notes.append("repaired: not searched (the local repair keeps most of the reference within the bound)")
        if cands:
            # deviations only of the candidates within the bound: the others cannot win
            limit = cost_bound * max(min(c.cost for c in cands), floor) * (1 + 1e-12)
            cands = [
                replace(c, deviation=_deviation(checker, c.path, ref) if c.cost <= limit else math.inf) for c in cands
            ]
            best, margin = choose(cands, cost_bound, floor)
            win = cands[best]
            path, method, rank, deviation = win.path, win.name, win.rank, win.deviation
            cheapest = max(min(c.cost for c in cands), floor)
            summaries = tuple(c.summary(cheapest, cost_bound) for c in cands)
            listing = ", ".join(f"{c.name} (cost {c.cost:.3f}, deviation {c.deviation:.3f})" for c in cands)
            reason = f"{reason}; {'; '.join(notes)}; chose {win.name} of {listing}"
        else:
            reason = f"{reason}; {'; '.join(notes)}"
    if path is None and fallback_planner:
        remaining = deadline - time.perf_counter()
        budget = min(fallback_time_limit, remaining) if math.isfinite(remaining) else fallback_time_limit
        if budget > 0:
            allowed = np.ones(roadmap.n_nodes, dtype=bool)
            allowed[ref.travelled_nodes] = False
            path, why = fallback(q, fallback_planner, budget, fallback_range, seed, allowed, seeded=fallback_seeded)
            method = "fallback" if path is not None else method
            reason = f"{reason}; {why}"
        else:
            reason = f"{reason}; no time left for the fallback planner"
    shortcut_s, shortcuts = 0.0, 0
    if path is not None and method != "kept" and shortcut_time > 0 and len(path) >= 3 and len(ref.rest):
        remaining = deadline - time.perf_counter()
        budget = min(shortcut_time, remaining) if math.isfinite(remaining) else shortcut_time
        if budget > 0:
            sc = shortcut(path, checker, reference=ref.rest, time_limit=budget, rng=np.random.default_rng(seed))
            shortcut_s, shortcuts = sc.time_s, sc.shortcuts
            if sc.shortcuts:
                path, deviation = sc.path, math.nan  # measured again on the returned path
                reason = f"{reason}; {sc.shortcuts} shortcut(s) taken"
    verified = path is not None and (
        checker.are_valid(path).all() if method != "fallback" else checker.path_valid(path)
    )
    if path is not None and not verified:
        reason = f"{reason}; the {method} path failed the final validity check"
        path, method = None, "failed"
    if path is not None and math.isnan(deviation):
        deviation = _deviation(checker, path, ref)
    elapsed = time.perf_counter() - t0
    checks = checker.stats.states - checks0

    valid, census_t, m_valid = -1, 0.0, 0
    if census and len(ranked):
        tc = time.perf_counter()
        valid, m_valid = _census(q, ranked)
        census_t = time.perf_counter() - tc
    n = len(ranked)
    feasible = valid >= 0 and (n - (n - valid)) > (n - valid)
    if path is None:
        path = np.zeros((0, cs.dim))
        method = "failed"
    r = max(len(path) - 2, 1) if len(path) else 1
    logb = theorem1_log_bound(m_valid, r) if m_valid else -math.inf
    bound = math.exp(logb) if math.isfinite(logb) else 0.0
    frechet = math.nan
    if len(path):
        # a coarser resampling than the deviation's: the Fréchet table is quadratic
        res_ = _FRECHET_STEPS * checker.resolution
        frechet = float(
            discrete_frechet(
                np.ascontiguousarray(densify(path, res_, cs.distance, cs.interpolate)),
                np.ascontiguousarray(densify(ref.rest, res_, cs.distance, cs.interpolate)),
                cs.continuous,
            )
        )
    return RecoveryResult(
        method=method,
        reason=reason,
        path=path,
        reduced_path=cs.project(path),
        joint_names=cs.free_joints,
        cost=cs.path_length(path) if len(path) else math.inf,
        nodes=len(path),
        reconfigurations=len(path) - len(ref.states) if len(path) else 0,
        ranked_paths=n,
        valid_paths=valid,
        path_rank=rank if method == "ranked" else -1,
        time_s=elapsed,
        checks=checks,
        mpv_bound=bound,
        mpv_log10_bound=logb / math.log(10) if math.isfinite(logb) else -math.inf,
        feasible=bool(feasible),
        census_time_s=census_t,
        attempts=q.attempts,
        deviation=deviation if len(path) else math.nan,
        frechet=frechet,
        kept_fraction=_kept_fraction(cs, path, ref),
        violated_stretches=len(violation.stretches),
        violated_states=violation.violated_states,
        candidates=summaries,
        margin=margin,
        reference=ref.rest,
        shortcuts=shortcuts if len(path) else 0,
        shortcut_time_s=shortcut_s,
    )
