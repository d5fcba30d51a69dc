"""What the optional shortcut pass buys and costs: recovery with and without it.

``python -m mpv_planner.bench.shortcut_bench [--scenario NAME ...] [--seeds N] [--repeats R]
[--shortcut-time S] [--json FILE]``

Per scenario and seed the scenario is ranked and changed once
(:func:`~mpv_planner.bench.scenario_run.run_scenario`), then recovery runs from unknown marks and
the initial path as the reference, alternately without and with the shortcut pass
(``repeats`` times each, interleaved, so load drifts hit both alike). Reported per
scenario: the median over seeds and the worst seed of the path cost [rad], its
smoothness (sum of turning angles [rad], :func:`~mpv_planner.planning.metrics.smoothness`),
its deviation from the reference [rad], its nodes and the recovery time [s], for each
arm, and of the per-seed ratios with / without.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from typing import Any

import numpy as np

from mpv_planner.model.jsonable import dumps
from mpv_planner.model.resources import SCENARIO_NAMES
from mpv_planner.planning.metrics import smoothness

__all__ = ["shortcut_benchmark", "main"]

_KEYS = ("cost", "smoothness", "deviation", "nodes", "time_s")
"""Per-arm quantities reported."""


def _seed(name: str, seed: int, repeats: int, shortcut_time: float) -> dict[str, Any]:
    """One seed: both arms on the same ranked and changed planner, interleaved."""
    from mpv_planner.bench.scenario_run import run_scenario

    run = run_scenario(name, seed=seed, census=False)
    p = run.planner
    reference = np.array(run.initial_path, dtype=float, copy=True)
    roadmap = p.roadmap
    assert roadmap is not None  # run_scenario has ranked
    base = p.settings
    arms: dict[str, list[Any]] = {"off": [], "on": []}
    for k in range(repeats):
        for arm in ("off", "on") if k % 2 == 0 else ("on", "off"):
            p.settings = base.replace(recovery={"shortcut": arm == "on", "shortcut_time": shortcut_time})
            roadmap.reset_marks(valid=False)
            p.reference = reference.copy()
            t0 = time.perf_counter()
            r = p.recover(census=False)
            arms[arm].append((time.perf_counter() - t0, r))
    p.settings = base
    row: dict[str, Any] = {"seed": seed}
    for arm, runs in arms.items():
        r = runs[-1][1]
        row[arm] = {
            "method": r.method,
            "cost": float(r.cost),
            "smoothness": smoothness(r.path, p.cspace.difference) if r.success else math.nan,
            "deviation": float(r.deviation),
            "nodes": int(r.nodes),
            "time_s": float(statistics.median(t for t, _ in runs)),
            "shortcuts": int(r.shortcuts),
            "shortcut_time_s": float(r.shortcut_time_s),
        }
    return row


def _stats(values: list[float], worst: str) -> dict[str, float]:
    v = [x for x in values if math.isfinite(x)]
    if not v:
        return {"median": math.nan, "worst": math.nan}
    return {"median": float(statistics.median(v)), "worst": float(max(v) if worst == "max" else min(v))}


def shortcut_benchmark(
    scenarios: tuple[str, ...] = SCENARIO_NAMES, seeds: int = 15, repeats: int = 3, shortcut_time: float = 0.25
) -> dict[str, Any]:
    """Recovery with and without the shortcut pass on seeds 1..``seeds`` of each scenario.

    Returns:
        ``{"scenarios": [{"scenario", "off": {key: {median, worst}}, "on": {...},
        "ratio": {key: {median, worst}}, "shortcuts": {median, worst}, "per_seed": [...]}],
        "settings": {...}}``; the worst seed is the largest value (cost, smoothness,
        deviation, nodes, time) or, for the ratios of cost and smoothness, the largest
        ratio (the least gain).
    """
    out = []
    for name in scenarios:
        per = [_seed(name, s, repeats, shortcut_time) for s in range(1, seeds + 1)]
        summary: dict[str, Any] = {"scenario": name, "per_seed": per}
        for arm in ("off", "on"):
            summary[arm] = {k: _stats([d[arm][k] for d in per], "max") for k in _KEYS}
        summary["ratio"] = {
            k: _stats([d["on"][k] / d["off"][k] if d["off"][k] else math.nan for d in per], "max") for k in _KEYS
        }
        summary["shortcuts"] = _stats([d["on"]["shortcuts"] for d in per], "min")
        summary["methods"] = sorted({d["off"]["method"] for d in per})
        out.append(summary)
    return {
        "scenarios": out,
        "settings": {"seeds": seeds, "repeats": repeats, "shortcut_time": shortcut_time},
    }


def _markdown(res: dict[str, Any]) -> str:
    lines = [
        "| scenario | quantity | off median | off worst | on median | on worst | on/off median | on/off worst |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for s in res["scenarios"]:
        for k in _KEYS:
            a, b, r = s["off"][k], s["on"][k], s["ratio"][k]
            lines.append(
                f"| {s['scenario']} | {k} | {a['median']:.3f} | {a['worst']:.3f} | {b['median']:.3f} | "
                f"{b['worst']:.3f} | {r['median']:.3f} | {r['worst']:.3f} |"
            )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Command line: print the table (and write the JSON with ``--json``)."""
    ap = argparse.ArgumentParser(prog="python -m mpv_planner.bench.shortcut_bench", description=__doc__)
    ap.add_argument("--scenario", nargs="+", default=list(SCENARIO_NAMES), help="scenario names or files")
    ap.add_argument("--seeds", type=int, default=15, help="seeds 1..N")
    ap.add_argument("--repeats", type=int, default=3, help="timed recoveries per arm and seed (median)")
    ap.add_argument("--shortcut-time", type=float, default=0.25, help="shortcut budget [s]")
    ap.add_argument("--json", default=None, help="write the full result here")
    a = ap.parse_args(argv)
    if a.seeds < 1 or a.repeats < 1 or not (a.shortcut_time > 0):
        ap.error("--seeds and --repeats must be >= 1 and --shortcut-time > 0")
    res = shortcut_benchmark(tuple(a.scenario), a.seeds, a.repeats, a.shortcut_time)
    print(_markdown(res))
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            f.write(dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
