"""LazyPRM* (Bohlin & Kavraki 2000; PRM* radius of Karaman & Frazzoli 2011), the paper's
baseline [36], on our roadmap code: a blind roadmap, searched lazily, densified until the
time limit. A :class:`~mpv_planner.baselines.planners.Baseline` of
:data:`~mpv_planner.baselines.planners.BASELINES`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import PlanningError
from mpv_planner.ompl import bridge as ompl_bridge
from mpv_planner.ompl.bridge import STATUS_DNF, STATUS_INVALID, STATUS_SOLVED, PlanResult
from mpv_planner.planning.graph import arcs, arcs_csr
from mpv_planner.planning.roadmap import INVALID, UNKNOWN, VALID, kdtree_coordinates
from mpv_planner.planning.shortest_paths import csr_shortest_path_tree, path_from_predecessors

__all__ = ["LazyPRMstar", "prm_star_radius", "prm_star_k"]


def _unit_ball_volume(d: int) -> float:
    return math.pi ** (d / 2.0) / math.gamma(d / 2.0 + 1.0)


def prm_star_radius(n: int, d: int, measure: float, factor: float = 1.0) -> float:
    """PRM* connection radius of Karaman & Frazzoli (2011).

    ``r = factor * gamma * (log n / n)^(1/d)`` with
    ``gamma = 2 (1 + 1/d)^(1/d) (mu(X) / zeta_d)^(1/d)``, zeta_d the volume of the unit
    d-ball and mu(X) the volume of the space (an upper bound of mu(X_free)).

    Args:
        n: number of roadmap nodes (>= 2).
        d: dimension of the space (>= 1).
        measure: mu(X) [rad^d].
        factor: multiplier (>= 1 keeps the asymptotic optimality guarantee).

    Returns:
        The radius [rad].
    """
    gamma = 2.0 * (1.0 + 1.0 / d) ** (1.0 / d) * (measure / _unit_ball_volume(d)) ** (1.0 / d)
    n = max(int(n), 2)
    return float(factor * gamma * (math.log(n) / n) ** (1.0 / d))


def prm_star_k(n: int, d: int) -> int:
    """k-nearest PRM* neighbour count ``ceil(e (1 + 1/d) log n)`` (Karaman & Frazzoli)."""
    return max(1, int(math.ceil(math.e * (1.0 + 1.0 / d) * math.log(max(int(n), 2)))))


@dataclass(frozen=True)
class LazyPRMstar:
    """LazyPRM* on our roadmap code: build blind, search, check only what the path needs.

    The roadmap is sampled uniformly inside the current bounds of the reduced C-space
    without any collision check, and connected by the PRM* radius
    (:func:`prm_star_radius`). Dijkstra's shortest start -> goal path is then checked
    lazily: its unknown nodes in one batch, then its unknown edges in one batch
    (:meth:`CollisionChecker.motions_valid`); invalid ones leave the graph and the
    search repeats, until a path is fully valid or start and goal are disconnected.
    Then the number of samples doubles (validity marks are kept) and the search
    resumes, until the time limit.

    Attributes:
        name: baseline name reported in results.
        initial_samples: samples of the first roadmap (start and goal on top).
        radius_factor: multiplier of the PRM* radius.
        max_neighbours: cap on the neighbours per node inside the radius: None uses the
            k-PRM* count :func:`prm_star_k` (the radius alone spans the whole space in
            high dimensions, which would make the roadmap complete); 0 for no cap.
        refine: keep doubling the roadmap after the first solution until the time limit
            and return the best path (the asymptotically optimal mode); by default the
            first valid path, the shortest on its roadmap, is returned.

    Raises:
        PlanningError: non-positive ``initial_samples`` or ``radius_factor``, negative
            ``max_neighbours``.
    """

    name: str = "LazyPRMstar"
    initial_samples: int = 500
    radius_factor: float = 1.0
    max_neighbours: int | None = None
    refine: bool = False

    def __post_init__(self) -> None:
        if (
            isinstance(self.initial_samples, bool)
            or not isinstance(self.initial_samples, int)
            or self.initial_samples <= 0
        ):
            raise PlanningError(f"initial_samples must be a positive integer, got {self.initial_samples!r}")
        if not (
            isinstance(self.radius_factor, (int, float))
            and math.isfinite(self.radius_factor)
            and self.radius_factor > 0
        ):
            raise PlanningError(f"radius_factor must be a positive number, got {self.radius_factor!r}")
        if self.max_neighbours is not None and (
            isinstance(self.max_neighbours, bool) or not isinstance(self.max_neighbours, int) or self.max_neighbours < 0
        ):
            raise PlanningError(f"max_neighbours must be None or a non-negative integer, got {self.max_neighbours!r}")

    # ------------------------------------------------------------------ public
    def plan(
        self,
        checker: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan start -> goal with LazyPRM* in the checker's reduced C-space.

        Args:
            checker: collision checker of the C-space to plan in.
            start_full, goal_full: (n_full,) configurations; projected (locked joints at
                their lock values) and checked.
            time_limit: time budget [s]; checked before every expensive step (each chunk of
                neighbour queries while connecting the roadmap, building the search graph,
                every search round), so a plan returns within about one such step of it.
            seed: seed of the samples; None draws fresh entropy.

        Returns:
            A :class:`PlanResult`; ``tree_nodes`` is the number of roadmap nodes and
            ``checks`` the states checked (final verification excluded).

        Raises:
            PlanningError: invalid start or goal, bad ``time_limit`` or ``seed``.

        Notes:
            Edges are checked with the checker's own (wrapped) motion check, so the
            path is valid for :meth:`CollisionChecker.path_valid` by construction; it is
            verified once more before it is returned. Per search round: O(E) to build
            the masked CSR graph, O(E log N) Dijkstra, then one batched check.
        """
        t0 = time.perf_counter()
        ompl_bridge.check_time_seed(time_limit, seed)
        start, goal = ompl_bridge.endpoints(checker, start_full, goal_full)
        deadline = t0 + float(time_limit)
        checks0 = checker.stats.states
        cs = checker.cspace
        d = cs.reduced_dim
        lo, hi = cs.reduced_bounds()
        span = hi - lo
        measure = float(np.prod(np.where(span > 0, span, 1.0)))
        rng = np.random.default_rng(seed)

        nodes = np.stack([start, goal])  # full configurations; 0 = start, 1 = goal
        node_mark = np.array([VALID, VALID], dtype=np.int8)
        known: dict[tuple[int, int], bool] = {}
        samples = self.initial_samples
        best: np.ndarray | None = None
        best_cost = math.inf
        status = STATUS_DNF
        while True:
            have = len(nodes) - 2
            if samples > have:
                # the one step that does not check the deadline inside: O(samples * n_full)
                # numbers, far below the cost of connecting them
                Q = cs.lift(rng.uniform(lo, hi, size=(samples - have, d)))
                nodes = np.vstack([nodes, Q])
                node_mark = np.concatenate([node_mark, np.full(len(Q), UNKNOWN, dtype=np.int8)])
            found = self._search(checker, nodes, node_mark, known, d, measure, deadline)
            if found is not None:
                cost = float(cs.path_length(nodes[found]))
                if cost < best_cost:
                    best, best_cost = nodes[found].copy(), cost
                if not self.refine:
                    break
            if time.perf_counter() >= deadline:
                break
            samples *= 2
        checks = checker.stats.states - checks0
        if best is None:
            return PlanResult.failed(
                cs,
                time.perf_counter() - t0,
                self.name,
                status,
                len(nodes),
                checks,
                f"no valid path within {time_limit} s on {len(nodes)} roadmap nodes",
            )
        if not checker.path_valid(best):
            return PlanResult.failed(
                cs, time.perf_counter() - t0, self.name, STATUS_INVALID, len(nodes), checks, "path failed path_valid"
            )
        return PlanResult(
            True,
            best,
            cs.project(best),
            time.perf_counter() - t0,
            self.name,
            STATUS_SOLVED,
            len(nodes),
            best_cost,
            checks,
        )

    def replan(
        self,
        checker_changed: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from scratch (a new blind roadmap) in the changed C-space; see :meth:`plan`."""
        return self.plan(checker_changed, start_full, goal_full, time_limit, seed)

    # ------------------------------------------------------------------ internals
    def connections(
        self, checker: CollisionChecker, nodes: np.ndarray, d: int, measure: float, deadline: float = math.inf
    ) -> np.ndarray | None:
        """Roadmap edges (E, 2), i < j, sorted: pairs within the PRM* radius (capped).

        The start-goal pair (0, 1) is always an edge, so a valid straight line is found
        first (as :func:`mpv_planner.ompl.bridge.plan` does for the OMPL planners).

        Args:
            checker: its C-space gives the metric (continuous joints periodic).
            nodes: (N, n_full) full configurations; node 0 is the start, node 1 the goal.
            d: dimension of the reduced space.
            measure: its volume mu(X).
            deadline: ``time.perf_counter()`` value after which the neighbour queries stop
                (checked between chunks of :data:`_QUERY_CHUNK` nodes).

        Returns:
            Unique sorted node pairs, or None when the deadline passed first.
        """
        N = len(nodes)
        r = prm_star_radius(N, d, measure, self.radius_factor)
        X, box = kdtree_coordinates(checker.cspace, nodes)
        tree = cKDTree(X, boxsize=box)
        cap = prm_star_k(N, d) if self.max_neighbours is None else self.max_neighbours
        chunks = [np.zeros((0, 2), dtype=np.int64), np.array([[0, 1]], dtype=np.int64)]
        for lo in range(0, N, _QUERY_CHUNK):
            if time.perf_counter() >= deadline:
                return None
            idx = np.arange(lo, min(lo + _QUERY_CHUNK, N))
            if cap == 0 or cap >= N - 1:
                near = tree.query_ball_point(X[idx], r)
                src = np.repeat(idx, [len(n) for n in near])
                dst = np.fromiter((j for n in near for j in n), dtype=np.int64, count=len(src))
            else:
                _, nbr = tree.query(X[idx], k=cap + 1, distance_upper_bound=r)
                src = np.repeat(idx, cap + 1)
                dst = nbr.reshape(-1).astype(np.int64)
            ok = (dst < N) & (dst != src)
            chunks.append(np.stack([np.minimum(src[ok], dst[ok]), np.maximum(src[ok], dst[ok])], axis=1))
        return np.unique(np.vstack(chunks), axis=0)

    def _search(self, checker, nodes, node_mark, known, d, measure, deadline) -> list[int] | None:
        """Lazy shortest-path rounds on the current roadmap; a valid node path or None."""
        cs = checker.cspace
        N = len(nodes)
        E = self.connections(checker, nodes, d, measure, deadline)
        if E is None:
            return None
        keys = E[:, 0] * N + E[:, 1]
        edge_mark = np.full(len(E), UNKNOWN, dtype=np.int8)
        if known and len(E):
            kk = np.array([i * N + j for i, j in known], dtype=np.int64)
            kv = np.array(list(known.values()), dtype=bool)
            pos = np.searchsorted(keys, kk)
            hit = (pos < len(keys)) & (keys[np.minimum(pos, len(keys) - 1)] == kk)
            edge_mark[pos[hit]] = np.where(kv[hit], VALID, INVALID)
        weights = cs.distance(nodes[E[:, 0]], nodes[E[:, 1]]) if len(E) else np.zeros(0)
        if time.perf_counter() >= deadline:
            return None
        skeleton = arcs(N, E, weights)
        while time.perf_counter() < deadline:
            graph = arcs_csr(skeleton, node_mark != INVALID, edge_mark != INVALID)
            tree = csr_shortest_path_tree(graph, 0)
            path = path_from_predecessors(tree.predecessors, 0, 1)
            if path is None:
                return None
            p = np.asarray(path, dtype=np.int64)
            todo = p[node_mark[p] == UNKNOWN]
            if todo.size:
                ok = checker.are_valid(nodes[todo])
                node_mark[todo] = np.where(ok, VALID, INVALID)
                if not ok.all():
                    continue
            a, b = np.minimum(p[:-1], p[1:]), np.maximum(p[:-1], p[1:])
            eid = np.searchsorted(keys, a * N + b)
            todo_e = eid[edge_mark[eid] == UNKNOWN]
            if todo_e.size:
                ok = checker.motions_valid(nodes[E[todo_e, 0]], nodes[E[todo_e, 1]])
                edge_mark[todo_e] = np.where(ok, VALID, INVALID)
                for e, v in zip(todo_e.tolist(), ok.tolist()):
                    known[(int(E[e, 0]), int(E[e, 1]))] = bool(v)
                if not ok.all():
                    continue
            return path
        return None


_QUERY_CHUNK = 2048
"""Nodes per neighbour query between two deadline checks while connecting the roadmap."""
