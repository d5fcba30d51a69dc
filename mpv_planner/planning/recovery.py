"""Algorithm 2: recovery in a changed C-space from the ranked paths.

Order of work, cheapest first:

1. **ranked**: project every ranked path into the changed C-space (locked joints held
   at their values, Eq. 1), walk them in rank order and validate each lazily and in
   batch (nodes first, then edges; marks are shared across paths so nothing is
   checked twice), stop at the first valid one, and connect the projected start S_a
   and goal S_b to its nearest reachable vertices with valid straight motions;
2. **repaired**: when every ranked path is invalid, a lazy shortest path through the
   whole roadmap with the invalid marks masked, edges weighted by their length in the
   changed C-space (each candidate validated in batches, newly found invalid nodes and
   edges masked, search repeated; start and goal attachments offered nearest first);
3. **fallback**: a complete planner from OMPL in the reduced C-space, within the query
   time limit.

Motions are checked coarse-to-fine in batches; a ranked or repaired path gets a final
check at twice the checker's resolution (the midpoints between the states already
checked), so it stays valid when re-checked at half the resolution. Every returned
path is re-checked in the changed C-space; a path that fails that check is never
returned (method ``failed``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.kernels import cheapest_motions
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.errors import PlanningError
from mpv_planner.model.jsonable import jsonable
from mpv_planner.planning.graph import arcs, arcs_indptr, masked_shortest_paths
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, Roadmap

if TYPE_CHECKING:
    from mpv_planner.planning.planner import MPVPlanner

METHODS = ("ranked", "repaired", "fallback", "failed")
"""Possible values of :attr:`RecoveryResult.method`."""


@dataclass(frozen=True)
class RecoveryResult:
    """Outcome of one recovery query (the fields of the DESIGN §6 JSON)."""

    method: str
    """``ranked``, ``repaired``, ``fallback`` or ``failed``."""
    reason: str
    """Why this method was used (or why recovery failed)."""
    path: np.ndarray
    """(m, n) full configurations, locked joints at their values; empty when failed."""
    reduced_path: np.ndarray
    """(m, n_free) the same path over the movable joints."""
    joint_names: tuple[str, ...]
    """Movable (free) joints, the columns of ``reduced_path``."""
    cost: float
    """C-space length of the path [rad]."""
    nodes: int
    """Configurations in the path."""
    reconfigurations: int
    """|nodes(p')| - |nodes(p)|: path nodes beyond those of the initial path."""
    ranked_paths: int
    """Size of the ranked set, n."""
    valid_paths: int
    """Ranked paths valid in the changed C-space (n - t); -1 when not counted."""
    path_rank: int
    """Rank (0-based) of the ranked path used; -1 for other methods."""
    time_s: float
    """Wall time of the query up to the returned path [s]."""
    checks: int
    """States checked by the collision checker during the query."""
    mpv_bound: float
    """Theorem 1: r (m - r)! r! / m! (computed in log space)."""
    mpv_log10_bound: float
    """log10 of ``mpv_bound`` (the bound itself underflows for large m)."""
    feasible: bool
    """Roadmap feasibility (n - t) > t; False when not counted."""
    census_time_s: float = 0.0
    """Time spent counting valid ranked paths after the path was found [s]."""
    attempts: int = 0
    """Ranked paths examined (ranked), searches made (repaired)."""

    @property
    def success(self) -> bool:
        """Whether a path was returned."""
        return self.method != "failed"

    def to_dict(
        self,
        planner: MPVPlanner,
        *,
        scenario: str,
        robot: str,
        urdf: str,
        initial_path: np.ndarray,
        rank_time_s: float,
    ) -> dict[str, Any]:
        """The JSON object of this recovery (``docs/design.md``, "JSON contract").

        Used by ``mpv recover --json`` and the node's ``~/query`` response. Non-finite
        numbers become None (:func:`mpv_planner.model.jsonable.jsonable`).

        Args:
            planner: the planner, in the C-space the recovery ran in.
            scenario: scenario name.
            robot: robot name.
            urdf: path of the URDF used (or a description of its source).
            initial_path: the top-ranked initial path (full configurations).
            rank_time_s: time the ranking took [s].
        """
        cs = planner.cspace
        return jsonable(
            {
                "scenario": scenario,
                "robot": robot,
                "urdf": urdf,
                "resolution": planner.checker.resolution,
                "joint_names": list(cs.free_joints),
                "locked": {j: float(v) for j, v in cs.locked.items()},
                "limits": cs.limits_dict(),
                "initial_joint_names": list(cs.joint_names),
                "initial_path": np.asarray(initial_path, dtype=float),
                "path": np.asarray(self.reduced_path, dtype=float),
                "obstacles": planner.world.to_list(),
                "method": self.method,
                "reason": self.reason,
                "cost": float(self.cost),
                "reconfigurations": int(self.reconfigurations),
                "nodes": int(self.nodes),
                "ranked_paths": int(self.ranked_paths),
                "valid_paths": int(self.valid_paths),
                "time_s": float(self.time_s),
                "rank_time_s": float(rank_time_s),
                "checks": int(self.checks),
                "mpv_bound": float(self.mpv_bound),
                "feasible": bool(self.feasible),
            }
        )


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


@dataclass
class _Query:
    roadmap: Roadmap
    checker: CollisionChecker
    cspace: ConfigurationSpace
    Sa: np.ndarray
    Sb: np.ndarray
    connect: int
    deadline: float
    t0: float
    checks0: int
    attempts: int = 0

    def expired(self) -> bool:
        return time.perf_counter() > self.deadline


def _attach(q: _Query, x: np.ndarray, cand: np.ndarray) -> int | None:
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


def _with_ends(q: _Query, core: np.ndarray) -> np.ndarray:
    """[S_a] + core + [S_b], leaving out an end that ``core`` already starts or ends at."""
    parts = [core]
    if q.cspace.distance(core[0], q.Sa) >= 1e-12:
        parts.insert(0, q.Sa[None])
    if q.cspace.distance(core[-1], q.Sb) >= 1e-12:
        parts.append(q.Sb[None])
    return np.vstack(parts)


def _assemble(q: _Query, node_path: np.ndarray, edge_ids: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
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


def _verified(q: _Query, path: np.ndarray, segment_edges: np.ndarray) -> bool:
    """Final check of a found path at twice the checker's resolution (the midpoints
    between the states already checked); roadmap edges that fail it are marked invalid
    so the search does not offer them again.

    ``segment_edges`` are the roadmap edges of the path's segments (-1: not an edge).
    """
    ok = q.checker.midpoints_valid(path[:-1], path[1:])
    bad = segment_edges[~ok]
    q.roadmap.edge_mark[bad[bad >= 0]] = INVALID
    return bool(ok.all())


def _try_ranked(q: _Query, ranked: RankedSet) -> tuple[np.ndarray | None, int, str]:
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
        rm.mark_nodes(q.checker, q.cspace, np.concatenate(ranked.paths[start:stop]))
        for rank in range(start, stop):
            p, e = ranked.paths[rank], ranked.edge_ids[rank]
            q.attempts += 1
            if np.any(rm.node_mark[p] != VALID) or np.any(rm.edge_mark[e] == INVALID):
                continue
            if not rm.mark_edges(q.checker, q.cspace, e, stop_at_first_invalid=True).all():
                continue
            found = _assemble(q, p, e)
            if found is not None and _verified(q, *found):
                return found[0], rank, f"ranked path {rank} is valid in the changed C-space"
        start, group = stop, n
    return None, -1, f"all {n} ranked paths are invalid in the changed C-space"


_LOOKAHEAD_NODES = 32
"""Unknown nodes in the first repair node batch (later ones double): those on the
shortest paths through them."""
_LOOKAHEAD_EDGES = 4
"""Unknown motions checked per repair batch: those on the shortest paths through them."""
_LOOKAHEAD_ATTACH = 4
"""Start or goal attachments checked per repair batch once one on the path is unknown."""
_SEARCH_SLACK = 0.2
"""How far past the shortest path's length the guided search of a repair round keeps
exact distances [relative]: the lookahead ranks motions by the paths through them."""
_ATTACH_CANDIDATES = 200
"""Nearest usable nodes offered as attachments of the start and the goal (checked lazily)."""


def _try_repair(q: _Query, max_searches: int = 500) -> tuple[np.ndarray | None, str]:
    """Lazy shortest path through the whole roadmap in the changed C-space, in batches.

    The graph is the roadmap with its edges weighted by their length in the changed
    C-space (projected ends), plus the projected start S_a and goal S_b joined to
    their nearest usable nodes by candidate straight motions, offered nearest first in
    a window that doubles whenever the graph is disconnected. Each round takes the
    shortest path over everything not known to be invalid (LazyPRM). When it has
    unknown nodes, one batch checks the unknown nodes with the smallest
    ``d(S_a, x) + d(x, S_b)`` (the shortest paths through them: the nodes the next
    searches would reach for), batches doubling from ``_LOOKAHEAD_NODES``;
    when its nodes are valid but motions are unknown, one batch checks its unknown
    motions and the few with the next smallest ``d(S_a, u) + |uv| + d(v, S_b)``. A
    path all of whose nodes and motions are valid gets the final check at twice the
    resolution (:meth:`CollisionChecker.midpoints_valid`) and is returned. Failures
    are masked and the search repeats; roadmap marks stay for later queries.

    Notes:
        One compiled search from S_a over the masks in place per round, O(E log N)
        at worst, and one full Dijkstra from S_b per attachment window: its field
        ranks the lookahead and guides the rounds' searches (A*, settling only the
        paths within ``_SEARCH_SLACK`` of the shortest). Batching the lookahead makes
        the number of checker calls (each with a fixed cost) a few instead of one per
        search, at the price of some checks off the final path; a motion a round
        leaves unfinished keeps how far its coarse-to-fine check got, so no state of
        a motion is checked twice.
    """
    rm, cs = q.roadmap, q.cspace
    N, E = rm.n_nodes, rm.n_edges
    P = cs.constrain(rm.nodes)
    # out of a cut range is invalid without a collision check: such nodes are never
    # searched through, attached to or offered to the lookahead
    rm.mark_out_of_bounds(cs)
    usable = np.flatnonzero(rm.node_mark != INVALID)
    if usable.size == 0:
        return None, "every roadmap node is invalid in the changed C-space"
    # attachment candidates: many, since they are checked lazily in distance order; near
    # a held arm the nearest nodes are often unreachable by a straight motion
    m = max(3 * q.connect, _ATTACH_CANDIDATES)

    def nearest(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = cs.distance(P[usable], x)
        order = np.argsort(d, kind="stable")[:m]
        return usable[order], d[order]

    a_nodes, a_d = nearest(q.Sa)
    b_nodes, b_d = nearest(q.Sb)
    va, vb = N, N + 1
    # the motions of the graph: roadmap edges, then the S_a and S_b attachments; only
    # roadmap edges keep their marks beyond this query
    ends = np.vstack(
        [rm.edges, np.stack([np.full(a_nodes.size, va), a_nodes], 1), np.stack([np.full(b_nodes.size, vb), b_nodes], 1)]
    ).astype(np.int64)
    # lengths in the changed C-space: with joints locked an edge can be much shorter
    # than it was, and the repaired path should be short in the reduced space
    lengths = cs.distance(P[rm.edges[:, 0]], P[rm.edges[:, 1]]) if E else np.zeros(0)
    weights = np.concatenate([lengths, a_d, b_d])
    skeleton = arcs(N + 2, ends, np.maximum(weights, 1e-12))
    tail, head = np.ascontiguousarray(ends[:, 0]), np.ascontiguousarray(ends[:, 1])
    X = np.vstack([P, q.Sa[None], q.Sb[None]])  # configuration of every graph vertex
    node_mark = np.concatenate([rm.node_mark, [VALID, VALID]]).astype(rm.node_mark.dtype)
    motion_mark = np.concatenate(
        [rm.edge_mark, np.full(a_nodes.size + b_nodes.size, UNKNOWN, dtype=rm.edge_mark.dtype)]
    )
    # how far each unfinished motion's coarse-to-fine check got: a motion left
    # unfinished by one round resumes there in the next instead of starting over
    motion_verified = np.zeros(len(ends), dtype=np.int64)
    # motion id of an arc (u, v): the skeleton's arcs are sorted by (tail, head)
    arc_key = skeleton.tail * (N + 2) + skeleton.head

    indptr = arcs_indptr(skeleton)

    def distances(source: int, toward_b: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        return masked_shortest_paths(
            skeleton,
            source,
            node_mark != INVALID,
            (motion_mark != INVALID) & offered,
            indptr,
            None if toward_b is None else vb,
            toward_b,
            _SEARCH_SLACK,
        )

    # attachments are offered nearest first, in a window that widens only when the
    # graph is disconnected: far attachments are straight-line shortcuts that the search
    # would otherwise try (and usually fail) before any path through the roadmap
    window = 3 * q.connect
    offered = np.ones(len(ends), dtype=bool)

    def offer(w: int) -> None:
        offered[E:] = False
        offered[E : E + min(w, a_nodes.size)] = True
        offered[E + a_nodes.size : E + a_nodes.size + min(w, b_nodes.size)] = True

    offer(window)
    node_batch = _LOOKAHEAD_NODES
    # distances to S_b only rank the lookahead: the field computed once per attachment
    # window is a lower bound of the current one (marks only remove edges), ranks as
    # well in measurements, and saves a Dijkstra run per round
    db = None
    for _ in range(max_searches):
        if q.expired():
            return None, "query time limit reached while repairing through the roadmap"
        q.attempts += 1
        # guided by the distance field from S_b once there is one (A*: a field of the
        # same window is a consistent lower bound, since marks only remove edges); it
        # settles the near-shortest paths, which is all the path and the lookahead use
        da, pred = distances(va, db)
        if not np.isfinite(da[vb]):
            if window >= max(a_nodes.size, b_nodes.size):
                return None, "the roadmap is disconnected in the changed C-space"
            window *= 2
            offer(window)
            db = None
            continue
        sp = [vb]
        while sp[-1] != va:
            sp.append(int(pred[sp[-1]]))
        sp.reverse()
        sp_nodes = np.array(sp, dtype=np.int64)
        sp_motions = skeleton.edge_id[np.searchsorted(arc_key, sp_nodes[:-1] * (N + 2) + sp_nodes[1:])]
        unknown_nodes = sp_nodes[node_mark[sp_nodes] == UNKNOWN]
        unknown_motions = sp_motions[motion_mark[sp_motions] == UNKNOWN]
        if unknown_nodes.size == 0 and unknown_motions.size == 0:
            # the final check at twice the resolution, motion by motion of the graph path
            fine = q.checker.midpoints_valid(X[sp_nodes[:-1]], X[sp_nodes[1:]])
            if not fine.all():
                bad = sp_motions[~fine]
                motion_mark[bad] = INVALID
                rm.edge_mark[bad[bad < E]] = INVALID
                continue
            return _with_ends(q, P[sp_nodes[1:-1]]), "repaired through the roadmap with invalid nodes and edges masked"
        if db is None:
            db = distances(vb)[0]
        if unknown_nodes.size:
            f = da + db
            pool = np.flatnonzero((node_mark == UNKNOWN) & np.isfinite(f))
            # batches grow geometrically: O(log N) calls however many nodes turn out
            # invalid, at most twice the checks of the last batch
            size = max(node_batch, 2 * unknown_nodes.size)
            node_batch *= 2
            pick = pool[np.argsort(f[pool], kind="stable")[:size]]
            batch = np.union1d(pick, unknown_nodes)
            rm.mark_nodes(q.checker, cs, batch)
            node_mark[batch] = rm.node_mark[batch]
            continue
        # the few cheapest unknown motions, in one compiled pass over all of them
        field = (da, db, tail, head, weights, (motion_mark == UNKNOWN) & offered, node_mark == VALID)
        pick = [cheapest_motions(*field, 0, len(ends), max(_LOOKAHEAD_EDGES, unknown_motions.size)), unknown_motions]
        # an unknown attachment on the path: its end's next candidates in the same batch
        # (when the nearest fail, many usually do)
        for lo, hi in ((E, E + a_nodes.size), (E + a_nodes.size, len(ends))):
            if np.any((unknown_motions >= lo) & (unknown_motions < hi)):
                pick.append(cheapest_motions(*field, lo, hi, _LOOKAHEAD_ATTACH))
        batch = np.unique(np.concatenate(pick))
        # all or nothing for the path: stop at the first round that breaks a motion
        # (the lookahead's unfinished motions stay unknown, with their progress kept)
        progress = motion_verified[batch]
        ok, decided = q.checker.motions_status(
            X[ends[batch, 0]], X[ends[batch, 1]], ends_known_valid=True, stop_at_first_invalid=True, verified=progress
        )
        motion_verified[batch] = progress
        batch, ok = batch[decided], ok[decided]
        motion_mark[batch] = np.where(ok, VALID, INVALID)
        roadmap_part = batch < E
        rm.edge_mark[batch[roadmap_part]] = motion_mark[batch[roadmap_part]]
    return None, f"no valid roadmap path after {max_searches} lazy searches"


def _census(q: _Query, ranked: RankedSet) -> tuple[int, int]:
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


def recover(
    roadmap: Roadmap,
    ranked: RankedSet,
    checker: CollisionChecker,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    time_limit: float | None = None,
    connect_neighbours: int = 10,
    fallback_planner: str | None = "RRTConnect",
    fallback_time_limit: float = 5.0,
    seed: int = 1,
    census: bool = True,
) -> RecoveryResult:
    """Algorithm 2: a valid path from ``start`` to ``goal`` in the checker's (changed) C-space.

    Args:
        roadmap: the roadmap; its marks must belong to the checker's C-space (reset them
            to ``UNKNOWN`` after every change).
        ranked: the ranked paths (Algorithm 1).
        checker: collision checker of the changed C-space.
        start, goal: full configurations; projected (locked joints set to their values).
        time_limit: wall-clock limit of the whole query [s]; None for none.
        connect_neighbours: path vertices tried when connecting S_a and S_b.
        fallback_planner: OMPL planner name, or None for no fallback.
        fallback_time_limit: budget of the fallback planner [s] (capped by the time limit).
        seed: seed of the fallback planner.
        census: after the path is found, count the valid ranked paths for ``valid_paths``,
            ``feasible`` and Theorem 1 (timed separately, in ``census_time_s``).

    Returns:
        A :class:`RecoveryResult`; ``method == "failed"`` with a reason when no valid path
        was found.

    Raises:
        PlanningError: the projected start or goal is invalid in the changed C-space.

    Notes:
        Ranked stage: O(sum over examined paths of their states), batched per path;
        usually only the first valid path is checked. Repair: lazy Dijkstra,
        O(E log N) per search. Paper: Algorithm 2 and Theorem 1.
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
    q = _Query(roadmap, checker, cs, Sa, Sb, max(1, int(connect_neighbours)), deadline, t0, checks0)

    path, rank, reason = _try_ranked(q, ranked)
    method = "ranked" if path is not None else None
    if path is None:
        path, why = _try_repair(q)
        reason = f"{reason}; {why}"
        method = "repaired" if path is not None else None
    if path is None and fallback_planner:
        remaining = deadline - time.perf_counter()
        budget = min(fallback_time_limit, remaining) if math.isfinite(remaining) else fallback_time_limit
        if budget > 0:
            from mpv_planner.baselines.ompl_bridge import plan

            res = plan(checker, Sa, Sb, planner=fallback_planner, time_limit=budget, seed=seed)
            if res.success:
                path, method = res.path, "fallback"
                reason = f"{reason}; {fallback_planner} found a path in the reduced C-space"
            else:
                reason = f"{reason}; {fallback_planner}: {res.status}"
        else:
            reason = f"{reason}; no time left for the fallback planner"
    verified = path is not None and (
        checker.are_valid(path).all() if method in ("ranked", "repaired") else checker.path_valid(path)
    )
    if path is not None and not verified:
        reason = f"{reason}; the {method} path failed the final validity check"
        path, method = None, None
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
    return RecoveryResult(
        method=method,
        reason=reason,
        path=path,
        reduced_path=cs.project(path),
        joint_names=cs.free_joints,
        cost=cs.path_length(path) if len(path) else math.inf,
        nodes=len(path),
        reconfigurations=len(path) - ranked.initial_nodes if len(path) else 0,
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
    )
