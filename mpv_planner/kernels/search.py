"""Compiled graph, bounds and polyline kernels of the repair search: the masked A* /
Dijkstra over the roadmap's CSR arrays, the few cheapest unknown motions of a lazy round,
the bounds test every checker call makes, and the distances of recovery's minimal
violation (nearest point of a polyline, directed Hausdorff and discrete Fréchet
distances in the C-space metric).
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


@njit(**_OPTS)
def pairwise_sum(a):
    """The sum of ``a`` (n,) in numpy's pairwise order (eight accumulators from eight
    values on), so that a motion's length, and its step count, are numpy's to the bit."""
    n = a.shape[0]
    if n < 8:
        r = 0.0
        for i in range(n):
            r += a[i]
        return r
    r0, r1, r2, r3, r4, r5, r6, r7 = a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]
    i = 8
    while i < n - (n % 8):
        r0 += a[i]
        r1 += a[i + 1]
        r2 += a[i + 2]
        r3 += a[i + 3]
        r4 += a[i + 4]
        r5 += a[i + 5]
        r6 += a[i + 6]
        r7 += a[i + 7]
        i += 8
    r = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        r += a[i]
        i += 1
    return r


@njit(**_OPTS)
def _segment_distance(X, k, Y, j, wrap, pair):
    """Distance of X[k] to the segment Y[j] -> Y[j + 1], and its parameter in [0, 1]
    (continuous ``wrap`` joints along the shorter arc, as the C-space moves)."""
    n = X.shape[1]
    two_pi = 2.0 * np.pi
    dd = 0.0
    vd = 0.0
    for i in range(n):
        d = Y[j + 1, i] - Y[j, i]
        v = X[k, i] - Y[j, i]
        if wrap[i]:
            d = (d + np.pi) % two_pi - np.pi
            v = (v + np.pi) % two_pi - np.pi
        pair[0, i] = d
        pair[1, i] = v
        dd += d * d
        vd += v * d
    t = 0.0
    if dd > 0.0:
        t = min(max(vd / dd, 0.0), 1.0)
    s = 0.0
    for i in range(n):
        r = pair[1, i] - t * pair[0, i]
        s += r * r
    return np.sqrt(s), t


@njit(**_OPTS)
def polyline_nearest(X, Y, wrap):
    """Nearest point of the polyline Y (m >= 2, n) to every row of X (K, n).

    Returns:
        ``(dist, seg, t)``, (K,) each: the distance, the segment Y[seg] -> Y[seg + 1]
        of the nearest point (the earliest on ties) and its parameter along it.

    Notes:
        O(K m n), no temporaries (in numpy: (K, m, n) differences per block).
    """
    K = X.shape[0]
    m = Y.shape[0]
    dist = np.empty(K)
    seg = np.zeros(K, dtype=np.int64)
    par = np.zeros(K)
    pair = np.empty((2, X.shape[1]))
    for k in range(K):
        best = np.inf
        for j in range(m - 1):
            d, t = _segment_distance(X, k, Y, j, wrap, pair)
            if d < best:
                best = d
                seg[k] = j
                par[k] = t
        dist[k] = best
    return dist, seg, par


@njit(**_OPTS)
def directed_hausdorff(X, Y, wrap):
    """``max over rows x of X of the distance of x to the polyline Y`` (m >= 2).

    Notes:
        Worst case O(K m n); the scan of x's segments stops as soon as one is nearer
        than the running maximum (x cannot raise it), which on paths that mostly
        coincide makes it close to O((K + m) n).
    """
    K = X.shape[0]
    m = Y.shape[0]
    pair = np.empty((2, X.shape[1]))
    out = 0.0
    last = 0
    for k in range(K):
        # start at the segment that was nearest the previous row: consecutive rows of
        # a path are near the same part of the other one
        best = np.inf
        arg = last
        for step in range(m - 1):
            j = (last + step) % (m - 1)
            d, _ = _segment_distance(X, k, Y, j, wrap, pair)
            if d < best:
                best = d
                arg = j
            if best <= out:
                break
        last = arg
        if best > out:
            out = best
    return out


@njit(**_OPTS)
def discrete_frechet(P, Q, wrap):
    """Discrete Fréchet distance of the vertex sequences P (m, n) and Q (k, n) (Eiter &
    Mannila), C-space metric with the ``wrap`` joints along the shorter arc.

    Notes:
        O(m k n) time, O(k) memory (one row of the coupling table at a time).
    """
    m = P.shape[0]
    k = Q.shape[0]
    n = P.shape[1]
    two_pi = 2.0 * np.pi
    prev = np.empty(k)
    row = np.empty(k)
    for a in range(m):
        for b in range(k):
            s = 0.0
            for i in range(n):
                d = Q[b, i] - P[a, i]
                if wrap[i]:
                    d = (d + np.pi) % two_pi - np.pi
                s += d * d
            d = np.sqrt(s)
            if a == 0 and b == 0:
                row[b] = d
            elif a == 0:
                row[b] = max(d, row[b - 1])
            elif b == 0:
                row[b] = max(d, prev[b])
            else:
                row[b] = max(d, min(prev[b], prev[b - 1], row[b - 1]))
        prev, row = row, prev
    return prev[k - 1]
