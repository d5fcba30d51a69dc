"""The benchmark's runs in OMPL's formats: benchmark logs and the Planner Arena database.

:func:`write_logs` writes one OMPL benchmark log per scenario (the text format that
OMPL's ``ompl_benchmark_statistics.py`` reads), :func:`write_database` the SQLite
database that script makes from them, which Planner Arena opens. Both come from the same
:class:`Experiment` objects (:func:`experiments`), so they hold the same values.

A log is, line by line: ``MPV version V``, ``Experiment NAME``, ``Running on HOST``,
``Starting at DATE``, the set-up and the CPU description each between ``<<<|`` and
``|>>>``, ``S is the random seed``, ``T seconds per run``, ``M MB per run``, ``N runs per
planner``, ``X seconds spent to collect the data``, ``K enum types`` and one
``name|value0|value1...`` line each, ``P planners``; then per planner its name, ``C common
properties`` (``name TYPE = value``), ``R properties for each run`` (``name TYPE``), ``N
runs`` with one ``v1; v2; ...; `` line each (an empty value where a property does not
apply), and a ``.`` line (no progress data).

Each run is one scenario x planner x seed of the campaign: ``time`` is the whole
computation (MPV: rank + recovery; a baseline: plan + re-plan from scratch), ``solved``
whether a valid new path came out, ``path length`` its C-space length [rad], ``trajectory
duration`` its execution time [s] (and ``trajectory vertices`` the waypoints it is timed
through). MPV's runs add
``recovery method`` (an enum), ``recovery time`` [s], ``ranked paths``, ``valid paths`` and
``reconfigurations``; every run has ``hausdorff`` [rad] (Table III's distance between the
initial and the new path) and the initial path's figures.

Notes:
    The database has the tables ``experiments``, ``plannerConfigs``, ``enums``, ``runs``
    (one column per property, the name's spaces as underscores) and ``progress`` (empty
    here), and the views ``bestPlannerConfigsPerExperiment`` and ``bestPlannerConfigs``,
    as ``ompl_benchmark_statistics.py`` (OMPL 1.6-2.0) creates them.
"""

from __future__ import annotations

import math
import platform
import re
import socket
import sqlite3
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from mpv_planner.bench.report import order
from mpv_planner.bench.runs import MPV

__all__ = ["Property", "PlannerRuns", "Experiment", "experiments", "write_logs", "write_log", "write_database"]

VERSION = "0.1.0"
"""Version written in the logs' first line (``MPV version ...``)."""


@dataclass(frozen=True)
class Property:
    """One per-run property of a planner in the log."""

    name: str
    """Name with spaces (``path length``); the database column has underscores."""
    type: str
    """SQL type: ``REAL``, ``INTEGER``, ``BOOLEAN`` or ``ENUM``."""
    value: Callable[[dict[str, Any]], Any]
    """The value from a row of the campaign (None or NaN: does not apply)."""

    @property
    def column(self) -> str:
        """Column name in the ``runs`` table."""
        return "_".join(self.name.split())


def _num(key: str) -> Callable[[dict[str, Any]], Any]:
    return lambda r: r.get(key)


def _int(key: str) -> Callable[[dict[str, Any]], Any]:
    def get(r: dict[str, Any]) -> Any:
        v: Any = r.get(key)
        try:
            f = float(v)
        except (TypeError, ValueError):
            return None
        return int(f) if math.isfinite(f) else None

    return get


COMMON: tuple[Property, ...] = (
    Property("time", "REAL", _num("time_s")),
    Property("solved", "BOOLEAN", lambda r: bool(r["success"])),
    Property("status", "ENUM", _num("status")),
    Property("path length", "REAL", _num("new_cost")),
    Property("path nodes", "INTEGER", _int("new_path_nodes")),
    Property("path clearance", "REAL", _num("new_clearance")),
    Property("path smoothness", "REAL", _num("new_smoothness")),
    Property("trajectory duration", "REAL", _num("new_trajectory_duration_s")),
    Property("trajectory vertices", "INTEGER", _int("new_trajectory_vertices")),
    Property("initial path length", "REAL", _num("initial_cost")),
    Property("initial trajectory duration", "REAL", _num("initial_trajectory_duration_s")),
    Property("initial time", "REAL", _num("time_initial_s")),
    Property("new time", "REAL", _num("time_new_s")),
    Property("hausdorff", "REAL", _num("hausdorff")),
    Property("graph states", "INTEGER", _int("nodes")),
    Property("checked states", "INTEGER", _int("checks")),
    Property("seed", "INTEGER", _int("seed")),
)
"""Properties of every planner's runs."""

MPV_EXTRA: tuple[Property, ...] = (
    Property("recovery method", "ENUM", _num("method")),
    Property("recovery time", "REAL", _num("time_new_s")),
    Property("ranked paths", "INTEGER", _int("ranked_paths")),
    Property("valid paths", "INTEGER", _int("valid_paths")),
    Property("reconfigurations", "INTEGER", _int("reconfigurations")),
)
"""MPV's recovery fields, added to its runs."""


@dataclass
class PlannerRuns:
    """One planner's block of a log."""

    name: str
    """Planner name (``mpv`` or a baseline's)."""
    settings: list[tuple[str, str, Any]]
    """Common properties: (name, type, value)."""
    properties: tuple[Property, ...]
    """Per-run properties, in column order."""
    rows: list[dict[str, Any]]
    """The campaign's rows of this planner (one per run)."""


@dataclass
class Experiment:
    """One scenario of the campaign as an OMPL benchmark experiment."""

    name: str
    """Experiment name (one word: ``mpv_bench_<scenario>``)."""
    scenario: str
    """Scenario name or file."""
    setup: str
    """Free text: what was run."""
    time_limit: float
    """Time limit of each baseline plan [s]."""
    runs: int
    """Runs per planner."""
    total_time: float
    """Sum of the runs' computation times [s]."""
    seed: int
    """First seed (the runs use seeds ``seed``, ``seed + 1``, ...)."""
    enums: dict[str, list[str]]
    """Enum property column -> its values (the value stored is the index)."""
    planners: list[PlannerRuns]
    """Planner blocks, in campaign order."""
    hostname: str = field(default_factory=lambda: (socket.gethostname().split() or ["localhost"])[0])
    """Machine name (one word: the log's reader takes the line's last word)."""
    date: str = field(default_factory=lambda: datetime.now().strftime("%Y-%m-%d %H:%M:%S"))
    """When the campaign wrote its results."""
    cpuinfo: str = field(default_factory=lambda: f"{platform.processor() or platform.machine()}\n")
    """CPU description."""


def _word(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]+", "_", Path(text).stem).strip("_") or "scenario"


def experiments(rows: Sequence[dict[str, Any]], meta: dict[str, Any] | None = None) -> list[Experiment]:
    """The campaign's rows as one :class:`Experiment` per scenario.

    Args:
        rows: rows of :data:`~mpv_planner.bench.runs.COLUMNS`.
        meta: the campaign's settings (written into each experiment's set-up text).

    Returns:
        Experiments in scenario order; the enums list every value of any scenario, so
        that every log (and the database) numbers them alike.
    """
    enums = {
        "status": order(rows, "status"),
        "recovery_method": order([r for r in rows if r["planner"] == MPV and r["method"]], "method"),
    }
    setup_meta = "".join(f"{k}: {v}\n" for k, v in (meta or {}).items())
    out = []
    for s in order(rows, "scenario"):
        mine = [r for r in rows if r["scenario"] == s]
        planners = []
        for p in order(mine, "planner"):
            prow = [r for r in mine if r["planner"] == p]
            first = prow[0]
            settings: list[tuple[str, str, Any]] = [("resolution", "REAL", first.get("resolution"))]
            if p == MPV:
                samples = first.get("samples")
                settings.append(("samples", "VARCHAR(32)", samples if samples not in ("", None) else "scenario"))
            else:
                settings.append(("time limit", "REAL", first.get("time_limit_s")))
            props = COMMON + MPV_EXTRA if p == MPV else COMMON
            planners.append(PlannerRuns(p, settings, props, prow))
        limits = [float(r["time_limit_s"]) for r in mine if _finite(r.get("time_limit_s"))]
        seeds = [int(r["seed"]) for r in mine]
        out.append(
            Experiment(
                name=f"mpv_bench_{_word(s)}",
                scenario=s,
                setup=f"scenario: {s}\n{setup_meta}",
                time_limit=max(limits) if limits else 0.0,
                runs=max(len(p.rows) for p in planners),
                total_time=sum(float(r["time_s"]) for r in mine if _finite(r.get("time_s"))),
                seed=min(seeds) if seeds else 0,
                enums=enums,
                planners=planners,
            )
        )
    return out


def _finite(v: Any) -> bool:
    try:
        return math.isfinite(float(v))
    except (TypeError, ValueError):
        return False


def _value(prop: Property, row: dict[str, Any], enums: dict[str, list[str]]) -> Any:
    """The typed value stored for ``prop`` (None where it does not apply)."""
    v = prop.value(row)
    if v is None or v == "":
        return None
    if prop.type == "ENUM":
        return enums[prop.column].index(str(v))
    if prop.type == "BOOLEAN":
        return int(bool(v))
    if prop.type == "INTEGER":
        return int(v)
    f = float(v)
    return f if not math.isnan(f) else None


def _text(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else "-inf")
    return str(v)


def write_log(exp: Experiment, path: str | Path) -> Path:
    """Write one experiment as an OMPL benchmark log (format: see the module docstring)."""
    lines = [
        f"MPV version {VERSION}",
        f"Experiment {exp.name}",
        f"Running on {exp.hostname}",
        f"Starting at {exp.date}",
        "<<<|",
        exp.setup.rstrip("\n"),
        "|>>>",
        "<<<|",
        exp.cpuinfo.rstrip("\n"),
        "|>>>",
        f"{exp.seed} is the random seed",
        f"{exp.time_limit!r} seconds per run",
        "0 MB per run",
        f"{exp.runs} runs per planner",
        f"{exp.total_time!r} seconds spent to collect the data",
        f"{len(exp.enums)} enum types",
        *("|".join([name, *values]) for name, values in exp.enums.items()),
        f"{len(exp.planners)} planners",
    ]
    for p in exp.planners:
        lines += [p.name, f"{len(p.settings)} common properties"]
        lines += [f"{name} {typ} = {_text(v)}" for name, typ, v in p.settings]
        lines += [f"{len(p.properties)} properties for each run", *(f"{q.name} {q.type}" for q in p.properties)]
        lines.append(f"{len(p.rows)} runs")
        for r in p.rows:
            lines.append("".join(f"{_text(_value(q, r, exp.enums))}; " for q in p.properties))
        lines.append(".")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
    return path


def write_logs(exps: Sequence[Experiment], directory: str | Path) -> list[Path]:
    """One log per experiment, ``<directory>/<experiment name>.log``."""
    return [write_log(e, Path(directory) / f"{e.name}.log") for e in exps]


_SCHEMA = """
CREATE TABLE experiments
    (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
    totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
    version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
    date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE plannerConfigs
    (id INTEGER PRIMARY KEY AUTOINCREMENT,
    name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE enums
    (name VARCHAR(512), value INTEGER, description TEXT,
    PRIMARY KEY (name, value));
CREATE TABLE runs
    (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
    FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
    FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE progress
    (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
    FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
"""

_RUNS = """SELECT plannerid, plannerConfigs.name AS plannerName, experimentid, solved, time AS total_time
    FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
    ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid"""

_VIEWS = f"""
CREATE VIEW bestPlannerConfigsPerExperiment AS
    SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
    FROM (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved, AVG(total_time) AS avg_total_time
          FROM ({_RUNS}) GROUP BY plannerid, experimentid)
    GROUP BY plannerName, experimentid ORDER BY avg_solved DESC, avg_total_time ASC;
CREATE VIEW bestPlannerConfigs AS
    SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
    FROM (SELECT plannerid, plannerName, AVG(solved) AS avg_solved, AVG(total_time) AS avg_total_time
          FROM ({_RUNS}) GROUP BY plannerid)
    GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC;
"""


def write_database(exps: Sequence[Experiment], path: str | Path) -> Path:
    """Write the experiments into a new Planner Arena SQLite database at ``path`` (replaced).

    Planner configurations are shared across experiments when name and settings are
    equal, as ``ompl_benchmark_statistics.py`` does; ``settings`` is the common-property
    lines each followed by a newline and ``;``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    conn = sqlite3.connect(path)
    try:
        c = conn.cursor()
        c.execute("PRAGMA FOREIGN_KEYS = ON")
        c.executescript(_SCHEMA)
        columns: set[str] = set()
        for exp in exps:
            for name, values in exp.enums.items():
                if c.execute("SELECT 1 FROM enums WHERE name = ?", (name,)).fetchone() is None:
                    c.executemany("INSERT INTO enums VALUES (?, ?, ?)", [(name, i, v) for i, v in enumerate(values)])
            c.execute(
                "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, "
                "cpuinfo, date, seed, setup) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    exp.name,
                    exp.total_time,
                    exp.time_limit,
                    0.0,
                    exp.runs,
                    f"MPV {VERSION}",
                    exp.hostname,
                    exp.cpuinfo,
                    exp.date,
                    str(exp.seed),
                    exp.setup,
                ),
            )
            exp_id = c.lastrowid
            for p in exp.planners:
                settings = "".join(f"{name} {typ} = {_text(v)}\n;" for name, typ, v in p.settings)
                found = c.execute(
                    "SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?", (p.name, settings)
                ).fetchone()
                if found is None:
                    c.execute("INSERT INTO plannerConfigs VALUES (?, ?, ?)", (None, p.name, settings))
                    planner_id = c.lastrowid
                else:
                    planner_id = found[0]
                for q in p.properties:
                    if q.column not in columns:
                        c.execute(f"ALTER TABLE runs ADD {q.column} {q.type}")
                        columns.add(q.column)
                names = ["experimentid", "plannerid", *(q.column for q in p.properties)]
                insert = f"INSERT INTO runs ({', '.join(names)}) VALUES ({', '.join('?' * len(names))})"
                c.executemany(
                    insert,
                    [(exp_id, planner_id, *(_db(_value(q, r, exp.enums)) for q in p.properties)) for r in p.rows],
                )
        c.executescript(_VIEWS)
        conn.commit()
    finally:
        conn.close()
    return path


def _db(v: Any) -> Any:
    """As the OMPL script stores it: infinities are missing values (NULL)."""
    return None if isinstance(v, float) and not math.isfinite(v) else v
