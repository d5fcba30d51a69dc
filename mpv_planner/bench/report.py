"""The benchmark's tables: Tables I-III, the Fig. 6 table, an execution-time table and a
timing table in markdown, and the runs as CSV (written and read back).

Every cell is mean ± sample standard deviation over the successful runs of a scenario x
planner, annotated "DNF" (every run failed) or "(k/N DNF)"; runs that raised or were lost
are listed by seed with their error under "Failed runs".

Below Table III the document states, per scenario, whether the paper's Table III claim
holds in these runs: that MPV's recovered path is the closest to the initial one (the
smallest mean Hausdorff distance of all planners that solved the scenario).
"""

from __future__ import annotations

import csv
import math
import statistics
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from mpv_planner.bench.runs import COLUMNS, MPV, STATUS_ERROR, STATUS_LOST

__all__ = [
    "PLANNER_LABELS",
    "SCENARIO_LABELS",
    "planner_label",
    "scenario_label",
    "finite",
    "mean_std",
    "table3_claim",
    "results_markdown",
    "md_table",
    "write_csv",
    "read_csv",
    "group",
    "order",
]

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


# ---------------------------------------------------------------------------- numbers
def planner_label(name: str) -> str:
    """Table label of a planner (``mpv`` -> "Our approach (MPV)", ...)."""
    return PLANNER_LABELS.get(name, name)


def scenario_label(name: str) -> str:
    """Table label of a scenario (the paper's environment name where there is one)."""
    return SCENARIO_LABELS.get(name, name)


def finite(values: Iterable[Any]) -> list[float]:
    """The values that are finite numbers, as floats (text, None, NaN and inf dropped)."""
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
    v = finite(values)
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
        errors = sum(r["status"] in (STATUS_ERROR, STATUS_LOST) for r in rows)
        return "error" if errors == len(rows) else "DNF"
    text = _pm((r.get(key, math.nan) for r in ok), digits)  # a column an older runs.csv lacks: "-"
    return f"{text} ({failed}/{len(rows)} DNF)" if failed else text


def _range(lo: Iterable[Any], hi: Iterable[Any], digits: int = 3) -> str:
    a, b = finite(lo), finite(hi)
    if not a or not b:
        return "-"
    return f"{_fmt(min(a), digits)}–{_fmt(max(b), digits)}"


def md_table(header: Sequence[str], rows: Sequence[Sequence[str]], align: str | None = None) -> str:
    """A markdown table; ``align`` one of l/c/r per column (default: first left, others centred)."""
    align = align or ("l" + "c" * (len(header) - 1))
    marks = {"l": ":---", "c": ":---:", "r": "---:"}
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(marks[a] for a in align) + " |"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def group(rows: Sequence[dict], scenario: str, planner: str) -> list[dict]:
    """The rows of one scenario x planner."""
    return [r for r in rows if r["scenario"] == scenario and r["planner"] == planner]


def _groups(rows: Sequence[dict], scenarios: Sequence[str], planners: Sequence[str]) -> Iterator:
    """``(scenario, planner, runs)`` for every scenario x planner that has runs, table order."""
    for s in scenarios:
        for p in planners:
            g = group(rows, s, p)
            if g:
                yield s, p, g


def order(rows: Sequence[dict], key: str) -> list[str]:
    """The distinct values of ``key`` in the order they first occur."""
    return list(dict.fromkeys(r[key] for r in rows))


# ---------------------------------------------------------------------------- Table III claim
def table3_claim(rows: Sequence[dict]) -> dict[str, dict[str, Any]]:
    """Per scenario: does MPV have the smallest mean Hausdorff distance of all planners?

    The paper's Table III claims MPV's recovered path stays closest to the initial one.
    Planners are compared by their mean over successful runs; a planner without a
    successful run of the scenario takes no part.

    Returns:
        scenario -> ``{"holds": True/False/None, "mpv": mean, "best": planner, "best_value": mean}``;
        ``holds`` is None when MPV or every baseline has no successful run there.
    """
    out: dict[str, dict[str, Any]] = {}
    planners = order(rows, "planner")
    for s in order(rows, "scenario"):
        means = {}
        for p in planners:
            m, _, n = mean_std(r["hausdorff"] for r in group(rows, s, p) if r["success"])
            if n:
                means[p] = m
        others = {p: m for p, m in means.items() if p != MPV}
        if MPV not in means or not others:
            out[s] = {"holds": None, "mpv": means.get(MPV, math.nan), "best": "", "best_value": math.nan}
            continue
        best = min(others, key=lambda p: others[p])
        out[s] = {"holds": means[MPV] <= others[best], "mpv": means[MPV], "best": best, "best_value": others[best]}
    return out


def _claim_lines(rows: Sequence[dict]) -> list[str]:
    lines = []
    for s, c in table3_claim(rows).items():
        if c["holds"] is None:
            why = "MPV did not succeed" if not math.isfinite(c["mpv"]) else "no baseline succeeded"
            lines.append(f"- {scenario_label(s)}: not decided ({why}).")
        else:
            verdict = "holds" if c["holds"] else "does not hold"
            cmp = "≤" if c["holds"] else ">"
            lines.append(
                f"- {scenario_label(s)}: {verdict}: MPV {_fmt(c['mpv'])} {cmp} "
                f"{planner_label(c['best'])} {_fmt(c['best_value'])} (the closest baseline)."
            )
    return lines


# ---------------------------------------------------------------------------- markdown
def _table1(rows: Sequence[dict], scenarios: Sequence[str]) -> list[str]:
    t1 = []
    for s in scenarios:
        g = group(rows, s, MPV)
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
    return [
        md_table(["Environments", "Total paths", "Cost", "N_nodes", "N_edges", "Roadmap nodes"], t1),
        "",
        "Total paths: size of the ranked set; cost, node and edge ranges over every ranked path of every run.",
        "",
    ]


def _table2(rows: Sequence[dict], scenarios: Sequence[str]) -> list[str]:
    t2 = []
    for s in scenarios:
        g = group(rows, s, MPV)
        methods = ", ".join(f"{m} {sum(r['method'] == m for r in g)}" for m in order(g, "method") if m)
        t2.append(
            [
                scenario_label(s),
                _cell(g, "initial_path_nodes"),
                _cell(g, "initial_cost"),
                _cell(g, "initial_trajectory_duration_s"),
                _cell(g, "new_path_nodes"),
                _cell(g, "new_cost"),
                _cell(g, "new_trajectory_duration_s"),
                _cell(g, "reconfigurations"),
                methods or "-",
            ]
        )
    header = [
        "Environments",
        "Initial path: Nodes",
        "Initial path: Cost",
        "Initial path: Duration [s]",
        "New path: Nodes",
        "New path: Cost",
        "New path: Duration [s]",
        "Reconfigurations",
        "Recovery method (runs)",
    ]
    return [
        md_table(header, t2),
        "",
        "Duration: the execution time of the path, the duration of its validated trajectory "
        "(URDF velocity limits, the scenario's trajectory settings).",
        "",
    ]


def _execution(rows: Sequence[dict], scenarios: Sequence[str], planners: Sequence[str]) -> list[str]:
    """The execution-time table: trajectory duration and vertices of the initial and the new path."""
    t = [
        [
            scenario_label(s),
            planner_label(p),
            *(
                _cell(g, f"{which}_{k}")
                for which in ("initial", "new")
                for k in ("trajectory_duration_s", "trajectory_vertices")
            ),
        ]
        for s, p, g in _groups(rows, scenarios, planners)
    ]
    header = [
        "Environments",
        "Planner",
        "Initial: Duration [s]",
        "Initial: Vertices",
        "New: Duration [s]",
        "New: Vertices",
    ]
    return [md_table(header, t), ""]


def results_markdown(rows: Sequence[dict], meta: dict[str, Any] | None = None) -> str:
    """Tables I-III (with the Table III claim's status), the Fig. 6 table, the execution-time table and a timing table.

    Args:
        rows: rows of :data:`~mpv_planner.bench.runs.COLUMNS` (from a campaign or :func:`read_csv`).
        meta: settings to print in the header (scenarios, planners, runs, ...).

    Returns:
        The markdown text.
    """
    scenarios, planners = order(rows, "scenario"), order(rows, "planner")
    meta = meta or {}
    out = ["# MPV benchmark: Tables I–III and Fig. 6", ""]
    if meta:
        out += [", ".join(f"{k}: {v}" for k, v in meta.items()), ""]
    out += [
        "Mean ± sample standard deviation over the successful runs (seeds 1..N); "
        '"DNF": every run failed, "(k/N DNF)": k of N runs failed. Costs and distances in C-space '
        "units [rad], clearance in metres. Times are wall-clock on a shared machine: compare them "
        "within one run of the benchmark only. A failed baseline plan counts at most its time limit.",
        "",
    ]
    has_mpv = any(r["planner"] == MPV for r in rows)
    out += ["## Table I: Ranked coarsely diverse paths", ""]
    out += _table1(rows, scenarios) if has_mpv else ["(MPV not among the planners)", ""]
    out += ["## Table II: MPV solution in new C-space", ""]
    out += _table2(rows, scenarios) if has_mpv else ["(MPV not among the planners)", ""]

    out += ["## Table III: Distance b/w initial and re-planned paths (symmetric Hausdorff, rad)", ""]
    t3 = [[scenario_label(s), *(_cell(group(rows, s, p), "hausdorff") for p in planners)] for s in scenarios]
    out += [md_table(["Environments", *map(planner_label, planners)], t3), ""]
    if has_mpv and len(planners) > 1:
        out += [
            "The paper's claim (Table III): MPV's new path is the closest to the initial one "
            "(smallest mean Hausdorff distance over the successful runs). In these runs:",
            "",
            *_claim_lines(rows),
            "",
        ]

    out += [
        "## Fig. 6: Computation time, cost, nodes, clearance, smoothness, path nodes, execution time",
        "",
        "Time: MPV rank + recovery, a baseline's plan + re-plan from scratch. Nodes: MPV's roadmap, "
        "a baseline's tree/roadmap (mean of plan and re-plan). Cost, clearance, smoothness, path "
        "nodes and execution time (the duration of the path's trajectory): mean of the initial and "
        "the new path.",
        "",
    ]
    t6 = [
        [
            scenario_label(s),
            planner_label(p),
            f"{sum(bool(r['success']) for r in g)}/{len(g)}",
            _pm(r["time_s"] for r in g),
            *(_cell(g, k) for k in ("cost", "nodes", "clearance", "smoothness", "path_nodes", "trajectory_duration_s")),
        ]
        for s, p, g in _groups(rows, scenarios, planners)
    ]
    header6 = ["Environments", "Planner", "Solved", "Time [s]", "Cost [rad]", "Nodes", "Clearance [m]"]
    out += [md_table([*header6, "Smoothness [rad]", "Path nodes", "Duration [s]"], t6), ""]

    out += [
        "## Execution time",
        "",
        "The duration [s] of the initial and the new path's trajectory, and the vertices it is "
        "timed through: every planner's path timed alike (plan_trajectory, URDF velocity limits, "
        "the scenario's trajectory settings: velocity scaling, acceleration limit, corner deviation).",
        "",
    ]
    out += _execution(rows, scenarios, planners)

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
    out += [md_table(["Environments", "Planner", "Initial [s]", "New [s]", "Total [s]"], tt), ""]

    bad = [r for r in rows if not r["success"]]
    if bad:
        out += ["## Failed runs", ""]
        out += [f"- {r['scenario']} / {r['planner']} seed {r['seed']}: {r['status']}: {r['message']}" for r in bad]
        out.append("")
    return "\n".join(out)


# ---------------------------------------------------------------------------- CSV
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
