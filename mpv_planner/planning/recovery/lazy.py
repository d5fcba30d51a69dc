"""Lazy roadmap search between two configurations in a changed C-space (LazyPRM, batched).

One routine serves the two repairs of a recovery: the *global* repair (the shortest
path from the query start to its goal through the roadmap, edge weights = lengths in
the changed C-space) and the *local* repair of an invalid stretch of the reference (a
detour between two reference states, edge weights = length plus a penalty for the
distance from the reference; :mod:`mpv_planner.planning.recovery.local`). Marks of
roadmap nodes and edges are shared with every other stage and later queries.
"""

from __future__ import annotations

import math

import numpy as np

from mpv_planner.kernels import cheapest_motions
from mpv_planner.planning.graph import arcs, arcs_indptr
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.dedup import merge_repeats
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID
from mpv_planner.planning.shortest_paths import masked_shortest_paths

__all__ = ["lazy_route"]

_LOOKAHEAD_NODES = 32
"""Unknown nodes in the first repair node batch (later ones double): those on the
shortest paths through them."""
_LOOKAHEAD_EDGES = 4
"""Unknown motions checked per repair batch: those on the shortest paths through them."""
_LOOKAHEAD_ATTACH = 4
"""Start or goal attachments checked per repair batch once one on the path is unknown."""
_SEARCH_SLACK = 0.2
"""How far past the shortest path's weight the guided search of a repair round keeps
exact distances [relative]: the lookahead ranks motions by the paths through them."""
_ATTACH_CANDIDATES = 200
"""Nearest usable nodes offered as attachments of the two ends (checked lazily)."""


def lazy_route(
    ctx: RecoveryContext,
    xa: np.ndarray,
    xb: np.ndarray,
    *,
    allowed: np.ndarray | None = None,
    penalty: float = 0.0,
    node_offset: np.ndarray | None = None,
    offset_a: float = 0.0,
    offset_b: float = 0.0,
    cost_cap: float = math.inf,
    max_searches: int = 500,
) -> tuple[np.ndarray | None, str]:
    """Lazy cheapest path from ``xa`` to ``xb`` through the roadmap, checked in batches.

    The graph is the roadmap (nodes not ``allowed`` left out) plus ``xa`` and ``xb``
    joined to their nearest usable nodes by candidate straight motions, offered
    nearest first in a window that doubles whenever the graph is disconnected. A
    motion of length l between states whose distances from the reference are o(u),
    o(v) weighs ``l (1 + penalty (o(u) + o(v)) / 2)``: its length plus the penalty
    times its distance from the reference integrated along it (trapezoid rule), so a
    detour stays close to the reference. Each round takes the cheapest path over
    everything not known to be invalid (LazyPRM). When it has unknown nodes, one
    batch checks the unknown nodes with the smallest ``d(xa, x) + d(x, xb)`` in the
    weighted graph (the nodes the next searches would reach for), batches doubling
    from ``_LOOKAHEAD_NODES``; when its nodes are valid but motions are unknown, one
    batch checks its unknown motions and the few cheapest others. A path all of whose
    nodes and motions are valid gets the final check at twice the resolution
    (:meth:`CollisionChecker.midpoints_valid`) and is returned. Failures are masked
    and the search repeats; roadmap marks stay for later queries.

    Args:
        ctx: the recovery context (roadmap, checker, deadline).
        xa, xb: projected end configurations, already checked valid.
        allowed: optional (N,) bool: roadmap nodes the path may use.
        penalty: weight of the distance from the reference [1/rad]; 0 for plain lengths.
        node_offset: (N,) distance of each projected node from the reference [rad]
            (needed when ``penalty`` > 0).
        offset_a, offset_b: the same for ``xa`` and ``xb`` [rad].
        cost_cap: stop (no path) once the cheapest path over the unmasked graph weighs
            more: a lower bound of every later round's weight.
        max_searches: rounds before giving up.

    Returns:
        ``(path, reason)``: the (k, n) path from ``xa`` to ``xb`` (consecutive
        duplicates merged) or None, and why.

    Notes:
        One compiled search from xa over the masks in place per round, O(E log N) at
        worst, and one full Dijkstra from xb per attachment window: its field ranks the
        lookahead and guides the rounds' searches (A*, settling only the paths within
        ``_SEARCH_SLACK`` of the cheapest; a consistent heuristic whatever the weights,
        since marks only remove motions). Batching the lookahead makes the number of
        checker calls (each with a fixed cost) a few instead of one per search, at the
        price of some checks off the final path; a motion a round leaves unfinished
        keeps how far its coarse-to-fine check got, so no state of a motion is checked
        twice.
    """
    rm, cs = ctx.roadmap, ctx.cspace
    N, E = rm.n_nodes, rm.n_edges
    P = ctx.P
    # out of a cut range is invalid without a collision check: such nodes are never
    # searched through, attached to or offered to the lookahead
    rm.mark_out_of_bounds(cs)
    ok_nodes = rm.node_mark != INVALID
    if allowed is not None:
        ok_nodes = ok_nodes & allowed
    usable = np.flatnonzero(ok_nodes)
    if usable.size == 0:
        return None, "every roadmap node is invalid in the changed C-space"
    off = np.zeros(N) if node_offset is None else np.asarray(node_offset, dtype=float)
    # attachment candidates: many, since they are checked lazily in distance order; near
    # a held arm the nearest nodes are often unreachable by a straight motion
    m = max(3 * ctx.connect, _ATTACH_CANDIDATES)

    def nearest(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = cs.distance(P[usable], x)
        order = np.argsort(d, kind="stable")[:m]
        return usable[order], d[order]

    a_nodes, a_d = nearest(xa)
    b_nodes, b_d = nearest(xb)
    va, vb = N, N + 1
    # the motions of the graph: roadmap edges, then the xa and xb attachments; only
    # roadmap edges keep their marks beyond this search
    ends = np.vstack(
        [rm.edges, np.stack([np.full(a_nodes.size, va), a_nodes], 1), np.stack([np.full(b_nodes.size, vb), b_nodes], 1)]
    ).astype(np.int64)
    offsets = np.concatenate([off, [offset_a, offset_b]])
    lengths = np.concatenate([ctx.lengths, a_d, b_d])
    weights = lengths * (1.0 + penalty * 0.5 * (offsets[ends[:, 0]] + offsets[ends[:, 1]]))
    skeleton = arcs(N + 2, ends, np.maximum(weights, 1e-12))
    tail, head = np.ascontiguousarray(ends[:, 0]), np.ascontiguousarray(ends[:, 1])
    X = np.vstack([P, xa[None], xb[None]])  # configuration of every graph vertex
    node_mark = np.concatenate([rm.node_mark, [VALID, VALID]]).astype(rm.node_mark.dtype)
    if allowed is not None:
        node_mark[:N][~allowed] = INVALID
    motion_mark = np.concatenate(
        [rm.edge_mark, np.full(a_nodes.size + b_nodes.size, UNKNOWN, dtype=rm.edge_mark.dtype)]
    )
    # how far each unfinished motion's coarse-to-fine check got: a motion left
    # unfinished by one round resumes there in the next instead of starting over
    motion_verified = np.zeros(len(ends), dtype=np.int64)
    # motion id of an arc (u, v): the skeleton's arcs are sorted by (tail, head)
    arc_key = skeleton.tail * (N + 2) + skeleton.head
    indptr = arcs_indptr(skeleton)
    offered = np.ones(len(ends), dtype=bool)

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
    window = 3 * ctx.connect

    def offer(w: int) -> None:
        offered[E:] = False
        offered[E : E + min(w, a_nodes.size)] = True
        offered[E + a_nodes.size : E + a_nodes.size + min(w, b_nodes.size)] = True

    offer(window)
    node_batch = _LOOKAHEAD_NODES
    # distances to xb only rank the lookahead: the field computed once per attachment
    # window is a lower bound of the current one (marks only remove edges), ranks as
    # well in measurements, and saves a Dijkstra run per round
    db = None
    for _ in range(max_searches):
        if ctx.expired():
            return None, "query time limit reached while searching the roadmap"
        ctx.attempts += 1
        da, pred = distances(va, db)
        if not np.isfinite(da[vb]):
            if window >= max(a_nodes.size, b_nodes.size):
                return None, "the roadmap is disconnected in the changed C-space"
            window *= 2
            offer(window)
            db = None
            continue
        if da[vb] > cost_cap:
            return None, f"no roadmap path can cost less than {cost_cap:.3f}"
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
            fine = ctx.checker.midpoints_valid(X[sp_nodes[:-1]], X[sp_nodes[1:]])
            if not fine.all():
                bad = sp_motions[~fine]
                motion_mark[bad] = INVALID
                rm.edge_mark[bad[bad < E]] = INVALID
                continue
            return merge_repeats(cs, X[sp_nodes]), "found through the roadmap with invalid nodes and edges masked"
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
            rm.mark_nodes(ctx.checker, cs, batch)
            node_mark[batch] = rm.node_mark[batch]
            continue
        # the few cheapest unknown motions, in one compiled pass over all of them
        fld = (da, db, tail, head, weights, (motion_mark == UNKNOWN) & offered, node_mark == VALID)
        picks = [cheapest_motions(*fld, 0, len(ends), max(_LOOKAHEAD_EDGES, unknown_motions.size)), unknown_motions]
        # an unknown attachment on the path: its end's next candidates in the same batch
        # (when the nearest fail, many usually do)
        for lo, hi in ((E, E + a_nodes.size), (E + a_nodes.size, len(ends))):
            if np.any((unknown_motions >= lo) & (unknown_motions < hi)):
                picks.append(cheapest_motions(*fld, lo, hi, _LOOKAHEAD_ATTACH))
        batch = np.unique(np.concatenate(picks))
        # all or nothing for the path: stop at the first round that breaks a motion
        # (the lookahead's unfinished motions stay unknown, with their progress kept)
        progress = motion_verified[batch]
        # roadmap edges valid before the change need only what changed since (the ledger)
        scope = rm.ledger.edge_scope(ctx.checker, cs, rm.nodes, rm.edges, np.where(batch < E, batch, -1))
        A, B = X[ends[batch, 0]], X[ends[batch, 1]]
        if scope is None:
            ok, decided = ctx.checker.motions_status(
                A, B, ends_known_valid=True, stop_at_first_invalid=True, verified=progress
            )
        else:
            ok, decided = ctx.checker.motions_status_scoped(
                A, B, scope, ends_known_valid=True, stop_at_first_invalid=True, verified=progress
            )
        motion_verified[batch] = progress
        batch, ok = batch[decided], ok[decided]
        motion_mark[batch] = np.where(ok, VALID, INVALID)
        roadmap_part = batch < E
        rm.edge_mark[batch[roadmap_part]] = motion_mark[batch[roadmap_part]]
    return None, f"no valid roadmap path after {max_searches} lazy searches"
