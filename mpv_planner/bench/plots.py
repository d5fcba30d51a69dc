"""Fig. 6 of the paper as a PNG: its six panels (time, cost, nodes, clearance, smoothness,
path nodes) and the execution time (trajectory duration), one group of bars per scenario,
one bar per planner."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from mpv_planner.bench.report import group, mean_std, order, planner_label, scenario_label

__all__ = ["FIG6_METRICS", "plot_fig6"]

FIG6_METRICS: tuple[tuple[str, str], ...] = (
    ("time_s", "Computation time [s]"),
    ("cost", "Path cost [rad]"),
    ("nodes", "Roadmap / tree nodes"),
    ("clearance", "Min clearance [m]"),
    ("smoothness", "Smoothness [rad]"),
    ("path_nodes", "Path nodes"),
    ("trajectory_duration_s", "Execution time (trajectory duration) [s]"),
)
"""The panels: Fig. 6's six and the execution time, (column, title)."""


def plot_fig6(rows: Sequence[dict], path: str | Path) -> Path:
    """Fig. 6's six panels and the execution time: one group per scenario, one bar per planner.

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

    scenarios, planners = order(rows, "scenario"), order(rows, "planner")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(2, 4, figsize=(19, 8.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    width = 0.8 / max(len(planners), 1)
    x = np.arange(len(scenarios))
    for ax, (key, title), letter in zip(axes.flat, FIG6_METRICS, "abcdefg"):
        tops: list[float] = []
        dnf_x: list[float] = []
        for j, p in enumerate(planners):
            means, stds = [], []
            xs = x - 0.4 + width * (j + 0.5)
            for i, s in enumerate(scenarios):
                g = group(rows, s, p)
                use = g if key == "time_s" else [r for r in g if r["success"]]
                m, sd, n = mean_std(r.get(key, np.nan) for r in use)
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
    legend = axes.flat[len(FIG6_METRICS)]  # the panel left over holds the legend
    legend.axis("off")
    legend.legend(handles, labels, loc="center", frameon=False)
    fig.suptitle("Fig. 6: MPV recovery vs re-planning from scratch (mean ± std)")
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
