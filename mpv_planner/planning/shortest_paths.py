"""Shortest paths over roadmap graph arrays (:mod:`.graph`): Dijkstra with a
deterministic tie rule, and a compiled Dijkstra/A* over masks.

Shortest paths break ties between equally short predecessors by the lowest node id
(see :func:`csr_shortest_path_tree`), so a path never depends on heap internals.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from mpv_planner import kernels
from mpv_planner.errors import RoadmapError
from mpv_planner.planning.graph import Arcs, arcs, arcs_csr, arcs_indptr, validate_graph, validate_node

__all__ = [
    "NO_PREDECESSOR",
    "ShortestPathTree",
    "masked_shortest_paths",
    "csr_shortest_path_tree",
    "shortest_path_tree",
    "shortest_path",
    "path_from_predecessors",
]

NO_PREDECESSOR = -1
"""Predecessor value of the source and of unreachable vertices."""

_TIE_RTOL = 1e-12
"""Relative tolerance under which two path lengths count as equal for tie-breaking."""


class ShortestPathTree(NamedTuple):
    """Single-source shortest paths (Dijkstra)."""

    source: int
    """Root vertex of the tree."""
    dist: np.ndarray
    """``(N,)`` float64 distance from the source [rad or m]; inf where unreachable."""
    predecessors: np.ndarray
    """``(N,)`` int64 previous vertex on the shortest path from the source;
    :data:`NO_PREDECESSOR` (-1) for the source and unreachable vertices."""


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
