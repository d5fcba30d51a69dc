"""Tests of mpv_planner.bench.cluster: the progress bar, and failed or lost runs on a Dask cluster.

Equality of distributed and serial tables is tested end to end in test_bench.py.
"""

from __future__ import annotations

import io
import os
import time

import pytest

from mpv_planner.bench.cluster import Progress, collect_runs
from mpv_planner.bench.runs import STATUS_LOST, RunTask, failed_row


def test_progress_bar_lines():
    s = io.StringIO()
    bar = Progress(2, stream=s)
    bar.update("a")
    bar.update("b")
    lines = s.getvalue().splitlines()
    assert len(lines) == 2 and lines[-1].startswith("[" + "#" * 28 + "] 2/2") and lines[-1].endswith("b")
    quiet = io.StringIO()
    Progress(1, stream=quiet, enabled=False).update("x")
    assert quiet.getvalue() == ""


def test_a_run_that_raises_or_kills_its_worker_is_a_lost_row_with_its_error():
    pytest.importorskip("distributed")
    import dask

    def runner(task, threads):
        if task.seed == 2:
            raise ValueError("boom in run 2")
        if task.seed == 3:
            time.sleep(2.0)  # after runs 1 and 2 came back (their results die with the worker otherwise)
            os._exit(3)  # the worker process dies
        row = failed_row(task, "solved", f"threads {threads}")
        row["success"] = True
        return row

    tasks = [RunTask("cluttered", "mpv", i, i, None, 1.0) for i in (1, 2, 3)]
    out = io.StringIO()
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        rows = collect_runs(tasks, jobs=2, stream=out, runner=runner)
    assert [r["seed"] for r in rows] == [1, 2, 3], rows
    share = max(1, (os.cpu_count() or 1) // 2)  # each of the 2 workers gets its share of the cores
    assert rows[0]["success"] and rows[0]["message"] == f"threads {share}", (rows[0]["status"], rows[0]["message"])
    assert rows[1]["status"] == STATUS_LOST and "ValueError: boom in run 2" in rows[1]["message"]
    assert rows[2]["status"] == STATUS_LOST and "KilledWorker" in rows[2]["message"]
    assert out.getvalue().count("\n") == 3  # the bar counted every run
