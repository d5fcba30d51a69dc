"""What a ranking built: :class:`RankResult`, its sizes, costs and timings, and the
shortfall of a ranking with fewer paths than asked for.

:meth:`MPVPlanner.rank <mpv_planner.planning.planner.MPVPlanner.rank>` and
:meth:`~mpv_planner.planning.planner.MPVPlanner.load` return one; the node's ``~/rank``
service and the bench report it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.connection import Connection
from mpv_planner.planning.diverse import DiversePaths
from mpv_planner.planning.ranking import RankedPaths
from mpv_planner.planning.roadmap import Roadmap

__all__ = ["RankResult", "rank_result", "shortfall_reason"]


@dataclass(frozen=True)
class RankResult:
    """What :meth:`MPVPlanner.rank` built and how long it took."""

    roadmap_nodes: int
    """Nodes of the PRM roadmap G (start and goal included)."""
    roadmap_edges: int
    """Valid edges of G."""
    topology_nodes: int
    """Vertices left by the strong collapse (T)."""
    critical_points: int
    """Persistent local minima of the Morse function (M)."""
    diverse_paths: int
    """Coarsely diverse paths found (|P|)."""
    ranked_paths: int
    """Ranked paths (|R|)."""
    initial_cost: float
    """Cost of the active path, the top-ranked path as the robot follows it (shortened
    when ``ranking.shorten`` is on) [rad]."""
    initial_nodes: int
    """Vertices of the active path."""
    raw_initial_cost: float
    """Cost of the top-ranked roadmap path [rad] (Table I)."""
    raw_initial_nodes: int
    """Nodes of the top-ranked roadmap path (Table I)."""
    cost_range: tuple[float, float]
    """Min and max cost over the ranked roadmap paths [rad] (Table I)."""
    nodes_range: tuple[int, int]
    """Min and max nodes over the ranked roadmap paths (Table I)."""
    edges_range: tuple[int, int]
    """Min and max edges over the ranked roadmap paths (Table I)."""
    shortened_cost_range: tuple[float, float]
    """Min and max cost over the ranked paths as the robot would follow them [rad]."""
    shortened_nodes_range: tuple[int, int]
    """Min and max vertices over the ranked paths as the robot would follow them."""
    tau: float
    """Fréchet threshold the diverse paths were kept by [rad]; the shortened paths stay
    distinct by it (:func:`~mpv_planner.planning.path_shortening.distinct_versions`)."""
    shortened_paths: int
    """Ranked paths that keep a shortened version (the others keep their roadmap path:
    shortening off, out of time, or every shortened version too close to another path)."""
    roadmap_time_s: float
    """Roadmap construction [s]."""
    topology_time_s: float
    """Strong collapse, clearance and critical points [s]."""
    diverse_time_s: float
    """Diverse path extraction [s]."""
    ranking_time_s: float
    """Algorithm 1 ranking [s]."""
    shortening_time_s: float
    """Shortening of the ranked paths [s] (0 when off or loaded)."""
    time_s: float
    """Total [s]."""
    checks: int
    """States checked by the collision checker."""
    from_cache: bool = False
    """Whether the ranking was loaded from a saved file."""
    requested_paths: int = 0
    """Ranked paths asked for (the setting ``ranking.max_paths``, n)."""
    shortfall: str = ""
    """Why fewer than ``requested_paths`` paths were ranked; empty when not fewer."""
    connection: str = "roadmap"
    """What connected start and goal: ``"roadmap"`` (as built), ``"growth"`` or
    ``"planner"`` (the fallback planner's path joined the roadmap;
    :mod:`mpv_planner.planning.connection`)."""
    growth_steps: int = 0
    """Roadmap growth steps taken while start and goal were unconnected."""
    planner_time_s: float = 0.0
    """Time of the fallback planner call that connected start and goal [s]; 0 when none."""
    inserted_nodes: int = 0
    """Roadmap nodes added from the planner's path and sampled about it."""

    def as_dict(self) -> dict:
        """Fields as a JSON-ready dict."""
        from dataclasses import asdict

        d = asdict(self)
        d["cost_range"] = list(self.cost_range)
        d["nodes_range"] = list(self.nodes_range)
        d["edges_range"] = list(self.edges_range)
        d["shortened_cost_range"] = list(self.shortened_cost_range)
        d["shortened_nodes_range"] = list(self.shortened_nodes_range)
        return d


def shortfall_reason(diverse: DiversePaths, asked: int, connection: Connection) -> str:
    """Why the diverse-path step found fewer than ``asked`` paths, in words."""
    why = (
        f"{len(diverse.paths)} of {asked} paths: the roadmap holds no more paths that differ by the "
        f"Fréchet threshold tau = {diverse.tau:.3f} rad ({diverse.candidates_tried} candidates tried, "
        f"{diverse.rejected} too close to a kept one)"
    )
    if connection.how == "planner":
        why += "; start and goal are joined only through the fallback planner's passage"
    return why


def rank_result(
    roadmap: Roadmap,
    ranked: RankedPaths,
    followed: Sequence[np.ndarray],
    cspace: ConfigurationSpace,
    shortened: int,
    tau: float,
    **fields: float | int | bool | str,
) -> RankResult:
    """The :class:`RankResult` of a ranking: the sizes and costs of its roadmap, its
    ranked roadmap paths and the paths the robot follows (``followed``, in ``cspace``'s
    metric), with the timings and counts ``fields``."""
    cs, costs = cspace, ranked.cost
    cost = np.array([cs.path_length(p) for p in followed])
    nodes = np.array([len(p) for p in followed])
    return RankResult(
        roadmap_nodes=roadmap.n_nodes,
        roadmap_edges=roadmap.n_edges,
        ranked_paths=len(ranked.paths),
        initial_cost=float(cost[0]),
        initial_nodes=int(nodes[0]),
        raw_initial_cost=float(costs[0]),
        raw_initial_nodes=int(ranked.n_nodes[0]),
        cost_range=(float(costs.min()), float(costs.max())),
        nodes_range=(int(ranked.n_nodes.min()), int(ranked.n_nodes.max())),
        edges_range=(int(ranked.n_edges.min()), int(ranked.n_edges.max())),
        shortened_cost_range=(float(cost.min()), float(cost.max())),
        shortened_nodes_range=(int(nodes.min()), int(nodes.max())),
        tau=float(tau),
        shortened_paths=shortened,
        **fields,  # type: ignore[arg-type]
    )
