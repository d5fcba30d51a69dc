"""When a computation must stop: a termination condition shaped like OMPL's.

OMPL's planners take a ``PlannerTerminationCondition``: a callable that says whether to
stop, built from a time limit (``timedPlannerTerminationCondition``) and composed with
others (``plannerOrTerminationCondition``). :class:`Deadline` is the same object for the
stages of a recovery: ``deadline()`` (or ``deadline.expired()``) says whether to stop,
:meth:`Deadline.remaining` how much time is left, ``a | b`` stops when either would, and
:meth:`Deadline.within` caps a stage's own budget by the query's.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

__all__ = ["Clock", "Deadline"]

Clock = Callable[[], float]
"""A monotonic clock [s] (``time.perf_counter`` unless a test gives another)."""


class Deadline:
    """A point on a monotonic clock after which a computation must stop, and optional
    stop conditions that end it earlier.

    Args:
        at: clock reading the computation must stop at [s]; ``inf`` for never.
        clock: the clock ``at`` is read on.
        stops: callables that return True when the computation must stop (for example
            a cancel request); each is called by :meth:`expired`.
    """

    __slots__ = ("at", "clock", "stops")

    def __init__(
        self, at: float = math.inf, clock: Clock = time.perf_counter, stops: tuple[Callable[[], bool], ...] = ()
    ):
        self.at = float(at)
        """Clock reading the computation must stop at [s]; inf for never."""
        self.clock = clock
        """The clock :attr:`at` is read on."""
        self.stops = tuple(stops)
        """Further stop conditions (each True when the computation must stop)."""

    @classmethod
    def after(cls, seconds: float | None, clock: Clock = time.perf_counter) -> Deadline:
        """A deadline ``seconds`` from now [s]; None (or inf) for never."""
        if seconds is None or math.isinf(seconds):
            return cls(math.inf, clock)
        return cls(clock() + float(seconds), clock)

    @classmethod
    def never(cls, clock: Clock = time.perf_counter) -> Deadline:
        """A deadline that never expires (its stop conditions aside)."""
        return cls(math.inf, clock)

    def expired(self) -> bool:
        """Whether the computation must stop: the clock is past :attr:`at`, or a stop condition holds."""
        return self.clock() > self.at or any(stop() for stop in self.stops)

    __call__ = expired

    def remaining(self) -> float:
        """Time left until :attr:`at` [s] (negative once past it; inf for never)."""
        return self.at - self.clock()

    def budget(self, seconds: float) -> float:
        """The smaller of ``seconds`` and the time left [s]: what a stage with its own limit may spend."""
        return min(float(seconds), self.remaining())

    def within(self, seconds: float) -> Deadline:
        """This deadline, or ``seconds`` from now when that is sooner (OMPL's ``plannerOrTerminationCondition``
        of this one and a timed condition)."""
        return self | Deadline.after(seconds, self.clock)

    def __or__(self, other: Deadline) -> Deadline:
        """The deadline that stops when either of the two would."""
        return Deadline(min(self.at, other.at), self.clock, self.stops + other.stops)

    def __repr__(self) -> str:
        return f"Deadline(remaining={self.remaining():.3f} s)" if math.isfinite(self.at) else "Deadline(never)"
