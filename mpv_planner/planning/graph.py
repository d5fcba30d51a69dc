"""Graph primitives over roadmaps given as plain arrays: validation, CSR skeletons,
adjacency and edge lookup.

A roadmap graph is passed around as

* ``n_nodes``: number of vertices, ids ``0 .. n_nodes - 1``;
* ``edges``: ``(E, 2)`` int array, undirected, every edge listed once, no self-loops;
* ``weights``: ``(E,)`` float array, the C-space length of each edge [rad or m], >= 0;
* ``node_mask``: optional ``(N,)`` bool array, True = usable (a masked node loses all
  of its edges);
* ``edge_mask``: optional ``(E,)`` bool array, True = usable.

Masks are how the roadmap keeps validity marks without deleting anything
(``docs/design.md``, "Roadmap"): every function here takes them and builds the usable
subgraph on the fly. The searches over these arrays (Dijkstra, A*, with their
tie-breaking rule) are :mod:`.shortest_paths`. All functions are deterministic.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse import csr_matrix

from mpv_planner.errors import PlanningError, RoadmapError

__all__ = [
    "GraphArrays",
    "Arcs",
    "Adjacency",
    "validate_graph",
    "validate_node",
    "arcs",
    "arcs_csr",
    "arcs_indptr",
    "csr_graph",
    "neighbours",
    "edge_index",
    "path_edges",
]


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
