"""The motion-quality benchmark (``mpv bench --quality``): what the robot would execute.

Per scenario and seed, after the scenario's changes, three paths for the changed
C-space, each timed by the same validated parameterisation
(:func:`~mpv_planner.planning.trajectory_planning.plan_trajectory`, URDF velocity
limits and the scenario's ``trajectory`` settings: velocity scaling, acceleration limit and
corner deviation):

* ``mpv``: MPV's recovery (the path the node would publish);
* ``rrtconnect_simplify``: OMPL RRTConnect plus OMPL's path simplification, re-planned
  from scratch (what a MoveIt user gets by default);
* ``aorrtc``: AORRTC refining for its time limit (5 s by default).

Each is reported by cost (C-space length [rad]), vertices, trajectory duration [s] (and
the duration of the same path stopping at every vertex, ``max_deviation = 0``),
symmetric Hausdorff distance to the initial (pre-change) path [rad], and the ratio of
the duration to toppra's time-optimal parameterisation of the same executed geometry
(:func:`~mpv_planner.bench.timing_reference.toppra_duration`); per scenario as the
median and the worst seed. A planner's DNF is counted, not timed.
"""

from __future__ import annotations

import argparse
import math
import statistics
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from mpv_planner.bench.report import md_table
from mpv_planner.bench.runs import positive_float, positive_int, scenario_names
from mpv_planner.bench.stamp import stamp, stamp_line
from mpv_planner.errors import MpvError
from mpv_planner.model.jsonable import dumps
from mpv_planner.model.trajectory_settings import TrajectorySettings
from mpv_planner.planning.trajectory_planning import timed_path, urdf_timing_limits

__all__ = ["QUALITY_PLANNERS", "QUALITY_METRICS", "quality_benchmark", "quality_markdown"]

QUALITY_PLANNERS = ("mpv", "rrtconnect_simplify", "aorrtc")
"""Rows of the quality table, per scenario."""
QUALITY_METRICS = ("cost", "vertices", "duration_s", "rest_duration_s", "hausdorff", "toppra_ratio")
"""Columns: each reported as the median and the worst seed (largest value)."""


def _row(checker, initial: np.ndarray, full: np.ndarray, reduced: np.ndarray, s: TrajectorySettings) -> dict:
    from mpv_planner.bench.runs import _hausdorff
    from mpv_planner.bench.timing_reference import toppra_duration

    tr = timed_path(checker, reduced, s)
    rest = timed_path(checker, reduced, replace(s, max_deviation=0.0))  # stopping at every vertex
    ref = toppra_duration(tr, urdf_timing_limits(checker.robot, checker.cspace.free_joints, s))
    return {
        "cost": float(checker.cspace.path_length(full)),
        "vertices": int(len(full)),
        "duration_s": float(tr.duration),
        "stops": int(tr.stops),
        "rest_duration_s": float(rest.duration),
        "hausdorff": float(_hausdorff(checker, initial, full)),
        "toppra_s": float(ref),
        "toppra_ratio": float(tr.duration / ref) if ref > 0 else math.nan,
    }


def _quality_seed(sc, seed: int, samples: int | None, limits: dict[str, float], s: TrajectorySettings) -> dict:
    from mpv_planner.baselines.planners import get_baseline
    from mpv_planner.bench.scenario_run import run_scenario

    settings = sc.settings.replace(roadmap={"samples": samples}) if samples else None
    run = run_scenario(sc, seed=seed, settings=settings, census=False)
    chk = run.planner.checker
    initial = np.asarray(run.initial_path, dtype=float)
    out: dict[str, Any] = {"seed": seed}
    r = run.result
    out["mpv"] = _row(chk, initial, r.path, r.reduced_path, s) if r.success else {"dnf": True}
    planners = {
        "rrtconnect_simplify": (get_baseline("RRTConnect", simplify=True), limits["rrtconnect_simplify"]),
        "aorrtc": (get_baseline("AORRTC"), limits["aorrtc"]),
    }
    for key, (planner, limit) in planners.items():
        res = planner.replan(chk, run.setup.start, run.setup.goal, time_limit=limit, seed=1000 * seed + 1)
        out[key] = _row(chk, initial, res.path, res.reduced_path, s) if res.success else {"dnf": True}
    return out


def _summary(name: str, per: list[dict], errors: list[str], s: TrajectorySettings) -> dict[str, Any]:
    rows: dict[str, Any] = {}
    for planner in QUALITY_PLANNERS:
        got = [d[planner] for d in per if not d[planner].get("dnf")]
        row: dict[str, Any] = {"solved": len(got), "seeds": len(per)}
        for m in QUALITY_METRICS:
            vals = [float(g[m]) for g in got if math.isfinite(float(g[m]))]
            row[m] = float(statistics.median(vals)) if vals else math.nan
            row[f"{m}_worst"] = float(max(vals)) if vals else math.nan
        rows[planner] = row
    return {"scenario": name, "planners": rows, "errors": errors, "per_seed": per, "trajectory": s.as_dict()}


def quality_benchmark(args: argparse.Namespace) -> dict[str, Any]:
    """Cost, vertices, duration and Hausdorff distance of MPV and two re-planners.

    Args:
        args: ``scenario`` (name, comma list or ``all``), ``runs`` (seeds 1..N),
            ``samples`` (roadmap override), ``quality_time_limit`` (AORRTC's budget,
            default 5 s; RRTConnect's is ``time_limit``, default 10 s), ``out``
            (directory for ``quality.md`` / ``quality.json``; None writes nothing),
            ``command`` (the command line for the stamp).

    Returns:
        ``{"stamp", "scenarios": [{"scenario", "planners": {name: {metric, metric_worst,
        solved, seeds}}, "errors", "per_seed"}], "settings"}``.

    Raises:
        PlanningError: bad arguments.
        ScenarioError: an unknown scenario.
    """
    from mpv_planner.model.scenario import load_scenario

    names = scenario_names(getattr(args, "scenario", "all"))
    runs = positive_int(getattr(args, "runs", 15) or 15, "--runs")
    samples = getattr(args, "samples", None)
    if samples is not None:
        samples = positive_int(samples, "--samples")
    limits = {
        "rrtconnect_simplify": positive_float(getattr(args, "time_limit", 10.0) or 10.0, "--time-limit"),
        "aorrtc": positive_float(getattr(args, "quality_time_limit", 5.0) or 5.0, "--quality-time-limit"),
    }
    loaded = [load_scenario(n) for n in names]
    out = []
    for name, sc in zip(names, loaded):
        per: list[dict] = []
        errors: list[str] = []
        for seed in range(1, runs + 1):
            try:
                per.append(_quality_seed(sc, seed, samples, limits, sc.trajectory))
            except MpvError as e:
                errors.append(f"seed {seed}: {type(e).__name__}: {e}")
        out.append(_summary(name, per, errors, sc.trajectory))
    shared = {sc.trajectory for sc in loaded}
    # one line of timing settings when every scenario times alike (the bundled ones do)
    common = next(iter(shared)).as_dict() if len(shared) == 1 else dict.fromkeys(TrajectorySettings().as_dict())
    result: dict[str, Any] = {
        "stamp": stamp(getattr(args, "command", None) or "mpv bench --quality"),
        "scenarios": out,
        "settings": {
            "runs": runs,
            "samples": samples,
            "time_limits_s": limits,
            **common,
        },
    }
    target = getattr(args, "out", None)
    if target:
        d = Path(target)
        d.mkdir(parents=True, exist_ok=True)
        (d / "quality.md").write_text(quality_markdown(result) + "\n")
        (d / "quality.json").write_text(dumps(result, indent=2) + "\n")
        result["files"] = {"markdown": str(d / "quality.md"), "json": str(d / "quality.json")}
    return result


def quality_markdown(d: dict[str, Any]) -> str:
    """The quality table: one row per scenario and planner, ``median (worst)`` per metric."""

    def cell(row: dict, m: str, digits: int) -> str:
        a, b = row[m], row[f"{m}_worst"]
        if not math.isfinite(a):
            return "—"
        return f"{a:.{digits}f} ({b:.{digits}f})"

    head = [
        "scenario",
        "planner",
        "solved",
        "cost [rad]",
        "vertices",
        "duration [s]",
        "stopping at every vertex [s]",
        "Hausdorff [rad]",
        "/ toppra",
    ]
    rows = []
    for sc in d["scenarios"]:
        for planner in QUALITY_PLANNERS:
            r = sc["planners"][planner]
            rows.append(
                [
                    sc["scenario"],
                    planner,
                    f"{r['solved']}/{r['seeds']}",
                    cell(r, "cost", 2),
                    cell(r, "vertices", 0),
                    cell(r, "duration_s", 2),
                    cell(r, "rest_duration_s", 2),
                    cell(r, "hausdorff", 2),
                    cell(r, "toppra_ratio", 3),
                ]
            )
    s = d["settings"]

    def timing(t: dict) -> str:
        return (
            f"max_deviation {t['max_deviation']} rad, acceleration {t['acceleration_limit']} rad/s^2, "
            f"URDF velocities x {t['velocity_scaling']}"
        )

    if s.get("max_deviation") is not None:
        how = timing(s)
    else:  # scenarios whose trajectory groups differ
        how = "; ".join(f"{sc['scenario']}: {timing(sc['trajectory'])}" for sc in d["scenarios"])
    lines = [
        "# Motion quality: median (worst seed)",
        "",
        stamp_line(d["stamp"]),
        "",
        f"Seeds 1..{s['runs']}; every path timed by plan_trajectory with its scenario's trajectory settings ({how}); "
        f"RRTConnect + simplify {s['time_limits_s']['rrtconnect_simplify']} s, AORRTC "
        f"{s['time_limits_s']['aorrtc']} s; '/ toppra' is the duration over toppra's time-optimal "
        "parameterisation of the same executed geometry.",
        "",
        md_table(head, rows),
    ]
    errors = [f"- {sc['scenario']}: {e}" for sc in d["scenarios"] for e in sc["errors"]]
    if errors:
        lines += ["", "Errors:", *errors]
    return "\n".join(lines)


def print_quality(d: dict[str, Any]) -> None:
    """Print the quality table (and where it was written)."""
    print(quality_markdown(d))
    if "files" in d:
        print(f"\nwritten: {d['files']['markdown']}, {d['files']['json']}")
