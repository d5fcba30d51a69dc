"""Connecting start and goal in the roadmap before ranking: growth, then a planner's path.

A PRM of a fixed size misses narrow passages (a shelf, a cage, a box opening): start
and goal end up in different connected components, and there is nothing to rank. A
complete planner solves such a problem in well under a second, so ranking never gives
up while one can:

1. **Growth.** While start and goal are unconnected, the roadmap grows by
   ``roadmap.samples / 2`` nodes per step (drawn by the mix ``roadmap.sampler``) until
   a quarter of ``ranking.time_limit`` has passed since ranking began (the build counts).
2. **Planner.** The fallback planner (``fallback.planner``, through
   :func:`mpv_planner.ompl.bridge.plan_between`) plans from the start's component to
   the goal's: its trees grow from the start and the component's nodes nearest the
   goal, towards the goal and the goal component's nodes nearest the start, with the
   rest of the budget.
3. **Insertion.** The planner's states become roadmap nodes, each connected to its K
   nearest nodes like any sample (so it has a visibility j), and its motions become
   edges, each checked again at the checker's resolution: the roadmap's own validity
   guarantee for every edge.
4. **Growth about the path.** ``ranking.path_samples`` Gaussian samples about the path
   (:func:`~mpv_planner.planning.sampling.samples_near`) join the roadmap, so the
   diverse-path step finds alternatives in the passage the planner found, not only
   the planner's own path.

The outcome says which step connected them; when none did, ranking fails naming the
budget and what the planner reported.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import connected_components

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import PlanningError, RoadmapError
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.graph import csr_graph
from mpv_planner.planning.roadmap import Roadmap
from mpv_planner.planning.sampling import SamplerMix, samples_near

__all__ = ["GROWTH_SHARE", "Connection", "components", "connect_start_goal", "insert_path", "planner_range"]

GROWTH_SHARE = 0.25
"""Share of ``ranking.time_limit`` after which growth stops and the planner is called."""
_MAX_SEEDS = 256
"""Most nodes of each component offered to the planner (nearest the other end first)."""
_RANGE_STEPS = 10
"""Planner range when ``fallback.range`` is None: this many checker resolutions."""
_SAME = 1e-9
"""Planner states closer than this to the previous one [rad] are merged."""


@dataclass(frozen=True)
class Connection:
    """How start and goal came to be connected in the roadmap."""

    how: str
    """``"roadmap"`` (as built), ``"growth"`` or ``"planner"``."""
    growth_steps: int
    """Growth steps taken."""
    planner_time_s: float
    """Time of the planner call [s]; 0 when it was not called."""
    inserted_nodes: int
    """Nodes added from the planner's path and about it."""
    message: str
    """What happened, in words."""


def components(roadmap: Roadmap) -> np.ndarray:
    """``(N,)`` connected-component label of every node."""
    graph = csr_graph(roadmap.n_nodes, roadmap.edges, np.maximum(roadmap.lengths, 1e-12))
    return connected_components(graph, directed=False)[1]


def planner_range(checker: CollisionChecker, setting: float | None) -> float:
    """Tree extension length [rad]: the setting, or when it is None ``_RANGE_STEPS``
    checker resolutions (at most a fifth of the reduced space's diagonal, OMPL's default)."""
    if setting is not None:
        return float(setting)
    lo, hi = checker.cspace.reduced_bounds()
    extent = float(np.linalg.norm(hi - lo)) if len(lo) else 1.0
    res = checker.resolution
    return float(min(_RANGE_STEPS * res, 0.2 * extent)) or res


def insert_path(roadmap: Roadmap, checker: CollisionChecker, path: np.ndarray, first: int, last: int) -> int:
    """Insert a valid path from node ``first`` to node ``last`` as nodes and edges.

    Args:
        roadmap: the roadmap (its C-space is the checker's).
        checker: collision checker of the roadmap's C-space.
        path: ``(m, n)`` full configurations; ``path[0]`` is node ``first``'s
            configuration and ``path[-1]`` node ``last``'s; every state valid.
        first, last: the roadmap nodes the path joins.

    Returns:
        Nodes added.

    Raises:
        RoadmapError: a motion of the path fails the check at the checker's resolution.

    Notes:
        One K-nearest connection batch for the new nodes and one motion batch for the
        path's own motions (:meth:`Roadmap.add_nodes`).
    """
    cs = checker.cspace
    inner = np.asarray(path[1:-1], dtype=float)
    if len(inner):
        keep = np.concatenate([[True], cs.distance(inner[1:], inner[:-1]) > _SAME])
        inner = inner[keep]
    ids = np.concatenate([[first], roadmap.n_nodes + np.arange(len(inner)), [last]]).astype(np.int64)
    hops = np.stack([ids[:-1], ids[1:]], axis=1)
    hops = hops[hops[:, 0] != hops[:, 1]]
    roadmap.add_nodes(checker, inner, edges=hops)
    return len(inner)


def _seeds(roadmap: Roadmap, cs, members: np.ndarray, toward: np.ndarray) -> np.ndarray:
    order = np.argsort(cs.distance(roadmap.nodes[members], toward), kind="stable")
    return members[order[:_MAX_SEEDS]]


def connect_start_goal(roadmap: Roadmap, checker: CollisionChecker, settings: PlannerSettings, t0: float) -> Connection:
    """Grow the roadmap, then plan and insert a path, until start and goal are connected.

    Args:
        roadmap: the built roadmap (nodes ``roadmap.start`` and ``roadmap.goal``).
        checker: collision checker of the roadmap's C-space.
        settings: ``seed``, ``roadmap.samples``, ``roadmap.sampler``,
            ``roadmap.sampler_sigma``, ``ranking.time_limit``, ``ranking.path_samples``,
            ``fallback.planner`` and ``fallback.range`` are read.
        t0: when ranking began (:func:`time.perf_counter`); the budget counts from it.

    Returns:
        A :class:`Connection`.

    Raises:
        PlanningError: start and goal still unconnected: the planner found no path in
            the budget (the message names the budget, the components and its status).
        RoadmapError: growth found too few valid samples.

    Notes:
        Growth: O(samples · K · L / resolution) states per step. The planner: one OMPL
        query through Python callbacks, plus one state check per seed.
    """
    from mpv_planner.ompl.bridge import plan_between

    s, rs, ks, fs = settings, settings.roadmap, settings.ranking, settings.fallback
    a, b = roadmap.start, roadmap.goal
    labels = components(roadmap)
    if labels[a] == labels[b]:
        return Connection("roadmap", 0, 0.0, 0, "the roadmap connects start and goal")
    mix = SamplerMix(rs.sampler, rs.sampler_sigma)
    deadline = t0 + ks.time_limit
    steps = 0
    while time.perf_counter() < t0 + GROWTH_SHARE * ks.time_limit:
        steps += 1
        roadmap.grow(checker, max(1, rs.samples // 2), seed=s.seed + 7919 * steps, sampler=mix)
        labels = components(roadmap)
        if labels[a] == labels[b]:
            return Connection("growth", steps, 0.0, 0, f"{steps} growth steps connected start and goal")
    cs = checker.cspace
    sa = _seeds(roadmap, cs, np.flatnonzero(labels == labels[a]), roadmap.nodes[b])
    sb = _seeds(roadmap, cs, np.flatnonzero(labels == labels[b]), roadmap.nodes[a])
    sa = np.concatenate([[a], sa[sa != a]])
    sb = np.concatenate([[b], sb[sb != b]])
    left = deadline - time.perf_counter()
    where = (
        f"start and goal are not connected in the roadmap ({roadmap.n_nodes} nodes after {steps} growth steps; "
        f"components of {int((labels == labels[a]).sum())} and {int((labels == labels[b]).sum())} nodes)"
    )
    if left <= 0:
        raise PlanningError(f"cannot rank: {where}, and ranking.time_limit {ks.time_limit} s left no time to plan")
    t1 = time.perf_counter()
    res = plan_between(
        checker,
        roadmap.nodes[sa],
        roadmap.nodes[sb],
        planner=fs.planner,
        time_limit=left,
        seed=s.seed,
        range=planner_range(checker, fs.range),
    )
    planner_time = time.perf_counter() - t1
    if not res.result.success:
        raise PlanningError(
            f"cannot rank: {where}, and {fs.planner} found no path between their components "
            f"in {left:.2f} s of ranking.time_limit {ks.time_limit} s ({res.result.status}"
            f"{': ' + res.result.message if res.result.message else ''})"
        )
    first, last = int(sa[res.start_index]), int(sb[res.goal_index])
    path = res.result.path
    try:
        added = insert_path(roadmap, checker, path, first, last)
    except RoadmapError as e:
        raise PlanningError(f"cannot rank: the {fs.planner} path could not join the roadmap: {e}") from e
    if ks.path_samples:
        rng = np.random.default_rng(s.seed + 104729)
        near = samples_near(checker, rng, path, ks.path_samples, rs.sampler_sigma)
        roadmap.add_nodes(checker, near)
        added += len(near)
    return Connection(
        "planner",
        steps,
        planner_time,
        added,
        f"{fs.planner} joined the start's component ({sa.size} seeds) to the goal's ({sb.size} seeds) "
        f"in {planner_time:.2f} s after {steps} growth steps",
    )
