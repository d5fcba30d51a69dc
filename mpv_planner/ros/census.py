"""The node's census of valid ranked paths, done so that it gives way to input.

The census (how many ranked paths are valid in the current C-space: ``valid_paths``,
``feasible`` and Theorem 1's bound) is display work: it runs after the trajectory is
published, through a :class:`YieldingChecker` that stops as soon as input is queued.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import MpvError
from mpv_planner.planning.recovery import RecoveryResult

if TYPE_CHECKING:
    from mpv_planner.planning.planner import MPVPlanner
    from mpv_planner.ros.published import Active


class CensusSession(Protocol):
    """What the census reads and sets of the node's state (a :class:`~mpv_planner.ros.session.PlannerSession`)."""

    planner: MPVPlanner
    active: Active | None
    """The last published trajectory."""
    last_census: RecoveryResult | None
    """Where the census goes (read by the status)."""

    def census_key(self) -> tuple: ...  # noqa: D102
    def start(self) -> tuple[np.ndarray, str]: ...  # noqa: D102
    def goal(self) -> np.ndarray | None: ...  # noqa: D102
    def publish_status(self) -> None: ...  # noqa: D102


class GiveWay(MpvError):
    """Display work stopped because input is waiting (caught in the node, never raised out of it)."""


class YieldingChecker(CollisionChecker):
    """A collision checker that checks in small batches and gives way to input between them.

    The census re-runs the core's recovery with it so that new input interrupts the
    census within milliseconds (:class:`GiveWay` is raised before a batch once
    ``stop()`` holds) instead of waiting for all of it (20-100 ms). Results and
    statistics are the wrapped checker's: validity is per configuration and per
    motion, so splitting a batch changes nothing, and an interrupted census leaves the
    roadmap marks consistent (the core writes a batch's marks after its check returns).

    It is a :class:`CollisionChecker` by type (so the planner accepts it) but builds no
    state of its own: ``__init__`` does not call the base constructor, and every
    attribute it does not define is read from the wrapped checker.

    Args:
        checker: the planner's checker (every other attribute is read from it).
        stop: asked before every batch.
        states: configurations per :meth:`are_valid` batch.
        motions: motions per :meth:`motions_valid` batch.
    """

    def __init__(  # noqa: D107 - documented on the class
        self, checker: CollisionChecker, stop: Callable[[], bool], states: int = 256, motions: int = 8
    ) -> None:
        self._inner, self._stop_asked = checker, stop
        self._state_batch, self._motion_batch = states, motions

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)

    def _give_way(self) -> None:
        if self._stop_asked():
            raise GiveWay("input is waiting")

    def is_valid(self, q: np.ndarray) -> bool:
        self._give_way()
        return self._inner.is_valid(q)

    def are_valid(self, Q: np.ndarray) -> np.ndarray:
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        parts = []
        for i in range(0, max(len(Q), 1), self._state_batch):
            self._give_way()
            parts.append(self._inner.are_valid(Q[i : i + self._state_batch]))
        return np.concatenate(parts)

    def _by_motions(self, check: Callable[..., Any], A: np.ndarray, B: np.ndarray, **options: Any) -> list:
        A, B = np.atleast_2d(np.asarray(A, dtype=float)), np.atleast_2d(np.asarray(B, dtype=float))
        parts = []
        verified = options.pop("verified", None)
        for i in range(0, max(len(A), 1), self._motion_batch):
            self._give_way()
            if verified is not None:  # a view: the checker's progress lands in the caller's array
                options["verified"] = verified[i : i + self._motion_batch]
            parts.append(check(A[i : i + self._motion_batch], B[i : i + self._motion_batch], **options))
        return parts

    def motions_status(self, A: np.ndarray, B: np.ndarray, **options: Any) -> tuple[np.ndarray, np.ndarray]:
        parts = self._by_motions(self._inner.motions_status, A, B, **options)
        return np.concatenate([v for v, _ in parts]), np.concatenate([d for _, d in parts])

    def motions_valid(self, A: np.ndarray, B: np.ndarray, **options: Any) -> np.ndarray:
        return np.concatenate(self._by_motions(self._inner.motions_valid, A, B, **options))

    def midpoints_valid(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        return np.concatenate(self._by_motions(self._inner.midpoints_valid, A, B))

    def certify(self, A: np.ndarray, B: np.ndarray, **options: Any) -> np.ndarray:
        return np.concatenate(self._by_motions(self._inner.certify, A, B, **options))

    def certifying(self) -> CollisionChecker:
        inner = self._inner.certifying()
        if inner is self._inner:
            return self
        return YieldingChecker(inner, self._stop_asked, self._state_batch, self._motion_batch)

    def path_valid(self, path: np.ndarray) -> bool:
        path = np.atleast_2d(np.asarray(path, dtype=float))
        if len(path) == 1:
            return self.is_valid(path[0])
        return bool(np.all(self.motions_valid(path[:-1], path[1:])))


def run_census(s: CensusSession, census_of: tuple, stop: Callable[[], bool]) -> bool:
    """Count the valid ranked paths for the status of the publication ``census_of`` (caller holds ``s.lock``).

    The recovery is re-run (the roadmap marks make that quick) with the census, through
    a :class:`YieldingChecker` so that ``stop`` can interrupt it, and without the fallback
    planner: a fallback path is not counted (re-planning for display only could take
    seconds), its status keeps ``valid_paths`` -1.

    Args:
        s: the node's session.
        census_of: :meth:`PlannerSession.census_key` of the publication to count for.
        stop: asked before every checker batch.

    Returns:
        False when ``stop`` interrupted it, else True (counted, moot, or failed).
    """
    p = s.planner
    if census_of != s.census_key() or s.active is None or s.active.method == "fallback":
        return True  # the state changed since (its own census is owed), or not countable
    try:
        s.last_census = p.census(s.start()[0], s.goal(), YieldingChecker(p.checker, stop))
    except GiveWay:
        return False
    except MpvError:
        s.last_census = None
    s.publish_status()
    return True


def with_census(s: CensusSession, result: RecoveryResult, stop: Callable[[], bool]) -> RecoveryResult:
    """``result`` with the count of valid ranked paths (``valid_paths``, ``feasible``, ``mpv_bound``).

    For ``~/query``: counted after the trajectory is published, giving way to queued
    input; under a stream of changes the answer comes at once with ``valid_paths`` -1
    (not counted) rather than after the count, and the change worker counts later for
    ``~/status``.
    """
    p = s.planner
    try:
        c = p.census(s.start()[0], s.goal(), YieldingChecker(p.checker, stop))
    except (GiveWay, MpvError):  # input waits; or (not expected: the state just recovered in) the count fails
        return result
    s.last_census = c
    return replace(
        result,
        valid_paths=c.valid_paths,
        feasible=c.feasible,
        mpv_bound=c.mpv_bound,
        mpv_log10_bound=c.mpv_log10_bound,
        census_time_s=c.census_time_s,
    )
