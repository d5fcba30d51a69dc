"""What ``mpv soak`` measured: its report, the node-load targets, and its stamped artefact.

:class:`SoakReport` holds the raw figures of one run (per phase, see
:mod:`mpv_planner.ros_tools.soak`); :func:`soak_table` makes them one table, a row per
figure, each with its median and worst and, where :data:`NODE_TARGETS` states one, the
target and whether the median and the worst meet it (``ok``) or not (``MISS``), as
``mpv bench --speed`` marks its ratios. :func:`write_soak_report` writes that table as
the artefact ``soak_report`` (``docs/results/soak_report.json`` with ``--out
docs/results``), stamped with the command, commit, date, CPU and cores. Nothing here
needs ROS: the table is built from plain numbers.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from mpv_planner.bench.artefacts import Table, write_artefact

NODE_TARGETS: dict[str, float] = {
    "markers_applied_s": 0.5,
    "markers_query_s": 0.1,
    "deletes_to_trajectory_s": 0.5,
    "burst_query_max_s": 0.15,
    "qos_median_difference_s": 0.001,
}
"""Targets of the node under load [s]: a 10,000-marker ``~/obstacles`` message applied
(after its receipt, and after it was published) ``markers_applied_s``; ``~/query`` with
those markers in the world ``markers_query_s``; the message deleting them to the next
trajectory (from publishing) ``deletes_to_trajectory_s``; the longest ``~/query`` during a
100 Hz burst ``burst_query_max_s``; the medians of send-to-trajectory from latched and
from volatile publishers apart by at most ``qos_median_difference_s`` (and both kinds give
one trajectory per message)."""


@dataclass
class SoakReport:
    """Figures of one soak run (times in seconds)."""

    phases: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Per phase: catch-up time, query latencies, receipt-to-applied times, RSS ..."""
    trajectories: int = 0
    """Trajectories checked."""
    invalid: list[str] = field(default_factory=list)
    """Why each invalid (or unmatched) trajectory failed the check."""
    apply_ms: dict[str, float] = field(default_factory=dict)
    """In-process apply time of one change with 1000 obstacles: median and max [ms]."""

    @property
    def ok(self) -> bool:
        """No invalid trajectory, and every phase caught up."""
        return not self.invalid and all(p.get("caught_up", True) for p in self.phases.values())


HEADER = ("phase", "what is measured", "n", "median", "worst", "target")
"""Columns of :func:`soak_table`."""


def _ms(x: float, digits: int = 1) -> str:
    return f"{1e3 * x:.{digits}f} ms"


def _mark(x: float, target: float | None) -> str:
    return "" if target is None else (" ok" if math.isfinite(x) and abs(x) <= target else " MISS")


def _figure(phase: str, what: str, values: Sequence[float], target: float | None = None, fmt: Any = _ms) -> list[str]:
    """A row of measurements [s]: median and worst (the largest), each judged against ``target`` [s].

    A measurement that never came (NaN: a timeout) makes the worst ``timed out``.
    """
    done = [float(x) for x in values if math.isfinite(x)]
    lost = len(values) - len(done)
    t = "—" if target is None else f"≤ {_ms(target, 0) if fmt is _ms else fmt(target)}"
    if not done:
        return [phase, what, str(len(values)), "timed out" + _mark(math.nan, target), "—", t]
    med = float(statistics.median(done))
    worst = max(done)
    if lost:
        worst_cell = f"{lost} timed out" + _mark(math.nan, target)
    elif len(done) > 1:
        worst_cell = fmt(worst) + _mark(worst, target)
    else:
        worst_cell = "—"
    return [phase, what, str(len(values)), fmt(med) + _mark(med, target), worst_cell, t]


def _verdict(phase: str, what: str, figure: str, target: str, met: bool) -> list[str]:
    """A row of one judged statement (not a time)."""
    return [phase, what, "", figure + (" ok" if met else " MISS"), "—", target]


def _fact(phase: str, what: str, figure: str) -> list[str]:
    return [phase, what, "", figure, "—", "—"]


def _burst_rows(name: str, p: Mapping[str, Any], rate_hz: float, query_target: float | None) -> list[list[str]]:
    """Rows of a burst phase (``_phase`` of the soak): catch-up, receipt to applied, ``~/query``."""
    what = f"{p['messages']} messages at {rate_hz:g} Hz"
    rows = [
        _figure(name, f"{what}: last message sent → the status with all applied", [p["catch_up_s"]]),
        _figure(name, "receipt → applied, per batch (node)", p["receipt_to_applied"]),
        _figure(name, "`~/query` answer during the burst", p["query"], query_target),
    ]
    if "all_in_world" in p:
        rows.append(
            _verdict(name, "every add in the world", "yes" if p["all_in_world"] else "no", "all", p["all_in_world"])
        )
    return rows


def soak_table(report: SoakReport, settings: Mapping[str, Any]) -> Table:
    """The soak's figures as one table, a row per figure (see the module docstring).

    Args:
        report: what the run measured.
        settings: the run's :class:`~mpv_planner.ros_tools.soak.SoakSettings` as a dict
            (``rate_hz``, ``flap_hz``, ``query_period_s``, ``samples``, ``scenario``).

    Returns:
        The table (``HEADER``); its note says what the medians are over.
    """
    T = NODE_TARGETS
    rate, rows = float(settings.get("rate_hz", 100.0)), []
    # the ~/query target holds for a 100 Hz burst: a slower one is not judged by it
    burst_target = T["burst_query_max_s"] if rate >= 100.0 else None
    a = report.apply_ms
    if a:
        rows.append(
            [
                "apply",
                f"one move among {int(a['obstacles']):,} obstacles, in-process",
                str(int(a.get("changes", 0)) or ""),
                f"{a['median']:.2f} ms",
                f"{a['max']:.2f} ms",
                "—",
            ]
        )
    rss: list[str] = []
    for name, p in report.phases.items():
        if name.startswith("qos_"):
            kind = name[4:]
            rows.append(
                _figure(
                    name, f"{p['messages']} moves from {kind} publishers: sent → trajectory", p["send_to_trajectory"]
                )
            )
        elif name == "markers":
            rows += _marker_rows(p)
        elif name == "restart":
            rows.append(
                _figure(
                    name,
                    "SIGKILL, start → first valid trajectory (ranking from cache: "
                    f"{'yes' if p['from_cache'] else 'no'})",
                    [p["start_to_first_valid_s"]],
                    fmt=lambda x: f"{x:.2f} s",
                )
            )
        else:
            hz = float(settings.get("flap_hz", 50.0)) if name == "flapping" else rate
            rows += _burst_rows(name, p, hz, burst_target if hz >= 100.0 else None)
        if name.startswith("adds#"):
            rss.append(f"{p['rss_mib']:.0f}")
        if name == "qos_volatile" and "qos_latched" in report.phases:
            rows += _qos_rows(report.phases["qos_latched"], p)
    if rss:
        rows.append(
            _fact("adds", "node RSS after each repetition (adds, then their deletion)", " → ".join(rss) + " MiB")
        )
    rows.append(
        _verdict(
            "all",
            "published trajectories checked against the world sent",
            f"{report.trajectories} checked, {len(report.invalid)} invalid",
            "0 invalid",
            not report.invalid and report.trajectories > 0,
        )
    )
    note = (
        f"Scenario `{settings.get('scenario', 'cluttered')}`, {settings.get('samples', '?')} roadmap samples; the "
        f"node is a separate process, the client on the same machine. `~/query` is called every "
        f"{float(settings.get('query_period_s', 0.1)):g} s during each burst. Median and worst over the n "
        "measurements of the run; a target is judged on the median and on the worst alike (ok: met, MISS: "
        "missed). Receipt → applied is the node's own figure (`~/status` `last_apply_s`); the other times are "
        "the client's, from publishing or calling to the message that answers."
    )
    return Table(HEADER, rows, note, ("l", "l", "r", "r", "r", "l"))


def _qos_rows(latched: Mapping[str, Any], volatile: Mapping[str, Any]) -> list[list[str]]:
    """The comparison of the two publisher kinds: one trajectory per message each, and the medians' difference."""
    T = NODE_TARGETS

    def med(p: Mapping[str, Any]) -> float:
        v = [x for x in p["send_to_trajectory"] if math.isfinite(x)]
        return float(statistics.median(v)) if v else math.nan

    def got(p: Mapping[str, Any]) -> str:
        return f"{len(p['send_to_trajectory'])}/{p['messages']}"

    same = latched["messages"] == volatile["messages"] and all(
        len(p["send_to_trajectory"]) == p["messages"] and p["applied_once"] for p in (latched, volatile)
    )
    diff = med(volatile) - med(latched)
    return [
        _verdict(
            "qos",
            "messages that reached a trajectory, latched / volatile (each applied once)",
            f"{got(latched)} / {got(volatile)}",
            "the same, all",
            same,
        ),
        [
            "qos",
            "median sent → trajectory, volatile − latched",
            "",
            (f"{1e3 * diff:+.2f} ms" if math.isfinite(diff) else "—") + _mark(diff, T["qos_median_difference_s"]),
            "—",
            f"within ±{_ms(T['qos_median_difference_s'], 0)}",
        ],
    ]


def _marker_rows(p: Mapping[str, Any]) -> list[list[str]]:
    """Rows of the large-message phase: the markers applied, ``~/query`` among them, their deletion."""
    T, n = NODE_TARGETS, f"{p['markers']:,}"
    return [
        _figure(
            "markers", f"{n}-marker message: receipt → applied (node)", p["receipt_to_applied"], T["markers_applied_s"]
        ),
        _figure(
            "markers",
            f"{n}-marker message: published → the status with it applied (after its re-plan)",
            p["publish_to_applied"],
            T["markers_applied_s"],
        ),
        _figure(
            "markers",
            f"`~/query` answer with {p['obstacles_at_query']:,} obstacles in the world",
            p["query"],
            T["markers_query_s"],
        ),
        _figure("markers", f"{n} deletes in one message: receipt → applied (node)", p["delete_receipt_to_applied"]),
        _figure(
            "markers",
            f"{n} deletes in one message: published → new trajectory",
            p["delete_to_trajectory"],
            T["deletes_to_trajectory_s"],
        ),
    ]


def print_report(report: SoakReport, settings: Mapping[str, Any]) -> None:
    """The figures as a Markdown table, then the first invalid trajectories, if any."""
    print(soak_table(report, settings).markdown())
    for why in report.invalid[:10]:
        print(f"  INVALID: {why}")


def write_soak_report(
    report: SoakReport, settings: Mapping[str, Any], command: str, directory: Path | None = None
) -> Path:
    """Write the artefact ``soak_report``: the table of :func:`soak_table`, the raw report,
    the settings and :data:`NODE_TARGETS`, stamped for ``command``.

    Returns:
        The path written (``<directory>/soak_report.json``).
    """
    data = {"report": asdict(report), "settings": dict(settings), "targets_s": dict(NODE_TARGETS)}
    return write_artefact("soak_report", command, {"phases": soak_table(report, settings)}, data, directory)
