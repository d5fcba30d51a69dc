"""Run a scenario end to end: rank, apply its changes, recover. Shared by the CLI,
the benchmarks and the tests."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .planner import MPVPlanner, RankResult
from .recovery import RecoveryResult
from .scenario import Scenario, ScenarioSetup, load_scenario
from .settings import PlannerSettings


@dataclass
class ScenarioRun:
    """A ranked planner, the scenario's changes applied, and the recovery result."""

    scenario: Scenario
    """The scenario."""
    setup: ScenarioSetup
    """Robot, initial world and C-space, start and goal."""
    planner: MPVPlanner
    """The planner, in the changed C-space."""
    rank: RankResult
    """Ranking sizes and times."""
    initial_path: np.ndarray
    """Top-ranked initial path (full configurations)."""
    initial_valid_after_change: bool
    """Whether the top-ranked initial path is still valid after the change (it should not be)."""
    result: RecoveryResult
    """Recovery outcome."""


def run_scenario(scenario: Scenario | str, seed: int | None = None, settings: PlannerSettings | None = None,
                 census: bool = True) -> ScenarioRun:
    """Rank, apply every change of ``scenario``, recover.

    Args:
        scenario: a Scenario or a name/file for :func:`load_scenario`.
        seed: overrides the scenario's planner seed.
        settings: overrides the scenario's planner settings entirely.
        census: count valid ranked paths after recovery.
    """
    sc = load_scenario(scenario) if isinstance(scenario, str) else scenario
    setup = sc.setup()
    s = settings or sc.settings
    if seed is not None:
        s = s.replace(seed=int(seed))
    planner = MPVPlanner(setup.robot, setup.world, setup.cspace, s)
    rank = planner.rank(setup.start, setup.goal)
    initial = planner.initial_path().copy()
    planner.apply(list(sc.changes))
    still_valid = planner.checker.path_valid(planner.cspace.constrain(initial))
    result = planner.recover(census=census)
    return ScenarioRun(sc, setup, planner, rank, initial, bool(still_valid), result)


def _finite_or_none(x: float) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def recovery_dict(planner: MPVPlanner, result: RecoveryResult, *, scenario: str, robot: str, urdf: str,
                  initial_path: np.ndarray, rank_time_s: float) -> dict[str, Any]:
    """The DESIGN §6 JSON object of one recovery (used by the CLI and the ROS node).

    Args:
        planner: the planner, in the C-space the recovery ran in.
        result: the recovery.
        scenario: scenario name.
        robot: robot name.
        urdf: path of the URDF used (or a description of its source).
        initial_path: the top-ranked initial path (full configurations).
        rank_time_s: time the ranking took [s].
    """
    cs = planner.cspace
    return {
        "scenario": scenario,
        "robot": robot,
        "urdf": urdf,
        "resolution": planner.checker.resolution,
        "joint_names": list(cs.free_joints),
        "locked": {j: float(v) for j, v in cs.locked.items()},
        "limits": cs.limits_dict(),
        "initial_joint_names": list(cs.joint_names),
        "initial_path": np.asarray(initial_path, dtype=float).tolist(),
        "path": np.asarray(result.reduced_path, dtype=float).tolist(),
        "obstacles": planner.world.to_list(),
        "method": result.method,
        "reason": result.reason,
        "cost": _finite_or_none(result.cost),
        "reconfigurations": int(result.reconfigurations),
        "nodes": int(result.nodes),
        "ranked_paths": int(result.ranked_paths),
        "valid_paths": int(result.valid_paths),
        "time_s": float(result.time_s),
        "rank_time_s": float(rank_time_s),
        "checks": int(result.checks),
        "mpv_bound": float(result.mpv_bound),
        "feasible": bool(result.feasible),
    }


def recovery_json(run: ScenarioRun) -> dict[str, Any]:
    """The DESIGN §6 JSON object of a scenario run."""
    return recovery_dict(run.planner, run.result, scenario=run.scenario.name, robot=run.setup.robot.name,
                         urdf=str(run.scenario.urdf_path), initial_path=run.initial_path,
                         rank_time_s=run.rank.time_s)
