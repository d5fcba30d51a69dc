"""The paper's Section VI campaign (``mpv bench``): every scenario x planner x seed, then
Tables I-III, Fig. 6 and the runs in OMPL's formats.

:func:`run_tables` validates the arguments, makes one :class:`~mpv_planner.bench.runs.RunTask`
per scenario x planner x seed (seeds 1..runs), has :func:`~mpv_planner.bench.cluster.collect_runs`
run them (serially, on a local Dask cluster or on an existing one) and writes into ``--out``:

* ``results.md``: Tables I-III (with the status of the paper's Table III claim), the Fig. 6
  table, a timing table and the failed runs (:func:`~mpv_planner.bench.report.results_markdown`);
* ``runs.csv``: one row per run, columns :data:`~mpv_planner.bench.runs.COLUMNS`;
* ``fig6.png``: six panels in the layout of Fig. 6 (:func:`~mpv_planner.bench.plots.plot_fig6`);
* ``ompl/mpv_bench_<scenario>.log``: one OMPL benchmark log per scenario, and
  ``benchmark.db``: the Planner Arena database of all of them (:mod:`mpv_planner.bench.ompl_log`).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from mpv_planner.bench.cluster import collect_runs, describe_cluster
from mpv_planner.bench.ompl_log import experiments, write_database, write_logs
from mpv_planner.bench.plots import plot_fig6
from mpv_planner.bench.report import results_markdown, write_csv
from mpv_planner.bench.runs import (
    STATUS_ERROR,
    STATUS_LOST,
    RunTask,
    parse_planners,
    positive_float,
    positive_int,
    scenario_names,
)

__all__ = ["make_tasks", "write_outputs", "run_tables"]


def make_tasks(args: argparse.Namespace) -> tuple[list[RunTask], dict[str, Any]]:
    """The campaign's runs from ``mpv bench`` arguments, and the settings for the results' header.

    Raises:
        PlanningError: bad arguments (unknown planner, non-positive runs, ...).
        ScenarioError: an unknown scenario.
    """
    from mpv_planner.model.scenario import load_scenario

    scenarios = scenario_names(getattr(args, "scenario", "all"))
    for s in scenarios:
        load_scenario(s)  # fail fast on a bad name
    planners = parse_planners(getattr(args, "planners", "mpv"))
    runs = positive_int(getattr(args, "runs", 1), "--runs")
    jobs = positive_int(getattr(args, "jobs", 1), "--jobs")
    limit = positive_float(getattr(args, "time_limit", 10.0), "--time-limit")
    samples = getattr(args, "samples", None)
    if samples is not None:
        samples = positive_int(samples, "--samples")
    tasks = [RunTask(s, p, i, i, samples, limit) for s in scenarios for p in planners for i in range(1, runs + 1)]
    meta = {
        "scenarios": ",".join(scenarios),
        "planners": ",".join(planners),
        "runs": runs,
        "seeds": f"1..{runs}",
        "time limit": f"{limit:g} s",
        "samples": samples or "scenario's",
        "executed": describe_cluster(jobs, getattr(args, "scheduler", None)),
    }
    return tasks, meta


def write_outputs(rows: Sequence[dict], out: str | Path, meta: dict[str, Any] | None = None) -> dict[str, Path]:
    """Write ``results.md``, ``runs.csv``, ``fig6.png``, the OMPL logs, ``benchmark.db`` and the
    artefact ``results_report.json`` (the tables, stamped) into ``out``.

    Returns:
        ``{"markdown", "csv", "png", "artefact", "database"}`` and ``"log <scenario>"`` -> paths written.
    """
    from mpv_planner.bench.artefacts import tables_from_markdown, write_report_artefact

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    md = out / "results.md"
    text = results_markdown(rows, meta)
    md.write_text(text + "\n")
    paths = {"markdown": md, "csv": write_csv(rows, out / "runs.csv"), "png": plot_fig6(rows, out / "fig6.png")}
    # the tables as the stamped artefact docs/results.md is filled from (table1, table2, ... in order)
    command = "mpv " + " ".join(sys.argv[1:]) if sys.argv[1:] and sys.argv[1] == "bench" else "mpv bench"
    if tables_from_markdown(text):  # an empty campaign has no table to stamp
        paths["artefact"] = write_report_artefact("results_report", command, text, out)
    exps = experiments(rows, meta)
    for e, p in zip(exps, write_logs(exps, out / "ompl")):
        paths[f"log {e.scenario}"] = p
    paths["database"] = write_database(exps, out / "benchmark.db")
    return paths


def run_tables(args: argparse.Namespace) -> int:
    """``mpv bench``: Tables I-III and Fig. 6 for every scenario x planner x run.

    Args:
        args: ``scenario`` (name, comma list or "all"), ``runs`` (seeds 1..runs),
            ``planners`` (comma list; ``mpv`` and baseline names), ``jobs`` (local Dask
            workers; 1 runs serially here), optional ``scheduler`` (address of a Dask
            scheduler), ``time_limit`` [s] (each baseline plan), ``out`` (directory),
            ``samples`` (MPV roadmap override or None); optional ``progress`` (default True).

    Returns:
        0 when every run ran (DNFs included), 1 when some run raised or was lost.

    Raises:
        PlanningError: bad arguments (unknown planner, non-positive runs, ...), Dask missing
            or its scheduler unreachable.
        ScenarioError: an unknown scenario.
    """
    tasks, meta = make_tasks(args)
    jobs = positive_int(getattr(args, "jobs", 1), "--jobs")
    scheduler = getattr(args, "scheduler", None)
    print(
        f"mpv bench: {len(tasks)} runs ({meta['scenarios']} x {meta['planners']} x {meta['runs']} seeds), "
        f"time limit {meta['time limit']} per baseline plan, {meta['executed']}",
        file=sys.stderr,
        flush=True,
    )
    t0 = time.perf_counter()
    rows = collect_runs(tasks, jobs=jobs, scheduler=scheduler, progress=getattr(args, "progress", True))
    meta["wall time"] = f"{time.perf_counter() - t0:.0f} s"
    paths = write_outputs(rows, getattr(args, "out", "mpv_out/bench"), meta)
    print(results_markdown(rows, meta))
    for p in paths.values():
        print(f"wrote {p}", file=sys.stderr)
    errors = [r for r in rows if r["status"] in (STATUS_ERROR, STATUS_LOST)]
    for r in errors:
        print(f"mpv bench: {r['scenario']}/{r['planner']} seed {r['seed']} failed: {r['message']}", file=sys.stderr)
    return 1 if errors else 0
