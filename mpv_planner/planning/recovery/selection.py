"""Choose the recovery by violation: the candidate closest to the reference within a cost bound."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["COST_ROUNDING", "Candidate", "choose", "cost_limit"]

COST_ROUNDING = 1e-12
"""Relative slack of the cost bound: a candidate whose cost equals the bound up to
rounding of the lengths' sums is within it."""


def cost_limit(costs: Sequence[float], cost_bound: float, floor: float) -> float:
    """The largest cost a candidate may have to be chosen [rad]: ``cost_bound`` times the
    larger of the cheapest cost and ``floor``, with :data:`COST_ROUNDING` slack."""
    return cost_bound * max(min(costs), floor) * (1 + COST_ROUNDING)


@dataclass(frozen=True)
class Candidate:
    """One valid path offered to :func:`choose`."""

    name: str
    """``local`` (the repaired reference), ``ranked`` (a surviving ranked path) or
    ``repaired`` (the global repair through the roadmap)."""
    path: np.ndarray
    """(k, n) full configurations."""
    cost: float
    """C-space length [rad]."""
    deviation: float
    """Symmetric Hausdorff distance to the reference [rad]."""
    rank: int = -1
    """Rank of the ranked path (``ranked`` only), else -1."""

    def summary(self, cheapest: float, bound: float) -> dict[str, object]:
        """A JSON-ready row: name, cost, deviation, rank and whether it was within the bound."""
        return {
            "name": self.name,
            "cost": float(self.cost),
            "deviation": float(self.deviation),
            "rank": int(self.rank),
            "within_bound": bool(self.cost <= bound * cheapest * (1 + COST_ROUNDING)),
        }


def choose(candidates: Sequence[Candidate], cost_bound: float, floor: float = 0.0) -> tuple[int, float]:
    """Index of the candidate to return, and its margin.

    Among the candidates whose cost is at most ``cost_bound`` times the larger of the
    cheapest candidate's cost and ``floor`` (the cost of the reference: the robot had
    accepted that much), the one with the smallest deviation from the reference; ties
    go to the earlier candidate.

    Args:
        candidates: at least one.
        cost_bound: >= 1.
        floor: cost the bound never goes below [rad].

    Returns:
        ``(index, margin)``: margin is how much closer to the reference the winner is
        than the next candidate within the bound [rad] (inf when it is alone).

    Notes:
        O(k) for k candidates.
    """
    limit = cost_limit([c.cost for c in candidates], cost_bound, floor)
    eligible = [i for i, c in enumerate(candidates) if c.cost <= limit]
    best = min(eligible, key=lambda i: (candidates[i].deviation, i))
    others = [candidates[i].deviation for i in eligible if i != best]
    margin = min(others) - candidates[best].deviation if others else math.inf
    return best, float(margin)
