"""An rclpy multi-threaded executor that hands callbacks to its pool without busy-looping."""

from __future__ import annotations

import threading
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

from rclpy._rclpy_pybind11 import InvalidHandle
from rclpy.executors import MultiThreadedExecutor

HANDOFF_WAIT_S = 0.1
"""Longest the spinning thread of :class:`HandOffExecutor` waits for a pool thread to start a callback [s]."""


class _HandOffPool(ThreadPoolExecutor):
    """A thread pool whose :meth:`submit` returns once a pool thread has started the call.

    A callable submitted again while it is still queued or running is not queued a
    second time: the caller waits for the start of the first submission instead.

    Args:
        max_workers: pool threads.
        wait_s: longest :meth:`submit` waits for the start [s] (all threads busy: it
            returns, the call stays queued).
    """

    def __init__(self, max_workers: int, wait_s: float = HANDOFF_WAIT_S) -> None:
        super().__init__(max_workers, thread_name_prefix="mpv_executor")
        self._wait_s = wait_s
        self._pending_lock = threading.Lock()
        self._pending: dict[Any, tuple[threading.Event, Future]] = {}

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        with self._pending_lock:
            entry = self._pending.get(fn)
            if entry is None:
                started = threading.Event()

                def run() -> Any:
                    started.set()
                    try:
                        return fn(*args, **kwargs)
                    finally:
                        with self._pending_lock:
                            self._pending.pop(fn, None)

                entry = self._pending[fn] = (started, super().submit(run))
        started, future = entry
        started.wait(self._wait_s)  # the GIL is free meanwhile: this is what lets the pool thread start
        return future


class HandOffExecutor(MultiThreadedExecutor):
    """rclpy's :class:`~rclpy.executors.MultiThreadedExecutor` without its busy loop.

    In rclpy up to at least 7.1.x (Jazzy) the executor hands a ready callback to its
    thread pool and goes straight back to looking for work; a callback that is queued
    in the pool but not started yet is found again, handed over again and the loop
    does not wait (ros2/rclpy#1452, fixed upstream by ros2/rclpy#1547). The spinning
    thread then loops holding the GIL, and the pool thread that should run the
    callback starts it only after 20-300 ms (measured here: ``mpv demo --ros``,
    publication to subscription callback, 2 CPUs). This executor's pool makes the
    spinning thread wait, GIL released, until a pool thread has started the
    callback (at most ``HANDOFF_WAIT_S`` when every thread is busy), so a callback
    starts within about a millisecond, and it never queues a callback twice.

    Args:
        num_threads: pool threads (the node needs at least 3, see the module docstring).
        context: the rclpy context.
    """

    def __init__(self, num_threads: int = 4, *, context: Any = None) -> None:
        super().__init__(num_threads=num_threads, context=context)
        self._executor.shutdown(wait=False)  # the stock pool has started no thread yet
        self._executor = _HandOffPool(num_threads)

    def wait_for_ready_callbacks(self, *args: Any, **kwargs: Any) -> Any:
        """rclpy's, but a wait set that met an entity destroyed meanwhile is built again.

        A subscription's QoS event handler destroyed by another thread (a lifecycle
        transition, a reconfiguration, a node destroyed while a shared executor spins)
        between rclpy taking its list of waitables and entering them makes rclpy
        (Jazzy) raise ``InvalidHandle`` from ``add_to_wait_set`` and end the spin: it
        skips the failed enter but adds the waitable anyway. The node has already
        dropped that handler from its waitables, so the next pass does not meet it.
        """
        while True:
            try:
                return super().wait_for_ready_callbacks(*args, **kwargs)
            except InvalidHandle:
                self._cb_iter = None  # that generator is finished; the next call builds a new one
