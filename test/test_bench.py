"""Tests of ``mpv bench`` (mpv_planner.bench.collision_speed dispatch through the CLI).

Default suite: a quick ``mpv bench`` and ``mpv bench --speed`` through the command line
and argument errors. Full experiments (every scenario, 15 seeds, the paper's planners)
are marked ``slow``: ``pytest -m slow test/test_bench.py``. No test asserts on a timing.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from mpv_planner.bench import campaign as ex
from mpv_planner.cli import commands as cli
from mpv_planner.model.resources import SCENARIO_NAMES

QUICK = [
    "--scenario",
    "cluttered",
    "--runs",
    "1",
    "--samples",
    "300",
    "--planners",
    "mpv,RRTConnect",
    "--time-limit",
    "2",
    "--no-progress",
]


def test_parser_bench_options():
    a = cli.build_parser().parse_args(["bench"])
    assert (a.scenario, a.runs, a.jobs, a.time_limit, a.out, a.samples, a.repeats, a.progress) == (
        "all",
        15,
        1,
        10.0,
        "mpv_out/bench",
        None,
        5,
        True,
    )
    assert a.planners == "mpv,LazyPRMstar,AORRTC,InformedRRTstar"
    assert not cli.build_parser().parse_args(["bench", "--no-progress"]).progress


def test_cli_bench_quick(tmp_path, capsys):
    rc = cli.main(["bench", *QUICK, "--out", str(tmp_path)])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    assert {p.name for p in tmp_path.iterdir()} >= {"results.md", "runs.csv", "fig6.png"}
    assert "## Table III" in cap.out  # the tables are printed too
    rows = ex.read_csv(tmp_path / "runs.csv")
    assert [r["planner"] for r in rows] == ["mpv", "RRTConnect"]
    assert all(r["success"] for r in rows)


def test_cli_bench_speed_quick(tmp_path, capsys):
    rc = cli.main(
        [
            "bench",
            "--speed",
            "--scenario",
            "cluttered",
            "--runs",
            "1",
            "--samples",
            "300",
            "--time-limit",
            "2",
            "--repeats",
            "1",
            "--out",
            str(tmp_path),
        ]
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
    ],
)
def test_cli_bench_bad_arguments(tmp_path, capsys, argv, needle):
    rc = cli.main(["bench", *QUICK, "--out", str(tmp_path), *argv])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("mpv: error:") and needle in err


# ---------------------------------------------------------------------------- full experiments
@pytest.fixture(scope="module")
def full_tables(tmp_path_factory):
    """``mpv bench --scenario all --runs 15`` with the paper's planners (about 10 min on 2 cores)."""
    out = tmp_path_factory.mktemp("full_tables")
    rc = cli.main(["bench", "--scenario", "all", "--runs", "15", "--jobs", "2", "--out", str(out), "--no-progress"])
    planners = ex.parse_planners(cli.build_parser().parse_args(["bench"]).planners)
    return rc, out, ex.read_csv(out / "runs.csv"), planners


@pytest.mark.slow
def test_full_tables_all_scenarios(full_tables):
    rc, out, rows, planners = full_tables
    assert len(rows) == len(SCENARIO_NAMES) * len(planners) * 15
    assert rc == 0, [r["message"] for r in rows if r["status"] == ex.STATUS_ERROR]
    text = (out / "results.md").read_text()
    for s in SCENARIO_NAMES:
        assert ex.scenario_label(s) in text
        assert sum(r["success"] for r in rows if r["scenario"] == s and r["planner"] == "mpv") >= 14, s


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="not reproduced (README, Results): MPV's recovery often switches to another "
    "ranked path or repairs through the roadmap, far from the initial path",
)
def test_paper_table3_claim_mpv_recovery_path_stays_closest_to_the_initial_one(full_tables):
    _, _, rows, planners = full_tables
    for s in SCENARIO_NAMES:
        mpv = ex.mean_std(r["hausdorff"] for r in rows if r["scenario"] == s and r["planner"] == "mpv" and r["success"])
        assert mpv[2] > 0, f"MPV never succeeded on {s}"
        for p in planners[1:]:
            other = ex.mean_std(
                r["hausdorff"] for r in rows if r["scenario"] == s and r["planner"] == p and r["success"]
            )
            if other[2]:
                assert mpv[0] <= other[0], f"{s}: MPV Hausdorff {mpv[0]:.3f} > {p} {other[0]:.3f}"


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


def test_outputs_are_under_out(tmp_path):
    """Nothing is written outside ``--out`` (the default mpv_out/bench is not touched)."""
    before = Path("mpv_out/bench/runs.csv").stat().st_mtime if Path("mpv_out/bench/runs.csv").exists() else None
    ex.write_outputs([], tmp_path / "empty")  # empty results still give well-formed files
    assert (tmp_path / "empty" / "results.md").read_text().startswith("# MPV benchmark")
    after = Path("mpv_out/bench/runs.csv").stat().st_mtime if Path("mpv_out/bench/runs.csv").exists() else None
    assert before == after
