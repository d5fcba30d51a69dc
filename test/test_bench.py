"""Acceptance of ``mpv bench`` (mpv_planner.bench.campaign through the command line).

Default suite: one quick serial bench (cluttered, 300 roadmap samples, mpv and
RRTConnect, seeds 1 and 2; a module fixture shared by every test here), the same bench on a
two-worker Dask LocalCluster and through ``--scheduler`` on a scheduler and two workers
started as processes, which must give the serial run's tables, plus ``mpv bench --speed``
and argument errors. Full experiments (every scenario, 15 seeds, the paper's planners) are
marked ``slow``: ``pytest -m slow test/test_bench.py``. No test asserts on a timing.
"""

from __future__ import annotations

import csv
import json
import math
import os
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mpv_planner.bench import report
from mpv_planner.bench.runs import COLUMNS, STATUS_ERROR, TIMING_COLUMNS, parse_planners
from mpv_planner.cli import commands as cli
from mpv_planner.model.resources import SCENARIO_NAMES

QUICK = [
    "--scenario",
    "cluttered",
    "--runs",
    "2",
    "--samples",
    "300",
    "--planners",
    "mpv,RRTConnect",
    "--time-limit",
    "2",
    "--no-progress",
]

DETERMINISTIC = [c for c in COLUMNS if c not in TIMING_COLUMNS]
"""Columns that must not depend on where a run ran (methods, costs, nodes, distances, ...)."""


def deterministic(rows: list[dict]) -> list[dict]:
    return [{k: ("nan" if isinstance(r[k], float) and math.isnan(r[k]) else r[k]) for k in DETERMINISTIC} for r in rows]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """``(exit code, out dir, stdout, rows)`` of the quick bench, serial (the only quick bench here)."""
    out = tmp_path_factory.mktemp("serial")
    cap = _Capture()
    with cap:
        rc = cli.main(["bench", *QUICK, "--out", str(out)])
    return rc, out, cap.text, report.read_csv(out / "runs.csv")


class _Capture:
    """stdout of a block (the fixture is module-scoped, so capsys is not available)."""

    def __enter__(self):
        import contextlib
        import io

        self._buf = io.StringIO()
        self._cm = contextlib.redirect_stdout(self._buf)
        self._cm.__enter__()
        return self

    def __exit__(self, *exc):
        self._cm.__exit__(*exc)
        self.text = self._buf.getvalue()


def test_parser_bench_options():
    a = cli.build_parser().parse_args(["bench"])
    assert (a.scenario, a.runs, a.jobs, a.scheduler, a.time_limit, a.out, a.samples, a.repeats, a.progress) == (
        "all",
        15,
        1,
        None,
        10.0,
        "mpv_out/bench",
        None,
        5,
        True,
    )
    assert a.planners == "mpv,LazyPRMstar,AORRTC,InformedRRTstar"
    assert not cli.build_parser().parse_args(["bench", "--no-progress"]).progress
    assert cli.build_parser().parse_args(["bench", "--scheduler", "tcp://h:1"]).scheduler == "tcp://h:1"


def test_quick_bench_writes_tables_csv_figure_and_ompl_formats(serial):
    rc, out, stdout, rows = serial
    assert rc == 0, [r["message"] for r in rows]
    names = {p.name for p in out.iterdir()}
    assert names >= {"results.md", "runs.csv", "fig6.png", "benchmark.db", "ompl", "results_report.json"}
    assert [p.name for p in (out / "ompl").iterdir()] == ["mpv_bench_cluttered.log"]
    from mpv_planner.bench.artefacts import read_artefact

    art = read_artefact("results_report", out)  # the stamped tables the docs are filled from
    assert art["stamp"]["command"].startswith("mpv bench")
    assert art["tables"]["table1"]["header"][:2] == ["Environments", "Total paths"]
    assert "## Table III" in stdout  # the tables are printed too
    text = (out / "results.md").read_text()
    for head in ("Table I", "Table II", "Table III", "Fig. 6", "Execution time"):
        assert f"## {head}" in text
    assert "| Environments | Total paths | Cost | N_nodes | N_edges |" in text
    assert "| Environments | Our approach (MPV) | RRTConnect |" in text
    claim = report.table3_claim(rows)["cluttered"]
    verdict = "holds" if claim["holds"] else "does not hold"
    assert f"- Cluttered: {verdict}: MPV " in text
    with (out / "runs.csv").open() as f:
        assert tuple(next(csv.reader(f))) == COLUMNS
    with sqlite3.connect(out / "benchmark.db") as db:
        assert db.execute("SELECT count(*) FROM runs").fetchone()[0] == len(rows)
        durations = [d for (d,) in db.execute("SELECT trajectory_duration FROM runs")]
    assert durations == [r["new_trajectory_duration_s"] for r in rows]


def test_quick_bench_rows_hold_consistent_metrics(serial):
    _, _, _, rows = serial
    assert [(r["planner"], r["seed"]) for r in rows] == [("mpv", 1), ("mpv", 2), ("RRTConnect", 1), ("RRTConnect", 2)]
    for r in rows:
        assert r["success"], r["message"]
        for k in ("time_s", "cost", "nodes", "clearance", "path_nodes", "hausdorff", "initial_cost", "new_cost"):
            assert math.isfinite(r[k]) and r[k] > 0, k
        assert r["smoothness"] >= 0
        assert r["cost"] == pytest.approx(0.5 * (r["initial_cost"] + r["new_cost"]))
        for which in ("initial", "new"):  # every planner's paths timed as the robot executes them
            assert r[f"{which}_trajectory_duration_s"] > 0.0
            assert 2 <= r[f"{which}_trajectory_vertices"] <= r[f"{which}_path_nodes"]
        mean = 0.5 * (r["initial_trajectory_duration_s"] + r["new_trajectory_duration_s"])
        assert r["trajectory_duration_s"] == pytest.approx(mean)
        assert r["time_s"] == pytest.approx(r["time_initial_s"] + r["time_new_s"])
        assert r["dof"] == 3 and r["reduced_dof"] == 2
        assert r["reconfigurations"] == r["new_path_nodes"] - r["initial_path_nodes"]
    for mpv in rows[:2]:
        assert mpv["nodes"] == mpv["nodes_initial"] == mpv["nodes_new"] >= 300
        # the top-ranked roadmap path: cost ranks first (to 1e-3 of the start-goal
        # distance, < 2*pi*sqrt(3) on this arm): it costs the ranked set's minimum, up to that tolerance
        assert mpv["ranked_paths"] >= 1
        assert -1e-9 <= mpv["raw_initial_cost"] - mpv["ranked_cost_min"] <= 1e-3 * 2 * math.pi * math.sqrt(3)
        # the followed initial path is the top-ranked one shortened: never longer
        assert mpv["initial_cost"] <= mpv["raw_initial_cost"] + 1e-9
        assert mpv["method"] in ("kept", "local", "ranked", "repaired", "fallback")
    for rrt in rows[2:]:
        assert rrt["nodes"] == pytest.approx(0.5 * (rrt["nodes_initial"] + rrt["nodes_new"]))


def test_two_worker_local_cluster_gives_the_serial_tables(serial, tmp_path):
    pytest.importorskip("distributed")
    import os

    _, out1, _, rows1 = serial
    keys = ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS")
    before = {k: os.environ.get(k) for k in keys}
    rc = cli.main(["bench", *QUICK, "--jobs", "2", "--out", str(tmp_path)])
    assert rc == 0
    # the workers' thread counts do not stay in this process (its numba would refuse to compile)
    assert {k: os.environ.get(k) for k in keys} == before
    rows2 = report.read_csv(tmp_path / "runs.csv")
    assert deterministic(rows2) == deterministic(rows1)
    assert "LocalCluster, 2 worker processes" in (tmp_path / "results.md").read_text()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dask_cluster(tmp_path):
    """``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1; killed at teardown."""
    pytest.importorskip("distributed")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path.cwd()), os.environ.get("PYTHONPATH", "")])}
    log = (tmp_path / "dask.log").open("w")
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", str(port)]
            + ["--no-dashboard"],
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    ]
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.2)
        else:
            pytest.fail("dask scheduler did not start: " + (tmp_path / "dask.log").read_text())
        for _ in range(2):
            procs.append(
                subprocess.Popen(
                    [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1"]
                    + ["--nworkers", "1", "--host", "127.0.0.1", "--no-dashboard"],
                    env=env,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                )
            )
        from distributed import Client

        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=90)
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=10)
        log.close()


def test_bench_on_a_scheduler_gives_the_serial_tables(serial, dask_cluster, tmp_path):
    _, _, _, rows1 = serial
    rc = cli.main(["bench", *QUICK, "--scheduler", dask_cluster, "--out", str(tmp_path)])
    assert rc == 0
    assert deterministic(report.read_csv(tmp_path / "runs.csv")) == deterministic(rows1)
    assert f"Dask cluster at {dask_cluster}" in (tmp_path / "results.md").read_text()


def test_bench_with_an_unreachable_scheduler_is_an_error(tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed")
    from mpv_planner.bench import cluster

    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 2.0)
    address = f"tcp://127.0.0.1:{_free_port()}"
    rc = cli.main(["bench", *QUICK, "--scheduler", address, "--out", str(tmp_path)])
    assert rc == 2
    assert address in capsys.readouterr().err


def test_cli_bench_speed_quick(tmp_path, capsys):
    rc = cli.main(
        ["bench", "--speed", "--scenario", "cluttered", "--runs", "1", "--samples", "300", "--time-limit", "2"]
        + ["--repeats", "1", "--out", str(tmp_path)]
    )
    assert rc == 0
    assert "Re-plan / recovery" in capsys.readouterr().out
    s = json.loads((tmp_path / "speed.json").read_text())["scenarios"][0]
    assert s["replan_ratio"] > 0 and s["validate_ratio"] > 0


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--planners", "mpv,Nope"], "unknown planner 'Nope'"),
        (["--scenario", "no_such_scenario"], "no_such_scenario"),
        (["--runs", "0"], "--runs must be a positive integer"),
        (["--jobs", "0"], "--jobs must be a positive integer"),
        (["--samples", "-3"], "--samples must be a positive integer"),
        (["--time-limit", "-1"], "--time-limit must be a positive number"),
    ],
)
def test_cli_bench_bad_arguments(tmp_path, capsys, argv, needle):
    rc = cli.main(["bench", *QUICK, "--out", str(tmp_path), *argv])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("mpv: error:") and needle in err
    assert not any(tmp_path.iterdir())  # nothing written on bad input


def test_outputs_are_under_out(tmp_path):
    """Nothing is written outside ``--out`` (the default mpv_out/bench is not touched)."""
    from mpv_planner.bench.campaign import write_outputs

    before = Path("mpv_out/bench/runs.csv").stat().st_mtime if Path("mpv_out/bench/runs.csv").exists() else None
    write_outputs([], tmp_path / "empty")  # empty results still give well-formed files
    assert (tmp_path / "empty" / "results.md").read_text().startswith("# MPV benchmark")
    after = Path("mpv_out/bench/runs.csv").stat().st_mtime if Path("mpv_out/bench/runs.csv").exists() else None
    assert before == after


# ---------------------------------------------------------------------------- full experiments
@pytest.fixture(scope="module")
def full_tables(tmp_path_factory):
    """``mpv bench --scenario all --runs 15`` with the paper's planners (about 10 min on 2 cores)."""
    out = tmp_path_factory.mktemp("full_tables")
    rc = cli.main(["bench", "--scenario", "all", "--runs", "15", "--jobs", "2", "--out", str(out), "--no-progress"])
    planners = parse_planners(cli.build_parser().parse_args(["bench"]).planners)
    return rc, out, report.read_csv(out / "runs.csv"), planners


@pytest.mark.slow
def test_full_tables_all_scenarios(full_tables):
    rc, out, rows, planners = full_tables
    assert len(rows) == len(SCENARIO_NAMES) * len(planners) * 15
    assert rc == 0, [r["message"] for r in rows if r["status"] == STATUS_ERROR]
    text = (out / "results.md").read_text()
    for s in SCENARIO_NAMES:
        assert report.scenario_label(s) in text
        assert sum(r["success"] for r in rows if r["scenario"] == s and r["planner"] == "mpv") >= 14, s
    # every baseline reports at most its limit (twice: plan and re-plan) unless it solved both
    for r in rows:
        if r["planner"] != "mpv" and not r["success"]:
            assert r["time_s"] <= 2 * r["time_limit_s"], r
    assert "The paper's claim (Table III)" in text


@pytest.mark.slow
def test_full_speed_all_scenarios(tmp_path):
    """``mpv bench --speed --scenario all --runs 5``: structure only (speed is not asserted)."""
    rc = cli.main(["bench", "--speed", "--scenario", "all", "--runs", "5", "--out", str(tmp_path)])
    assert rc == 0
    d = json.loads((tmp_path / "speed.json").read_text())
    assert [s["scenario"] for s in d["scenarios"]] == list(SCENARIO_NAMES)
    for s in d["scenarios"]:
        assert not s["errors"], s["errors"]
        assert s["replan_ratio"] is not None and math.isfinite(s["replan_ratio"]) and s["replan_ratio"] > 0


@pytest.mark.slow
def test_collision_benchmark_runs(capsys):
    assert cli.main(["bench", "--collision"]) == 0
    out = capsys.readouterr().out
    for s in SCENARIO_NAMES:
        assert s in out
