"""Tests of mpv_planner.bench.report: cells, Tables I-III markdown, the Table III claim, CSV."""

from __future__ import annotations

import csv
import math

from bench_rows import row

from mpv_planner.bench import report
from mpv_planner.bench.runs import COLUMNS, STATUS_ERROR, STATUS_LOST


def test_mean_std():
    assert report.mean_std([1.0, 2.0, 3.0]) == (2.0, 1.0, 3)
    assert report.mean_std([4.0]) == (4.0, 0.0, 1)
    m, s, n = report.mean_std([math.nan, math.inf, "", None])
    assert n == 0 and math.isnan(m) and math.isnan(s)


def test_cell_dnf_annotations():
    ok = [row(seed=1), row(seed=3)]
    assert report._cell(ok, "hausdorff") == "2 ± 1.41"
    assert report._cell([*ok, row(seed=2, success=False)], "hausdorff").endswith("(1/3 DNF)")
    assert report._cell([row(success=False), row(seed=2, success=False)], "hausdorff") == "DNF"
    assert report._cell([row(success=False, status=STATUS_ERROR)], "hausdorff") == "error"
    assert report._cell([], "hausdorff") == "n/a"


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
    md = report.results_markdown(rows, {"runs": 2})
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
    p = report.write_csv(rows, tmp_path / "runs.csv")
    with p.open() as f:
        reader = csv.reader(f)
        assert tuple(next(reader)) == COLUMNS
        assert len(list(reader)) == 2
    back = report.read_csv(p)
    assert back[0]["success"] is True and back[1]["success"] is False
    assert back[0]["clearance"] == math.inf and math.isnan(back[1]["hausdorff"])
    assert back[0]["message"] == 'a, "quoted" message'
    assert back[0]["cost"] == 1.0 and back[0]["planner"] == "mpv"


def test_table3_claim_is_decided_per_scenario_by_the_smallest_mean_hausdorff():
    rows = [
        row(seed=1, hausdorff=0.5),
        row(seed=2, hausdorff=0.7),
        row(planner="AORRTC", seed=1, hausdorff=0.4),
        row(planner="AORRTC", seed=2, hausdorff=1.0),  # mean 0.7 > MPV's 0.6
        row(scenario="pick_and_place", seed=1, hausdorff=2.0),
        row(scenario="pick_and_place", planner="AORRTC", seed=1, hausdorff=1.5),
        row(scenario="object_displacement", seed=1, hausdorff=1.0),
        row(scenario="object_displacement", planner="AORRTC", seed=1, success=False),
    ]
    claim = report.table3_claim(rows)
    assert claim["cluttered"]["holds"] is True and claim["cluttered"]["best"] == "AORRTC"
    assert claim["pick_and_place"]["holds"] is False and claim["pick_and_place"]["best_value"] == 1.5
    assert claim["object_displacement"]["holds"] is None  # no baseline solved it
    md = report.results_markdown(rows)
    assert "- Cluttered: holds: MPV 0.6 ≤ AORRTC (RRT*-Connect) 0.7 (the closest baseline)" in md
    assert "- Pick and Place: does not hold: MPV 2 > AORRTC (RRT*-Connect) 1.50" in md
    assert "- Object displacement: not decided (no baseline succeeded)." in md


def test_lost_runs_are_listed_with_their_error():
    rows = [row(seed=1), row(seed=2, success=False, status=STATUS_LOST, message="KilledWorker: worker died")]
    md = report.results_markdown(rows)
    assert "- cluttered / mpv seed 2: lost: KilledWorker: worker died" in md
    assert report._cell([rows[1]], "hausdorff") == "error"


def _table(md: str, title: str) -> list[list[str]]:
    """The rows of the markdown table under ``## title``, as stripped cells (header first, rule dropped)."""
    part = md.split(f"## {title}")[1].split("\n## ")[0]
    lines = [line for line in part.splitlines() if line.startswith("|")]
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines if not line.startswith("| :")]


def test_table2_reports_the_duration_of_the_initial_and_the_new_path():
    rows = [row(seed=1, initial_trajectory_duration_s=2.0, new_trajectory_duration_s=3.0), row(seed=2)]
    head, cluttered = _table(report.results_markdown(rows), "Table II")
    cells = dict(zip(head, cluttered))
    assert cells["Initial path: Duration [s]"] == "2 ± 0" and cells["New path: Duration [s]"] == "2.50 ± 0.707"
    assert cells["Initial path: Nodes"] == "1.50 ± 0.707", "the older columns stay"


def test_fig6_table_and_execution_table_report_durations_for_every_planner():
    rows = [
        row(seed=1, trajectory_duration_s=4.0, new_trajectory_duration_s=5.0, new_trajectory_vertices=7),
        row(planner="AORRTC", seed=1, trajectory_duration_s=1.5, new_trajectory_duration_s=1.25),
        row(planner="AORRTC", seed=2, success=False),
    ]
    md = report.results_markdown(rows)
    head, *body = _table(md, "Fig. 6")
    fig6 = {r[1]: dict(zip(head, r)) for r in body}
    assert fig6["Our approach (MPV)"]["Duration [s]"] == "4 ± 0"
    assert fig6["AORRTC (RRT*-Connect)"]["Duration [s]"] == "1.50 ± 0 (1/2 DNF)"
    head, *body = _table(md, "Execution time")
    execution = {r[1]: dict(zip(head, r)) for r in body}
    assert execution["Our approach (MPV)"]["New: Duration [s]"] == "5 ± 0"
    assert execution["Our approach (MPV)"]["New: Vertices"] == "7 ± 0"
    assert execution["AORRTC (RRT*-Connect)"]["New: Duration [s]"] == "1.25 ± 0 (1/2 DNF)"


def test_rows_of_an_older_runs_csv_without_duration_columns_still_render():
    old = [{k: v for k, v in row(seed=1).items() if "trajectory" not in k}]
    head, cluttered = _table(report.results_markdown(old), "Table II")
    assert dict(zip(head, cluttered))["New path: Duration [s]"] == "-"
