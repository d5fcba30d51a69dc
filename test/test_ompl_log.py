"""Tests of mpv_planner.bench.ompl_log: OMPL benchmark logs and the Planner Arena database.

The reference is OMPL's own reader (``ompl.tools.readBenchmarkLog`` and ``computeViews``,
what ``ompl_benchmark_statistics.py`` runs): the database it makes from our logs must equal
the one we write, table by table and view by view.
"""

from __future__ import annotations

import math
import sqlite3

import pytest
from bench_rows import row

from mpv_planner.bench import ompl_log
from mpv_planner.bench.runs import STATUS_ERROR

TABLES = ("experiments", "plannerConfigs", "enums", "runs", "progress")
VIEWS = ("bestPlannerConfigsPerExperiment", "bestPlannerConfigs")


@pytest.fixture
def rows():
    return [
        row(seed=1, method="ranked", ranked_paths=12, valid_paths=5, samples=300),
        row(seed=2, method="repaired", ranked_paths=11, valid_paths=0, samples=300, clearance=math.inf),
        row(planner="AORRTC", seed=1),
        row(planner="AORRTC", seed=2, success=False),
        row(planner="AORRTC", seed=3, success=False, status=STATUS_ERROR, message="PlanningError: x"),
        row(scenario="pick_and_place", seed=1, method="fallback"),
        row(scenario="pick_and_place", planner="AORRTC", seed=1),
    ]


@pytest.fixture
def written(rows, tmp_path):
    for r in rows:
        r.setdefault("time_limit_s", 5.0)
        r["time_limit_s"] = 5.0
        r["resolution"] = 0.05
        r["checks"] = 100 * r["seed"]
    exps = ompl_log.experiments(rows, {"runs": 3})
    logs = ompl_log.write_logs(exps, tmp_path / "ompl")
    db = ompl_log.write_database(exps, tmp_path / "benchmark.db")
    return exps, logs, db


def _dump(path):
    with sqlite3.connect(path) as c:
        out = {}
        for t in TABLES + VIEWS:
            cur = c.execute(f"SELECT * FROM {t}")
            out[t] = ([d[0] for d in cur.description], cur.fetchall())
        for t in TABLES:
            out[f"{t} types"] = [(r[1], r[2]) for r in c.execute(f"PRAGMA table_info({t})")]
    return out


def test_one_log_per_scenario_in_the_ompl_layout(written):
    exps, logs, _ = written
    assert [p.name for p in logs] == ["mpv_bench_cluttered.log", "mpv_bench_pick_and_place.log"]
    lines = logs[0].read_text().splitlines()
    assert lines[:2] == ["MPV version 0.1.0", "Experiment mpv_bench_cluttered"]
    assert lines[2].startswith("Running on ") and lines[3].startswith("Starting at ")
    assert "5.0 seconds per run" in lines and "3 runs per planner" in lines and "2 planners" in lines
    assert "status|solved|DNF|error" in lines
    assert "recovery_method|ranked|repaired|fallback" in lines
    mpv = lines.index("mpv")
    assert lines[mpv + 1 : mpv + 4] == ["2 common properties", "resolution REAL = 0.05", "samples VARCHAR(32) = 300"]
    assert "recovery method ENUM" in lines and "hausdorff REAL" in lines and "2 runs" in lines
    assert lines[-1] == "." and all(line.endswith("; ") for line in lines if line.count("; ") > 5)


def test_ompl_reader_makes_our_database_from_our_logs(written, tmp_path):
    tools = pytest.importorskip("ompl.tools")
    _, logs, db = written
    ref = tmp_path / "reference.db"
    tools.readBenchmarkLog(str(ref), [str(p) for p in logs], False)
    tools.computeViews(str(ref), False)
    ours, theirs = _dump(db), _dump(ref)
    assert ours.keys() == theirs.keys()
    for key in ours:
        assert ours[key] == theirs[key], key


def test_database_schema_and_run_values(written, rows):
    _, _, db = written
    with sqlite3.connect(db) as c:
        names = {r[0] for r in c.execute("SELECT name FROM sqlite_master WHERE type IN ('table', 'view')")}
        assert names >= set(TABLES) | set(VIEWS)
        columns = [r[1] for r in c.execute("PRAGMA table_info(runs)")]
        assert columns[:3] == ["id", "experimentid", "plannerid"]
        for col in ("time", "solved", "status", "path_length", "hausdorff", "recovery_method", "recovery_time"):
            assert col in columns
        status = {v: k for k, v in c.execute("SELECT description, value FROM enums WHERE name = 'status'")}
        method = {v: k for k, v in c.execute("SELECT description, value FROM enums WHERE name = 'recovery_method'")}
        got = c.execute(
            "SELECT e.name, p.name, r.seed, r.time, r.solved, r.status, r.path_length, r.hausdorff, "
            "r.recovery_method, r.recovery_time, r.graph_states, r.path_clearance "
            "FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
            "ORDER BY r.id"
        ).fetchall()
        assert c.execute("SELECT count(*) FROM progress").fetchone()[0] == 0
    assert len(got) == len(rows)
    for g, r in zip(got, rows):
        exp, planner, seed, t, solved, st, length, hd, meth, rec_t, nodes, clear = g
        assert (exp, planner, seed) == (f"mpv_bench_{r['scenario']}", r["planner"], r["seed"])
        assert t == pytest.approx(r["time_s"]) and solved == int(r["success"]) and status[st] == r["status"]
        if r["success"]:
            assert length == pytest.approx(r["new_cost"]) and hd == pytest.approx(r["hausdorff"])
        else:
            assert length is None and hd is None
        if r["planner"] == "mpv":
            assert method[meth] == r["method"] and rec_t == pytest.approx(r["time_new_s"])
        else:
            assert meth is None and rec_t is None
        assert nodes == (int(r["nodes"]) if math.isfinite(r["nodes"]) else None)
        assert clear is None if not math.isfinite(r["new_clearance"]) else clear == pytest.approx(r["new_clearance"])


def test_planner_arena_views_rank_planners_by_solved_then_time(written):
    _, _, db = written
    with sqlite3.connect(db) as c:
        best = c.execute(
            "SELECT p.name, b.avg_solved FROM bestPlannerConfigs b JOIN plannerConfigs p ON b.plannerid = p.id"
        ).fetchall()
    assert best[0] == ("mpv", 1.0)  # every MPV run solved
    assert dict(best)["AORRTC"] == pytest.approx(2 / 4)  # 1 of 3 on cluttered, 1 of 1 on pick and place
