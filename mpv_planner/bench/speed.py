"""The speed benchmark (``mpv bench --speed``): MPV recovery against re-planning the
changed problem from scratch with RRTConnect, and against validating the returned path.

Timings are interleaved in one process, so that load drifts on a shared machine hit all
three alike; every ratio is given as the median over seeds and its worst seed.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from mpv_planner.bench.report import finite, md_table, scenario_label
from mpv_planner.bench.runs import positive_float, positive_int, scenario_names
from mpv_planner.errors import MpvError
from mpv_planner.model.jsonable import dumps

__all__ = ["SPEED_TARGETS", "speed_benchmark", "speed_markdown", "print_speed"]

SPEED_TARGETS: dict[str, float] = {"replan_ratio": 10.0, "validate_ratio": 3.0}
"""Targets of :func:`speed_benchmark`: re-plan / recovery >= 10, recovery / validation <= 3
(judged against both validations: at the checker's resolution, and at half of it as recovery
verifies)."""


def _median_time(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    times, last = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        last = fn()
        times.append(time.perf_counter() - t0)
    return float(statistics.median(times)), last


def _states_per_s(checker, seed: int, count: int = 4000, repeats: int = 3) -> float:
    rng = np.random.default_rng(seed)
    lo, hi = checker.cspace.reduced_bounds()
    Q = checker.cspace.lift(rng.uniform(lo, hi, size=(count, checker.cspace.reduced_dim)))
    checker.are_valid(Q[:50])  # warm-up
    best = min(_median_time(lambda: checker.are_valid(Q), 1)[0] for _ in range(repeats))
    return count / best if best > 0 else math.inf


def _valid_at_half_resolution(checker, path: np.ndarray) -> bool:
    """What a returned path is guaranteed: every state at the checker's resolution and
    every midpoint between them valid (what recovery verifies before it returns)."""
    path = np.atleast_2d(path)
    return checker.path_valid(path) and (len(path) < 2 or bool(checker.midpoints_valid(path[:-1], path[1:]).all()))


def _speed_seed(sc, seed: int, samples: int | None, repeats: int, limit: float, rrt) -> dict[str, Any]:
    """One seed of :func:`speed_benchmark`: timings interleaved so load drifts hit all three alike."""
    from mpv_planner.bench.scenario_run import run_scenario

    settings = sc.settings.replace(roadmap={"samples": samples}) if samples else None
    run = run_scenario(sc, seed=seed, settings=settings, census=False)
    p = run.planner

    # run_scenario has recovered once, so the planner's reference is that recovery's path:
    # every timed recovery starts from the path the robot followed before the change
    reference = np.array(run.initial_path, dtype=float, copy=True)

    def recover_fresh():
        # every repeat starts where the first did: unknown marks, the initial path as the reference
        # (a successful recovery becomes the reference, and the next one would keep it)
        p.roadmap.reset_marks(valid=False)
        p.reference = reference.copy()
        return p.recover(census=False)

    res = recover_fresh()  # warm-up (imports, caches)
    t_rec, t_val, t_fine, t_cert, plans = [], [], [], [], []
    for k in range(repeats):
        t, res = _median_time(recover_fresh, 1)
        t_rec.append(t)
        if res.success:
            t_val.append(_median_time(lambda: p.checker.path_valid(res.path), 1)[0])
            t_fine.append(_median_time(lambda: _valid_at_half_resolution(p.checker, res.path), 1)[0])
            if len(res.path) > 1:
                t_cert.append(_median_time(lambda: p.checker.certify(res.path[:-1], res.path[1:]), 1)[0])
        plans.append(rrt.replan(p.checker, run.setup.start, run.setup.goal, time_limit=limit, seed=1000 * seed + k))
    rec = float(statistics.median(t_rec))
    val = float(statistics.median(t_val)) if t_val else math.nan
    fine = float(statistics.median(t_fine)) if t_fine else math.nan
    cert = float(statistics.median(t_cert)) if t_cert else math.nan
    # a DNF counts as the limit: the ratio is then a lower bound of the true one
    replan = float(statistics.median(r.time_s if r.success else limit for r in plans))
    return {
        "seed": seed,
        "recovery_s": rec,
        "replan_s": replan,
        "validate_s": val,
        "replan_ratio": replan / rec if rec > 0 else math.inf,
        "validate_ratio": rec / val if val > 0 else math.nan,
        "validate_fine_s": fine,
        "validate_fine_ratio": rec / fine if fine > 0 else math.nan,
        "certify_s": cert,
        "certify_ratio": rec / cert if cert > 0 else math.nan,
        "replan_solved": sum(bool(r.success) for r in plans),
        "replan_tries": len(plans),
        "method": res.method,
        "path_nodes": int(res.nodes),
        "recovery_checks": int(res.checks),
        "states_per_s": _states_per_s(p.checker, seed),
    }


def _speed_summary(name: str, per: list[dict[str, Any]], errors: list[str], repeats: int) -> dict[str, Any]:
    def med(key: str) -> float:
        v = finite(d[key] for d in per)
        return float(statistics.median(v)) if v else math.nan

    rr = finite(d["replan_ratio"] for d in per)
    vr = finite(d["validate_ratio"] for d in per)
    fr = finite(d["validate_fine_ratio"] for d in per)
    cr = finite(d.get("certify_ratio", math.nan) for d in per)
    return {
        "scenario": name,
        "seeds": [d["seed"] for d in per],
        "repeats": repeats,
        "recovery_s": med("recovery_s"),
        "replan_s": med("replan_s"),
        "validate_s": med("validate_s"),
        "replan_ratio": float(statistics.median(rr)) if rr else math.nan,
        "replan_ratio_min": float(min(rr)) if rr else math.nan,
        "validate_ratio": float(statistics.median(vr)) if vr else math.nan,
        "validate_ratio_max": float(max(vr)) if vr else math.nan,
        "validate_fine_s": med("validate_fine_s"),
        "validate_fine_ratio": float(statistics.median(fr)) if fr else math.nan,
        "validate_fine_ratio_max": float(max(fr)) if fr else math.nan,
        "certify_s": med("certify_s") if all("certify_s" in d for d in per) else math.nan,
        "certify_ratio": float(statistics.median(cr)) if cr else math.nan,
        "certify_ratio_max": float(max(cr)) if cr else math.nan,
        "states_per_s": med("states_per_s"),
        "recovery_checks": med("recovery_checks"),
        "replan_solved": sum(d["replan_solved"] for d in per),
        "replan_tries": sum(d["replan_tries"] for d in per),
        "methods": sorted({d["method"] for d in per}),
        "errors": errors,
        "per_seed": per,
    }


def speed_benchmark(args: argparse.Namespace) -> dict[str, Any]:
    """Recovery vs re-planning from scratch vs validating the returned path, in one run.

    Per scenario and seed (seeds 1..min(runs, 5)): rank and apply the changes
    (:func:`~mpv_planner.bench.scenario_run.run_scenario`), then time

    * ``planner.recover()`` after ``planner.roadmap.reset_marks(valid=False)`` (median
      over ``repeats``), i.e. Algorithm 2 from unknown marks, as after a fresh change;
    * RRTConnect re-planning the changed problem from scratch with the same changed
      checker (median over ``repeats`` seeds; a DNF counts as the time limit, so the ratio
      is then a lower bound);
    * ``checker.path_valid(result.path)`` (median over ``repeats``), and the same plus
      ``checker.midpoints_valid`` of its segments: the check at half the resolution that
      recovery makes before it returns a path, so its lower bound;
    * the checker's states/s on uniform samples of the changed C-space (best of 3).

    Args:
        args: ``scenario``, ``runs``, ``samples``, ``time_limit`` (RRTConnect, default
            10 s), ``out`` (directory for ``speed.md`` / ``speed.json``; None writes
            nothing), optional ``repeats`` (default 5).

    Returns:
        ``{"scenarios": [per-scenario dict], "targets": SPEED_TARGETS, "settings": {...}}``;
        per scenario: ``recovery_s``, ``replan_s``, ``validate_s``, ``validate_fine_s``
        (validation with the midpoints too: the guarantee a recovered path gets)
        (medians over seeds), ``replan_ratio`` = replan / recovery, ``validate_ratio`` =
        recovery / validate and ``validate_fine_ratio`` = recovery / validate_fine
        (medians of the per-seed ratios, with their minimum / maximum), ``states_per_s``,
        ``replan_solved``, ``methods``, ``seeds``.

    Raises:
        PlanningError: bad arguments.
        ScenarioError: an unknown scenario.
    """
    from mpv_planner.baselines.planners import get_baseline
    from mpv_planner.model.scenario import load_scenario

    scenarios = scenario_names(getattr(args, "scenario", "all"))
    runs = min(positive_int(getattr(args, "runs", 3) or 3, "--runs"), 5)
    repeats = positive_int(getattr(args, "repeats", 5) or 5, "--repeats")
    limit = positive_float(getattr(args, "time_limit", 10.0) or 10.0, "--time-limit")
    samples = getattr(args, "samples", None)
    if samples is not None:
        samples = positive_int(samples, "--samples")
    rrt = get_baseline("RRTConnect")
    loaded = [load_scenario(name) for name in scenarios]  # fail fast on a bad name
    out: list[dict[str, Any]] = []
    for name, sc in zip(scenarios, loaded):
        per: list[dict[str, Any]] = []
        errors: list[str] = []
        for seed in range(1, runs + 1):
            try:
                per.append(_speed_seed(sc, seed, samples, repeats, limit, rrt))
            except MpvError as e:
                errors.append(f"seed {seed}: {type(e).__name__}: {e}")
        out.append(_speed_summary(name, per, errors, repeats))
    result = {
        "scenarios": out,
        "targets": dict(SPEED_TARGETS),
        "settings": {"runs": runs, "repeats": repeats, "time_limit_s": limit, "samples": samples},
    }
    target = getattr(args, "out", None)
    if target:
        d = Path(target)
        d.mkdir(parents=True, exist_ok=True)
        (d / "speed.md").write_text(speed_markdown(result) + "\n")
        (d / "speed.json").write_text(dumps(result, indent=2) + "\n")
        result["files"] = {"markdown": str(d / "speed.md"), "json": str(d / "speed.json")}
    return result


def speed_markdown(d: dict[str, Any]) -> str:
    """The speed benchmark as a markdown table (see :func:`speed_benchmark`)."""
    t = d["targets"]

    def ms(x: float, digits: int = 2) -> str:
        return f"{1e3 * x:.{digits}f}" if math.isfinite(x) else "-"

    def ratio(median: float, worst: float, meets: Callable[[float], bool]) -> str:
        """Median and worst seed, each judged against its target."""
        if not math.isfinite(median):
            return "-"
        pairs = ((median, "median"), (worst, "worst seed"))
        return ", ".join(f"{x:.1f}× {what} {'ok' if meets(x) else 'MISS'}" for x, what in pairs)

    def high(x: float) -> bool:
        return x >= t["replan_ratio"]

    def low(x: float) -> bool:
        return x <= t["validate_ratio"]

    rows, notes = [], []
    for s in d["scenarios"]:
        rr, vr, fr = s["replan_ratio"], s["validate_ratio"], s.get("validate_fine_ratio", math.nan)
        rows.append(
            [
                scenario_label(s["scenario"]),
                ms(s["recovery_s"]),
                ms(s["replan_s"], 1),
                ratio(rr, s["replan_ratio_min"], high),
                ms(s["validate_s"]),
                ratio(vr, s["validate_ratio_max"], low),
                ms(s.get("validate_fine_s", math.nan)),
                ratio(fr, s.get("validate_fine_ratio_max", math.nan), low),
                ms(s.get("certify_s", math.nan)),
                ratio(s.get("certify_ratio", math.nan), s.get("certify_ratio_max", math.nan), low),
                f"{s['states_per_s']:,.0f}" if math.isfinite(s["states_per_s"]) else "-",
                f"{s['replan_solved']}/{s['replan_tries']}",
                ", ".join(s["methods"]) or "-",
            ]
        )
        notes += [f"- {s['scenario']} {e}" for e in s.get("errors", [])]
    st = d["settings"]
    head = (
        f"# MPV speed benchmark\n\nSeeds 1..{st['runs']}, medians over {st['repeats']} repeats per seed "
        f"(every ratio: median over seeds and the worst seed), RRTConnect time limit {st['time_limit_s']:g} s "
        f"(a DNF counts as the limit), roadmap samples {st['samples'] or 'scenario'}. "
        f"Targets: re-plan / recovery ≥ {t['replan_ratio']:g}×, recovery / validation ≤ "
        f"{t['validate_ratio']:g}×. Recovery starts from unknown roadmap marks. Validation is "
        f"`checker.path_valid` of the returned path (every state at the checker's resolution r); "
        f"validation at r/2 adds the midpoints between those states, which is what recovery verifies "
        f"before it returns a path (so that it stays valid re-checked at half the resolution); "
        f"certification proves every motion of the returned path free at every configuration on it "
        f"(`checker.certify`, what the certified gate checks). "
        f"Measured in one process on a shared machine.\n"
    )
    table = md_table(
        [
            "Environments",
            "Recovery [ms]",
            "RRTConnect re-plan [ms]",
            "Re-plan / recovery †",
            "Validate path [ms]",
            "Recovery / validation",
            "Validate at r/2 [ms]",
            "Recovery / validation at r/2",
            "Certify path [ms]",
            "Recovery / certification",
            "Checker [states/s]",
            "RRTConnect solved",
            "Recovery method",
        ],
        rows,
    )
    note = (
        "\n\n† Unlike implementations: the OMPL baseline checks states one at a time through Python "
        "callbacks (one call per sampled state, one batched call per motion), while recovery batches "
        "compiled (numba) checks over whole paths; the ratio measures both the algorithm and that difference."
    )
    return head + "\n" + table + note + ("\n\nErrors:\n" + "\n".join(notes) if notes else "")


def print_speed(d: dict[str, Any]) -> None:
    """Print the speed benchmark table (and where it was written)."""
    print(speed_markdown(d))
    for p in d.get("files", {}).values():
        print(f"wrote {p}", file=sys.stderr)
