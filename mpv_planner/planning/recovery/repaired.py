"""The ``repaired`` stage: the shortest path through the roadmap with the invalid marks masked.

Searched (:func:`~mpv_planner.planning.recovery.lazy.lazy_route` from S_a to S_b) only
when the local repair failed, replaced more than half of the reference or costs more
than the cost bound allows, and then only while it can be within the cost bound of the
other candidates.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.lazy import lazy_route
from mpv_planner.planning.recovery.reference import Reference
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome

__all__ = ["RepairedStage", "global_repair_needed"]


def global_repair_needed(
    cs: ConfigurationSpace, bound: float, floor: float, local: np.ndarray | None, ref: Reference
) -> bool:
    """Whether the global repair can change the choice enough to be searched.

    It is skipped when the local repair succeeded, keeps at least half of the
    reference's states and costs at most ``bound`` times the reference (``floor``): then
    no path can put it out of the bound, and the shortest path through the roadmap,
    which ignores the reference, is not expected to be closer to it.
    """
    if local is None:
        return True
    cost = cs.path_length(local)
    return cost > bound * floor or ref.kept_fraction(cs, local) < 0.5


def _cheapest_local(cs: ConfigurationSpace, found: Sequence[Candidate]) -> np.ndarray | None:
    """The shortest ``local`` candidate's path (the first on ties), None without one."""
    best: np.ndarray | None = None
    for c in found:
        if c.name == "local" and (best is None or cs.path_length(best) > cs.path_length(c.path)):
            best = c.path
    return best


class RepairedStage:
    """The shortest path from S_a to S_b through the masked roadmap (:func:`lazy_route`).

    Notes:
        The lazy search from S_a to S_b, stopped once its lower bound leaves the cost bound.
    """

    name = "repaired"

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate] = ()) -> StageOutcome:
        """The repaired path as a candidate, or why there is none (or why it was not searched)."""
        cs, ref, bound = ctx.cspace, ctx.ref, ctx.settings.cost_bound
        floor = cs.path_length(ref.states)
        if not global_repair_needed(cs, bound, floor, _cheapest_local(cs, found), ref):
            return StageOutcome(
                (), "repaired: not searched (the local repair keeps most of the reference within the bound)"
            )
        # the shortest path matters only when it can be within the bound of the others
        cap = bound * max(min(c.cost for c in found), floor) if found else math.inf
        path, why = lazy_route(ctx, ctx.Sa, ctx.Sb, allowed=ctx.allowed, cost_cap=cap)
        note = f"repaired: {why}"
        if path is None:
            return StageOutcome((), note)
        return StageOutcome((Candidate(self.name, path, cs.path_length(path), math.nan),), note)
