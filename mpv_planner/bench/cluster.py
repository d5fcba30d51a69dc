"""Running the benchmark's runs: in this process, or on a Dask cluster.

:func:`collect_runs` takes independent :class:`~mpv_planner.bench.runs.RunTask` objects
and returns their rows in task order:

* ``jobs == 1`` and no scheduler: one after the other in this process (Dask is not needed);
* otherwise each run is submitted to a :class:`distributed.Client`: of an existing cluster
  (``scheduler="tcp://HOST:PORT"``), or of a :class:`distributed.LocalCluster` started here
  with ``jobs`` worker processes of one thread each.

Each run executes with its worker's share of the cores for numba's threads (the collision
checker's batches) and for BLAS: ``cores // jobs`` on a local cluster, ``cores of the host //
threads of the workers on that host`` on an existing one. Every worker loads the numba kernels
before the runs start. A run is a pure function of its task, so the rows do not depend on
where it ran, except the timing columns.

A run that raised inside :func:`~mpv_planner.bench.runs.run_task` is an ``"error"`` row (it
never raises); a run whose worker died or whose result could not be fetched is a ``"lost"``
row with the reason. No run is missing from the result.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any, TextIO

from mpv_planner.bench.runs import STATUS_LOST, RunTask, failed_row, run_task
from mpv_planner.errors import PlanningError

__all__ = ["Progress", "collect_runs", "run_with_threads", "describe_cluster"]

CONNECT_TIMEOUT_S = 10.0
"""How long :func:`collect_runs` tries to reach a ``scheduler`` before it gives up [s]."""

_DASK_HINT = 'install the benchmark extra:  pip install ".[bench]"  (dask[distributed])'


class Progress:
    """A progress bar over finished runs on a text stream (stderr by default).

    On a terminal it redraws one line; otherwise it prints one line per finished run.
    """

    def __init__(self, total: int, stream: TextIO | None = None, width: int = 28, enabled: bool = True) -> None:
        self.total, self.done, self.width = max(int(total), 1), 0, width
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.t0 = time.perf_counter()
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def update(self, label: str = "") -> None:
        """Count one more finished run, labelled ``label``."""
        self.done += 1
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.t0
        eta = elapsed / self.done * (self.total - self.done)
        fill = int(round(self.width * self.done / self.total))
        bar = "#" * fill + "-" * (self.width - fill)
        text = f"[{bar}] {self.done}/{self.total} {elapsed:6.0f}s eta {eta:5.0f}s {label}"
        if self.tty:
            self.stream.write("\r" + text[:150].ljust(150))
            if self.done >= self.total:
                self.stream.write("\n")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()


def _quiet_ompl() -> None:
    try:
        from mpv_planner.ompl.bridge import set_log_level

        set_log_level("error")
    except Exception:  # noqa: BLE001 (OMPL missing: baselines fail as errors anyway)
        pass


def run_with_threads(task: RunTask, threads: int | dict[str, int]) -> dict[str, Any]:
    """:func:`run_task` with numba and BLAS limited to ``threads`` threads, OMPL's output off.

    The worker entry point. numba's thread count is per calling thread
    (:func:`numba.set_num_threads`), so it is set here, in the thread that runs the task.

    Args:
        task: the run.
        threads: threads for this run, or worker address -> threads (the worker running
            this looks itself up; 1 when it is not listed, e.g. it joined after submission).
    """
    import numba
    from threadpoolctl import threadpool_limits

    if isinstance(threads, dict):
        from distributed import get_worker

        threads = threads.get(get_worker().address, 1)
    launched = numba.config.NUMBA_NUM_THREADS  # type: ignore[attr-defined]  # set at import, not declared
    numba.set_num_threads(max(1, min(int(threads), launched)))
    _quiet_ompl()
    with threadpool_limits(limits=int(threads), user_api="blas"):
        return run_task(task)


def _prepare_worker() -> None:
    """Load every numba kernel in the worker process before its first run, as ``mpv`` does in its
    own process, so that no run's time includes loading (or compiling) machine code."""
    from mpv_planner import kernels

    kernels.warm_up()


def _host(address: str) -> str:
    return address.split("://", 1)[-1].rsplit(":", 1)[0]


def _shares(client: Any) -> dict[str, int]:
    """Worker address -> its share of its host's cores (cores // threads of the workers on that host)."""
    cores = client.run(os.cpu_count)
    workers = client.scheduler_info(n_workers=-1)["workers"]
    per_host: dict[str, int] = {}
    for addr, w in workers.items():
        per_host[_host(addr)] = per_host.get(_host(addr), 0) + int(w.get("nthreads", 1))
    return {addr: max(1, int(cores.get(addr) or 1) // max(per_host[_host(addr)], 1)) for addr in workers}


def _result(future: Any, attempts: int = 3) -> dict[str, Any]:
    """The future's row; when fetching it failed but the run did not (its worker died holding
    the result), wait for the scheduler to recompute it, up to ``attempts`` times."""
    for attempt in range(attempts):
        try:
            return future.result()
        except Exception:
            if future.status == "error" or attempt == attempts - 1:
                raise
    raise AssertionError("unreachable")


def describe_cluster(jobs: int, scheduler: str | None) -> str:
    """How :func:`collect_runs` runs with these arguments (for the results' header)."""
    if scheduler:
        return f"Dask cluster at {scheduler}"
    if jobs <= 1:
        return "serial, in one process"
    return f"Dask LocalCluster, {jobs} worker processes x 1 thread"


def collect_runs(
    tasks: Sequence[RunTask],
    jobs: int = 1,
    scheduler: str | None = None,
    progress: bool = True,
    stream: TextIO | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
    runner: Callable[[RunTask, int | dict[str, int]], dict[str, Any]] | None = None,
) -> list[dict[str, Any]]:
    """Run ``tasks`` serially or on a Dask cluster and return their rows in task order.

    Args:
        tasks: independent, seeded runs.
        jobs: worker processes of a local cluster; 1 without ``scheduler`` runs here, serially.
        scheduler: address of an existing Dask scheduler (``tcp://HOST:PORT``); ``jobs`` is
            then ignored.
        progress: draw a progress bar over finished runs on ``stream`` (stderr by default).
        stream: where the progress bar goes.
        on_row: called with each row as it finishes (in completion order).
        runner: what a worker calls with a task and its thread share (default
            :func:`run_with_threads`; serial runs call :func:`run_task`); it must be picklable.

    Returns:
        One row per task, in the order of ``tasks``; rows do not depend on ``jobs`` or
        ``scheduler`` except for the timing columns.

    Raises:
        PlanningError: Dask is needed but not installed, or the scheduler cannot be reached.
    """
    bar = Progress(len(tasks), stream, enabled=progress)
    rows: list[dict[str, Any] | None] = [None] * len(tasks)

    def done(i: int, row: dict[str, Any]) -> None:
        rows[i] = row
        tag = "ok" if row["success"] else row["status"]
        bar.update(f"{row['scenario']}/{row['planner']} seed {row['seed']}: {tag}")
        if on_row:
            on_row(row)

    if scheduler is None and jobs <= 1:
        _quiet_ompl()  # this process's thread settings stay as they are
        for i, t in enumerate(tasks):
            done(i, runner(t, os.cpu_count() or 1) if runner else run_task(t))
    else:
        _on_cluster(tasks, jobs, scheduler, done, runner or run_with_threads)
    return [r if r is not None else failed_row(t, STATUS_LOST, "no result") for r, t in zip(rows, tasks)]


def _restore_environ(saved: dict[str, str | None]) -> None:
    """Put back the environment variables ``saved`` (None: unset)."""
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


def _on_cluster(
    tasks: Sequence[RunTask],
    jobs: int,
    scheduler: str | None,
    done: Callable[[int, dict[str, Any]], None],
    runner: Callable[[RunTask, int | dict[str, int]], dict[str, Any]],
) -> None:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as e:
        raise PlanningError(f"--jobs {jobs} / --scheduler need Dask ({e}); {_DASK_HINT}") from None

    cluster = None
    saved: dict[str, str | None] = {}
    try:
        if scheduler:
            try:
                client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError) as e:
                raise PlanningError(f"cannot reach the Dask scheduler --scheduler {scheduler!r}: {e}") from None
            threads: int | dict[str, int] = _shares(client)
        else:
            import dask

            share = max(1, (os.cpu_count() or 1) // jobs)
            env = {k: str(share) for k in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS")}
            # before the worker process starts, not after: a spawned worker re-imports the
            # parent's main module (``mpv`` imports numba), and numba fixes its thread count at
            # import; a count changed later fails the next compile ("Cannot set NUMBA_NUM_THREADS")
            pre_spawn = {**dask.config.get("distributed.nanny.pre-spawn-environ", default={}), **env}
            # the nanny sets these in this process too before it spawns a worker; this
            # process's numba keeps its own count, so its next compile must see it again
            saved = {k: os.environ.get(k) for k in pre_spawn}
            try:
                with dask.config.set({"distributed.nanny.pre-spawn-environ": pre_spawn}):
                    cluster = LocalCluster(
                        n_workers=jobs,
                        threads_per_worker=1,
                        processes=True,
                        host="127.0.0.1",
                        dashboard_address=None,
                        silence_logs=logging.ERROR,
                        env=env,
                    )
            finally:
                _restore_environ(saved)
            client = Client(cluster)
            threads = share
        with client:
            client.run(_prepare_worker)  # workers that join later load the kernels in their first run
            futures = [client.submit(runner, t, threads, pure=False) for t in tasks]
            index = {f.key: i for i, f in enumerate(futures)}
            for f in as_completed(futures):
                i = index[f.key]
                try:
                    row = _result(f)
                except Exception as e:  # noqa: BLE001 (a lost worker or result is one failed run)
                    row = failed_row(tasks[i], STATUS_LOST, f"run lost on the cluster: {type(e).__name__}: {e}")
                done(i, row)
                f.release()
    finally:
        if cluster is not None:
            cluster.close()
            _restore_environ(saved)  # a worker restarted meanwhile set them again
