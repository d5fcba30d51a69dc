"""Reconfiguring the node's planning state: parameter changes, a new robot or scenario, the ranking cache.

Functions of a :class:`~mpv_planner.ros.session.PlannerSession`; the caller holds its lock.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mpv_planner.errors import MpvError
from mpv_planner.model.changes import HoldJoints
from mpv_planner.model.cspace import held_value
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.roadmap import Roadmap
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
    if structural:  # the joints outside the new planning group: where /joint_states measures them
        measured = s.joint_states.measured_held(cfg.cspace)
        if measured:
            cfg.cspace.hold(measured)
    settings = effective_settings(cfg.settings, values)
    planner = MPVPlanner(cfg.robot, cfg.world, cfg.cspace, settings) if structural else s.planner
    start = configuration_vector(values["start"], cfg.cspace, "start")
    goal = configuration_vector(values["goal"], cfg.cspace, "goal")
    check_endpoints(planner, {n: q for n, q in (("start", start), ("goal", goal)) if structural or n in proposed})
    # --- commit
    edits: list[Edit] = []
    old_values = dict(s.values)
    old_limit = s.values.get("query.time_limit")
    s.values = values
    s.start_param, s.goal_param = start, goal
    if structural:
        install_config(s, cfg, planner)
        s.set_input("parameters", True, f"reconfigured: scenario {cfg.scenario_name or '(none)'}")
    else:
        apply_live_settings(s, settings)
        s.set_input("parameters", True, f"set {', '.join(sorted(proposed))}")
        at_rank = sorted(n for n in proposed if n in AT_RANK and proposed[n] != old_values.get(n))
        if at_rank and s.planner.is_ranked:
            s.log.info(f"{', '.join(at_rank)} changed: the ranking keeps the old value until ~/rank re-ranks")
        if "query.time_limit" in proposed and proposed["query.time_limit"] != old_limit:
            edits.append(Edit("parameter query.time_limit", [], received=time.perf_counter()))
        if "goal" in proposed and s.planner.is_ranked:
            s.log.info("goal changed: the ranking was built for the old goal; call ~/rank to re-rank")
    s.publish_status()
    return edits


AT_RANK = ("seed", "roadmap.samples", "roadmap.neighbours", "diverse.max_paths", "collision.padding")
"""Parameters of the ranking: a change takes effect at the next ``~/rank`` (a structural change re-loads)."""


def apply_live_settings(s: PlannerSession, settings: PlannerSettings) -> None:
    """Fallback, query time limit and gate act on the live planner; the rest waits for ~/rank."""
    p = s.planner
    p.settings = p.settings.replace(
        fallback={"planner": settings.fallback.planner, "time_limit": settings.fallback.time_limit},
        recovery={"time_limit": settings.recovery.time_limit},
        collision={"gate": settings.collision.gate},
    )
    p.time_limit = settings.recovery.time_limit
    p.checker.set_gate(settings.collision.gate)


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
    s.rank_held = None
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

    The joints outside the planning group are loaded where the saved ranking holds them,
    then held where ``/joint_states`` measured them, if it did and elsewhere (a change of
    the C-space, as a later move is).

    Returns:
        Whether a ranking was loaded.
    """
    loaded = _load_cache(s)
    s.joint_states.set_in_force(s.planner.cspace)
    return loaded


def _load_cache(s: PlannerSession) -> bool:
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
    before = p.cspace.held_joints()
    cached = cached_held(s, path)
    if cached:  # the ranking was saved with the joints outside the planning group elsewhere: load it there
        p.apply([HoldJoints(tuple(sorted(cached.items())))])
    try:
        rr = p.load(path, p.cspace.constrain(start), p.cspace.constrain(goal))
    except MpvError as e:
        if cached:
            p.apply([HoldJoints(tuple(sorted(before.items())))])
        s.cache_note = f"ignored {path}: {e}"
        s.log.warn(f"roadmap cache ignored: {e}; call ~/rank to re-rank")
        return False
    s.rank_held = p.cspace.held_joints()
    measured = {j: v for j, v in s.joint_states.measured_held(p.cspace).items() if v != s.rank_held.get(j)}
    if measured:  # where /joint_states measured them: a change of the C-space, as a later move would be
        p.apply([HoldJoints(tuple(sorted(measured.items())))])
    s.rank_result = rr
    s.initial_path = p.initial_path().copy()
    s.paths.forget()
    s.cache_note = f"loaded {path}"
    s.log.info(f"roadmap cache loaded from {path}: {rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths")
    return True


def cached_held(s: PlannerSession, path: str) -> dict[str, float]:
    """The values a saved ranking holds the joints outside the planning group at, where they differ.

    Only when every value is within this robot's limits; else none (then the key differs
    and the file is ignored).
    """
    try:
        key = Roadmap.stored_key(path)
    except MpvError:
        return {}
    cs = s.planner.cspace
    reference = key.get("cspace", {}).get("reference") if isinstance(key.get("cspace"), dict) else None
    if not isinstance(reference, list) or len(reference) != len(cs.robot_joint_names):
        return {}
    held = cs.held_joints()
    out: dict[str, float] = {}
    for j, v in zip(cs.robot_joint_names, reference):
        if j not in held or round(held[j], 9) == v:
            continue
        try:
            out[j] = held_value(j, v, cs.held_limits[j])
        except MpvError:
            return {}
    return out
