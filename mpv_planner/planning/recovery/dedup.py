"""Repeated states: one tolerance and one helper for every stage of a recovery."""

from __future__ import annotations

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace

__all__ = ["SAME_STATE", "merge_repeats", "same_state"]

SAME_STATE = 1e-12
"""Two configurations closer than this [rad] are one state.

Why this value: the repeats a recovery merges come from arithmetic on equal states
(a roadmap node and its projection, a densified polyline's vertex, a planner path's
end spliced to a roadmap route), whose distance is 0 or a rounding error of about
1e-16 per unit of coordinate; 1e-12 is four orders above that, so every such repeat is
merged, and more than eight below any checker resolution, so no motion a checker would
look at is ever dropped. Of the two tolerances the stages used (1e-12 for the paths
they return, 1e-9 for the reference), this is the one that leaves the paths returned on
the bundled scenarios bit for bit as they were (docs/results/digest_refactor.txt): no
state of a reference there is between 1e-12 and 1e-9 from the next.
"""


def same_state(cs: ConfigurationSpace, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether ``a`` and ``b`` (broadcasting rows) are one state: closer than :data:`SAME_STATE`."""
    return cs.distance(a, b) < SAME_STATE


def merge_repeats(cs: ConfigurationSpace, X: np.ndarray) -> np.ndarray:
    """``X`` (k, n) with every state that repeats the one before it left out.

    Notes:
        O(k n). The first state is always kept, so the path's start stays.
    """
    if len(X) < 2:
        return X
    return X[np.concatenate([[True], cs.distance(X[:-1], X[1:]) >= SAME_STATE])]
