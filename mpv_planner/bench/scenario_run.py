"""Run a scenario end to end: rank, apply its changes, recover. Shared by the CLI,
the benchmarks and the tests."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from mpv_planner.model.scenario import Scenario, ScenarioSetup, load_scenario
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.planner import MPVPlanner, RankResult
from mpv_planner.planning.recovery import RecoveryResult
from mpv_planner.planning.trajectory import Trajectory
from mpv_planner.planning.trajectory_planning import timed_path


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


def run_scenario(
    scenario: Scenario | str, seed: int | None = None, settings: PlannerSettings | None = None, census: bool = True
) -> ScenarioRun:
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


def recovered_trajectory(run: ScenarioRun) -> Trajectory | None:
    """The validated trajectory of the recovered path, timed as the node times it, or None when recovery failed.

    URDF velocity limits of the free joints and the scenario's ``trajectory`` settings
    (:func:`~mpv_planner.planning.trajectory_planning.timed_path`).

    Raises:
        MpvError: the path cannot be timed.
    """
    if not run.result.success:
        return None
    return timed_path(run.planner.checker, run.result.reduced_path, run.scenario.trajectory)


def recovery_json(run: ScenarioRun) -> dict[str, Any]:
    """The JSON object of a scenario run (docs/design.md, "JSON contract").

    Beyond the contract's fields: ``trajectory_duration_s``, the duration [s] of the
    validated trajectory of the recovered path (:func:`recovered_trajectory`; NaN when
    recovery failed), and ``trajectory_vertices``, the waypoints it was timed through
    (0 when recovery failed); ``held_joints``, every movable joint outside the planning
    group at the value it is held at; ``padding``, the checker's padding [m].
    """
    import math

    data = run.result.to_dict(
        cspace=run.planner.cspace,
        resolution=run.planner.checker.resolution,
        obstacles=run.planner.world.to_list(),
        scenario=run.scenario.name,
        robot=run.setup.robot.name,
        urdf=str(run.scenario.urdf_path),
        initial_path=run.initial_path,
        rank_time_s=run.rank.time_s,
    )
    duration, vertices = math.nan, 0
    tr = recovered_trajectory(run)
    if tr is not None:
        duration, vertices = float(tr.duration), int(tr.vertices)
    data["trajectory_duration_s"] = duration
    data["trajectory_vertices"] = vertices
    data["held_joints"] = run.planner.cspace.held_joints()
    data["padding"] = run.planner.checker.settings.padding
    return data
