"""The paper's Section VI experiments: Tables I-III, Fig. 6 and the speed benchmark.

:func:`run_tables` (``mpv bench``) runs every scenario x planner x seed:

* **MPV** (planner ``mpv``): :func:`mpv_planner.cli.demo.run_scenario` ranks in the
  initial C-space, applies the scenario's changes and recovers. Its computation time is
  rank time + recovery time (the paper's "total time taken to compute a path in the
  initial and the new C-space"); its nodes are the roadmap's.
* **Baselines** (any name of :data:`mpv_planner.baselines.planners.BASELINES`, or a paper name of
  :data:`~mpv_planner.baselines.planners.PAPER_BASELINES`): plan the initial problem, then plan the
  changed problem from scratch, each under ``--time-limit`` (and under the scenario's
  query time limit for the changed problem); a DNF when either fails. Time is the sum,
  nodes the mean of the two trees / roadmaps.

For every planner, path cost, path nodes, minimum clearance (over the path densified at
the checker's resolution) and smoothness are recorded for the initial and the new path
and averaged, as the paper does for Fig. 6; the Hausdorff distance (Table III) is the
symmetric one between the initial path, constrained into the changed C-space, and the
new path, both densified at the checker's resolution, with the C-space metric.

Outputs in ``--out``: ``results.md`` (Tables I-III, the Fig. 6 table, a timing table),
``runs.csv`` (one row per scenario x planner x run, columns :data:`COLUMNS`) and
``fig6.png`` (six panels in the layout of Fig. 6).

:func:`speed_benchmark` (``mpv bench --speed``) times, in one process so ratios hold on
a noisy machine, MPV recovery against re-planning the changed problem from scratch
with RRTConnect and against validating the returned path alone.
"""

from __future__ import annotations

import argparse
import csv
import math
import multiprocessing
import statistics
import sys
import time
import traceback
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, NamedTuple, TextIO

import numpy as np

from mpv_planner.model.errors import MpvError, PlanningError
from mpv_planner.model.jsonable import dumps
from mpv_planner.model.resources import SCENARIO_NAMES

__all__ = [
    "COLUMNS",
    "TIMING_COLUMNS",
    "RunTask",
    "run_task",
    "run_tables",
    "collect_runs",
    "write_outputs",
    "results_markdown",
    "write_csv",
    "read_csv",
    "plot_fig6",
    "speed_benchmark",
    "print_speed",
    "speed_markdown",
    "planner_label",
    "parse_planners",
    "mean_std",
]

MPV = "mpv"
"""Planner name of our method in ``--planners``."""

PLANNER_LABELS: dict[str, str] = {
    MPV: "Our approach (MPV)",
    "LazyPRMstar": "LazyPRM*",
    "AORRTC": "AORRTC (RRT*-Connect)",
    "InformedRRTstar": "Informed RRT*",
    "RRTConnect": "RRTConnect",
    "PRMstar": "PRM*",
    "RRTstar": "RRT*",
    "BITstar": "BIT*",
}
"""Column labels of the planners in the tables (the paper's names where they apply)."""

SCENARIO_LABELS: dict[str, str] = {
    "cluttered": "Cluttered",
    "pick_and_place": "Pick and Place",
    "object_displacement": "Object displacement",
}
"""Row labels of the scenarios (the paper's environment names)."""

COLUMNS: tuple[str, ...] = (
    "scenario",
    "planner",
    "run",
    "seed",
    "success",
    "status",
    "method",
    "time_s",
    "time_initial_s",
    "time_new_s",
    "census_time_s",
    "nodes",
    "nodes_initial",
    "nodes_new",
    "initial_cost",
    "initial_path_nodes",
    "new_cost",
    "new_path_nodes",
    "cost",
    "path_nodes",
    "initial_clearance",
    "new_clearance",
    "clearance",
    "initial_smoothness",
    "new_smoothness",
    "smoothness",
    "hausdorff",
    "reconfigurations",
    "ranked_paths",
    "valid_paths",
    "ranked_cost_min",
    "ranked_cost_max",
    "ranked_nodes_min",
    "ranked_nodes_max",
    "ranked_edges_min",
    "ranked_edges_max",
    "roadmap_edges",
    "dof",
    "reduced_dof",
    "resolution",
    "time_limit_s",
    "samples",
    "checks",
    "message",
)
"""Columns of ``runs.csv``, in order.

``time_initial_s``/``time_new_s`` are rank/recovery time for MPV and plan/re-plan time
for a baseline; ``nodes_*`` roadmap nodes (MPV, the same roadmap for both) or tree /
roadmap nodes of the plan and re-plan; ``cost``, ``path_nodes``, ``clearance`` [m] and
``smoothness`` [rad] are the means of the initial and new values (Fig. 6); costs and
the Hausdorff distance are in C-space units [rad]. ``ranked_*`` (Table I) and
``valid_paths`` are MPV's only.
"""

TIMING_COLUMNS: frozenset[str] = frozenset({"time_s", "time_initial_s", "time_new_s", "census_time_s"})
"""Columns that depend on the machine's speed (everything else is seeded)."""

FIG6_METRICS: tuple[tuple[str, str], ...] = (
    ("time_s", "Computation time [s]"),
    ("cost", "Path cost [rad]"),
    ("nodes", "Roadmap / tree nodes"),
    ("clearance", "Min clearance [m]"),
    ("smoothness", "Smoothness [rad]"),
    ("path_nodes", "Path nodes"),
)
"""The six panels of Fig. 6: (column, title)."""

STATUS_ERROR = "error"
"""``status`` of a run that raised (the message says what)."""

SPEED_TARGETS: dict[str, float] = {"replan_ratio": 10.0, "validate_ratio": 3.0}
"""Targets of :func:`speed_benchmark`: re-plan / recovery >= 10, recovery / validation <= 3
(judged against both validations: at the checker's resolution, and at half of it as recovery
verifies)."""


# ============================================================================ helpers
def planner_label(name: str) -> str:
    """Table label of a planner (``mpv`` -> "Our approach (MPV)", ...)."""
    return PLANNER_LABELS.get(name, name)


def scenario_label(name: str) -> str:
    """Table label of a scenario (the paper's environment name where there is one)."""
    return SCENARIO_LABELS.get(name, name)


def _scenario_names(arg: str | Sequence[str] | None) -> list[str]:
    if arg is None or arg == "all":
        return list(SCENARIO_NAMES)
    if isinstance(arg, str):
        names = [s.strip() for s in arg.split(",") if s.strip()]
    else:
        names = [str(s) for s in arg]
    if not names:
        raise PlanningError("no scenario given: pass a scenario name, a comma-separated list or 'all'")
    return list(dict.fromkeys(names))


def parse_planners(spec: str | Sequence[str]) -> list[str]:
    """Planner names from ``--planners``: ``mpv`` and baseline names, canonicalised.

    Args:
        spec: comma-separated names or a sequence; ``mpv`` (any case) is our method,
            others are keys of :data:`~mpv_planner.baselines.planners.BASELINES` or the paper's
            names (:data:`~mpv_planner.baselines.planners.PAPER_BASELINES`).

    Returns:
        Unique canonical names, in the given order.

    Raises:
        PlanningError: an empty list or an unknown name (the message lists valid names).
    """
    from mpv_planner.baselines.planners import BASELINES, PAPER_BASELINES

    raw = [s.strip() for s in spec.split(",")] if isinstance(spec, str) else [str(s).strip() for s in spec]
    raw = [s for s in raw if s]
    if not raw:
        raise PlanningError("no planner given: pass e.g. --planners mpv,LazyPRMstar")
    out = []
    for name in raw:
        if name.lower() == MPV:
            out.append(MPV)
            continue
        key = PAPER_BASELINES.get(name, name)
        if key not in BASELINES:
            valid = [MPV, *BASELINES, *PAPER_BASELINES]
            raise PlanningError(f"unknown planner {name!r}; valid planners: {', '.join(valid)}")
        out.append(key)
    return list(dict.fromkeys(out))


def _positive_int(value: Any, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise PlanningError(f"{what} must be a positive integer, got {value!r}")
    return int(value)


def _positive_float(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise PlanningError(f"{what} must be a positive number, got {value!r}")
    return float(value)


def _finite(values: Iterable[Any]) -> list[float]:
    out = []
    for v in values:
        try:
            f = float(v)
        except (TypeError, ValueError):
            continue
        if math.isfinite(f):
            out.append(f)
    return out


def mean_std(values: Iterable[Any]) -> tuple[float, float, int]:
    """Mean, sample standard deviation (0 for one value) and count of the finite values.

    Returns:
        ``(nan, nan, 0)`` when no value is finite.
    """
    v = _finite(values)
    if not v:
        return math.nan, math.nan, 0
    return float(statistics.fmean(v)), float(statistics.stdev(v)) if len(v) > 1 else 0.0, len(v)


def _fmt(x: float, digits: int = 3) -> str:
    """About ``digits`` significant digits; integers as integers; "-" for NaN."""
    if not math.isfinite(x):
        return "inf" if x == math.inf else ("-inf" if x == -math.inf else "-")
    if float(x).is_integer() and abs(x) < 1e6:
        return str(int(x))
    if abs(x) >= 1e5 or abs(x) < 1e-3:
        return f"{x:.{digits - 1}e}"
    lead = int(math.floor(math.log10(abs(x)))) + 1  # digits before the point
    return f"{x:.{max(digits - lead, 0)}f}" if lead > 0 else f"{x:.{digits}g}"


def _pm(values: Iterable[Any], digits: int = 3) -> str:
    m, s, n = mean_std(values)
    return "-" if n == 0 else f"{_fmt(m, digits)} ± {_fmt(s, digits)}"


def _cell(rows: Sequence[dict], key: str, digits: int = 3) -> str:
    """mean ± std of ``key`` over the successful runs; "DNF" / "k/N DNF" annotations."""
    if not rows:
        return "n/a"
    ok = [r for r in rows if r["success"]]
    failed = len(rows) - len(ok)
    if not ok:
        errors = sum(r["status"] == STATUS_ERROR for r in rows)
        return "error" if errors == len(rows) else "DNF"
    text = _pm((r[key] for r in ok), digits)
    return f"{text} ({failed}/{len(rows)} DNF)" if failed else text


def _range(lo: Iterable[Any], hi: Iterable[Any], digits: int = 3) -> str:
    a, b = _finite(lo), _finite(hi)
    if not a or not b:
        return "-"
    return f"{_fmt(min(a), digits)}–{_fmt(max(b), digits)}"


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]], align: str | None = None) -> str:
    align = align or ("l" + "c" * (len(header) - 1))
    marks = {"l": ":---", "c": ":---:", "r": "---:"}
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(marks[a] for a in align) + " |"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


class _Progress:
    """A small progress bar on a text stream (stderr by default).

    On a terminal it redraws one line; otherwise it prints one line per finished item.
    """

    def __init__(self, total: int, stream: TextIO | None = None, width: int = 28, enabled: bool = True) -> None:
        self.total, self.done, self.width = max(int(total), 1), 0, width
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.t0 = time.perf_counter()
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def update(self, label: str = "") -> None:
        self.done += 1
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.t0
        eta = elapsed / self.done * (self.total - self.done)
        fill = int(round(self.width * self.done / self.total))
        bar = "#" * fill + "-" * (self.width - fill)
        text = f"[{bar}] {self.done}/{self.total} {elapsed:6.0f}s eta {eta:5.0f}s {label}"
        if self.tty:
            self.stream.write("\r" + text[:150].ljust(150))
            if self.done >= self.total:
                self.stream.write("\n")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()


# ============================================================================ one run
class RunTask(NamedTuple):
    """One independent, seeded run of the benchmark (picklable for worker processes)."""

    scenario: str
    """Scenario name or YAML file."""
    planner: str
    """``mpv`` or a baseline name."""
    run: int
    """Run number, 1-based."""
    seed: int
    """Seed of every random choice of the run."""
    samples: int | None
    """Roadmap samples override for MPV (None: the scenario's)."""
    time_limit: float
    """Time limit of each baseline plan [s]."""


def _empty_row(task: RunTask) -> dict[str, Any]:
    row: dict[str, Any] = {c: math.nan for c in COLUMNS}
    row.update(
        scenario=task.scenario,
        planner=task.planner,
        run=task.run,
        seed=task.seed,
        success=False,
        status="",
        method="",
        message="",
        time_limit_s=task.time_limit,
        samples=task.samples if task.samples else "",
    )
    return row


def _path_stats(checker, path: np.ndarray) -> tuple[float, int, float, float]:
    """(cost [rad], nodes, min clearance [m], smoothness [rad]) of a full-configuration path."""
    from mpv_planner.planning.metrics import densify, min_clearance, smoothness

    cs = checker.cspace
    P = np.asarray(path, dtype=float)
    dense = densify(P, checker.resolution, cs.distance, cs.interpolate)
    return (
        float(cs.path_length(P)),
        int(len(P)),
        min_clearance(checker.clearances(dense)),
        smoothness(P, cs.difference),
    )


def _hausdorff(checker_new, initial: np.ndarray, new: np.ndarray) -> float:
    from mpv_planner.planning.metrics import hausdorff

    cs = checker_new.cspace
    return hausdorff(
        cs.constrain(initial), new, distance=cs.distance, resolution=checker_new.resolution, interpolate=cs.interpolate
    )


def _fill_paths(row: dict[str, Any], chk0, chk1, initial: np.ndarray | None, new: np.ndarray | None) -> None:
    """Initial/new/averaged path metrics and the Hausdorff distance into ``row``."""
    if initial is not None and len(initial):
        c, n, cl, sm = _path_stats(chk0, initial)
        row.update(initial_cost=c, initial_path_nodes=n, initial_clearance=cl, initial_smoothness=sm)
    if new is not None and len(new):
        c, n, cl, sm = _path_stats(chk1, new)
        row.update(new_cost=c, new_path_nodes=n, new_clearance=cl, new_smoothness=sm)
    if initial is not None and len(initial) and new is not None and len(new):
        for k in ("cost", "path_nodes", "clearance", "smoothness"):
            row[k] = 0.5 * (float(row[f"initial_{k}"]) + float(row[f"new_{k}"]))
        row["hausdorff"] = _hausdorff(chk1, initial, new)
        row["reconfigurations"] = int(row["new_path_nodes"]) - int(row["initial_path_nodes"])


def _run_mpv(task: RunTask, row: dict[str, Any]) -> None:
    from mpv_planner.cli.demo import run_scenario
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(task.scenario)
    settings = sc.settings.replace(samples=int(task.samples)) if task.samples else None
    run = run_scenario(sc, seed=task.seed, settings=settings, census=True)
    p, rk, r = run.planner, run.rank, run.result
    st = run.setup
    chk0 = CollisionChecker(
        st.robot, st.world, st.cspace, CheckerSettings(resolution=p.checker.resolution), allowed=p.checker.allowed
    )
    row.update(
        success=bool(r.success),
        status="solved" if r.success else "DNF",
        method=r.method,
        message=r.reason,
        time_s=rk.time_s + r.time_s,
        time_initial_s=rk.time_s,
        time_new_s=r.time_s,
        census_time_s=r.census_time_s,
        nodes=rk.roadmap_nodes,
        nodes_initial=rk.roadmap_nodes,
        nodes_new=rk.roadmap_nodes,
        ranked_paths=rk.ranked_paths,
        valid_paths=r.valid_paths,
        ranked_cost_min=rk.cost_range[0],
        ranked_cost_max=rk.cost_range[1],
        ranked_nodes_min=rk.nodes_range[0],
        ranked_nodes_max=rk.nodes_range[1],
        ranked_edges_min=rk.edges_range[0],
        ranked_edges_max=rk.edges_range[1],
        roadmap_edges=rk.roadmap_edges,
        dof=p.cspace.dim,
        reduced_dof=p.cspace.reduced_dim,
        resolution=p.checker.resolution,
        checks=rk.checks + r.checks,
    )
    _fill_paths(row, chk0, p.checker, run.initial_path, r.path if r.success else None)
    if r.success:
        row["reconfigurations"] = int(r.reconfigurations)


def _run_baseline(task: RunTask, row: dict[str, Any]) -> None:
    from mpv_planner.baselines.planners import get_baseline
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.changes import apply_changes
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(task.scenario)
    st = sc.setup()
    cs_settings = CheckerSettings(resolution=sc.settings.resolution)
    chk0 = CollisionChecker(st.robot, st.world, st.cspace, cs_settings)
    applied = apply_changes(st.world, st.cspace, list(sc.changes), st.start, sc.settings.query_time_limit or None)
    chk1 = CollisionChecker(st.robot, applied.world, applied.cspace, cs_settings, allowed=chk0.allowed)
    base = get_baseline(task.planner)
    limit1 = min(task.time_limit, applied.time_limit) if applied.time_limit else task.time_limit
    r0 = base.plan(chk0, st.start, st.goal, time_limit=task.time_limit, seed=task.seed)
    r1 = base.replan(chk1, st.start, st.goal, time_limit=limit1, seed=task.seed)
    ok = bool(r0.success and r1.success)
    status = (
        "solved"
        if ok
        else ("DNF" if {r0.status, r1.status} <= {"solved", "DNF"} else (r0.status if not r0.success else r1.status))
    )
    msgs = [
        f"{what}: {r.status}{' (' + r.message + ')' if r.message else ''}"
        for what, r in (("initial", r0), ("changed", r1))
    ]
    row.update(
        success=ok,
        status=status,
        method="plan+replan",
        message="; ".join(msgs),
        time_s=r0.time_s + r1.time_s,
        time_initial_s=r0.time_s,
        time_new_s=r1.time_s,
        census_time_s=0.0,
        nodes=0.5 * (r0.tree_nodes + r1.tree_nodes),
        nodes_initial=r0.tree_nodes,
        nodes_new=r1.tree_nodes,
        dof=applied.cspace.dim,
        reduced_dof=applied.cspace.reduced_dim,
        resolution=chk1.resolution,
        checks=r0.checks + r1.checks,
    )
    _fill_paths(row, chk0, chk1, r0.path if r0.success else None, r1.path if r1.success else None)


def run_task(task: RunTask) -> dict[str, Any]:
    """Run one scenario x planner x seed and return its row of :data:`COLUMNS`.

    Never raises for a failed run: an exception is recorded as status ``"error"`` with
    its message (the benchmark goes on with the other runs).

    Args:
        task: what to run.

    Returns:
        A dict with every key of :data:`COLUMNS`; NaN where a metric does not apply.
    """
    row = _empty_row(task)
    try:
        if task.planner == MPV:
            _run_mpv(task, row)
        else:
            _run_baseline(task, row)
    except Exception as e:  # noqa: BLE001 (one failed run must not end the benchmark)
        msg = f"{type(e).__name__}: {e}"
        if not isinstance(e, MpvError):  # a bug rather than bad input: say where
            frame = traceback.extract_tb(e.__traceback__)[-1]
            msg += f" (at {Path(frame.filename).name}:{frame.lineno})"
        row.update(success=False, status=STATUS_ERROR, message=msg)
    return row


def _run_task_quiet(task: RunTask) -> dict[str, Any]:
    """Worker entry point: :func:`run_task` with OMPL's console output off."""
    try:
        from mpv_planner.baselines.ompl_bridge import set_log_level

        set_log_level("error")
    except Exception:  # noqa: BLE001 (OMPL missing: baselines fail as errors anyway)
        pass
    return run_task(task)


def _share_cores(workers: int) -> None:
    """Worker initializer: split the cores among the workers, so that the checker's
    threads (:attr:`CheckerSettings.threads`) of parallel runs do not oversubscribe them."""
    import numba

    numba.set_num_threads(max(1, numba.config.NUMBA_NUM_THREADS // workers))


def collect_runs(
    tasks: Sequence[RunTask],
    jobs: int = 1,
    progress: bool = True,
    stream: TextIO | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Run ``tasks`` (in worker processes when ``jobs > 1``) and return rows in task order.

    Args:
        tasks: independent, seeded runs.
        jobs: worker processes (spawned); 1 runs in this process.
        progress: draw a progress bar on ``stream`` (stderr by default).
        stream: where the progress bar goes.
        on_row: called with each row as it finishes (in completion order).

    Returns:
        One row per task, in the order of ``tasks``; results do not depend on ``jobs``
        except for the timing columns (:data:`TIMING_COLUMNS`).
    """
    bar = _Progress(len(tasks), stream, enabled=progress)
    rows: list[dict[str, Any] | None] = [None] * len(tasks)

    def done(i: int, row: dict[str, Any]) -> None:
        rows[i] = row
        tag = "ok" if row["success"] else row["status"]
        bar.update(f"{row['scenario']}/{row['planner']} seed {row['seed']}: {tag}")
        if on_row:
            on_row(row)

    if jobs <= 1 or len(tasks) <= 1:
        for i, t in enumerate(tasks):
            done(i, _run_task_quiet(t))
    else:
        ctx = multiprocessing.get_context("spawn")
        workers = min(jobs, len(tasks))
        with ProcessPoolExecutor(
            max_workers=workers, mp_context=ctx, initializer=_share_cores, initargs=(workers,)
        ) as ex:
            futures = {ex.submit(_run_task_quiet, t): i for i, t in enumerate(tasks)}
            for f in as_completed(futures):
                i = futures[f]
                try:
                    row = f.result()
                except Exception as e:  # noqa: BLE001 (a crashed worker is one failed run)
                    row = _empty_row(tasks[i])
                    row.update(status=STATUS_ERROR, message=f"worker failed: {type(e).__name__}: {e}")
                done(i, row)
    return [r for r in rows if r is not None]


# ============================================================================ outputs
def _group(rows: Sequence[dict], scenario: str, planner: str) -> list[dict]:
    return [r for r in rows if r["scenario"] == scenario and r["planner"] == planner]


def _groups(rows: Sequence[dict], scenarios: Sequence[str], planners: Sequence[str]):
    """``(scenario, planner, runs)`` for every scenario x planner that has runs, table order."""
    for s in scenarios:
        for p in planners:
            g = _group(rows, s, p)
            if g:
                yield s, p, g


def _order(rows: Sequence[dict], key: str) -> list[str]:
    return list(dict.fromkeys(r[key] for r in rows))


def results_markdown(rows: Sequence[dict], meta: dict[str, Any] | None = None) -> str:
    """Tables I-III, the Fig. 6 table and a timing table as one markdown document.

    Args:
        rows: rows of :data:`COLUMNS` (from :func:`collect_runs` or :func:`read_csv`).
        meta: settings to print in the header (scenarios, planners, runs, ...).

    Returns:
        The markdown text.
    """
    scenarios, planners = _order(rows, "scenario"), _order(rows, "planner")
    meta = meta or {}
    out = ["# MPV benchmark: Tables I–III and Fig. 6", ""]
    if meta:
        out += [", ".join(f"{k}: {v}" for k, v in meta.items()), ""]
    out += [
        "Mean ± sample standard deviation over the successful runs (seeds 1..N); "
        '"DNF": every run failed, "(k/N DNF)": k of N runs failed. Costs and distances in C-space '
        "units [rad], clearance in metres. Times are wall-clock on a shared machine: compare them "
        "within one run of the benchmark only.",
        "",
    ]

    mpv_rows = [r for r in rows if r["planner"] == MPV]
    out += ["## Table I: Ranked coarsely diverse paths", ""]
    if mpv_rows:
        t1 = []
        for s in scenarios:
            g = _group(rows, s, MPV)
            ok = [r for r in g if math.isfinite(float(r["ranked_paths"]))]
            if not ok:
                t1.append([scenario_label(s), "error" if g else "n/a", "-", "-", "-", "-"])
                continue
            t1.append(
                [
                    scenario_label(s),
                    _pm((r["ranked_paths"] for r in ok), 3),
                    _range((r["ranked_cost_min"] for r in ok), (r["ranked_cost_max"] for r in ok)),
                    _range((r["ranked_nodes_min"] for r in ok), (r["ranked_nodes_max"] for r in ok)),
                    _range((r["ranked_edges_min"] for r in ok), (r["ranked_edges_max"] for r in ok)),
                    _pm((r["nodes"] for r in ok), 4),
                ]
            )
        out += [
            _md_table(["Environments", "Total paths", "Cost", "N_nodes", "N_edges", "Roadmap nodes"], t1),
            "",
            "Total paths: size of the ranked set; cost, node and edge ranges over every ranked path of every run.",
            "",
        ]
    else:
        out += ["(MPV not among the planners)", ""]

    out += ["## Table II: MPV solution in new C-space", ""]
    if mpv_rows:
        t2 = []
        for s in scenarios:
            g = _group(rows, s, MPV)
            methods = ", ".join(f"{m} {sum(r['method'] == m for r in g)}" for m in _order(g, "method") if m)
            t2.append(
                [
                    scenario_label(s),
                    _cell(g, "initial_path_nodes"),
                    _cell(g, "initial_cost"),
                    _cell(g, "new_path_nodes"),
                    _cell(g, "new_cost"),
                    _cell(g, "reconfigurations"),
                    methods or "-",
                ]
            )
        out += [
            _md_table(
                [
                    "Environments",
                    "Initial path: Nodes",
                    "Initial path: Cost",
                    "New path: Nodes",
                    "New path: Cost",
                    "Reconfigurations",
                    "Recovery method (runs)",
                ],
                t2,
            ),
            "",
        ]
    else:
        out += ["(MPV not among the planners)", ""]

    out += ["## Table III: Distance b/w initial and re-planned paths (symmetric Hausdorff, rad)", ""]
    t3 = [[scenario_label(s), *(_cell(_group(rows, s, p), "hausdorff") for p in planners)] for s in scenarios]
    out += [_md_table(["Environments", *map(planner_label, planners)], t3), ""]

    out += [
        "## Fig. 6: Computation time, cost, nodes, clearance, smoothness, path nodes",
        "",
        "Time: MPV rank + recovery, a baseline's plan + re-plan from scratch. Nodes: MPV's roadmap, "
        "a baseline's tree/roadmap (mean of plan and re-plan). Cost, clearance, smoothness and path "
        "nodes: mean of the initial and the new path.",
        "",
    ]
    t6 = [
        [
            scenario_label(s),
            planner_label(p),
            f"{sum(bool(r['success']) for r in g)}/{len(g)}",
            _pm(r["time_s"] for r in g),
            *(_cell(g, k) for k in ("cost", "nodes", "clearance", "smoothness", "path_nodes")),
        ]
        for s, p, g in _groups(rows, scenarios, planners)
    ]
    out += [
        _md_table(
            [
                "Environments",
                "Planner",
                "Solved",
                "Time [s]",
                "Cost [rad]",
                "Nodes",
                "Clearance [m]",
                "Smoothness [rad]",
                "Path nodes",
            ],
            t6,
        ),
        "",
    ]

    out += [
        "## Timing breakdown",
        "",
        "Initial: MPV rank (roadmap, topology, diverse paths, Algorithm 1) or a baseline's plan; "
        "new: MPV recovery (Algorithm 2) or a baseline's re-plan from scratch. Over all runs.",
        "",
    ]
    tt = [
        [
            scenario_label(s),
            planner_label(p),
            _pm(r["time_initial_s"] for r in g),
            _pm(r["time_new_s"] for r in g),
            _pm(r["time_s"] for r in g),
        ]
        for s, p, g in _groups(rows, scenarios, planners)
    ]
    out += [_md_table(["Environments", "Planner", "Initial [s]", "New [s]", "Total [s]"], tt), ""]

    bad = [r for r in rows if not r["success"]]
    if bad:
        out += ["## Failed runs", ""]
        out += [f"- {r['scenario']} / {r['planner']} seed {r['seed']}: {r['status']}: {r['message']}" for r in bad]
        out.append("")
    return "\n".join(out)


def _csv_value(v: Any) -> Any:
    if isinstance(v, (bool, np.bool_)):
        return int(bool(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if math.isnan(f):
            return ""
        return repr(f) if math.isfinite(f) else ("inf" if f > 0 else "-inf")
    if isinstance(v, np.integer):
        return int(v)
    return v


def write_csv(rows: Sequence[dict], path: str | Path) -> Path:
    """Write rows to ``path`` with the columns :data:`COLUMNS` (NaN as empty, booleans as 0/1)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(COLUMNS), extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: _csv_value(r.get(c, "")) for c in COLUMNS})
    return path


_TEXT_COLUMNS = frozenset({"scenario", "planner", "status", "method", "message", "samples"})


def read_csv(path: str | Path) -> list[dict[str, Any]]:
    """Read a ``runs.csv`` back into rows (numbers as float, NaN where empty)."""
    rows = []
    with Path(path).open(newline="") as f:
        for raw in csv.DictReader(f):
            row: dict[str, Any] = {}
            for k, v in raw.items():
                if k in _TEXT_COLUMNS:
                    row[k] = v
                elif k == "success":
                    row[k] = v in ("1", "True", "true")
                else:
                    row[k] = float(v) if v not in ("", None) else math.nan
            rows.append(row)
    return rows


def plot_fig6(rows: Sequence[dict], path: str | Path) -> Path:
    """Six panels in the layout of Fig. 6: one group per scenario, one bar per planner.

    Bars are means over the successful runs with standard-deviation error bars (time over
    all runs); an "x" marks a planner that did not finish in any run of a scenario.

    Args:
        rows: rows of :data:`COLUMNS`.
        path: PNG file to write.

    Returns:
        The path written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenarios, planners = _order(rows, "scenario"), _order(rows, "planner")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    width = 0.8 / max(len(planners), 1)
    x = np.arange(len(scenarios))
    for ax, (key, title), letter in zip(axes.flat, FIG6_METRICS, "abcdef"):
        tops: list[float] = []
        dnf_x: list[float] = []
        for j, p in enumerate(planners):
            means, stds = [], []
            xs = x - 0.4 + width * (j + 0.5)
            for i, s in enumerate(scenarios):
                g = _group(rows, s, p)
                use = g if key == "time_s" else [r for r in g if r["success"]]
                m, sd, n = mean_std(r[key] for r in use)
                means.append(m if n else 0.0)
                stds.append(sd if n else 0.0)
                if n:
                    tops.append(m + sd)
                if g and not any(r["success"] for r in g):
                    dnf_x.append(float(xs[i]))
            ax.bar(
                xs,
                means,
                width,
                yerr=stds,
                capsize=3,
                color=colors[j % len(colors)],
                label=planner_label(p),
                error_kw={"elinewidth": 0.8},
            )
        top = max(tops) if tops else 1.0
        if dnf_x:
            ax.plot(
                dnf_x,
                [0.04 * top] * len(dnf_x),
                marker="x",
                color="k",
                markersize=9,
                markeredgewidth=2,
                linestyle="none",
            )
        ax.set_title(f"({letter}) {title}")
        ax.set_xticks(x)
        ax.set_xticklabels([scenario_label(s) for s in scenarios], fontsize=9)
        ax.grid(axis="y", alpha=0.3)
        ax.set_ylim(bottom=0)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles.append(plt.Line2D([], [], marker="x", color="k", linestyle="none", markeredgewidth=2))
    labels.append("DNF (did not finish)")
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), frameon=False)
    fig.suptitle("Fig. 6: MPV recovery vs re-planning from scratch (mean ± std)")
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_outputs(rows: Sequence[dict], out: str | Path, meta: dict[str, Any] | None = None) -> dict[str, Path]:
    """Write ``results.md``, ``runs.csv`` and ``fig6.png`` into ``out``.

    Returns:
        ``{"markdown", "csv", "png"}`` -> paths written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    md = out / "results.md"
    md.write_text(results_markdown(rows, meta) + "\n")
    return {"markdown": md, "csv": write_csv(rows, out / "runs.csv"), "png": plot_fig6(rows, out / "fig6.png")}


def run_tables(args: argparse.Namespace) -> int:
    """``mpv bench``: Tables I-III and Fig. 6 for every scenario x planner x run.

    Args:
        args: ``scenario`` (name, comma list or "all"), ``runs`` (seeds 1..runs),
            ``planners`` (comma list; ``mpv`` and baseline names), ``jobs``,
            ``time_limit`` [s] (each baseline plan), ``out`` (directory), ``samples``
            (MPV roadmap override or None); optional ``progress`` (default True).

    Returns:
        0 when every run ran (DNFs included), 1 when some run raised an error.

    Raises:
        PlanningError: bad arguments (unknown planner, non-positive runs, ...).
        ScenarioError: an unknown scenario.
    """
    from mpv_planner.model.scenario import load_scenario

    scenarios = _scenario_names(getattr(args, "scenario", "all"))
    for s in scenarios:
        load_scenario(s)  # fail fast on a bad name
    planners = parse_planners(getattr(args, "planners", "mpv"))
    runs = _positive_int(getattr(args, "runs", 1), "--runs")
    jobs = _positive_int(getattr(args, "jobs", 1), "--jobs")
    limit = _positive_float(getattr(args, "time_limit", 10.0), "--time-limit")
    samples = getattr(args, "samples", None)
    if samples is not None:
        samples = _positive_int(samples, "--samples")
    tasks = [RunTask(s, p, i, i, samples, limit) for s in scenarios for p in planners for i in range(1, runs + 1)]
    print(
        f"mpv bench: {len(scenarios)} scenario(s) x {len(planners)} planner(s) x {runs} run(s) = {len(tasks)} runs, "
        f"time limit {limit:g} s per baseline plan, {jobs} job(s)",
        file=sys.stderr,
        flush=True,
    )
    t0 = time.perf_counter()
    rows = collect_runs(tasks, jobs=jobs, progress=getattr(args, "progress", True))
    meta = {
        "scenarios": ",".join(scenarios),
        "planners": ",".join(planners),
        "runs": runs,
        "seeds": f"1..{runs}",
        "time limit": f"{limit:g} s",
        "samples": samples or "scenario's",
        "jobs": jobs,
        "wall time": f"{time.perf_counter() - t0:.0f} s",
    }
    paths = write_outputs(rows, getattr(args, "out", "mpv_out/bench"), meta)
    print(results_markdown(rows, meta))
    for p in paths.values():
        print(f"wrote {p}", file=sys.stderr)
    errors = [r for r in rows if r["status"] == STATUS_ERROR]
    for r in errors:
        print(f"mpv bench: {r['scenario']}/{r['planner']} seed {r['seed']} failed: {r['message']}", file=sys.stderr)
    return 1 if errors else 0


# ============================================================================ speed
def _median_time(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    times, last = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        last = fn()
        times.append(time.perf_counter() - t0)
    return float(statistics.median(times)), last


def _states_per_s(checker, seed: int, count: int = 4000, repeats: int = 3) -> float:
    rng = np.random.default_rng(seed)
    Q = checker.cspace.lift(rng.uniform(*checker.cspace.reduced_bounds(), size=(count, checker.cspace.reduced_dim)))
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
    from mpv_planner.cli.demo import run_scenario

    settings = sc.settings.replace(samples=samples) if samples else None
    run = run_scenario(sc, seed=seed, settings=settings, census=False)
    p = run.planner

    def recover_fresh():
        p.roadmap.reset_marks(valid=False)
        return p.recover(census=False)

    res = recover_fresh()  # warm-up (imports, caches)
    t_rec, t_val, t_fine, plans = [], [], [], []
    for k in range(repeats):
        t, res = _median_time(recover_fresh, 1)
        t_rec.append(t)
        if res.success:
            t_val.append(_median_time(lambda: p.checker.path_valid(res.path), 1)[0])
            t_fine.append(_median_time(lambda: _valid_at_half_resolution(p.checker, res.path), 1)[0])
        plans.append(rrt.replan(p.checker, run.setup.start, run.setup.goal, time_limit=limit, seed=1000 * seed + k))
    rec = float(statistics.median(t_rec))
    val = float(statistics.median(t_val)) if t_val else math.nan
    fine = float(statistics.median(t_fine)) if t_fine else math.nan
    replan = float(statistics.median(r.time_s if r.success else max(r.time_s, limit) for r in plans))
    return {
        "seed": seed,
        "recovery_s": rec,
        "replan_s": replan,
        "validate_s": val,
        "replan_ratio": replan / rec if rec > 0 else math.inf,
        "validate_ratio": rec / val if val > 0 else math.nan,
        "validate_fine_s": fine,
        "validate_fine_ratio": rec / fine if fine > 0 else math.nan,
        "replan_solved": sum(bool(r.success) for r in plans),
        "replan_tries": len(plans),
        "method": res.method,
        "path_nodes": int(res.nodes),
        "recovery_checks": int(res.checks),
        "states_per_s": _states_per_s(p.checker, seed),
    }


def _speed_summary(name: str, per: list[dict[str, Any]], errors: list[str], repeats: int) -> dict[str, Any]:
    def med(key: str) -> float:
        v = _finite(d[key] for d in per)
        return float(statistics.median(v)) if v else math.nan

    rr = _finite(d["replan_ratio"] for d in per)
    vr = _finite(d["validate_ratio"] for d in per)
    fr = _finite(d["validate_fine_ratio"] for d in per)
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
    (:func:`~mpv_planner.cli.demo.run_scenario`), then time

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

    scenarios = _scenario_names(getattr(args, "scenario", "all"))
    runs = min(_positive_int(getattr(args, "runs", 3) or 3, "--runs"), 5)
    repeats = _positive_int(getattr(args, "repeats", 5) or 5, "--repeats")
    limit = _positive_float(getattr(args, "time_limit", 10.0) or 10.0, "--time-limit")
    samples = getattr(args, "samples", None)
    if samples is not None:
        samples = _positive_int(samples, "--samples")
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

    def ratio(x: float, bound: float, what: str, good: bool) -> str:
        if not math.isfinite(x):
            return "-"
        return f"{x:.1f}× ({what} {bound:.1f}×) {'ok' if good else 'MISS'}"

    rows, notes = [], []
    for s in d["scenarios"]:
        rr, vr, fr = s["replan_ratio"], s["validate_ratio"], s.get("validate_fine_ratio", math.nan)
        rows.append(
            [
                scenario_label(s["scenario"]),
                ms(s["recovery_s"]),
                ms(s["replan_s"], 1),
                ratio(rr, s["replan_ratio_min"], "min", rr >= t["replan_ratio"]),
                ms(s["validate_s"]),
                ratio(vr, s["validate_ratio_max"], "max", vr <= t["validate_ratio"]),
                ms(s.get("validate_fine_s", math.nan)),
                ratio(fr, s.get("validate_fine_ratio_max", math.nan), "max", fr <= t["validate_ratio"]),
                f"{s['states_per_s']:,.0f}" if math.isfinite(s["states_per_s"]) else "-",
                f"{s['replan_solved']}/{s['replan_tries']}",
                ", ".join(s["methods"]) or "-",
            ]
        )
        notes += [f"- {s['scenario']} {e}" for e in s.get("errors", [])]
    st = d["settings"]
    head = (
        f"# MPV speed benchmark\n\nSeeds 1..{st['runs']}, medians over {st['repeats']} repeats per seed "
        f"(ratios: median over seeds, with the worst seed), RRTConnect time limit {st['time_limit_s']:g} s "
        f"(a DNF counts as the limit), roadmap samples {st['samples'] or 'scenario'}. "
        f"Targets: re-plan / recovery ≥ {t['replan_ratio']:g}×, recovery / validation ≤ "
        f"{t['validate_ratio']:g}×. Recovery starts from unknown roadmap marks. Validation is "
        f"`checker.path_valid` of the returned path (every state at the checker's resolution r); "
        f"validation at r/2 adds the midpoints between those states, which is what recovery verifies "
        f"before it returns a path (so that it stays valid re-checked at half the resolution). "
        f"Measured in one process on a shared machine.\n"
    )
    table = _md_table(
        [
            "Environments",
            "Recovery [ms]",
            "RRTConnect re-plan [ms]",
            "Re-plan / recovery",
            "Validate path [ms]",
            "Recovery / validation",
            "Validate at r/2 [ms]",
            "Recovery / validation at r/2",
            "Checker [states/s]",
            "RRTConnect solved",
            "Recovery method",
        ],
        rows,
    )
    return head + "\n" + table + ("\n\nErrors:\n" + "\n".join(notes) if notes else "")


def print_speed(d: dict[str, Any]) -> None:
    """Print the speed benchmark table (and where it was written)."""
    print(speed_markdown(d))
    for p in d.get("files", {}).values():
        print(f"wrote {p}", file=sys.stderr)
