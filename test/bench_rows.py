"""Synthetic benchmark rows for the report and plot tests."""

from __future__ import annotations

import math

from mpv_planner.bench.runs import COLUMNS


def row(scenario="cluttered", planner="mpv", seed=1, success=True, **kw) -> dict:
    r = {c: math.nan for c in COLUMNS}
    r.update(
        scenario=scenario,
        planner=planner,
        run=seed,
        seed=seed,
        success=success,
        status="solved" if success else "DNF",
        method="ranked" if planner == "mpv" else "plan+replan",
        message="",
        samples="",
    )
    for k in (
        "time_s",
        "time_initial_s",
        "time_new_s",
        "cost",
        "nodes",
        "clearance",
        "smoothness",
        "path_nodes",
        "hausdorff",
        "initial_cost",
        "new_cost",
        "initial_path_nodes",
        "new_path_nodes",
        "reconfigurations",
        "initial_trajectory_duration_s",
        "new_trajectory_duration_s",
        "trajectory_duration_s",
        "initial_trajectory_vertices",
        "new_trajectory_vertices",
    ):
        r[k] = float(seed) if success or k.startswith("time") else math.nan
    if planner == "mpv":
        r.update(
            ranked_paths=10 + seed,
            ranked_cost_min=1.0,
            ranked_cost_max=2.0 + seed,
            ranked_nodes_min=5,
            ranked_nodes_max=9,
            ranked_edges_min=4,
            ranked_edges_max=8,
        )
    r.update(kw)
    return r
