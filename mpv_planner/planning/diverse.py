"""Coarsely diverse start -> goal paths (GetPath of [15]; docs/design.md, "Coarsely diverse paths").

Candidates, in this order:

1. the shortest path s -> g;
2. for each critical point c (in the given order, normally by f): SP(s, c) + SP(c, g),
   loops removed;
3. Voss-style ball avoidance: block the roadmap nodes inside a ball centred on a node
   of a kept path and search again.

A candidate is kept when its discrete Fréchet distance (on node coordinates) to every
kept path exceeds ``tau``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from mpv_planner.errors import ConfigurationError, PlanningError, RoadmapError
from mpv_planner.kernels import search
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.graph import arcs, arcs_csr, validate_graph, validate_node
from mpv_planner.planning.shortest_paths import csr_shortest_path_tree, path_from_predecessors

__all__ = [
    "Distance",
    "euclidean",
    "pairwise_distances",
    "discrete_frechet",
    "remove_loops",
    "DiverseSettings",
    "DiversePaths",
    "coarsely_diverse_paths",
]

Distance = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""``distance(a, b)``: C-space distance, broadcasting over leading axes [rad or m]."""

_MAX_BLOCK = 1 << 22
"""Max elements of one (rows, |Q|, d) difference block when building distance matrices."""


def euclidean(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance over the last axis, broadcasting over leading axes."""
    return np.linalg.norm(np.asarray(b, dtype=float) - np.asarray(a, dtype=float), axis=-1)


def _polyline(P: ArrayLike, what: str) -> np.ndarray:
    x = np.asarray(P, dtype=np.float64)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or len(x) == 0:
        raise ConfigurationError(f"{what} must be a non-empty (L, d) array of configurations, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ConfigurationError(f"{what} contains NaN or infinite coordinates")
    return x


def pairwise_distances(P: np.ndarray, Q: np.ndarray, distance: Distance | None = None) -> np.ndarray:
    """``(|P|, |Q|)`` matrix of distances between the rows of P and Q.

    Args:
        P: ``(m, d)`` configurations.
        Q: ``(n, d)`` configurations.
        distance: broadcasting metric; default Euclidean.

    Returns:
        ``(m, n)`` float64 distances [rad or m].

    Notes:
        Vectorised in row blocks so that the broadcast ``(rows, n, d)`` intermediate
        stays below about 4 M elements.
    """
    dist = distance or euclidean
    m, n = len(P), len(Q)
    rows = max(1, _MAX_BLOCK // max(1, n * P.shape[1]))
    if rows >= m:
        return np.asarray(dist(P[:, None, :], Q[None, :, :]), dtype=np.float64).reshape(m, n)
    out = np.empty((m, n))
    for i in range(0, m, rows):
        out[i : i + rows] = dist(P[i : i + rows, None, :], Q[None, :, :])
    return out


def discrete_frechet(P: ArrayLike, Q: ArrayLike, wrap: ArrayLike | None = None) -> float:
    """Discrete Fréchet distance between two polygonal paths (Eiter & Mannila).

    ``ca(i, j) = max(d(P_i, Q_j), min(ca(i-1, j), ca(i-1, j-1), ca(i, j-1)))`` with
    ``ca(0, 0) = d(P_0, Q_0)``; the result is ``ca(m-1, n-1)``. ``d`` is the Euclidean
    distance with the ``wrap`` coordinates along the shorter arc: the C-space metric
    (:meth:`ConfigurationSpace.distance` with ``wrap = cspace.continuous``).

    Args:
        P: ``(m, d)`` configurations (a 1-D array is read as m scalars).
        Q: ``(n, d)`` configurations, same d.
        wrap: ``(d,)`` bool, the coordinates measured along the shorter arc
            (continuous joints); None: none (Euclidean).

    Returns:
        The distance [rad or m].

    Raises:
        ConfigurationError: on empty paths, NaN, or mismatched dimensions.

    Notes:
        O(mnd) time, O(n) memory: the compiled kernel
        (:func:`mpv_planner.kernels.search.discrete_frechet`), the one implementation
        of the recursion, which the recovery's and the shortening's Fréchet distances
        (:mod:`mpv_planner.planning.distances`) call too.
    """
    p = _polyline(P, "P")
    q = _polyline(Q, "Q")
    if p.shape[1] != q.shape[1]:
        raise ConfigurationError(f"P and Q must have the same dimension, got {p.shape[1]} and {q.shape[1]}")
    w = np.zeros(p.shape[1], dtype=bool) if wrap is None else np.asarray(wrap, dtype=bool)
    if w.shape != (p.shape[1],):
        raise ConfigurationError(f"wrap must have one flag per coordinate ({p.shape[1]}), got shape {w.shape}")
    return float(search.discrete_frechet(np.ascontiguousarray(p), np.ascontiguousarray(q), w))


def remove_loops(path: Sequence[int]) -> list[int]:
    """Cut cycles out of a node path.

    Scanning left to right, whenever a node reappears the part between its two
    occurrences (the loop) is removed, keeping the first occurrence.

    Args:
        path: node ids.

    Returns:
        A simple path (no repeated node) with the same first and last node, and a
        subsequence of ``path``.

    Notes:
        O(L) amortised (each node is pushed and popped at most once).
    """
    out: list[int] = []
    where: dict[int, int] = {}
    for v in path:
        v = int(v)
        pos = where.get(v)
        if pos is not None:
            for w in out[pos + 1 :]:
                del where[w]
            del out[pos + 1 :]
        else:
            where[v] = len(out)
            out.append(v)
    return out


@dataclass(frozen=True)
class DiverseSettings:
    """Parameters of :func:`coarsely_diverse_paths`.

    Raises:
        PlanningError: on a non-positive ``max_paths``, negative or non-finite ``tau``
            or ``ball_radius``, or negative ``ball_attempts``.
    """

    max_paths: int = 20
    """n, the maximum number of paths returned."""
    tau: float | None = None
    """Fréchet threshold [rad]: a candidate is kept when its discrete Fréchet distance to
    every kept path is > tau. None = ``max(0.1 * D, median usable edge length)`` where D
    is the start-goal distance: 10 % of the query's scale, but never less than one
    typical roadmap edge, because paths that differ by swapping a single roadmap node
    are one edge length apart and are not *coarsely* diverse."""
    ball_radius: float | None = None
    """Radius of the avoidance balls [rad]. None = tau: the smallest radius that
    guarantees that the re-searched path is more than tau (Fréchet) away from the path
    the ball was placed on (the ball centre, a node of that path, must be matched to a
    node outside the ball)."""
    ball_attempts: int | None = None
    """Maximum number of ball placements (each one or two re-searches). None = 4 * n."""
    seed: int = 0
    """Seed of the random choice of ball centres."""

    def __post_init__(self) -> None:
        if isinstance(self.max_paths, bool) or not isinstance(self.max_paths, (int, np.integer)) or self.max_paths < 1:
            raise PlanningError(f"max_paths must be an integer >= 1, got {self.max_paths!r}")
        for name in ("tau", "ball_radius"):
            v = getattr(self, name)
            if v is not None and not (
                isinstance(v, (int, float, np.floating, np.integer)) and math.isfinite(v) and v >= 0
            ):
                raise PlanningError(f"{name} must be None or a finite number >= 0, got {v!r}")
        if self.ball_radius is not None and self.ball_radius == 0:
            raise PlanningError("ball_radius must be > 0")
        a = self.ball_attempts
        if a is not None and (isinstance(a, bool) or not isinstance(a, (int, np.integer)) or a < 0):
            raise PlanningError(f"ball_attempts must be None or an integer >= 0, got {a!r}")

    def resolved(self, start_goal_distance: float, median_edge: float) -> tuple[float, float, int]:
        """Concrete ``(tau, ball_radius, ball_attempts)`` for one query.

        Args:
            start_goal_distance: D, C-space distance between start and goal [rad].
            median_edge: median length of the usable roadmap edges [rad].

        Returns:
            ``(tau [rad], ball_radius [rad], ball_attempts)``.
        """
        tau = float(self.tau) if self.tau is not None else max(0.1 * float(start_goal_distance), float(median_edge))
        radius = float(self.ball_radius) if self.ball_radius is not None else tau
        if radius <= 0:
            radius = max(float(median_edge), 1e-12)
        attempts = int(self.ball_attempts) if self.ball_attempts is not None else 4 * int(self.max_paths)
        return tau, radius, attempts


class DiversePaths(NamedTuple):
    """Result of :func:`coarsely_diverse_paths`."""

    paths: list[list[int]]
    """Kept node paths start -> goal, simple, in the order they were found."""
    sources: list[str]
    """Per path, where it came from: ``"shortest"``, ``"critical"`` or ``"ball"``."""
    candidates_tried: int
    """Candidate paths tested against the Fréchet filter (the shortest path included)."""
    rejected: int
    """Candidates rejected as too close (Fréchet <= tau) to a kept path."""
    tau: float
    """Fréchet threshold actually used [rad]."""
    ball_radius: float
    """Ball-avoidance radius actually used [rad]."""


def coarsely_diverse_paths(
    nodes: ArrayLike,
    edges: ArrayLike,
    weights: ArrayLike,
    start: int,
    goal: int,
    critical: ArrayLike = (),
    settings: DiverseSettings | None = None,
    cspace: ConfigurationSpace | None = None,
    node_mask: ArrayLike | None = None,
    edge_mask: ArrayLike | None = None,
) -> DiversePaths:
    """GetPath [15]: up to n coarsely diverse start -> goal paths through the roadmap.

    1. The shortest path s -> g.
    2. For each critical point c in the given order: SP(s, c) + SP(c, g) from the two
       shortest-path trees rooted at s and at g (each computed once), loops removed.
    3. While fewer than n paths are kept and attempts remain: pick a kept path round
       robin (skipping paths without interior nodes), a uniformly random interior node
       of it (seeded), mask every roadmap node within ``ball_radius`` of that node
       (never start or goal) and search again. Masks **accumulate** over attempts, so
       each new path avoids a ball on many kept paths at once (hence is far from all of
       them); when the accumulated balls disconnect s from g, the accumulation restarts
       from this ball alone.

    Every candidate (a step-1, 2 or 3 path) is kept when its discrete Fréchet distance
    on node coordinates to every kept path exceeds tau; exact duplicates are rejected
    without computing it.

    Args:
        nodes: ``(N, d)`` roadmap configurations [rad].
        edges: ``(E, 2)`` integer endpoints, undirected, each edge once.
        weights: ``(E,)`` edge lengths [rad].
        start: start vertex s.
        goal: goal vertex g.
        critical: critical vertex ids in the order to try (e.g.
            ``CriticalPoints.indices``, sorted by f; an object with an ``indices``
            attribute is accepted). Masked or unreachable ones are skipped.
        settings: :class:`DiverseSettings`; default ``DiverseSettings()``.
        cspace: the C-space of the nodes, whose metric (:meth:`ConfigurationSpace.distance`,
            continuous joints along the shorter arc) the balls, the start-goal
            distance and the Fréchet test measure with; None: Euclidean.
        node_mask: optional ``(N,)`` bool, True = usable.
        edge_mask: optional ``(E,)`` bool, True = usable.

    Returns:
        :class:`DiversePaths` with between 1 and n paths (fewer than n when the
        candidates run out).

    Raises:
        RoadmapError: on invalid graph arrays or critical ids out of range.
        ConfigurationError: on bad node coordinates.
        PlanningError: when start or goal is out of range or masked, or start and goal
            are not connected in the (masked) roadmap.

    Notes:
        Two Dijkstra runs for steps 1-2, O(E log N); O(|path|) per critical point.
        Each ball attempt costs O(N d) for the ball, O(E) to rebuild the masked CSR and
        O(E log N) for Dijkstra. Each Fréchet test is O(L^2) on path lengths L,
        against up to n kept paths. Paper: Algorithm 1 lines 4-10 (GetPath, [15]).
    """
    cfg = settings or DiverseSettings()
    dist_fn = euclidean if cspace is None else cspace.distance
    wrap = None if cspace is None else cspace.continuous
    x = np.asarray(nodes, dtype=np.float64)
    if x.ndim != 2:
        raise ConfigurationError(f"nodes must have shape (N, d), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ConfigurationError("nodes contain NaN or infinite coordinates")
    g = validate_graph(len(x), edges, weights, node_mask, edge_mask)
    try:
        s = validate_node(g.n_nodes, start, "start")
        t = validate_node(g.n_nodes, goal, "goal")
    except RoadmapError as exc:  # an invalid start or goal is a bad planning request
        raise PlanningError(str(exc)) from None
    for v, name in ((s, "start"), (t, "goal")):
        if not g.node_mask[v]:
            raise PlanningError(f"{name} node {v} is masked (not usable)")
    crit_src = getattr(critical, "indices", critical)
    crit = [validate_node(g.n_nodes, c, "critical point") for c in np.asarray(crit_src).reshape(-1).tolist()]

    base = arcs(g.n_nodes, g.edges, g.weights)
    graph = arcs_csr(base, edge_mask=g.edge_mask)
    tree_s = csr_shortest_path_tree(graph, s)
    if not np.isfinite(tree_s.dist[t]):
        raise PlanningError(f"start {s} and goal {t} are not connected in the roadmap")
    tree_g = csr_shortest_path_tree(graph, t)

    usable_w = g.weights[g.edge_mask]
    median_edge = float(np.median(usable_w)) if usable_w.size else 0.0
    D = float(dist_fn(x[s], x[t]))
    tau, radius, max_attempts = cfg.resolved(D, median_edge)
    n_max = int(cfg.max_paths)

    kept: list[list[int]] = []
    kept_xy: list[np.ndarray] = []
    sources: list[str] = []
    seen: set[tuple[int, ...]] = set()
    tried = 0
    rejected = 0

    def offer(path: list[int], source: str) -> None:
        nonlocal tried, rejected
        tried += 1
        key = tuple(path)
        xy = x[path]
        if key in seen or any(discrete_frechet(xy, k, wrap) <= tau for k in kept_xy):
            rejected += 1
            seen.add(key)
            return
        seen.add(key)
        kept.append(path)
        kept_xy.append(xy)
        sources.append(source)

    sp = path_from_predecessors(tree_s.predecessors, s, t)
    if sp is None:  # cannot happen: dist[t] is finite
        raise PlanningError(f"no path from start {s} to goal {t} in the shortest-path tree")
    offer(sp, "shortest")

    for c in crit:
        if len(kept) >= n_max:
            break
        if not (np.isfinite(tree_s.dist[c]) and np.isfinite(tree_g.dist[c])):
            continue
        head = path_from_predecessors(tree_s.predecessors, s, c)
        tail = path_from_predecessors(tree_g.predecessors, t, c)  # t ... c
        if head is None or tail is None:
            continue
        offer(remove_loops(head + tail[::-1][1:]), "critical")

    rng = np.random.default_rng(cfg.seed)
    accumulated = np.ones(g.n_nodes, dtype=bool)
    turn = 0
    attempts = 0
    while len(kept) < n_max and attempts < max_attempts:
        host = None
        for _ in range(len(kept)):
            cand = kept[turn % len(kept)]
            turn += 1
            if len(cand) > 2:
                host = cand
                break
        if host is None:
            break  # no kept path has an interior node to place a ball on
        attempts += 1
        centre = host[int(rng.integers(1, len(host) - 1))]
        ball = np.asarray(dist_fn(x, x[centre]), dtype=np.float64) <= radius
        ball[s] = False
        ball[t] = False
        path = None
        trials = [accumulated & ~ball] if accumulated.all() else [accumulated & ~ball, ~ball]
        for trial in trials:
            tree = csr_shortest_path_tree(arcs_csr(base, g.node_mask & trial, g.edge_mask), s)
            if np.isfinite(tree.dist[t]):
                path = path_from_predecessors(tree.predecessors, s, t)
                accumulated = trial
                break
        if path is None:
            accumulated = np.ones(g.n_nodes, dtype=bool)
            continue
        offer(path, "ball")

    return DiversePaths(kept, sources, tried, rejected, tau, radius)
