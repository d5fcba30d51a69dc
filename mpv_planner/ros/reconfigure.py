"""Reconfiguring the node's planning state: parameter changes, a new robot or scenario, the ranking cache.

Functions of a :class:`~mpv_planner.ros.session.PlannerSession`; the caller holds its lock.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mpv_planner.errors import MpvError
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.ros.params import (
    STRUCTURAL,
    NodeConfig,
    check_endpoints,
    check_parameter,
    configuration_vector,
    effective_settings,
    load_configuration,
)
from mpv_planner.ros.worker import Edit

if TYPE_CHECKING:
    from mpv_planner.ros.session import PlannerSession


def commit_parameters(s: PlannerSession, proposed: Mapping[str, Any]) -> list[Edit]:
    """Validate ``proposed`` against the current state and apply it (caller holds :attr:`lock`).

    Returns:
        Input the change worker must handle (a re-plan after a new query time limit).

    Raises:
        MpvError: a bad value or combination; nothing is changed.
    """
    for name, value in proposed.items():
        check_parameter(name, value)
    values = {**s.values, **proposed}
    structural = any(n in proposed and proposed[n] != s.values.get(n) for n in STRUCTURAL)
    cfg = load_configuration(values) if structural else s.cfg
    settings = effective_settings(cfg.settings, values)
    planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, settings) if structural else s.planner
    start = configuration_vector(values["start"], cfg.cspace, "start")
    goal = configuration_vector(values["goal"], cfg.cspace, "goal")
    check_endpoints(planner, {n: q for n, q in (("start", start), ("goal", goal)) if structural or n in proposed})
    # --- commit
    edits: list[Edit] = []
    old_limit = s.values.get("query.time_limit")
    s.values = values
    s.start_param, s.goal_param = start, goal
    if structural:
        install_config(s, cfg, planner)
        s.set_input("parameters", True, f"reconfigured: scenario {cfg.scenario_name or '(none)'}")
    else:
        apply_live_settings(s, settings)
        s.set_input("parameters", True, f"set {', '.join(sorted(proposed))}")
        if "query.time_limit" in proposed and proposed["query.time_limit"] != old_limit:
            edits.append(Edit("parameter query.time_limit", [], received=time.perf_counter()))
        if "goal" in proposed and s.planner.is_ranked:
            s.log.info("goal changed: the ranking was built for the old goal; call ~/rank to re-rank")
    s.publish_status()
    return edits


def apply_live_settings(s: PlannerSession, settings: PlannerSettings) -> None:
    """Fallback and query time limit act on the live planner; the rest waits for ~/rank."""
    p = s.planner
    p.settings = p.settings.replace(
        fallback={"planner": settings.fallback.planner, "time_limit": settings.fallback.time_limit},
        recovery={"time_limit": settings.recovery.time_limit},
    )
    p.time_limit = settings.recovery.time_limit


def install_config(s: PlannerSession, cfg: NodeConfig, planner: MPVPlanner) -> None:
    """Switch to a new robot/scenario (caller holds :attr:`lock`): the ranking and trajectory are dropped."""
    s.cfg, s.planner = cfg, planner
    s.generation += 1
    s.state += 1
    s.active = None
    s.serving = False
    s.last_result = s.last_census = None
    s.recovery_error = ""
    s.rank_result, s.initial_path = None, None
    s.paths.forget()
    s.joint_states.forget()
    try_load_cache(s)
    s.publish_markers()
    s.log.info(
        f"configured: robot {cfg.robot.name}, scenario {cfg.scenario_name or '(none)'}, {len(cfg.world)} obstacles"
    )


def cache_path(s: PlannerSession) -> str:
    """The ``roadmap.cache`` parameter."""
    return str(s.values.get("roadmap.cache", "") or "")


def try_load_cache(s: PlannerSession) -> bool:
    """Load the saved ranking when its key matches the current problem (caller holds :attr:`lock`).

    Returns:
        Whether a ranking was loaded.
    """
    path = cache_path(s)
    if not path:
        s.cache_note = ""
        return False
    if not Path(path).exists():
        s.cache_note = f"no cache file {path} yet"
        s.log.info(f"roadmap cache {path} does not exist yet; call ~/rank")
        return False
    goal = s.goal()
    if goal is None:
        s.cache_note = f"cache {path} not loaded: no goal"
        return False
    start, _ = s.start()
    p = s.planner
    try:
        rr = p.load(path, p.cspace.constrain(start), p.cspace.constrain(goal))
    except MpvError as e:
        s.cache_note = f"ignored {path}: {e}"
        s.log.warn(f"roadmap cache ignored: {e}; call ~/rank to re-rank")
        return False
    s.rank_result = rr
    s.initial_path = p.initial_path().copy()
    s.paths.forget()
    s.cache_note = f"loaded {path}"
    s.log.info(f"roadmap cache loaded from {path}: {rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths")
    return True
