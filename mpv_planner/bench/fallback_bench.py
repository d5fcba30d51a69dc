"""The recovery fallback seeded from the roadmap against the fallback from the two ends alone.

``python -m mpv_planner.bench.fallback_bench [--scenario NAME ...] [--seeds N] [--direct]
[--json FILE]``

Per scenario and seed the scenario is ranked and changed once
(:func:`~mpv_planner.bench.scenario_run.run_scenario`). Then, alternately seeded and not (the
order flips every seed, so load drifts hit both alike):

* by default the whole recovery runs from unknown marks and the initial path as the
  reference, with ``fallback.seeded`` on or off: what a user gets;
* with ``--direct`` only the fallback stage runs (:func:`~mpv_planner.planning.recovery.fallback.fallback`),
  on the marks the scenario's recovery left, within the scenario's fallback time limit:
  the fallback measured even where the recovery solves the problem before it.

Reported per scenario and arm: successes, median and worst-seed time [s] (a failure
counts as its time), and the methods.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from dataclasses import replace
from typing import Any

import numpy as np

from mpv_planner.model.jsonable import dumps

__all__ = ["fallback_benchmark", "main"]


def _seed(name: str, seed: int, direct: bool) -> dict[str, Any]:
    from mpv_planner.bench.scenario_run import run_scenario
    from mpv_planner.planning.recovery.context import RecoveryContext
    from mpv_planner.planning.recovery.fallback import fallback

    run = run_scenario(name, seed=seed, census=False)
    p = run.planner
    roadmap = p.roadmap
    assert roadmap is not None  # run_scenario has ranked
    s = p.settings
    reference = np.array(run.initial_path, dtype=float, copy=True)
    row: dict[str, Any] = {"seed": seed, "recovery_method": run.result.method}
    for arm in ("seeded", "plain") if seed % 2 else ("plain", "seeded"):
        t0 = time.perf_counter()
        if direct:
            cs = p.cspace
            Sa, Sb = (
                cs.constrain(run.setup.start),
                cs.constrain(p.query_goal if p.query_goal is not None else run.setup.goal),
            )
            ctx = RecoveryContext(roadmap, p.checker, Sa, Sb, s.recovery, seed=s.seed)
            fb = replace(s.fallback, seeded=arm == "seeded")
            path, why = fallback(ctx, fb, fb.time_limit)
            ok, method = path is not None, "fallback" if path is not None else "failed"
        else:
            p.settings = s.replace(fallback={"seeded": arm == "seeded"})
            roadmap.reset_marks(valid=False)
            p.reference = reference.copy()
            r = p.recover(census=False)
            p.settings = s
            ok, method, why = r.success, r.method, r.reason
            path = r.path if r.success else None
        dt = time.perf_counter() - t0
        valid = path is not None and p.checker.path_valid(path)
        row[arm] = {"success": bool(ok and valid), "time_s": dt, "method": method, "reason": why[-240:]}
    return row


def fallback_benchmark(scenarios: tuple[str, ...], seeds: int = 15, direct: bool = False) -> dict[str, Any]:
    """Seeded against plain fallback on seeds 1..``seeds`` of each scenario (see the module doc).

    Returns:
        ``{"scenarios": [{"scenario", "seeded": {...}, "plain": {...}, "per_seed": [...]}], "direct": bool}``;
        per arm ``successes``, ``runs``, ``time_median_s``, ``time_worst_s``, ``methods``.
    """
    out = []
    for name in scenarios:
        per = [_seed(name, k, direct) for k in range(1, seeds + 1)]
        summary: dict[str, Any] = {"scenario": name, "per_seed": per}
        for arm in ("seeded", "plain"):
            t = [d[arm]["time_s"] for d in per]
            summary[arm] = {
                "successes": sum(d[arm]["success"] for d in per),
                "runs": len(per),
                "time_median_s": float(statistics.median(t)),
                "time_worst_s": float(max(t)),
                "methods": sorted({d[arm]["method"] for d in per}),
            }
        out.append(summary)
    return {"scenarios": out, "direct": direct}


def main(argv: list[str] | None = None) -> int:
    """Command line: print one line per scenario and arm (and write the JSON with ``--json``)."""
    ap = argparse.ArgumentParser(prog="python -m mpv_planner.bench.fallback_bench", description=__doc__)
    ap.add_argument("--scenario", nargs="+", required=True, help="scenario names or files")
    ap.add_argument("--seeds", type=int, default=15, help="seeds 1..N")
    ap.add_argument("--direct", action="store_true", help="time the fallback stage alone")
    ap.add_argument("--json", default=None, help="write the full result here")
    a = ap.parse_args(argv)
    if a.seeds < 1:
        ap.error("--seeds must be >= 1")
    res = fallback_benchmark(tuple(a.scenario), a.seeds, a.direct)
    print("| scenario | arm | solved | median [s] | worst [s] | methods |")
    print("|---|---|---|---|---|---|")
    for s in res["scenarios"]:
        for arm in ("seeded", "plain"):
            d = s[arm]
            print(
                f"| {s['scenario']} | {arm} | {d['successes']}/{d['runs']} | {d['time_median_s']:.3f} | "
                f"{d['time_worst_s']:.3f} | {', '.join(d['methods'])} |"
            )
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            f.write(dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
