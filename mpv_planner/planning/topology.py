"""Topology of the roadmap: GetTopologyGraph [31] and GetCriticalPoints [16].

* :func:`strong_collapse` / :func:`topology_graph` shrink the roadmap to a core that
  has the same homotopy type as the clique complex of the roadmap (dominated-vertex
  removal, i.e. strong collapse).
* :func:`morse_function` evaluates the discrete Morse function of [16] on the
  vertices, and :func:`critical_points` returns its local minima over graph
  neighbours, pruned by 0-dimensional persistence.

Both are pure functions over the array graph representation of
:mod:`mpv_planner.planning.graph`.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial import cKDTree

from mpv_planner.errors import RoadmapError
from mpv_planner.planning.graph import arcs, arcs_csr, validate_graph, validate_node

__all__ = [
    "TopologyGraph",
    "CriticalPoints",
    "strong_collapse",
    "topology_graph",
    "neighbour_counts",
    "morse_function",
    "critical_points",
]


class TopologyGraph(NamedTuple):
    """Result of GetTopologyGraph: the strong-collapse core of the roadmap."""

    kept: np.ndarray
    """``(M,)`` int64 sorted ids of the vertices that remain."""
    edges: np.ndarray
    """``(F,)`` int64 indices into the input ``edges`` of the edges induced on ``kept``
    (usable edges with both endpoints kept), ascending."""
    removed: int
    """Number of usable vertices removed as dominated."""


class CriticalPoints(NamedTuple):
    """Result of GetCriticalPoints: persistent local minima of the Morse function."""

    indices: np.ndarray
    """``(C,)`` int64 vertex ids, sorted by (f, id) ascending."""
    values: np.ndarray
    """``(C,)`` float64 Morse function value f at each critical point [dimensionless]."""
    persistence: np.ndarray
    """``(C,)`` float64 0-dimensional persistence (death - birth) [same units as f];
    inf for the global minimum of each connected component."""


# ----------------------------------------------------------------------------------
# GetTopologyGraph


def _closed_neighbourhoods(
    n: int, indptr: np.ndarray, indices: np.ndarray, usable: np.ndarray
) -> list[set[int] | None]:
    closed: list[set[int] | None] = [None] * n
    ind = indices.tolist()
    ptr = indptr.tolist()
    for v in np.flatnonzero(usable).tolist():
        s = set(ind[ptr[v] : ptr[v + 1]])
        s.add(v)
        closed[v] = s
    return closed


def _collapse(n: int, closed: list[set[int] | None], keep: set[int]) -> int:
    """Remove dominated vertices in place; returns the number removed."""
    queue = deque(v for v in range(n) if closed[v] is not None and v not in keep)
    queued = [False] * n
    for v in queue:
        queued[v] = True
    removed = 0
    while queue:
        v = queue.popleft()
        queued[v] = False
        nv = closed[v]
        if nv is None:
            continue
        size = len(nv)
        dominated = False
        for u in nv:
            if u != v:
                nu = closed[u]
                if nu is not None and len(nu) >= size and nv <= nu:
                    dominated = True
                    break
        if not dominated:
            continue
        closed[v] = None
        removed += 1
        nv.discard(v)
        for w in sorted(nv):
            nw = closed[w]
            nw.discard(v)  # type: ignore[union-attr]
            if not queued[w] and w not in keep:
                queued[w] = True
                queue.append(w)
    return removed


def topology_graph(
    n_nodes: int,
    edges: ArrayLike,
    keep: Iterable[int] = (),
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> TopologyGraph:
    """GetTopologyGraph: strong collapse of the clique complex of the roadmap.

    A vertex v is *dominated* by a neighbour u when its closed neighbourhood
    N[v] = {v} ∪ N(v) is contained in N[u]. Removing a dominated vertex is a strong
    collapse of the clique (flag) complex and preserves its homotopy type. Vertices
    are removed until none is dominated.

    Order (deterministic): a FIFO queue initially holding every usable vertex not in
    ``keep`` in ascending id; when a vertex is removed its remaining neighbours are
    re-queued (ascending id) if they are not queued already. Only the removal of a
    neighbour can make a vertex dominated (removing a vertex two hops away only
    shrinks the neighbourhoods of potential dominators), so an empty queue means no
    dominated vertex is left.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        keep: vertices never removed (start and goal). They may dominate others.
        node_mask: optional ``(N,)`` bool, True = usable; masked vertices are not part
            of the graph and never appear in the result.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        :class:`TopologyGraph` with the kept vertices and induced edges.

    Raises:
        RoadmapError: on invalid graph arrays, or a ``keep`` vertex that is out of
            range or masked.

    Notes:
        Each examination of v costs O(deg(v)) subset tests of O(deg(v)) each (Python
        set operations in C); a vertex is re-examined at most once per removed
        neighbour, so the total is O(sum_v deg(v)^3) in the worst case and about
        O(N k^2) on a K-nearest PRM of mean degree k. Reference [31] of the paper
        (GetTopologyGraph); strong collapses after Barmak & Minian.
    """
    g = validate_graph(n_nodes, edges, None, node_mask, edge_mask)
    keep_set: set[int] = set()
    for v in keep:
        iv = validate_node(g.n_nodes, v, "keep vertex")
        if not g.node_mask[iv]:
            raise RoadmapError(f"keep vertex {iv} is masked (not usable)")
        keep_set.add(iv)
    csr = arcs_csr(arcs(g.n_nodes, g.edges, g.weights), edge_mask=g.edge_mask)
    closed = _closed_neighbourhoods(g.n_nodes, csr.indptr, csr.indices, g.node_mask)
    removed = _collapse(g.n_nodes, closed, keep_set)
    alive = np.array([c is not None for c in closed], dtype=bool)
    kept = np.flatnonzero(alive).astype(np.int64)
    if len(g.edges):
        induced = g.edge_mask & alive[g.edges[:, 0]] & alive[g.edges[:, 1]]
    else:
        induced = np.zeros(0, dtype=bool)
    return TopologyGraph(kept, np.flatnonzero(induced).astype(np.int64), int(removed))


def strong_collapse(
    n_nodes: int,
    edges: ArrayLike,
    keep: Iterable[int] = (),
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> np.ndarray:
    """Vertices that survive the strong collapse (GetTopologyGraph [31]).

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        keep: vertices never removed (start and goal).
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        ``(M,)`` int64 sorted ids of the kept vertices.

    Raises:
        RoadmapError: see :func:`topology_graph`.

    Notes:
        Same algorithm and complexity as :func:`topology_graph`, which also returns
        the induced edges.
    """
    return topology_graph(n_nodes, edges, keep, node_mask, edge_mask).kept


# ----------------------------------------------------------------------------------
# GetCriticalPoints


def _configurations(nodes: ArrayLike, what: str = "nodes") -> np.ndarray:
    x = np.asarray(nodes, dtype=np.float64)
    if x.ndim != 2:
        raise RoadmapError(f"{what} must have shape (N, d), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise RoadmapError(f"{what} must be finite")
    return x


def neighbour_counts(nodes: ArrayLike, eps: float) -> np.ndarray:
    """Number of OTHER samples within ``eps`` of each sample (delta of [16]).

    Args:
        nodes: ``(N, d)`` configurations [rad or m].
        eps: radius [rad or m], > 0; the ball is closed (distance <= eps).

    Returns:
        ``(N,)`` int64 counts (duplicates of a sample count as others).

    Raises:
        RoadmapError: on a bad shape, non-finite coordinates or eps <= 0.

    Notes:
        Euclidean metric on the coordinates (a cKDTree), O(N log N + N m) for m
        neighbours per ball. For a wrapped metric, compute delta yourself and pass it to
        :func:`morse_function`.
    """
    x = _configurations(nodes)
    eps = float(eps)
    if not (math.isfinite(eps) and eps > 0):
        raise RoadmapError(f"eps must be a finite radius > 0, got {eps}")
    if len(x) == 0:
        return np.zeros(0, dtype=np.int64)
    tree = cKDTree(x)
    counts = tree.query_ball_point(x, eps, return_length=True)
    return np.asarray(counts, dtype=np.int64) - 1


def morse_function(
    nodes: ArrayLike,
    clearance: ArrayLike,
    eps: float,
    k: float,
    delta: ArrayLike | None = None,
) -> np.ndarray:
    """Discrete Morse function of [16] on the roadmap vertices.

    ``f(x) = delta(x) / (1 + delta(x)) * exp(k * d(x))`` where delta(x) is the number of
    other samples within ``eps`` of x (a density term) and d(x) the clearance of x.
    Vertices with delta = 0 get f = 0 exactly (also when exp overflows).

    Args:
        nodes: ``(N, d)`` configurations [rad or m].
        clearance: ``(N,)`` robot-obstacle distance per vertex [m]; finite.
        eps: density radius [rad or m], > 0 (ignored when ``delta`` is given).
        k: clearance gain [1/m], finite.
        delta: optional precomputed ``(N,)`` non-negative neighbour counts.

    Returns:
        ``(N,)`` float64 f values (inf where exp(k d) overflows).

    Raises:
        RoadmapError: on shape mismatches, non-finite inputs, eps <= 0 or negative
            counts.

    Notes:
        O(N log N) with the KD-tree, O(N) with a given delta. Paper reference [16]
        (GetCriticalPoints).
    """
    x = _configurations(nodes)
    n = len(x)
    d = np.asarray(clearance, dtype=np.float64)
    if d.shape != (n,):
        raise RoadmapError(f"clearance must have shape ({n},), got {d.shape}")
    if not np.all(np.isfinite(d)):
        raise RoadmapError("clearance must be finite (cap it for obstacle-free vertices)")
    k = float(k)
    if not math.isfinite(k):
        raise RoadmapError(f"k must be finite, got {k}")
    if delta is None:
        dl = neighbour_counts(x, eps).astype(np.float64)
    else:
        dl = np.asarray(delta, dtype=np.float64)
        if dl.shape != (n,):
            raise RoadmapError(f"delta must have shape ({n},), got {dl.shape}")
        if not np.all(np.isfinite(dl)) or np.any(dl < 0):
            raise RoadmapError("delta must be finite and >= 0")
    with np.errstate(over="ignore"):
        growth = np.exp(k * d)
    with np.errstate(invalid="ignore"):
        f = dl / (1.0 + dl) * growth
    f[dl == 0] = 0.0
    return f


def critical_points(
    n_nodes: int,
    edges: ArrayLike,
    f: ArrayLike,
    persistence: float = 0.0,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> CriticalPoints:
    """GetCriticalPoints [16]: persistent local minima of f over graph neighbours.

    Vertices are totally ordered by (f, id). A usable vertex v is a local minimum when
    (f(v), v) < (f(u), u) for every usable neighbour u (an isolated vertex is one).
    Persistence follows the sublevel-set filtration with union-find: vertices are
    added in (f, id) order; a vertex joining several components merges them into the
    one with the oldest (lowest) minimum, and every other component dies there with
    persistence f(v) - f(its minimum) (elder rule). The minimum of each connected
    component never dies: persistence inf. Minima with persistence > ``persistence``
    are returned.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        f: ``(N,)`` Morse function values (see :func:`morse_function`); no NaN.
        persistence: pruning threshold [units of f]; the default 0 drops the
            zero-persistence minima produced by ties, a negative value keeps every
            local minimum.
        node_mask: optional ``(N,)`` bool, True = usable; pass the kept vertices of
            :func:`topology_graph` here so removed vertices are not seen as isolated
            minima.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        :class:`CriticalPoints` sorted by (f, id).

    Raises:
        RoadmapError: on invalid graph arrays, f of the wrong shape or with NaN, or a
            NaN threshold.

    Notes:
        O(E + N log N) for the ordering and minima (vectorised), plus a near-linear
        O(E α(N)) union-find pass in Python. Paper reference [16].
    """
    g = validate_graph(n_nodes, edges, None, node_mask, edge_mask)
    n = g.n_nodes
    fv = np.asarray(f, dtype=np.float64)
    if fv.shape != (n,):
        raise RoadmapError(f"f must have shape ({n},), got {fv.shape}")
    if np.any(np.isnan(fv)):
        raise RoadmapError(f"f must not contain NaN (vertex {int(np.flatnonzero(np.isnan(fv))[0])})")
    thr = float(persistence)
    if math.isnan(thr):
        raise RoadmapError("persistence threshold must be a number, got NaN")

    order = np.lexsort((np.arange(n), fv))  # (f, id) ascending
    rank = np.empty(n, dtype=np.int64)
    rank[order] = np.arange(n)
    csr = arcs_csr(arcs(n, g.edges, g.weights), edge_mask=g.edge_mask)
    tails = np.repeat(np.arange(n, dtype=np.int64), np.diff(csr.indptr))
    heads = csr.indices.astype(np.int64)
    lower = rank[heads] < rank[tails]  # arc from v to an earlier neighbour
    is_min = g.node_mask.copy()
    is_min[tails[lower]] = False

    # union-find over the sublevel filtration; root's minimum = vertex of lowest rank
    parent = list(range(n))
    oldest = list(range(n))  # per root: vertex id of the component's minimum
    pers = np.full(n, np.inf)

    def find(x: int) -> int:
        root = x
        while parent[root] != root:
            root = parent[root]
        while parent[x] != root:
            parent[x], x = root, parent[x]
        return root

    low_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(tails[lower], minlength=n), out=low_ptr[1:])
    low_heads = heads[lower].tolist()  # arcs stay grouped by tail
    ptr = low_ptr.tolist()
    rank_l = rank.tolist()
    f_l = fv.tolist()
    usable = g.node_mask.tolist()
    for v in order.tolist():
        if not usable[v] or ptr[v] == ptr[v + 1]:
            continue
        roots = {find(u) for u in low_heads[ptr[v] : ptr[v + 1]]}
        if len(roots) == 1:
            parent[v] = roots.pop()
            continue
        elder = min(roots, key=lambda r: rank_l[oldest[r]])
        for r in roots:
            if r != elder:
                m = oldest[r]
                pers[m] = f_l[v] - f_l[m]
                parent[r] = elder
        parent[v] = elder

    minima = order[is_min[order]]
    keep = pers[minima] > thr
    idx = minima[keep].astype(np.int64)
    return CriticalPoints(idx, fv[idx], pers[idx])
