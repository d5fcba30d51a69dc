"""OMPL's space and validity for one query, wired to our checker.

OMPL never decides validity itself: the state validity checker and the motion
validator are ours, so a path OMPL returns is valid at our checker's resolution
(``ompl`` 2.0, nanobind bindings):

* **Space**: a ``RealVectorStateSpace`` over the free joints with their current bounds,
  continuous joints unrolled (:mod:`.unrolled`).
* **States**: a Python callable on the ``SpaceInformation``; it lifts the reduced
  state to a full configuration and calls :meth:`CollisionChecker.is_valid` (which
  wraps continuous joints itself).
* **Motions**: a Python subclass of ``ob.MotionValidator``. A motion a -> b is OMPL's
  straight line in R^n. It is cut into ``k`` equal pieces so that no piece moves a
  continuous joint by more than :data:`~.unrolled.MAX_CONTINUOUS_STEP` (< pi) and the
  pieces are checked with :meth:`CollisionChecker.motions_valid` in one batch: states
  at most ``checker.resolution`` apart, both ends included. On such a piece the
  checker's wrapped (shorter-arc) interpolation is the straight line, so the motion
  checked is the motion OMPL plans with.
* OMPL's longest valid segment is set to ``checker.resolution`` (as a fraction of the
  space's maximum extent), so OMPL-side interpolation (path simplification,
  ``PathGeometric.interpolate``) uses the same step.

Notes:
    OMPL 2.0.1 Python API facts this module relies on (verified):

    * ``ob.MotionValidator`` exposes only ``checkMotion(s1, s2)``; the C++ overload
      with ``lastValid`` calls it and leaves ``lastValid`` untouched. Planners that use
      the valid prefix (LBKPIECE1) then lose it (and may keep a bad state, which the
      final ``path_valid`` verification catches). None of the planners the baselines
      use needs it.
    * Callbacks must not reference OMPL objects: a Python callable held by C++ that
      refers back to the ``SpaceInformation`` forms a cycle the garbage collector
      cannot see. :class:`ValidityCallbacks` holds none; the OMPL objects of a query
      are the caller's, released before it returns.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from ompl import base as ob

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.ompl.unrolled import split_motion

__all__ = ["ValidityCallbacks", "space_information"]


class _MotionValidator(ob.MotionValidator):
    """OMPL motion validator delegating to a Python function of two states."""

    def __init__(self, si: ob.SpaceInformation, fn: Callable[[ob.State, ob.State], bool]) -> None:
        super().__init__(si)
        self._fn = fn

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:  # noqa: N802 (OMPL name)
        return self._fn(s1, s2)


class ValidityCallbacks:
    """Validity callbacks in the reduced space; holds no OMPL object (no C++ cycles)."""

    def __init__(self, checker: CollisionChecker, dim: int, continuous: np.ndarray) -> None:
        self.checker = checker
        self.cspace = checker.cspace
        self.dim = dim
        self.continuous = continuous
        self.accepted = 0
        self.error: BaseException | None = None
        self.deadline = math.inf
        """After this time (``time.perf_counter``) every check fails fast, so a planner
        iteration that checks many motions cannot overrun the time limit by much."""
        self.timed_out = False
        """Whether a check was refused because the deadline had passed."""

    def values(self, state: ob.State) -> np.ndarray:
        return np.fromiter((state[i] for i in range(self.dim)), dtype=float, count=self.dim)

    def motion_ok(self, a: np.ndarray, b: np.ndarray) -> bool:
        W = self.cspace.lift(split_motion(a, b, self.continuous))
        return bool(np.all(self.checker.motions_valid(W[:-1], W[1:])))

    def expired(self) -> bool:
        if time.perf_counter() > self.deadline:
            self.timed_out = True
            return True
        return False

    def state(self, s: ob.State) -> bool:
        if self.error is not None or self.expired():
            return False
        try:
            ok = self.checker.is_valid(self.cspace.lift(self.values(s)))
        except Exception as e:  # surfaced after solve()
            self.error = e
            return False
        self.accepted += ok
        return ok

    def motion(self, s1: ob.State, s2: ob.State) -> bool:
        if self.error is not None or self.expired():
            return False
        try:
            return self.motion_ok(self.values(s1), self.values(s2))
        except Exception as e:  # surfaced after solve()
            self.error = e
            return False


def space_information(
    cb: ValidityCallbacks, lo: np.ndarray, hi: np.ndarray, resolution: float
) -> tuple[ob.RealVectorStateSpace, ob.RealVectorBounds, ob.SpaceInformation, _MotionValidator]:
    """The set-up ``SpaceInformation`` of one query: the space over ``lo .. hi``, its
    validity checker and motion validator ``cb``'s, its longest valid segment
    ``resolution``.

    Returns:
        ``(space, bounds, si, mv)``: the caller keeps each while OMPL runs and releases
        them (``mv``, ``si``, ``space``, ``bounds`` last) when the query is done.
    """
    d = cb.dim
    space = ob.RealVectorStateSpace(d)
    bounds = ob.RealVectorBounds(d)
    for i in range(d):
        a, b = float(lo[i]), float(hi[i])
        if b - a < 1e-9:  # a joint restricted to a single value: OMPL needs an interval
            a, b = a - 5e-10, b + 5e-10
        bounds.setLow(i, a)
        bounds.setHigh(i, b)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(cb.state)
    mv = _MotionValidator(si, cb.motion)
    si.setMotionValidator(mv)
    si.setStateValidityCheckingResolution(min(1.0, max(1e-9, resolution / max(space.getMaximumExtent(), 1e-12))))
    si.setup()
    return space, bounds, si, mv
