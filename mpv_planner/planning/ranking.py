"""Ranking of coarsely diverse paths: Algorithm 1 of the paper, Propositions 1-3.

Paths are sorted by the key

    (round(cost / cost_tolerance), -visibility_score, -expansiveness_score, input index)

* **Proposition 1 (path cost).** ``cost`` = sum of the roadmap edge lengths along the
  path (C-space length) [rad]; shorter first. Rounding to ``cost_tolerance`` makes
  near-equal paths tie so that the next criteria decide.
* **Proposition 2 (node visibility).** A node with ``j`` successful connections out of
  its K attempts and ``0 < j < K`` has rank score ``K - j`` (low visibility = close to
  C-obst = high priority); nodes with j = K (fully visible) or j = 0 score 0.
  ``visibility_score`` = sum over the path's nodes; higher first.
* **Proposition 3 (edge expansiveness).** An edge of length h has rank score ``D - h``,
  D = start-goal C-space distance; smaller = higher priority.
  ``expansiveness_score`` = number of the path's edges with *high* priority; higher
  first. See :func:`rank_paths` for the threshold.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from mpv_planner.errors import PlanningError, RoadmapError
from mpv_planner.planning.diverse import Distance, euclidean
from mpv_planner.planning.graph import edge_index, path_edges, validate_graph, validate_node

__all__ = [
    "DEFAULT_RELATIVE_COST_TOLERANCE",
    "DEFAULT_EXPANSIVE_QUANTILE",
    "RankedPaths",
    "visibility_scores",
    "expansive_edges",
    "rank_paths",
]

DEFAULT_RELATIVE_COST_TOLERANCE = 1e-3
"""Default cost tolerance as a fraction of D: 0.1 % of the start-goal distance."""

DEFAULT_EXPANSIVE_QUANTILE = 0.25
"""Default share of roadmap edges with high expansiveness priority (lowest D - h)."""


class RankedPaths(NamedTuple):
    """Result of :func:`rank_paths`; every array is in rank order (best first)."""

    order: np.ndarray
    """``(n,)`` int64 index of each ranked path in the input list."""
    paths: list[list[int]]
    """Node paths in rank order."""
    cost: np.ndarray
    """``(n,)`` float64 path cost, sum of edge lengths [rad]."""
    visibility_score: np.ndarray
    """``(n,)`` int64 sum of (K - j) over path nodes with 0 < j < K."""
    expansiveness_score: np.ndarray
    """``(n,)`` int64 number of path edges with high expansiveness priority."""
    n_nodes: np.ndarray
    """``(n,)`` int64 number of nodes per path."""
    n_edges: np.ndarray
    """``(n,)`` int64 number of edges per path."""
    D: float
    """Start-goal C-space distance used for Proposition 3 [rad]."""
    K: int
    """Node-reachability parameter (connection attempts per node)."""
    cost_tolerance: float
    """Absolute rounding step of the cost key [rad]."""
    expansive_min_length: float
    """Edges at least this long [rad] had high expansiveness priority (D - h <= D - this);
    inf when no edge qualified."""


def visibility_scores(visibility: np.ndarray, K: int) -> np.ndarray:
    """Proposition 2 rank score per node: K - j where 0 < j < K, else 0.

    Args:
        visibility: ``(N,)`` integer j per node, 0 <= j <= K.
        K: connection attempts per node, >= 1.

    Returns:
        ``(N,)`` int64 scores.
    """
    j = np.asarray(visibility, dtype=np.int64)
    return np.where((j > 0) & (j < K), K - j, 0).astype(np.int64)


def expansive_edges(
    weights: np.ndarray,
    D: float,
    usable: np.ndarray | None = None,
    quantile: float = DEFAULT_EXPANSIVE_QUANTILE,
    fraction: float | None = None,
) -> tuple[np.ndarray, float]:
    """Proposition 3: which edges have high expansiveness priority (small D - h).

    Args:
        weights: ``(E,)`` edge lengths h [rad].
        D: start-goal distance [rad].
        usable: optional ``(E,)`` bool, the edges over which the quantile is taken.
        quantile: share of edges (by lowest rank score D - h) with high priority.
        fraction: if given, replaces the quantile rule: high priority iff
            h >= fraction * D.

    Returns:
        ``(mask, min_length)``: ``(E,)`` bool high-priority flags (False on unusable
        edges) and the length threshold [rad] (inf when no edge qualifies).
    """
    w = np.asarray(weights, dtype=np.float64)
    ok = np.ones(len(w), dtype=bool) if usable is None else np.asarray(usable, dtype=bool)
    if fraction is not None:
        min_len = float(fraction) * float(D)
    elif ok.any():
        score = D - w[ok]
        # lowest `quantile` of D - h; "lower" keeps the threshold an actual edge score
        min_len = float(D - np.quantile(score, quantile, method="lower"))
    else:
        min_len = math.inf
    mask = ok & (w >= min_len)
    if not mask.any():
        min_len = math.inf
    return mask, min_len


def rank_paths(
    paths: Sequence[Sequence[int]],
    nodes: ArrayLike,
    edges: ArrayLike,
    weights: ArrayLike,
    visibility: ArrayLike,
    K: int,
    D: float | None = None,
    *,
    cost_tolerance: float | None = None,
    expansive_quantile: float = DEFAULT_EXPANSIVE_QUANTILE,
    expansive_fraction: float | None = None,
    edge_mask: ArrayLike | None = None,
    distance: Distance | None = None,
) -> RankedPaths:
    """Algorithm 1 (ranking part): sort diverse paths by Propositions 1-3.

    Sort key per path: ``(round(cost / cost_tolerance), -visibility_score,
    -expansiveness_score, input index)``.

    Defaults and why:

    * ``cost_tolerance`` None = ``1e-3 * D`` [rad] (0.1 % of the start-goal distance;
      if D = 0, 0.1 % of the largest path cost). Cost differences that small are far
      below the collision checker's resolution (typically 1e-2 rad) and below what two
      different roadmap detours can be told apart by, so such paths are treated as
      equally long and visibility and expansiveness decide, as the paper intends;
      any larger tolerance would let Propositions 2-3 override real length
      differences. Rounding is to the nearest multiple (costs just either side of a
      bucket boundary do not tie).
    * Expansiveness threshold: an edge has high priority when its rank score D - h is
      within the lowest ``expansive_quantile`` (default 25 %, i.e. the longest quarter
      of edges) of all usable roadmap edges given here (the edges of S, Algorithm 1
      lines 18-21). A fixed fraction of D (``expansive_fraction``) is offered too, but
      on a K-nearest PRM the edges are much shorter than D, so almost no edge would
      qualify and the criterion would never break a tie; the quantile is scale-free
      and always separates long from short edges.

    Args:
        paths: node paths (start -> goal), each a sequence of vertex ids.
        nodes: ``(N, d)`` roadmap configurations [rad] (used for D when D is None).
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        weights: ``(E,)`` edge lengths [rad].
        visibility: ``(N,)`` integer j per node, successful connections out of K,
            0 <= j <= K.
        K: connection attempts per node (the paper uses 5), >= 1.
        D: start-goal C-space distance [rad] (the straight, possibly infeasible,
            s-g length). None = ``distance(nodes[p[0]], nodes[p[-1]])`` of the first
            path.
        cost_tolerance: absolute rounding step of the cost [rad], > 0; None = see above.
        expansive_quantile: share of edges with high expansiveness priority, in [0, 1].
        expansive_fraction: if given (>= 0), high priority iff h >= fraction * D instead.
        edge_mask: optional ``(E,)`` bool restricting the edges of the quantile.
        distance: broadcasting C-space metric for D; default Euclidean.

    Returns:
        :class:`RankedPaths` (empty arrays when ``paths`` is empty).

    Raises:
        RoadmapError: on invalid graph arrays, node ids out of range, or visibility of
            the wrong shape or outside [0, K].
        PlanningError: on an empty path, a path hop that is not an edge, K < 1, a
            negative or non-finite D, a non-positive cost tolerance, or a quantile
            outside [0, 1].

    Notes:
        O(E) for the edge lookup and threshold, O(sum of path lengths) for the
        scores, O(n log n) for the sort. Paper: Algorithm 1, Propositions 1-3.
    """
    x = np.asarray(nodes, dtype=np.float64)
    if x.ndim != 2:
        raise RoadmapError(f"nodes must have shape (N, d), got {x.shape}")
    g = validate_graph(len(x), edges, weights, None, edge_mask)
    if isinstance(K, bool) or not isinstance(K, (int, np.integer)) or K < 1:
        raise PlanningError(f"K must be an integer >= 1, got {K!r}")
    K = int(K)
    j = np.asarray(visibility)
    if j.shape != (g.n_nodes,) or not np.issubdtype(j.dtype, np.integer):
        raise RoadmapError(f"visibility must be an integer array of shape ({g.n_nodes},), got {j.dtype} {j.shape}")
    if g.n_nodes and (j.min() < 0 or j.max() > K):
        raise RoadmapError(f"visibility j must lie in [0, K={K}], got range [{j.min()}, {j.max()}]")
    if not 0.0 <= float(expansive_quantile) <= 1.0:
        raise PlanningError(f"expansive_quantile must be in [0, 1], got {expansive_quantile}")
    if expansive_fraction is not None and not (math.isfinite(expansive_fraction) and expansive_fraction >= 0):
        raise PlanningError(f"expansive_fraction must be None or a finite number >= 0, got {expansive_fraction}")

    plist: list[list[int]] = []
    for i, p in enumerate(paths):
        q = [validate_node(g.n_nodes, v, f"node of path {i}") for v in p]
        if not q:
            raise PlanningError(f"path {i} is empty")
        plist.append(q)

    if D is None:
        if plist:
            D = float((distance or euclidean)(x[plist[0][0]], x[plist[0][-1]]))
        else:
            D = 0.0
    D = float(D)
    if not (math.isfinite(D) and D >= 0):
        raise PlanningError(f"D must be a finite distance >= 0, got {D}")

    lookup = edge_index(g.edges)
    hops = [path_edges(p, lookup) for p in plist]
    cost = np.array([float(g.weights[h].sum()) for h in hops], dtype=np.float64)

    if cost_tolerance is None:
        scale = D if D > 0 else (float(cost.max()) if cost.size else 0.0)
        tol = DEFAULT_RELATIVE_COST_TOLERANCE * scale if scale > 0 else 1.0
    else:
        tol = float(cost_tolerance)
        if not (math.isfinite(tol) and tol > 0):
            raise PlanningError(f"cost_tolerance must be a finite number > 0, got {cost_tolerance}")

    node_score = visibility_scores(j, K)
    vis = np.array([int(node_score[p].sum()) for p in plist], dtype=np.int64)
    high, min_len = expansive_edges(g.weights, D, g.edge_mask, float(expansive_quantile), expansive_fraction)
    exp = np.array([int(high[h].sum()) for h in hops], dtype=np.int64)

    keys = [(int(math.floor(c / tol + 0.5)), -int(v), -int(e), i) for i, (c, v, e) in enumerate(zip(cost, vis, exp))]
    order = np.array(sorted(range(len(keys)), key=keys.__getitem__), dtype=np.int64)
    n_nodes = np.array([len(p) for p in plist], dtype=np.int64)
    return RankedPaths(
        order=order,
        paths=[plist[i] for i in order],
        cost=cost[order],
        visibility_score=vis[order],
        expansiveness_score=exp[order],
        n_nodes=n_nodes[order],
        n_edges=n_nodes[order] - 1,
        D=D,
        K=K,
        cost_tolerance=tol,
        expansive_min_length=min_len,
    )
