"""Tests of mpv_planner.bench.campaign: tables, CSV, Fig. 6, parallel runs, speed benchmark.

The default suite runs one small benchmark (cluttered, 300 roadmap samples, mpv and
RRTConnect, one seed) in this process and once more with ``jobs=2``, plus a one-seed
speed benchmark. Nothing here asserts on a timing: timings are only checked to be
positive and finite.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import struct
from pathlib import Path

import numpy as np
import pytest
import yaml

from mpv_planner.bench import campaign as ex
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.errors import MpvError, PlanningError, ScenarioError
from mpv_planner.model.resources import scenario_path
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World

QUICK = dict(scenario="cluttered", runs=1, samples=300, planners="mpv,RRTConnect", time_limit=2.0, progress=False)


def quick_args(out: Path, **kw) -> argparse.Namespace:
    return argparse.Namespace(**{**QUICK, "jobs": 1, "out": str(out), **kw})


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG signature"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def non_timing(rows: list[dict]) -> list[dict]:
    out = []
    for r in rows:
        out.append(
            {
                k: ("nan" if isinstance(v, float) and math.isnan(v) else v)
                for k, v in r.items()
                if k not in ex.TIMING_COLUMNS
            }
        )
    return out


@pytest.fixture(scope="module")
def quick_bench(tmp_path_factory) -> tuple[Path, int]:
    out = tmp_path_factory.mktemp("bench1")
    return out, ex.run_tables(quick_args(out))


# ---------------------------------------------------------------------------- helpers (synthetic rows)
def row(scenario="cluttered", planner="mpv", seed=1, success=True, **kw) -> dict:
    r = {c: math.nan for c in ex.COLUMNS}
    r.update(
        scenario=scenario,
        planner=planner,
        run=seed,
        seed=seed,
        success=success,
        status="solved" if success else "DNF",
        method="ranked" if planner == "mpv" else "plan+replan",
        message="",
        samples="",
    )
    for k in (
        "time_s",
        "time_initial_s",
        "time_new_s",
        "cost",
        "nodes",
        "clearance",
        "smoothness",
        "path_nodes",
        "hausdorff",
        "initial_cost",
        "new_cost",
        "initial_path_nodes",
        "new_path_nodes",
        "reconfigurations",
    ):
        r[k] = float(seed) if success or k.startswith("time") else math.nan
    if planner == "mpv":
        r.update(
            ranked_paths=10 + seed,
            ranked_cost_min=1.0,
            ranked_cost_max=2.0 + seed,
            ranked_nodes_min=5,
            ranked_nodes_max=9,
            ranked_edges_min=4,
            ranked_edges_max=8,
        )
    r.update(kw)
    return r


def test_mean_std():
    assert ex.mean_std([1.0, 2.0, 3.0]) == (2.0, 1.0, 3)
    assert ex.mean_std([4.0]) == (4.0, 0.0, 1)
    m, s, n = ex.mean_std([math.nan, math.inf, "", None])
    assert n == 0 and math.isnan(m) and math.isnan(s)


def test_cell_dnf_annotations():
    ok = [row(seed=1), row(seed=3)]
    assert ex._cell(ok, "hausdorff") == "2 ± 1.41"
    assert ex._cell([*ok, row(seed=2, success=False)], "hausdorff").endswith("(1/3 DNF)")
    assert ex._cell([row(success=False), row(seed=2, success=False)], "hausdorff") == "DNF"
    assert ex._cell([row(success=False, status=ex.STATUS_ERROR)], "hausdorff") == "error"
    assert ex._cell([], "hausdorff") == "n/a"


def test_parse_planners():
    assert ex.parse_planners("MPV, LazyPRMstar,AORRTC,mpv") == ["mpv", "LazyPRMstar", "AORRTC"]
    assert ex.parse_planners(["LazyPRM*", "RRT*-Connect", "Informed RRT*-Connect"]) == [
        "LazyPRMstar",
        "AORRTC",
        "InformedRRTstar",
    ]
    with pytest.raises(PlanningError, match="unknown planner 'nope'.*valid planners: mpv"):
        ex.parse_planners("mpv,nope")
    with pytest.raises(PlanningError):
        ex.parse_planners(" , ")


def test_markdown_layout_synthetic():
    rows = [
        row(seed=1),
        row(seed=2),
        row(planner="AORRTC", seed=1),
        row(planner="AORRTC", seed=2, success=False),
        row(planner="InformedRRTstar", seed=1, success=False),
        row(planner="InformedRRTstar", seed=2, success=False),
        row(scenario="pick_and_place", seed=1),
    ]
    md = ex.results_markdown(rows, {"runs": 2})
    for head in (
        "## Table I: Ranked coarsely diverse paths",
        "## Table II: MPV solution in new C-space",
        "## Table III: Distance b/w initial and re-planned paths",
        "## Fig. 6:",
        "## Timing breakdown",
    ):
        assert head in md
    table3 = md.split("## Table III")[1].split("##")[0]
    assert "| Environments | Our approach (MPV) | AORRTC (RRT*-Connect) | Informed RRT* |" in table3
    cluttered = next(line for line in table3.splitlines() if line.startswith("| Cluttered"))
    assert cluttered.split("|")[3].strip().endswith("(1/2 DNF)")
    assert cluttered.split("|")[4].strip() == "DNF"
    pick = next(line for line in table3.splitlines() if line.startswith("| Pick and Place"))
    assert "n/a" in pick  # no baseline rows for that scenario
    table1 = md.split("## Table I:")[1].split("##")[0]
    assert "| Cluttered | 11.5 ± 0.707 | 1–4 | 5–9 | 4–8 |" in table1
    assert "## Failed runs" in md


def test_csv_round_trip(tmp_path):
    rows = [row(seed=1, clearance=math.inf, message='a, "quoted" message'), row(planner="AORRTC", success=False)]
    p = ex.write_csv(rows, tmp_path / "runs.csv")
    with p.open() as f:
        reader = csv.reader(f)
        assert tuple(next(reader)) == ex.COLUMNS
        assert len(list(reader)) == 2
    back = ex.read_csv(p)
    assert back[0]["success"] is True and back[1]["success"] is False
    assert back[0]["clearance"] == math.inf and math.isnan(back[1]["hausdorff"])
    assert back[0]["message"] == 'a, "quoted" message'
    assert back[0]["cost"] == 1.0 and back[0]["planner"] == "mpv"


def test_fig6_png_with_dnf(tmp_path):
    rows = [
        row(seed=1),
        row(seed=2),
        row(planner="AORRTC", success=False),
        row(scenario="pick_and_place"),
        row(scenario="pick_and_place", planner="AORRTC", seed=3),
    ]
    p = ex.plot_fig6(rows, tmp_path / "fig6.png")
    w, h = png_size(p)
    assert w > 500 and h > 300


def test_progress_bar_lines():
    s = io.StringIO()
    bar = ex._Progress(2, stream=s)
    bar.update("a")
    bar.update("b")
    lines = s.getvalue().splitlines()
    assert len(lines) == 2 and lines[-1].startswith("[" + "#" * 28 + "] 2/2") and lines[-1].endswith("b")
    quiet = io.StringIO()
    ex._Progress(1, stream=quiet, enabled=False).update("x")
    assert quiet.getvalue() == ""


def test_bad_arguments(tmp_path):
    with pytest.raises(PlanningError, match="unknown planner"):
        ex.run_tables(quick_args(tmp_path, planners="mpv,NoSuchPlanner"))
    with pytest.raises(ScenarioError):
        ex.run_tables(quick_args(tmp_path, scenario="no_such_scenario"))
    with pytest.raises(PlanningError, match="--runs"):
        ex.run_tables(quick_args(tmp_path, runs=0))
    with pytest.raises(PlanningError, match="--time-limit"):
        ex.run_tables(quick_args(tmp_path, time_limit=-1.0))
    with pytest.raises(MpvError):
        ex.speed_benchmark(
            argparse.Namespace(scenario="no_such_scenario", runs=1, samples=300, time_limit=1.0, out=None)
        )
    assert not any(tmp_path.iterdir())  # nothing written on bad input


def test_run_task_records_errors(tmp_path):
    # 5 samples and no growth cannot connect start and goal: rank raises inside the run
    data = yaml.safe_load(scenario_path("cluttered").read_text())
    data["planner"]["growth_steps"] = 0
    f = tmp_path / "sparse.yaml"
    f.write_text(yaml.safe_dump(data))
    r = ex.run_task(ex.RunTask(str(f), "mpv", 1, 1, 5, 1.0))
    assert r["status"] == ex.STATUS_ERROR and not r["success"] and "PlanningError" in r["message"]
    assert set(r) == set(ex.COLUMNS)


# ---------------------------------------------------------------------------- the quick real run
def test_quick_bench_outputs(quick_bench):
    out, rc = quick_bench
    assert rc == 0
    md, runs, png = out / "results.md", out / "runs.csv", out / "fig6.png"
    for p in (md, runs, png):
        assert p.is_file() and p.stat().st_size > 0

    text = md.read_text()
    for head in ("Table I", "Table II", "Table III", "Fig. 6"):
        assert f"## {head}" in text
    assert "| Environments | Total paths | Cost | N_nodes | N_edges |" in text
    assert "| Environments | Our approach (MPV) | RRTConnect |" in text

    with runs.open() as f:
        header = next(csv.reader(f))
    assert tuple(header) == ex.COLUMNS
    rows = ex.read_csv(runs)
    assert [(r["scenario"], r["planner"], r["run"]) for r in rows] == [
        ("cluttered", "mpv", 1.0),
        ("cluttered", "RRTConnect", 1.0),
    ]
    w, h = png_size(png)
    assert w > 0 and h > 0

    mpv, rrt = rows
    for r in rows:
        assert r["success"], r["message"]
        for k in ("time_s", "cost", "nodes", "clearance", "path_nodes", "hausdorff", "initial_cost", "new_cost"):
            assert math.isfinite(r[k]) and r[k] > 0, k
        assert r["smoothness"] >= 0
        assert r["cost"] == pytest.approx(0.5 * (r["initial_cost"] + r["new_cost"]))
        assert r["time_s"] == pytest.approx(r["time_initial_s"] + r["time_new_s"])
        assert r["dof"] == 3 and r["reduced_dof"] == 2
    assert mpv["nodes"] == mpv["nodes_initial"] == mpv["nodes_new"] >= 300
    assert mpv["ranked_paths"] >= 1 and mpv["ranked_cost_min"] <= mpv["initial_cost"] + 1e-9
    assert mpv["method"] in ("kept", "local", "ranked", "repaired", "fallback")
    assert mpv["reconfigurations"] == mpv["new_path_nodes"] - mpv["initial_path_nodes"]
    assert rrt["nodes"] == pytest.approx(0.5 * (rrt["nodes_initial"] + rrt["nodes_new"]))


def test_quick_bench_jobs2_matches_jobs1(quick_bench, tmp_path):
    out1, _ = quick_bench
    rc = ex.run_tables(quick_args(tmp_path, jobs=2))
    assert rc == 0
    assert non_timing(ex.read_csv(tmp_path / "runs.csv")) == non_timing(ex.read_csv(out1 / "runs.csv"))


def test_speed_benchmark_quick(tmp_path, capsys):
    d = ex.speed_benchmark(
        argparse.Namespace(scenario="cluttered", runs=1, samples=300, time_limit=2.0, repeats=2, out=str(tmp_path))
    )
    (s,) = d["scenarios"]
    assert s["scenario"] == "cluttered" and s["seeds"] == [1] and not s["errors"]
    for k in (
        "replan_ratio",
        "validate_ratio",
        "recovery_s",
        "replan_s",
        "validate_s",
        "states_per_s",
        "validate_fine_s",
        "validate_fine_ratio",
    ):
        assert math.isfinite(s[k]) and s[k] > 0, k
    assert d["targets"] == ex.SPEED_TARGETS
    assert (tmp_path / "speed.md").read_text().startswith("# MPV speed benchmark")
    data = json.loads((tmp_path / "speed.json").read_text())
    assert data["scenarios"][0]["replan_ratio"] == pytest.approx(s["replan_ratio"])
    ex.print_speed(d)
    assert "Re-plan / recovery" in capsys.readouterr().out


def test_half_resolution_validation_rejects_a_path_whose_midpoint_collides():
    # a thin wall that a coarse step jumps over but its midpoint hits
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot)
    wall = Obstacle("wall", "box", (0.02, 0.2, 1.0), (0.0, 0.9, 0.3))
    checker = CollisionChecker(
        robot, World.from_obstacles([wall], frame=robot.root_link), cs, CheckerSettings(resolution=1.0)
    )
    a, b = np.array([1.1, 0.0, 0.0]), np.array([2.04, 0.0, 0.0])  # one step; its midpoint points along +y
    path = np.stack([a, b])
    assert checker.path_valid(path), "the coarse check misses the wall"
    assert not ex._valid_at_half_resolution(checker, path)
    clear = np.stack([a, np.array([0.3, 0.0, 0.0])])
    assert ex._valid_at_half_resolution(checker, clear)
