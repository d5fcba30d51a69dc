"""One run of the benchmark: a scenario x planner x seed, as a pure function.

:func:`run_task` runs one :class:`RunTask` and returns its row of :data:`COLUMNS`:

* **MPV** (planner ``mpv``): :func:`mpv_planner.bench.scenario_run.run_scenario` ranks in the
  initial C-space, applies the scenario's changes and recovers. Its computation time is
  rank time + recovery time (the paper's "total time taken to compute a path in the
  initial and the new C-space"); its nodes are the roadmap's.
* **Baselines** (any name of :data:`mpv_planner.baselines.planners.BASELINES`, or a paper name of
  :data:`~mpv_planner.baselines.planners.PAPER_BASELINES`): plan the initial problem, then plan the
  changed problem from scratch, each under the task's time limit (and under the scenario's
  query time limit for the changed problem); a DNF when either fails. A failed plan reports
  at most its limit (a planner may stop a little after its deadline); a solved plan its real
  time. Time is the sum, nodes the mean of the two trees / roadmaps.

For every planner, path cost, path nodes, minimum clearance (over the path densified at
the checker's resolution) and smoothness are recorded for the initial and the new path
and averaged, as the paper does for Fig. 6, and so is the execution time: the duration
of the path's trajectory, every planner's path timed alike
(:func:`~mpv_planner.planning.trajectory_planning.timed_path`: URDF velocity limits and
the scenario's ``trajectory`` settings, blends checked in the path's C-space), with the
vertices it was timed through; the Hausdorff distance (Table III) is the
symmetric one between the initial path, constrained into the changed C-space, and the
new path, both densified at the checker's resolution, with the C-space metric.

Every random choice of a run comes from its seed, so a row depends only on the task
(except the timing columns :data:`TIMING_COLUMNS`): runs can go to any process or machine.
"""

from __future__ import annotations

import math
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from mpv_planner.errors import MpvError, PlanningError
from mpv_planner.model.resources import SCENARIO_NAMES

__all__ = [
    "MPV",
    "COLUMNS",
    "TIMING_COLUMNS",
    "STATUS_ERROR",
    "STATUS_LOST",
    "RunTask",
    "run_task",
    "failed_row",
    "parse_planners",
    "scenario_names",
    "positive_int",
    "positive_float",
]

MPV = "mpv"
"""Planner name of our method in ``--planners``."""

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
    "initial_trajectory_duration_s",
    "new_trajectory_duration_s",
    "trajectory_duration_s",
    "initial_trajectory_vertices",
    "new_trajectory_vertices",
    "hausdorff",
    "reconfigurations",
    "ranked_paths",
    "valid_paths",
    "raw_initial_cost",
    "raw_initial_path_nodes",
    "shortening_time_s",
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
for a baseline [s] (a failed plan at most its limit); ``nodes_*`` roadmap nodes (MPV, the
same roadmap for both) or tree / roadmap nodes of the plan and re-plan; ``cost``,
``path_nodes``, ``clearance`` [m] and ``smoothness`` [rad] are the means of the initial and
new values (Fig. 6); costs and the Hausdorff distance are in C-space units [rad].
``*_trajectory_duration_s`` is the execution time of the initial / new path [s] (the
duration of its validated trajectory; ``trajectory_duration_s`` their mean) and
``*_trajectory_vertices`` the waypoints it was timed through (duplicates merged).
``ranked_*`` (Table I) and ``valid_paths`` are MPV's only.
"""

TIMING_COLUMNS: frozenset[str] = frozenset(
    {"time_s", "time_initial_s", "time_new_s", "census_time_s", "shortening_time_s"}
)
"""Columns that depend on the machine's speed (everything else is seeded)."""

STATUS_ERROR = "error"
"""``status`` of a run that raised (the message says what)."""

STATUS_LOST = "lost"
"""``status`` of a run whose worker died or whose result never came back (the message says why)."""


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


# ---------------------------------------------------------------------------- arguments
def scenario_names(arg: str | Sequence[str] | None) -> list[str]:
    """Scenario names from ``--scenario``: a name, a comma-separated list or "all".

    Raises:
        PlanningError: an empty list.
    """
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


def positive_int(value: Any, what: str) -> int:
    """``value`` as an int; PlanningError naming ``what`` unless it is a positive integer."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise PlanningError(f"{what} must be a positive integer, got {value!r}")
    return int(value)


def positive_float(value: Any, what: str) -> float:
    """``value`` as a float; PlanningError naming ``what`` unless it is a positive finite number."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise PlanningError(f"{what} must be a positive number, got {value!r}")
    return float(value)


# ---------------------------------------------------------------------------- one run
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


def failed_row(task: RunTask, status: str, message: str) -> dict[str, Any]:
    """The row of a run that produced no result (``status`` :data:`STATUS_ERROR` or :data:`STATUS_LOST`)."""
    row = _empty_row(task)
    row.update(success=False, status=status, message=message)
    return row


def _pairs(checker) -> list[tuple[int, int]]:
    """The checker's allowed self-collision pairs (a second checker of the robot skips computing them)."""
    return [(int(a), int(b)) for a, b in checker.allowed]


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


def _timing(row: dict[str, Any], which: str, checker, path: np.ndarray, settings) -> None:
    """The trajectory duration and vertices of a full-configuration path into ``row`` (``which``: initial/new).

    A path that cannot be timed leaves NaN and says why in the message (the run's other
    figures stand).
    """
    from mpv_planner.planning.trajectory_planning import timed_path

    try:
        tr = timed_path(checker, checker.cspace.project(np.asarray(path, dtype=float)), settings)
    except MpvError as e:
        row["message"] = "; ".join(m for m in (row.get("message") or "", f"{which} path not timed: {e}") if m)
        return
    row[f"{which}_trajectory_duration_s"] = float(tr.duration)
    row[f"{which}_trajectory_vertices"] = int(tr.vertices)


def _fill_paths(
    row: dict[str, Any], chk0, chk1, initial: np.ndarray | None, new: np.ndarray | None, trajectory
) -> None:
    """Initial/new/averaged path metrics, execution times and the Hausdorff distance into ``row``.

    ``trajectory`` is the scenario's
    :class:`~mpv_planner.model.trajectory_settings.TrajectorySettings`: every planner's
    paths are timed with it.
    """
    if initial is not None and len(initial):
        c, n, cl, sm = _path_stats(chk0, initial)
        row.update(initial_cost=c, initial_path_nodes=n, initial_clearance=cl, initial_smoothness=sm)
        _timing(row, "initial", chk0, initial, trajectory)
    if new is not None and len(new):
        c, n, cl, sm = _path_stats(chk1, new)
        row.update(new_cost=c, new_path_nodes=n, new_clearance=cl, new_smoothness=sm)
        _timing(row, "new", chk1, new, trajectory)
    if initial is not None and len(initial) and new is not None and len(new):
        for k in ("cost", "path_nodes", "clearance", "smoothness", "trajectory_duration_s"):
            row[k] = 0.5 * (float(row[f"initial_{k}"]) + float(row[f"new_{k}"]))
        row["hausdorff"] = _hausdorff(chk1, initial, new)
        row["reconfigurations"] = int(row["new_path_nodes"]) - int(row["initial_path_nodes"])


def _run_mpv(task: RunTask, row: dict[str, Any]) -> None:
    from mpv_planner.bench.scenario_run import run_scenario
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(task.scenario)
    settings = sc.settings.replace(roadmap={"samples": int(task.samples)}) if task.samples else None
    run = run_scenario(sc, seed=task.seed, settings=settings, census=True)
    p, rk, r = run.planner, run.rank, run.result
    st = run.setup
    chk0 = CollisionChecker(st.robot, st.world, st.cspace, p.checker.settings, allowed=_pairs(p.checker))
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
        raw_initial_cost=rk.raw_initial_cost,
        raw_initial_path_nodes=rk.raw_initial_nodes,
        shortening_time_s=rk.shortening_time_s,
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
    _fill_paths(row, chk0, p.checker, run.initial_path, r.path if r.success else None, sc.trajectory)
    if r.success:
        row["reconfigurations"] = int(r.reconfigurations)


def reported_time(result: Any, limit: float) -> float:
    """A plan's time as the bench reports it [s]: its real time, capped at ``limit``.

    A planner checks its deadline between steps, and an optimizing one spends its whole
    budget, then simplifies and has its path validated: solved or not, a plan may return
    a little after its limit, and the bench never reports it as taking longer than its
    budget.
    """
    return min(float(result.time_s), float(limit))


def _run_baseline(task: RunTask, row: dict[str, Any]) -> None:
    from mpv_planner.baselines.planners import get_baseline
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.changes import apply_changes, changed_goal
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(task.scenario)
    st = sc.setup()
    cs_settings = sc.settings.collision
    chk0 = CollisionChecker(st.robot, st.world, st.cspace, cs_settings)
    applied = apply_changes(st.world, st.cspace, list(sc.changes), st.start, sc.settings.recovery.time_limit)
    chk1 = CollisionChecker(st.robot, applied.world, applied.cspace, cs_settings, allowed=_pairs(chk0))
    base = get_baseline(task.planner)
    limit1 = min(task.time_limit, applied.time_limit) if applied.time_limit else task.time_limit
    r0 = base.plan(chk0, st.start, st.goal, time_limit=task.time_limit, seed=task.seed)
    goal1 = changed_goal(st.goal, applied.cspace, list(sc.changes))  # a set_goal change moves the goal
    r1 = base.replan(chk1, st.start, goal1, time_limit=limit1, seed=task.seed)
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
    t0, t1 = reported_time(r0, task.time_limit), reported_time(r1, limit1)
    row.update(
        success=ok,
        status=status,
        method="plan+replan",
        message="; ".join(msgs),
        time_s=t0 + t1,
        time_initial_s=t0,
        time_new_s=t1,
        census_time_s=0.0,
        nodes=0.5 * (r0.tree_nodes + r1.tree_nodes),
        nodes_initial=r0.tree_nodes,
        nodes_new=r1.tree_nodes,
        dof=applied.cspace.dim,
        reduced_dof=applied.cspace.reduced_dim,
        resolution=chk1.resolution,
        checks=r0.checks + r1.checks,
    )
    _fill_paths(row, chk0, chk1, r0.path if r0.success else None, r1.path if r1.success else None, sc.trajectory)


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
