"""A stand-in collision checker whose only obstacle is a disc in the (joint1, joint2)
plane, for tests of recovery and its fallback on hand-made roadmaps (the minimal
detour and the seeds are known in closed form)."""

from __future__ import annotations

import math

import numpy as np


class DiscChecker:
    """A checker of a C-space whose only obstacle is a disc in the (joint1, joint2) plane.

    Its motions are sampled; it has no gate (a returned path is proven by sampling)."""

    gate = "sampled"
    proof = "sampled"

    def __init__(self, cspace, centre, radius, resolution=0.02):
        self.cspace, self.c, self.r, self.resolution = cspace, np.asarray(centre), radius, resolution

        class _S:
            states = 0

        self.stats = _S()

    def are_valid(self, Q):
        Q = np.atleast_2d(Q)
        self.stats.states += len(Q)
        return (np.linalg.norm(Q[:, :2] - self.c, axis=1) > self.r) & self.cspace.within_bounds(Q)

    def _states(self, a, b, half=False):
        n = max(1, math.ceil(float(self.cspace.distance(a, b)) / self.resolution))
        t = (np.arange(n) + 0.5) / n if half else np.linspace(0, 1, n + 1)
        return a + t[:, None] * (b - a)

    def motions_status(self, A, B, *, ends_known_valid=False, stop_at_first_invalid=False, verified=None):
        ok = np.array([self.are_valid(self._states(a, b)).all() for a, b in zip(A, B, strict=True)], dtype=bool)
        return ok, np.ones(len(ok), dtype=bool)

    def motions_valid(self, A, B, *, ends_known_valid=False):
        return self.motions_status(A, B)[0]

    def midpoints_valid(self, A, B):
        return np.array([self.are_valid(self._states(a, b, True)).all() for a, b in zip(A, B, strict=True)], dtype=bool)
