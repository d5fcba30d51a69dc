"""The unrolled space OMPL plans in: continuous joints as real lines, motions cut so
that the checker's wrapped interpolation follows OMPL's straight lines.

OMPL plans in a ``RealVectorStateSpace`` (:mod:`.validity`): a continuous joint
(unrestricted) is *unrolled* to the bounds ``start +- 2 pi``, and the goal is offered
as its copies reached either way round (:func:`goal_representatives`), so paths may
cross the +-pi seam while the metric stays the C-space's Euclidean one. The checker
interpolates continuous joints along the shorter arc; on a piece that moves every
continuous joint by less than pi the two coincide, so a motion is checked, and
returned, as such pieces (:func:`split_motion`, :func:`split_path`).
"""

from __future__ import annotations

import math

import numpy as np

from mpv_planner.model.cspace import TWO_PI, wrap_angle

__all__ = ["MAX_CONTINUOUS_STEP", "split_motion", "split_path", "goal_representatives"]

MAX_CONTINUOUS_STEP: float = 3.0
"""Largest change of a continuous joint within one checked piece of a motion [rad] (< pi)."""


def split_motion(a: np.ndarray, b: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """Cut the straight line a -> b in R^n so no piece moves a continuous joint by > 3 rad.

    The checker interpolates continuous joints along the shorter arc; OMPL plans
    straight lines in R^n. On a piece that moves every continuous joint by less than pi
    the two coincide, so a motion is checked (and returned) as such pieces.

    Args:
        a, b: (d,) configurations (continuous joints unwrapped: any real value).
        continuous: (d,) bool, True for continuous joints.

    Returns:
        (k + 1, d) waypoints ``a + (i / k) (b - a)``, first exactly ``a``, last exactly
        ``b``; ``k = 1`` unless a continuous joint moves by more than
        :data:`MAX_CONTINUOUS_STEP`.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    k = 1
    if np.any(continuous):
        k = max(1, int(math.ceil(float(np.max(np.abs(b[continuous] - a[continuous]))) / MAX_CONTINUOUS_STEP)))
    if k == 1:
        return np.stack([a, b])
    W = a + (np.arange(k + 1, dtype=float) / k)[:, None] * (b - a)
    W[0], W[-1] = a, b
    return W


def split_path(path: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """A path in R^n with the :func:`split_motion` waypoints of every pair inserted.

    Args:
        path: (m, d) configurations (continuous joints unwrapped).
        continuous: (d,) bool, True for continuous joints.

    Returns:
        (m', d) path, m' >= m, on which the checker's wrapped interpolation follows the
        straight R^n segments (so :meth:`CollisionChecker.path_valid` checks them).
    """
    P = np.atleast_2d(np.asarray(path, dtype=float))
    if len(P) < 2 or not np.any(continuous):
        return P.copy()
    out = [P[:1]]
    for i in range(len(P) - 1):
        out.append(split_motion(P[i], P[i + 1], continuous)[1:])
    return np.vstack(out)


def goal_representatives(start: np.ndarray, goal: np.ndarray, wrap: np.ndarray, limit: int = 16) -> np.ndarray:
    """Copies of ``goal`` in the unrolled space: each wrapping joint reached either way round.

    For a wrapping continuous joint, the goal angle is represented once on the shorter
    arc from the start (``start + wrap(goal - start)``) and once on the longer arc (a
    full turn less or more), both within ``start +- 2 pi``.

    Args:
        start: (d,) start.
        goal: (d,) goal.
        wrap: (d,) bool, the wrapping continuous joints.
        limit: at most this many representatives; the longer arc is offered for the
            joints with the longest shorter arc first.

    Returns:
        (r, d) goal states, the shorter-arc one first.
    """
    near = np.asarray(goal, dtype=float).copy()
    near[wrap] = start[wrap] + wrap_angle(near[wrap] - start[wrap])
    reps = [near]
    idx = np.flatnonzero(wrap)
    delta = near[idx] - start[idx]
    for i in idx[np.argsort(-np.abs(delta), kind="stable")].tolist():
        dv = near[i] - start[i]
        if dv == 0.0 or 2 * len(reps) > limit:
            continue
        more = []
        for r in reps:
            q = r.copy()
            q[i] = near[i] - math.copysign(TWO_PI, dv)
            more.append(q)
        reps.extend(more)
    return np.array(reps)
