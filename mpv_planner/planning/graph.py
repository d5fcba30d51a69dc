"""Graph primitives over roadmaps given as plain arrays.

A roadmap graph is passed around as

* ``n_nodes``: number of vertices, ids ``0 .. n_nodes - 1``;
* ``edges``: ``(E, 2)`` int array, undirected, every edge listed once, no self-loops;
* ``weights``: ``(E,)`` float array, the C-space length of each edge [rad or m], >= 0;
* ``node_mask``: optional ``(N,)`` bool array, True = usable (a masked node loses all
  of its edges);
* ``edge_mask``: optional ``(E,)`` bool array, True = usable.

Masks are how the roadmap keeps validity marks without deleting anything
(``docs/design.md``, "Roadmap"): every function here takes them and builds the usable
subgraph on the fly.

All functions are deterministic. Shortest paths break ties between equally short
predecessors by the lowest node id (see :func:`csr_shortest_path_tree`).

The module is about 600 lines because it is the one graph layer under every search
(diverse paths, ranking, topology, repair): its functions share the CSR arrays and the
masking and tie-breaking rules, and most of the lines are their docstrings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from mpv_planner import kernels
from mpv_planner.errors import PlanningError, RoadmapError

__all__ = [
    "NO_PREDECESSOR",
    "GraphArrays",
    "Arcs",
    "ShortestPathTree",
    "Adjacency",
    "validate_graph",
    "validate_node",
    "arcs",
    "arcs_csr",
    "csr_graph",
    "csr_shortest_path_tree",
    "shortest_path_tree",
    "shortest_path",
    "path_from_predecessors",
    "neighbours",
    "edge_index",
    "path_edges",
]

NO_PREDECESSOR = -1
"""Predecessor value of the source and of unreachable vertices."""

_TIE_RTOL = 1e-12
"""Relative tolerance under which two path lengths count as equal for tie-breaking."""


class GraphArrays(NamedTuple):
    """A validated roadmap graph, arrays normalised to canonical dtypes."""

    n_nodes: int
    """Number of vertices."""
    edges: np.ndarray
    """``(E, 2)`` int64 endpoint ids, each undirected edge once."""
    weights: np.ndarray
    """``(E,)`` float64 edge lengths [rad or m], finite and >= 0."""
    node_mask: np.ndarray
    """``(N,)`` bool, True = usable vertex."""
    edge_mask: np.ndarray
    """``(E,)`` bool, True = usable edge (already False where an endpoint is masked)."""


class Arcs(NamedTuple):
    """Both directions of every edge, sorted by (tail, head): a reusable CSR skeleton.

    Building it costs one sort; :func:`arcs_csr` then produces the CSR matrix of any
    masked subgraph in O(E) without sorting again.
    """

    n_nodes: int
    """Number of vertices."""
    tail: np.ndarray
    """``(2E,)`` int64 arc start vertex (CSR row), non-decreasing."""
    head: np.ndarray
    """``(2E,)`` int64 arc end vertex (CSR column), increasing within a row."""
    weight: np.ndarray
    """``(2E,)`` float64 arc length [rad or m] (the edge's weight)."""
    edge_id: np.ndarray
    """``(2E,)`` int64 index of the undirected edge each arc comes from."""


class ShortestPathTree(NamedTuple):
    """Single-source shortest paths (Dijkstra)."""

    source: int
    """Root vertex of the tree."""
    dist: np.ndarray
    """``(N,)`` float64 distance from the source [rad or m]; inf where unreachable."""
    predecessors: np.ndarray
    """``(N,)`` int64 previous vertex on the shortest path from the source;
    :data:`NO_PREDECESSOR` (-1) for the source and unreachable vertices."""


class Adjacency(NamedTuple):
    """Neighbour lists in CSR form: neighbours of v are ``indices[indptr[v]:indptr[v+1]]``."""

    indptr: np.ndarray
    """``(N + 1,)`` int64 row pointers."""
    indices: np.ndarray
    """``(2E,)`` int64 neighbour ids, sorted ascending per vertex."""

    def of(self, v: int) -> np.ndarray:
        """Sorted neighbour ids of vertex ``v``."""
        return self.indices[self.indptr[v] : self.indptr[v + 1]]

    def degree(self) -> np.ndarray:
        """``(N,)`` number of neighbours per vertex."""
        return np.diff(self.indptr)


# ----------------------------------------------------------------------------------
# validation


def _as_mask(mask: object, size: int, what: str) -> np.ndarray:
    if mask is None:
        return np.ones(size, dtype=bool)
    arr = np.asarray(mask)
    if arr.dtype != bool:
        raise RoadmapError(f"{what} must be a boolean array, got dtype {arr.dtype}")
    if arr.shape != (size,):
        raise RoadmapError(f"{what} must have shape ({size},), got {arr.shape}")
    return arr


def _check_n_nodes(n_nodes: object) -> int:
    if isinstance(n_nodes, (bool, np.bool_)) or not isinstance(n_nodes, (int, np.integer)):
        raise RoadmapError(f"n_nodes must be an integer, got {n_nodes!r}")
    n = int(n_nodes)
    if n < 0:
        raise RoadmapError(f"n_nodes must be >= 0, got {n}")
    return n


def _check_edges(n_nodes: int, edges: ArrayLike) -> np.ndarray:
    arr = np.asarray(edges)
    if arr.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise RoadmapError(f"edges must have shape (E, 2), got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        raise RoadmapError(f"edges must be an integer array, got dtype {arr.dtype}")
    arr = arr.astype(np.int64, copy=False)
    bad = (arr < 0) | (arr >= n_nodes)
    if bad.any():
        row = int(np.flatnonzero(bad.any(axis=1))[0])
        raise RoadmapError(f"edge {row} = {arr[row].tolist()} has an endpoint outside 0..{n_nodes - 1}")
    return arr


def validate_node(n_nodes: int, v: object, what: str = "node") -> int:
    """Check that ``v`` is a vertex id of a graph with ``n_nodes`` vertices.

    Args:
        n_nodes: number of vertices.
        v: candidate vertex id.
        what: name used in the error message (``"start"``, ``"goal"``, ...).

    Returns:
        ``v`` as a Python int.

    Raises:
        RoadmapError: when ``v`` is not an integer in ``0 .. n_nodes - 1``.
    """
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
        raise RoadmapError(f"{what} must be an integer node id, got {v!r}")
    iv = int(v)
    if not 0 <= iv < n_nodes:
        raise RoadmapError(f"{what} {iv} is outside the node range 0..{n_nodes - 1}")
    return iv


def validate_graph(
    n_nodes: int,
    edges: ArrayLike,
    weights: ArrayLike | None = None,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
    *,
    check_duplicates: bool = True,
) -> GraphArrays:
    """Validate and normalise a roadmap graph.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        weights: ``(E,)`` edge lengths [rad or m]; None means all 1 (unweighted).
        node_mask: optional ``(N,)`` bool, True = usable vertex.
        edge_mask: optional ``(E,)`` bool, True = usable edge.
        check_duplicates: also reject self-loops and edges listed twice (in either
            order). Costs one O(E log E) sort.

    Returns:
        A :class:`GraphArrays` whose ``edge_mask`` is already cleared for edges that
        touch a masked node.

    Raises:
        RoadmapError: on wrong shapes or dtypes, endpoints out of range, negative or
            non-finite weights, self-loops or duplicate edges.
    """
    n = _check_n_nodes(n_nodes)
    e = _check_edges(n, edges)
    m = len(e)
    if weights is None:
        w = np.ones(m, dtype=np.float64)
    else:
        w = np.asarray(weights, dtype=np.float64)
        if w.shape != (m,):
            raise RoadmapError(f"weights must have shape ({m},), got {w.shape}")
        if m and not np.all(np.isfinite(w)):
            raise RoadmapError(f"weights must be finite; edge {int(np.flatnonzero(~np.isfinite(w))[0])} is not")
        if m and np.any(w < 0):
            raise RoadmapError(f"weights must be >= 0; edge {int(np.flatnonzero(w < 0)[0])} has {w[w < 0][0]}")
    nm = _as_mask(node_mask, n, "node_mask")
    em = _as_mask(edge_mask, m, "edge_mask")
    if check_duplicates and m:
        loops = e[:, 0] == e[:, 1]
        if loops.any():
            row = int(np.flatnonzero(loops)[0])
            raise RoadmapError(f"edge {row} = {e[row].tolist()} is a self-loop")
        lo = np.minimum(e[:, 0], e[:, 1])
        hi = np.maximum(e[:, 0], e[:, 1])
        key = lo * max(n, 1) + hi
        order = np.argsort(key, kind="stable")
        dup = np.flatnonzero(key[order][1:] == key[order][:-1])
        if dup.size:
            a, b = int(order[dup[0]]), int(order[dup[0] + 1])
            raise RoadmapError(f"edges {a} and {b} both connect {lo[a]} and {hi[a]}; list every edge once")
    if m:
        em = em & nm[e[:, 0]] & nm[e[:, 1]]
    return GraphArrays(n, e, w, nm, em)


# ----------------------------------------------------------------------------------
# CSR construction


def arcs(n_nodes: int, edges: np.ndarray, weights: np.ndarray) -> Arcs:
    """Both directions of every edge, sorted by (tail, head), for repeated CSR builds.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` validated endpoints (see :func:`validate_graph`).
        weights: ``(E,)`` validated lengths [rad or m].

    Returns:
        The sorted :class:`Arcs`.

    Notes:
        O(E log E) time, O(E) memory.
    """
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    w = np.asarray(weights, dtype=np.float64)
    ids = np.arange(len(e), dtype=np.int64)
    tail = np.concatenate([e[:, 0], e[:, 1]])
    head = np.concatenate([e[:, 1], e[:, 0]])
    # one integer key sorts several times faster than lexsort; equal keys (a repeated
    # edge) need lexsort's stable order
    key = tail * max(int(n_nodes), 1) + head
    order = np.argsort(key)
    if np.any(key[order][1:] == key[order][:-1]):
        order = np.lexsort((head, tail))
    return Arcs(
        int(n_nodes),
        tail[order],
        head[order],
        np.concatenate([w, w])[order],
        np.concatenate([ids, ids])[order],
    )


def arcs_csr(a: Arcs, node_mask: np.ndarray | None = None, edge_mask: np.ndarray | None = None) -> csr_matrix:
    """Symmetric CSR adjacency of the usable subgraph.

    Args:
        a: arcs from :func:`arcs`.
        node_mask: optional ``(N,)`` bool, True = usable; masked nodes lose all edges.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        ``(N, N)`` CSR matrix with sorted indices; entry (u, v) = edge length. Zero
        lengths are stored as explicit entries, which scipy.sparse.csgraph treats as
        edges.

    Notes:
        O(E) time (no sort: the arcs are pre-sorted).
    """
    keep = np.ones(len(a.tail), dtype=bool)
    if node_mask is not None:
        keep &= node_mask[a.tail] & node_mask[a.head]
    if edge_mask is not None:
        keep &= edge_mask[a.edge_id]
    tail = a.tail[keep]
    indptr = np.zeros(a.n_nodes + 1, dtype=np.int64)
    np.cumsum(np.bincount(tail, minlength=a.n_nodes), out=indptr[1:])
    return csr_matrix((a.weight[keep], a.head[keep], indptr), shape=(a.n_nodes, a.n_nodes))


def masked_shortest_paths(
    a: Arcs,
    source: int,
    node_mask: np.ndarray | None = None,
    edge_mask: np.ndarray | None = None,
    indptr: np.ndarray | None = None,
    target: int | None = None,
    heuristic: np.ndarray | None = None,
    slack: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Dijkstra from ``source`` over the usable subgraph, without building a matrix.

    The same distances as ``dijkstra(arcs_csr(a, node_mask, edge_mask), indices=source)``
    (compiled, :func:`kernels.masked_dijkstra`), for lazy searches that change a few
    marks between rounds.

    Args:
        a: arcs from :func:`arcs`.
        source: start vertex.
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.
        indptr: ``arcs_indptr(a)``, to skip recomputing it in a loop.
        target: with ``heuristic``, search towards this vertex (A*) and stop once
            every vertex with dist + heuristic <= (1 + slack) dist(target) is settled;
            only those get exact distances, the others an upper bound or inf.
        heuristic: ``(N,)`` consistent lower bound of the distance to ``target``
            (h(u) <= w(u, v) + h(v) for every usable arc; inf where the target is
            unreachable), e.g. exact distances in a graph with more usable edges.
        slack: how far past the target's distance the search keeps settling [relative].

    Returns:
        ``(dist, pred)``, each ``(N,)``: inf where unreachable,
        :data:`NO_PREDECESSOR` where no predecessor.

    Raises:
        RoadmapError: source is not a vertex.
    """
    source = validate_node(a.n_nodes, source, "source")
    n_edges = int(a.edge_id.max()) + 1 if a.edge_id.size else 0
    nm = np.ones(a.n_nodes, dtype=bool) if node_mask is None else np.asarray(node_mask, dtype=bool)
    em = np.ones(n_edges, dtype=bool) if edge_mask is None else np.asarray(edge_mask, dtype=bool)
    ptr = arcs_indptr(a) if indptr is None else indptr
    if (target is None) != (heuristic is None):
        raise RoadmapError("target and heuristic go together (A*), or neither (all shortest paths)")
    if target is None:
        stop, h = -1, np.zeros(a.n_nodes)
    else:
        stop = validate_node(a.n_nodes, target, "target")
        h = np.asarray(heuristic, dtype=float)
        if h.shape != (a.n_nodes,):
            raise RoadmapError(f"heuristic must have one value per vertex ({a.n_nodes}), got shape {h.shape}")
    return kernels.masked_dijkstra(
        ptr, a.head, a.weight, a.edge_id, nm, em, np.int64(source), np.int64(stop), h, float(slack)
    )


def arcs_indptr(a: Arcs) -> np.ndarray:
    """CSR row pointers ``(N + 1,)`` of the arcs (they are sorted by tail)."""
    return np.searchsorted(a.tail, np.arange(a.n_nodes + 1), side="left").astype(np.int64)


def csr_graph(
    n_nodes: int,
    edges: ArrayLike,
    weights: ArrayLike,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> csr_matrix:
    """Symmetric sparse adjacency matrix of a (masked) roadmap graph.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        weights: ``(E,)`` edge lengths [rad or m].
        node_mask: optional ``(N,)`` bool, True = usable; masked nodes lose all edges.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        ``(N, N)`` symmetric CSR matrix, entry (i, j) = (j, i) = weight of edge {i, j}.

    Raises:
        RoadmapError: on invalid input (see :func:`validate_graph`).

    Notes:
        O(E log E) time, O(N + E) memory.
    """
    g = validate_graph(n_nodes, edges, weights, node_mask, edge_mask)
    return arcs_csr(arcs(g.n_nodes, g.edges, g.weights), edge_mask=g.edge_mask)


# ----------------------------------------------------------------------------------
# shortest paths


def csr_shortest_path_tree(graph: csr_matrix, source: int) -> ShortestPathTree:
    """Dijkstra from ``source`` on a prebuilt symmetric CSR graph, ties by lowest id.

    Args:
        graph: ``(N, N)`` CSR adjacency from :func:`csr_graph` or :func:`arcs_csr`.
        source: root vertex (not validated here).

    Returns:
        The :class:`ShortestPathTree`.

    Notes:
        scipy's Dijkstra (binary/Fibonacci heap), O(E log N), then one vectorised
        O(E) pass that makes the predecessor of every vertex v the *lowest-id*
        neighbour u with ``dist[u] + w(u, v) == dist[v]`` (relative tolerance 1e-12) and
        ``dist[u] < dist[v]``. The strict decrease keeps the tree acyclic; vertices
        reached only through zero-length edges keep scipy's predecessor. So equally
        short paths are resolved by node id, independent of heap internals.
    """
    n = graph.shape[0]
    dist, pred = dijkstra(graph, directed=True, indices=int(source), return_predecessors=True)
    pred = pred.astype(np.int64)
    pred[pred < 0] = NO_PREDECESSOR
    if graph.nnz:
        tails = np.repeat(np.arange(n, dtype=np.int64), np.diff(graph.indptr))
        heads = graph.indices.astype(np.int64, copy=False)
        du = dist[tails]
        dv = dist[heads]
        with np.errstate(invalid="ignore"):
            tight = np.isfinite(du) & (du < dv) & (np.abs(du + graph.data - dv) <= _TIE_RTOL * np.maximum(1.0, dv))
        best = np.full(n, n, dtype=np.int64)
        np.minimum.at(best, heads[tight], tails[tight])
        has = best < n
        pred[has] = best[has]
    pred[int(source)] = NO_PREDECESSOR
    return ShortestPathTree(int(source), dist, pred)


def shortest_path_tree(
    n_nodes: int,
    edges: ArrayLike,
    weights: ArrayLike,
    source: int,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> ShortestPathTree:
    """Shortest paths from one source to every vertex (Dijkstra).

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints.
        weights: ``(E,)`` edge lengths [rad or m].
        source: root vertex.
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        The :class:`ShortestPathTree`. A masked source reaches nothing but itself
        (distance 0).

    Raises:
        RoadmapError: on invalid graph arrays or a source outside the node range.

    Notes:
        O(E log N); see :func:`csr_shortest_path_tree` for the tie rule.
    """
    g = validate_graph(n_nodes, edges, weights, node_mask, edge_mask)
    s = validate_node(g.n_nodes, source, "source")
    return csr_shortest_path_tree(arcs_csr(arcs(g.n_nodes, g.edges, g.weights), edge_mask=g.edge_mask), s)


def path_from_predecessors(predecessors: np.ndarray, source: int, target: int) -> list[int] | None:
    """Node path ``source -> target`` read from a predecessor array.

    Args:
        predecessors: ``(N,)`` predecessor per vertex (-1 or any negative = none), as in
            :class:`ShortestPathTree` (scipy's -9999 also works).
        source: root of the tree.
        target: end vertex.

    Returns:
        ``[source, ..., target]``, ``[source]`` when they are equal, or None when
        ``target`` is not reachable from ``source`` in the tree.

    Raises:
        RoadmapError: when source or target is out of range, or the predecessor chain
            contains a cycle.

    Notes:
        O(path length).
    """
    pred = np.asarray(predecessors)
    n = len(pred)
    s = validate_node(n, source, "source")
    t = validate_node(n, target, "target")
    out = [t]
    v = t
    for _ in range(n):
        if v == s:
            out.reverse()
            return out
        v = int(pred[v])
        if v < 0:
            return None
        out.append(v)
    raise RoadmapError(f"predecessor chain from {t} does not reach {s}: it contains a cycle")


def shortest_path(
    n_nodes: int,
    edges: ArrayLike,
    weights: ArrayLike,
    source: int,
    target: int,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> list[int] | None:
    """Shortest node path between two vertices (Dijkstra), ties by lowest node id.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints.
        weights: ``(E,)`` edge lengths [rad or m].
        source: start vertex.
        target: end vertex.
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        ``[source, ..., target]``, or None when target is unreachable or either
        endpoint is masked.

    Raises:
        RoadmapError: on invalid graph arrays or endpoints out of range.

    Notes:
        O(E log N).
    """
    g = validate_graph(n_nodes, edges, weights, node_mask, edge_mask)
    s = validate_node(g.n_nodes, source, "source")
    t = validate_node(g.n_nodes, target, "target")
    if not (g.node_mask[s] and g.node_mask[t]):
        return None
    tree = csr_shortest_path_tree(arcs_csr(arcs(g.n_nodes, g.edges, g.weights), edge_mask=g.edge_mask), s)
    return path_from_predecessors(tree.predecessors, s, t)


# ----------------------------------------------------------------------------------
# adjacency and edge lookup


def neighbours(
    n_nodes: int,
    edges: ArrayLike,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> Adjacency:
    """Neighbour lists of the usable subgraph in CSR form.

    Args:
        n_nodes: number of vertices.
        edges: ``(E, 2)`` integer endpoints.
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        :class:`Adjacency` with neighbours sorted by id.

    Raises:
        RoadmapError: on invalid graph arrays.

    Notes:
        O(E log E).
    """
    g = validate_graph(n_nodes, edges, None, node_mask, edge_mask)
    m = arcs_csr(arcs(g.n_nodes, g.edges, g.weights), edge_mask=g.edge_mask)
    return Adjacency(m.indptr.astype(np.int64), m.indices.astype(np.int64))


def edge_index(edges: ArrayLike) -> dict[tuple[int, int], int]:
    """Map each edge's endpoints, in both orders, to its edge id.

    Args:
        edges: ``(E, 2)`` integer endpoints.

    Returns:
        ``{(i, j): e, (j, i): e}`` for every edge e. If an edge is listed twice the
        lower id wins.

    Raises:
        RoadmapError: when ``edges`` is not an ``(E, 2)`` non-negative integer array.

    Notes:
        O(E) time and memory (a Python dict of 2E entries).
    """
    e = np.asarray(edges)
    if e.size == 0:
        return {}
    if e.ndim != 2 or e.shape[1] != 2 or not np.issubdtype(e.dtype, np.integer):
        raise RoadmapError(f"edges must be an (E, 2) integer array, got shape {e.shape} dtype {e.dtype}")
    if np.any(e < 0):
        raise RoadmapError("edges must have non-negative endpoints")
    # highest id first, both orientations adjacent, so that lower ids overwrite
    rev = e[::-1].astype(np.int64)
    both = np.stack([rev, rev[:, ::-1]], axis=1).reshape(-1, 2)
    ids = np.repeat(np.arange(len(e) - 1, -1, -1, dtype=np.int64), 2)
    return dict(zip(zip(both[:, 0].tolist(), both[:, 1].tolist()), ids.tolist()))


def path_edges(path: Sequence[int], lookup: Mapping[tuple[int, int], int]) -> np.ndarray:
    """Edge ids along a node path.

    Args:
        path: node ids ``[v0, v1, ..., vk]``.
        lookup: mapping from :func:`edge_index`.

    Returns:
        ``(k,)`` int64 array, the id of edge {v_i, v_i+1} for each hop.

    Raises:
        PlanningError: when a hop is not an edge of the roadmap.

    Notes:
        O(k).
    """
    p = [int(v) for v in path]
    out = np.empty(max(len(p) - 1, 0), dtype=np.int64)
    for i in range(len(p) - 1):
        try:
            out[i] = lookup[(p[i], p[i + 1])]
        except KeyError:
            raise PlanningError(f"path hop {i}: ({p[i]}, {p[i + 1]}) is not a roadmap edge") from None
    return out
