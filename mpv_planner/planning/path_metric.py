"""The cost the shortening passes minimise: the C-space length of a path [rad], or an
estimate of the time the robot takes to follow it [s].

A path's execution time is set by its slowest joints: a segment takes at least
``max_i |dq_i| / v_i`` at the velocity limits ``v``. The C-space length weighs a joint's
travel by its units only, so a slow joint (the PR2's torso lifts at 0.013 m/s, its arm
turns at 2-3.6 rad/s) costs next to nothing in radians and dominates the motion: a
path shortened in radians keeps the slow joint's back and forth. The *time* metric
weighs each joint by the inverse of its velocity limit, ``|| dq / v ||`` per segment
(the Euclidean norm, so that every joint's gain counts and the passes' proofs hold:
it is a norm on the joint differences, so the triangle inequality and the convexity
of a path's length through one vertex hold in it as in radians). It bounds the
segment's cruise time from above by at most sqrt(n) and from below by the time itself.

A metric never decides validity and never replaces the C-space length where the
method defines a bound in radians (the recovery's cost bound, the Fréchet test of the
diverse paths, Propositions 1-3): it only says which of two valid paths with the same
ends is shorter.
"""

from __future__ import annotations

import numpy as np

from mpv_planner.errors import ConfigurationError
from mpv_planner.model.cspace import ConfigurationSpace

__all__ = ["METRICS", "PathMetric", "length_metric", "path_metric", "time_weights"]

METRICS = ("time", "length")
"""Names of the shortening metrics: ``time`` (velocity-weighted [s]), ``length`` ([rad])."""


class PathMetric:
    """A weighted Euclidean length over the wrapped C-space difference.

    Args:
        cspace: the C-space of the paths.
        weights: (cspace.dim,) non-negative finite weights per joint; None: 1 (the C-space length).
        name: one of :data:`METRICS`.

    Raises:
        ConfigurationError: weights of the wrong shape, negative or not finite.
    """

    def __init__(self, cspace: ConfigurationSpace, weights: np.ndarray | None = None, name: str = "length") -> None:
        self.cspace = cspace
        self.name = name
        if weights is not None:
            w = np.asarray(weights, dtype=float)
            if w.shape != (cspace.dim,) or not np.all(np.isfinite(w)) or np.any(w < 0):
                raise ConfigurationError(
                    f"metric weights must be {cspace.dim} finite numbers >= 0 (one per joint of "
                    f"{list(cspace.joint_names)}), got {np.asarray(weights).tolist()!r}"
                )
            weights = w
        self.weights = weights

    def segments(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The cost of each straight motion a -> b (batched over leading axes)."""
        if self.weights is None:
            return self.cspace.distance(a, b)
        return np.linalg.norm(self.cspace.difference(a, b) * self.weights, axis=-1)

    def length(self, path: np.ndarray) -> float:
        """The cost of a path: the sum over its segments (0 for fewer than two states)."""
        p = np.asarray(path, dtype=float)
        if len(p) < 2:
            return 0.0
        return float(np.sum(self.segments(p[:-1], p[1:])))


def length_metric(cspace: ConfigurationSpace) -> PathMetric:
    """The C-space length [rad] (continuous joints wrapped)."""
    return PathMetric(cspace)


def time_weights(velocity_limits: np.ndarray) -> np.ndarray:
    """Per joint ``1 / v`` [s/rad or s/m]; a joint without a usable limit (0, negative or
    not finite: URDFs leave it unset) weighs as the median of the others (1 if none)."""
    v = np.asarray(velocity_limits, dtype=float)
    ok = np.isfinite(v) & (v > 0)
    w = np.ones(v.shape)
    w[ok] = 1.0 / v[ok]
    w[~ok] = float(np.median(w[ok])) if ok.any() else 1.0
    return w


def path_metric(name: str, robot, cspace: ConfigurationSpace) -> PathMetric:
    """The metric ``name`` over ``cspace``: ``length``, or ``time`` weighted by the
    robot's URDF velocity limits of the C-space's joints.

    Raises:
        ConfigurationError: an unknown name (the valid ones are :data:`METRICS`).
    """
    if name == "length":
        return length_metric(cspace)
    if name != "time":
        raise ConfigurationError(f"shortening metric must be one of {', '.join(METRICS)}, got {name!r}")
    idx = [robot.joint_index(j) for j in cspace.joint_names]
    return PathMetric(cspace, time_weights(np.asarray(robot.velocity_limits, dtype=float)[idx]), "time")
