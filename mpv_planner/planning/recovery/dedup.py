"""Repeated states: one tolerance and one helper for every stage of a recovery."""

from __future__ import annotations

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace

__all__ = ["SAME_STATE", "merge_repeats"]

SAME_STATE = 1e-12
"""Two configurations closer than this [rad] are one state.

Why this value: the repeats a recovery merges come from arithmetic on equal states
(a roadmap node and its projection, a densified polyline's vertex, a planner path's
end spliced to a roadmap route), whose distance is 0 or a rounding error of about
1e-16 per unit of coordinate; 1e-12 is four orders above that, so every such repeat is
merged, and more than eight below any checker resolution, so no motion a checker would
look at is ever dropped. The same tolerance decides when a reference state is a roadmap
node and when a path passes through a reference vertex. With it the paths returned on
the bundled scenarios match the committed digests bit for bit
(``docs/results/digests/comparison.txt``).
"""


def merge_repeats(cs: ConfigurationSpace, X: np.ndarray) -> np.ndarray:
    """``X`` (k, n) with every state that repeats the one before it left out.

    Notes:
        O(k n). The first state is always kept, so the path's start stays.
    """
    if len(X) < 2:
        return X
    return X[np.concatenate([[True], cs.distance(X[:-1], X[1:]) >= SAME_STATE])]
