"""Baseline planners of the paper's Section VI behind one interface.

The paper compares MPV recovery against LazyPRM* [36], RRT*-Connect [7] and Informed
RRT*-Connect [8]. OMPL 2.0's Python bindings have no LazyPRM*, no RRT*-Connect and no
Informed RRT*-Connect, so:

* ``LazyPRMstar`` is our own (:class:`~mpv_planner.baselines.lazy_prm_star.LazyPRMstar`),
  on the roadmap code's periodic k-d tree and the graph module's Dijkstra;
* ``AORRTC`` (asymptotically optimal RRT-Connect, OMPL) is the closest counterpart of
  RRT*-Connect, ``InformedRRTstar`` (OMPL) of Informed RRT*-Connect;
* ``RRTConnect``, ``PRMstar``, ``RRTstar`` and ``BITstar`` (OMPL) complete the set.

Every baseline plans in the checker's reduced C-space (locked joints removed, start and
goal projected), validates with our :class:`~mpv_planner.collision.checker.CollisionChecker`
at its resolution, and returns an :class:`~mpv_planner.ompl.bridge.PlanResult`. A
query without a solution in time is a DNF (``success`` False, status ``"DNF"``).

:data:`PAPER_BASELINES` maps the paper's names to ours; :func:`get_baseline` accepts
both.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, Protocol, runtime_checkable

import numpy as np

from mpv_planner.baselines.lazy_prm_star import LazyPRMstar, prm_star_k, prm_star_radius
from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import PlanningError, unknown_name
from mpv_planner.ompl import bridge as ompl_bridge
from mpv_planner.ompl.bridge import PlanResult

__all__ = [
    "Baseline",
    "OmplBaseline",
    "LazyPRMstar",
    "BASELINES",
    "PAPER_BASELINES",
    "get_baseline",
    "prm_star_radius",
    "prm_star_k",
]


@runtime_checkable
class Baseline(Protocol):
    """A planner the experiments compare MPV recovery against."""

    @property
    def name(self) -> str:
        """Name in :data:`BASELINES`."""
        ...

    def plan(
        self,
        checker: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan start -> goal in the checker's C-space."""
        ...

    def replan(
        self,
        checker_changed: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from scratch in a changed C-space (its locks define the reduced space)."""
        ...


# ---------------------------------------------------------------------------- OMPL
@dataclass(frozen=True)
class OmplBaseline:
    """An OMPL planner run through :func:`mpv_planner.ompl.bridge.plan`.

    Attributes:
        name: baseline name reported in results.
        planner: OMPL planner name (one of :data:`mpv_planner.ompl.bridge.PLANNERS`).
        simplify: shorten solutions with OMPL's path simplifier.
        stop_at_first: stop optimal planners at their first solution (default: refine
            until the time limit, as OMPL does).
        range: extension step [rad] for planners with ``setRange``; OMPL's default if None.

    Raises:
        PlanningError: a planner name the bindings do not have.
    """

    name: str
    planner: str
    simplify: bool = False
    stop_at_first: bool = False
    range: float | None = None

    def __post_init__(self) -> None:
        if self.planner not in ompl_bridge.PLANNERS:
            raise PlanningError(unknown_name("planner", self.planner, ompl_bridge.PLANNERS))

    def plan(
        self,
        checker: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan start -> goal with the OMPL planner.

        Args:
            checker: collision checker of the C-space to plan in.
            start_full, goal_full: (n_full,) configurations (projected onto the locks).
            time_limit: time budget [s].
            seed: seed of OMPL's RNGs for this call (see :func:`ompl_bridge.seed_ompl`).

        Returns:
            The :class:`PlanResult` (status ``"DNF"`` without a solution in time).

        Raises:
            PlanningError: invalid start or goal, bad arguments.
        """
        r = ompl_bridge.plan(
            checker,
            start_full,
            goal_full,
            planner=self.planner,
            time_limit=time_limit,
            seed=seed,
            simplify=self.simplify,
            optimizing_objective=True,
            stop_at_first=self.stop_at_first,
            range=self.range,
        )
        return r if r.planner == self.name else replace(r, planner=self.name)

    def replan(
        self,
        checker_changed: CollisionChecker,
        start_full: np.ndarray,
        goal_full: np.ndarray,
        time_limit: float = 5.0,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from scratch in the changed C-space (same arguments as :meth:`plan`)."""
        return self.plan(checker_changed, start_full, goal_full, time_limit, seed)


# ---------------------------------------------------------------------------- registry
def _ompl(name: str) -> Callable[..., OmplBaseline]:
    def factory(**options: Any) -> OmplBaseline:
        return OmplBaseline(name=name, planner=name, **options)

    factory.__name__ = f"make_{name}"
    factory.__doc__ = f"OMPL {name} as a baseline; options as :class:`OmplBaseline`."
    return factory


BASELINES: dict[str, Callable[..., Baseline]] = {
    "LazyPRMstar": LazyPRMstar,
    "RRTConnect": _ompl("RRTConnect"),
    "PRMstar": _ompl("PRMstar"),
    "RRTstar": _ompl("RRTstar"),
    "InformedRRTstar": _ompl("InformedRRTstar"),
    "AORRTC": _ompl("AORRTC"),
    "BITstar": _ompl("BITstar"),
}
"""Baseline name -> factory (keyword options of :class:`OmplBaseline` or :class:`LazyPRMstar`)."""

PAPER_BASELINES: dict[str, str] = {
    "LazyPRM*": "LazyPRMstar",
    "RRT*-Connect": "AORRTC",
    "Informed RRT*-Connect": "InformedRRTstar",
}
"""The paper's baseline names -> the closest baseline we have."""


def get_baseline(name: str, **options: Any) -> Baseline:
    """Construct a baseline by name.

    Args:
        name: a key of :data:`BASELINES`, or one of the paper's names in
            :data:`PAPER_BASELINES`.
        **options: forwarded to the factory (e.g. ``initial_samples`` for LazyPRM*,
            ``stop_at_first`` for OMPL planners).

    Returns:
        The baseline; its ``name`` is the :data:`BASELINES` key.

    Raises:
        PlanningError: an unknown name (the message lists the valid ones), or invalid
            options.
    """
    key = PAPER_BASELINES.get(name, name) if isinstance(name, str) else name
    if key not in BASELINES:
        raise PlanningError(unknown_name("baseline", name, [*BASELINES, *PAPER_BASELINES]))
    try:
        return BASELINES[key](**options)
    except TypeError as e:
        raise PlanningError(f"invalid options for baseline {key!r}: {e}") from None
