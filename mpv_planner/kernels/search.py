"""Compiled graph and bounds kernels of the repair search: the masked A* / Dijkstra over
the roadmap's CSR arrays, the few cheapest unknown motions of a lazy round, and the
bounds test every checker call makes.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS


@njit(**_OPTS)
def masked_dijkstra(indptr, head, weight, edge_id, node_ok, edge_ok, source, target, h, slack):
    """Single-source shortest paths over the usable part of a CSR graph, optionally
    guided towards a target (A*).

    Args:
        indptr, head, weight, edge_id: CSR arcs (tail-sorted); ``edge_id`` maps an arc
            to its undirected edge.
        node_ok: (N,) bool; arcs touching an unusable node are ignored.
        edge_ok: (E,) bool per undirected edge.
        source: start vertex.
        target: -1 for all shortest paths; else the search is ordered by dist + h and
            stops once every vertex with dist + h <= (1 + slack) dist(target) is
            settled (those have exact distances, the others an upper bound or inf).
        h: (N,) consistent lower bound of each vertex's distance to the target
            (h(u) <= w(u, v) + h(v)); inf prunes a vertex; zeros for plain Dijkstra.
        slack: how far past the target's distance to keep settling (relative).

    Returns:
        ``(dist, pred)``: (N,) distances (inf when unreachable or not reached) and
        predecessors (-1 where none).

    Notes:
        Indexed binary heap, O((N + A) log N); the masks are read in place, so a lazy
        search that invalidates a few edges per round rebuilds nothing. With a target
        and a tight heuristic it settles little more than the near-shortest paths.
    """
    n = indptr.shape[0] - 1
    dist = np.full(n, np.inf)
    pred = np.full(n, -1, dtype=np.int64)
    dist[source] = 0.0
    if not node_ok[source]:
        return dist, pred
    # indexed binary heap keyed by dist + h: heap[i] a vertex, pos[v] its slot (-1
    # never queued, -2 settled); decrease-key in place instead of duplicate entries
    heap = np.empty(n, dtype=np.int64)
    pos = np.full(n, -1, dtype=np.int64)
    size = 1
    heap[0] = source
    pos[source] = 0
    bound = np.inf
    while size:
        u = heap[0]
        if dist[u] + h[u] > bound:
            break
        pos[u] = -2
        if u == target:
            bound = dist[u] * (1.0 + slack) + 1e-12
        size -= 1
        if size:
            # move the last entry to the root and sift it down
            x = heap[size]
            kx = dist[x] + h[x]
            i = 0
            while True:
                c = 2 * i + 1
                if c >= size:
                    break
                if c + 1 < size and dist[heap[c + 1]] + h[heap[c + 1]] < dist[heap[c]] + h[heap[c]]:
                    c += 1
                if dist[heap[c]] + h[heap[c]] < kx:
                    heap[i] = heap[c]
                    pos[heap[i]] = i
                    i = c
                else:
                    break
            heap[i] = x
            pos[x] = i
        du = dist[u]
        for k in range(indptr[u], indptr[u + 1]):
            v = head[k]
            if pos[v] == -2 or not node_ok[v] or not edge_ok[edge_id[k]] or not h[v] < np.inf:
                continue
            nd = du + weight[k]
            if nd < dist[v]:
                dist[v] = nd
                pred[v] = u
                i = pos[v]
                if i == -1:
                    i = size
                    size += 1
                # sift up from its slot
                key = nd + h[v]
                while i > 0:
                    par = (i - 1) // 2
                    if dist[heap[par]] + h[heap[par]] > key:
                        heap[i] = heap[par]
                        pos[heap[i]] = i
                        i = par
                    else:
                        break
                heap[i] = v
                pos[v] = i
    return dist, pred


@njit(**_OPTS)
def within_bounds(Q, lo, hi, wrap, tol):
    """Per row of Q (B, n): every value inside [lo - tol, hi + tol], the ``wrap``
    columns (continuous joints) compared after wrapping to [-pi, pi)."""
    B, n = Q.shape
    out = np.ones(B, dtype=np.bool_)
    two_pi = 2.0 * np.pi
    for b in range(B):
        for i in range(n):
            x = Q[b, i]
            if wrap[i]:
                x = (x + np.pi) % two_pi - np.pi
            if not (x >= lo[i] - tol and x <= hi[i] + tol):
                out[b] = False
                break
    return out


@njit(**_OPTS)
def cheapest_motions(da, db, tail, head, weight, motion_ok, node_ok, lo, hi, k):
    """The ``k`` usable motions in ``[lo, hi)`` that the shortest paths through them make
    cheapest: smallest ``min(da[u] + db[v], da[v] + db[u]) + weight``, ties by index.

    Args:
        da, db: (N,) distances from the two ends of the search (inf: unreachable).
        tail, head: (M,) end vertices of each motion.
        weight: (M,) motion lengths.
        motion_ok, node_ok: (M,), (N,) bool: a motion may be picked when it and both
            its ends are ok.
        lo, hi: the index range searched.
        k: how many to return.

    Returns:
        (<= k,) int64 motion indices in increasing cost (motions of infinite cost are
        never picked).

    Notes:
        One pass with a sorted buffer of size k: O((hi - lo) k), for the few motions a
        lazy search's lookahead checks per round (in numpy: several passes over all
        motions and a sort per round).
    """
    best = np.empty(k, dtype=np.int64)
    cost = np.empty(k)
    n = 0
    for m in range(lo, hi):
        if not motion_ok[m]:
            continue
        u = tail[m]
        v = head[m]
        if not (node_ok[u] and node_ok[v]):
            continue
        f = min(da[u] + db[v], da[v] + db[u]) + weight[m]
        if not f < np.inf:
            continue
        if n == k and f >= cost[n - 1]:
            continue
        # insert after every entry of cost <= f (ties keep index order)
        i = n if n < k else k - 1
        while i > 0 and cost[i - 1] > f:
            best[i] = best[i - 1]
            cost[i] = cost[i - 1]
            i -= 1
        best[i] = m
        cost[i] = f
        if n < k:
            n += 1
    return best[:n].copy()
