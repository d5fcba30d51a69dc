"""Run a scenario end to end: rank, apply its changes, recover. Shared by the CLI,
the benchmarks and the tests."""

from __future__ import annotations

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


def recovery_json(run: ScenarioRun) -> dict[str, Any]:
    """The DESIGN §6 JSON object of a scenario run."""
    p, r, cs = run.planner, run.result, run.planner.cspace
    inf = float("inf")

    def num(x: float) -> float | None:
        return None if x in (inf, -inf) or x != x else float(x)

    return {
        "scenario": run.scenario.name,
        "robot": run.setup.robot.name,
        "urdf": str(run.scenario.urdf_path),
        "resolution": p.checker.resolution,
        "joint_names": list(cs.free_joints),
        "locked": {j: float(v) for j, v in cs.locked.items()},
        "limits": cs.limits_dict(),
        "initial_joint_names": list(cs.joint_names),
        "initial_path": run.initial_path.tolist(),
        "path": r.reduced_path.tolist(),
        "obstacles": p.world.to_list(),
        "method": r.method,
        "reason": r.reason,
        "cost": num(r.cost),
        "reconfigurations": int(r.reconfigurations),
        "nodes": int(r.nodes),
        "ranked_paths": int(r.ranked_paths),
        "valid_paths": int(r.valid_paths),
        "time_s": float(r.time_s),
        "rank_time_s": float(run.rank.time_s),
        "checks": int(r.checks),
        "mpv_bound": float(r.mpv_bound),
        "feasible": bool(r.feasible),
    }
