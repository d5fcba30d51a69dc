"""Tests of mpv_planner.bench.runs: planner names, one run as a row, failed plans' reported time."""

from __future__ import annotations

import math
import types

import pytest
import yaml

from mpv_planner.bench.runs import COLUMNS, STATUS_ERROR, RunTask, parse_planners, reported_time, run_task
from mpv_planner.errors import PlanningError
from mpv_planner.model.resources import scenario_path


def test_parse_planners():
    assert parse_planners("MPV, LazyPRMstar,AORRTC,mpv") == ["mpv", "LazyPRMstar", "AORRTC"]
    assert parse_planners(["LazyPRM*", "RRT*-Connect", "Informed RRT*-Connect"]) == [
        "LazyPRMstar",
        "AORRTC",
        "InformedRRTstar",
    ]
    with pytest.raises(PlanningError, match="unknown planner 'nope'.*valid planners: mpv"):
        parse_planners("mpv,nope")
    with pytest.raises(PlanningError):
        parse_planners(" , ")


def test_run_task_records_errors(tmp_path):
    # 5 samples cannot connect start and goal, and a budget spent by the build leaves
    # neither growth nor the planner any time: rank raises inside the run
    data = yaml.safe_load(scenario_path("cluttered").read_text())
    data["planner"]["ranking"]["time_limit"] = 1e-6
    f = tmp_path / "sparse.yaml"
    f.write_text(yaml.safe_dump(data))
    r = run_task(RunTask(str(f), "mpv", 1, 1, 5, 1.0))
    assert r["status"] == STATUS_ERROR and not r["success"] and "PlanningError" in r["message"]
    assert set(r) == set(COLUMNS)


def test_a_plan_reports_its_real_time_capped_at_its_limit_solved_or_not():
    late_fail = types.SimpleNamespace(success=False, time_s=7.5)
    early_fail = types.SimpleNamespace(success=False, time_s=0.2)
    late_solve = types.SimpleNamespace(success=True, time_s=5.3)
    early_solve = types.SimpleNamespace(success=True, time_s=1.5)
    assert reported_time(late_fail, 5.0) == 5.0
    assert reported_time(early_fail, 5.0) == 0.2
    assert reported_time(late_solve, 5.0) == 5.0
    assert reported_time(early_solve, 5.0) == 1.5


def test_a_baseline_run_reports_plan_times_within_their_limits():
    r = run_task(RunTask("cluttered", "LazyPRMstar", 1, 1, None, 0.05))
    assert r["status"] != STATUS_ERROR, r["message"]
    for k in ("time_initial_s", "time_new_s"):
        assert math.isfinite(r[k]) and (r[k] <= 0.05 or r["success"]), (k, r[k], r["message"])


def test_a_run_records_the_execution_time_of_both_paths_timed_with_the_scenarios_trajectory_settings(tmp_path):
    data = yaml.safe_load(scenario_path("cluttered").read_text())
    data["trajectory"] = {"acceleration_limit": 0.5}  # a quarter of the default
    slow = tmp_path / "slow.yaml"
    slow.write_text(yaml.safe_dump(data))
    rows = [run_task(RunTask(s, "mpv", 1, 1, 400, 1.0)) for s in ("cluttered", str(slow))]
    for r in rows:
        assert r["success"], r["message"]
        for which in ("initial", "new"):
            assert r[f"{which}_trajectory_duration_s"] > 0.0 and r[f"{which}_trajectory_vertices"] >= 2
        mean = 0.5 * (r["initial_trajectory_duration_s"] + r["new_trajectory_duration_s"])
        assert r["trajectory_duration_s"] == pytest.approx(mean)
    default, slower = rows
    assert slower["new_cost"] == default["new_cost"], "the same seeded paths"
    for which in ("initial", "new"):
        # a rest-to-rest motion under a quarter of the acceleration takes longer
        assert slower[f"{which}_trajectory_duration_s"] > default[f"{which}_trajectory_duration_s"]


def test_a_baseline_run_times_its_plan_and_its_re_plan():
    r = run_task(RunTask("cluttered", "RRTConnect", 1, 1, None, 5.0))
    assert r["success"], r["message"]
    for which in ("initial", "new"):
        assert r[f"{which}_trajectory_duration_s"] > 0.0 and r[f"{which}_trajectory_vertices"] >= 2
