"""The change worker of the ``mpv_planner`` node: it drains queued input and re-plans.

Subscription callbacks only convert (validate) a message and queue the result
(:meth:`ChangeWorker.enqueue`); they never wait for the planner, so no message is lost
while a recovery runs. One worker thread drains the whole queue at a time and applies it
as one batch: every message in order (each atomically; a rejected one changes nothing),
one checker update, then ONE recovery for the resulting state. The trajectory is
published as soon as its path is checked, then ``~/status``; the display work (census
of valid ranked paths, ``~/markers``) waits until input has been quiet for a moment (at
most a second under continuous input) and gives way to input that arrives while it runs.

The queue is bounded (:data:`MAX_QUEUED` messages): beyond that a message is dropped,
counted, logged and reported on ``~/status``, never silently.
"""

from __future__ import annotations

import collections
import threading
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Protocol

from mpv_planner.model.changes import Change
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.ros.census import CensusSession, run_census

if TYPE_CHECKING:
    from mpv_planner.ros.published import Logger

QUIET_S = 0.05
"""Input-free time after a change before its display work (census, markers) is done [s]."""
DISPLAY_MAX_DELAY_S = 1.0
"""Longest continuing input puts off the display work owed after a change [s]."""
MAX_QUEUED = 100_000
"""Most input messages waiting for the change worker; more are dropped, counted and reported (memory bound)."""


@dataclass
class Edit:
    """One queued input for the change worker."""

    source: str
    """Where it came from (``obstacles``, ``joint_faults``, ``parameter ...``, ``restart``)."""
    changes: list
    """The changes it carries (validated by the message conversion), applied atomically."""
    error: str | None = None
    """Why the message was rejected, or None."""
    received: float = 0.0
    """When it arrived [s, ``time.perf_counter``]."""
    queued: float = 0.0
    """When it was converted and queued [s, ``time.perf_counter``] (0: not recorded)."""
    recover: bool = True
    """Whether it asks for a recovery."""
    generation: int = -1
    """Configuration generation the message was read in (-1: the current one when queued)."""
    hold_latest: bool = False
    """Hold the joints outside the planning group at their latest ``/joint_states`` values,
    read when the worker applies it (so a change queued earlier never holds older values)."""


def describe_changes(changes: Sequence[Change]) -> str:
    """A short human-readable list of changes."""
    out = []
    for ch in changes:
        d = getattr(ch, "obstacle", None)
        name = d.name if d is not None else getattr(ch, "name", getattr(ch, "joint", ""))
        values = getattr(ch, "values", None)  # HoldJoints, SetGoal: (joint, value) pairs
        if not name and values:
            name = ", ".join(f"{j}={v:.4g}" for j, v in values)
        out.append(f"{type(ch).__name__}({name})" if name else type(ch).__name__)
    if len(out) > 12:  # a 10,000-marker message must not make a 10,000-item log line
        out = out[:10] + [f"... {len(out) - 10} more"]
    return ", ".join(out) or "nothing"


@dataclass(frozen=True)
class Display:
    """Display work the change worker owes after changes."""

    since: float
    """When the markers became owed (``perf_counter``); input puts them off until ``DISPLAY_MAX_DELAY_S`` later."""
    census_of: tuple | None
    """:meth:`PlannerSession.census_key` of the publication whose census is owed, or None."""
    markers: bool = True
    """Whether ``~/markers`` is owed."""


def display_wait(since: float, now: float, quiet: float = QUIET_S, max_delay: float = DISPLAY_MAX_DELAY_S) -> float:
    """How long the change worker waits for more input before display work owed since ``since`` [s].

    Args:
        since: when the work was first owed [s, any monotonic clock].
        now: the current time on that clock [s].
        quiet: input-free time wanted before display work [s].
        max_delay: longest the work may be put off in all [s].

    Returns:
        ``quiet``, shortened so that the work is done by ``since + max_delay``; 0 when
        it is due now (then it is done even if input is waiting).
    """
    return max(0.0, min(quiet, since + max_delay - now))


class WorkerSession(CensusSession, Protocol):
    """What the change worker reads and calls of the node's state (a ``PlannerSession``), the census's included."""

    lock: Any
    """Serialises everything that touches the planner (re-entrant)."""
    log: Logger
    generation: int
    """Configuration generation (input read in an older one is dropped)."""
    serving: bool
    """Whether changes re-plan at once."""
    dropped: int
    """Input messages dropped because the queue was full."""
    markers_owed: bool
    """Whether ``~/markers`` must be redrawn (set by a service call)."""
    census_owed: bool
    """Whether the census of the last publication is owed too (a ``~/query`` left it)."""

    def lock_wanted(self) -> bool: ...  # noqa: D102
    def apply_batch(self, batch: Sequence[Edit]) -> tuple[bool, bool, list[str]]: ...  # noqa: D102
    def recover_and_publish(  # noqa: D102
        self, trigger: str, census: bool, received: float | None = None
    ) -> tuple[RecoveryResult | None, bool]: ...
    def publish_markers(self, stop: Callable[[], bool] | None = None) -> bool: ...  # noqa: D102


class ChangeWorker:
    """The thread that applies queued input to the node's state (a :class:`WorkerSession`).

    Args:
        session: the state it changes (under ``session.lock``).
        max_queued: bound of the input queue (messages).
    """

    def __init__(self, session: WorkerSession, max_queued: int = MAX_QUEUED) -> None:
        self.session = session
        self.max_queued = max_queued
        self._cv = threading.Condition()
        self._queue: collections.deque[Edit] = collections.deque()
        self._stopping = False
        self._thread = threading.Thread(target=self._loop, name="mpv_change_worker", daemon=True)

    def start(self) -> None:
        """Start the worker thread."""
        self._thread.start()

    def stop(self, timeout: float = 10.0) -> None:
        """Stop the worker thread (input still queued is not applied)."""
        with self._cv:
            self._stopping = True
            self._cv.notify_all()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(timeout=timeout)

    def enqueue(self, edit: Edit) -> bool:
        """Queue input for the worker (any thread; never waits for the planner).

        Returns:
            False when the queue was full and the input was dropped (counted, logged and
            reported on ``~/status``).
        """
        s = self.session
        if edit.generation < 0:
            edit.generation = s.generation
        edit.queued = time.perf_counter()
        with self._cv:
            if len(self._queue) < self.max_queued:
                self._queue.append(edit)
                self._cv.notify()
                return True
        s.dropped += 1
        s.log.error(
            f"input queue full ({self.max_queued} messages): dropped a {edit.source} message "
            f"({s.dropped} dropped so far); the world may now differ from what was sent",
            throttle_duration_sec=1.0,
        )
        with s.lock:
            s.publish_status()
        return False

    def queued(self) -> int:
        """Messages waiting."""
        with self._cv:
            return len(self._queue)

    def input_waiting(self) -> bool:
        """Whether input is queued, a service call waits for the lock, or the worker is stopping.

        Display work (census, markers) gives way when this holds.
        """
        if self.session.lock_wanted():
            return True
        with self._cv:
            return bool(self._queue) or self._stopping

    def wake(self) -> None:
        """Make the worker look for owed display work (``session.markers_owed``)."""
        with self._cv:
            self._cv.notify()

    def _loop(self) -> None:
        """Drain the queue; do the display work owed after changes once input is quiet.

        A batch publishes its trajectory and then its status at once (:meth:`process`).
        The census of valid ranked paths and the markers are display work: they wait
        until no input arrived for ``QUIET_S`` (a burst goes straight to the next
        recovery) but at most ``DISPLAY_MAX_DELAY_S`` (so a steady stream of changes
        still updates them), and they give way to input that arrives while they run.
        """
        owed: Display | None = None
        while True:
            with self._cv:
                if owed is None:
                    while not self._queue and not self._stopping and not self.session.markers_owed:
                        self._cv.wait()
                elif not self._queue and not self._stopping:
                    self._cv.wait(display_wait(owed.since, time.perf_counter()))
                if self._stopping:
                    return
                batch = list(self._queue)
                self._queue.clear()
            if self.session.markers_owed:  # asked for by a service call: drawn with the display work
                s = self.session
                s.markers_owed = False
                census_of = s.census_key() if s.census_owed else None  # a ~/query that ran out of census time
                s.census_owed = False
                owed = owed or Display(time.perf_counter(), census_of)
            try:
                if batch:
                    owed = self.process(batch, owed)
                    if owed is not None and display_wait(owed.since, time.perf_counter()) == 0.0:
                        owed = self.finish(owed, overdue=True)
                elif owed is not None:
                    owed = self.finish(owed)
            except Exception as e:  # keep the worker alive whatever happens
                owed = None
                self.session.log.error(f"change worker: unexpected {type(e).__name__}: {e}\n{traceback.format_exc()}")

    def process(self, batch: list[Edit], owed: Display | None) -> Display | None:
        """Apply a batch in order, then recover once, publish the trajectory, then the status.

        Returns:
            The display work owed afterwards: ``owed`` (still due since when it was
            first owed) extended by this batch, or ``owed`` itself when the batch
            changed nothing.
        """
        s = self.session
        with s.lock:
            p = s.planner
            changed, recover, sources = s.apply_batch(batch)
            census_of = None
            recovered = recover and s.serving and p.is_ranked
            if recovered:
                trigger = ", ".join(dict.fromkeys(sources))
                received = min(ed.received for ed in batch)
                _, published = s.recover_and_publish(trigger, census=False, received=received)
                if published:
                    census_of = s.census_key()
            s.publish_status()  # right after the trajectory: it reports this recovery
            if not (changed or recovered):
                return owed
            since = owed.since if owed is not None and owed.markers else time.perf_counter()
            return Display(since, census_of)

    def finish(self, owed: Display, overdue: bool = False) -> Display | None:
        """The census of the last publication and its status, then the markers, unless input is waiting.

        Both give way to input that arrives while they run (they stop and stay owed).
        When ``overdue`` the markers are published even so: a steady stream of changes
        holds one recovery up by the marker work once every ``DISPLAY_MAX_DELAY_S``.

        Returns:
            None when everything is done, else the display work still owed.
        """
        s, waiting = self.session, self.input_waiting
        if owed.census_of is not None and not waiting():
            with s.lock:
                if run_census(s, owed.census_of, waiting):
                    owed = replace(owed, census_of=None)
        if owed.markers and (overdue or not waiting()):
            with s.lock:
                if s.publish_markers(stop=None if overdue else waiting):
                    owed = replace(owed, markers=False, since=time.perf_counter())
        return None if owed.census_of is None and not owed.markers else owed
