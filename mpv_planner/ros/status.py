"""The node's ``~/status`` (and ``/diagnostics``): a frozen snapshot of the node's state and its entries.

:class:`StatusSnapshot` is everything the status reports, copied under the session
lock (:meth:`mpv_planner.ros.session.PlannerSession.snapshot`); :func:`status_entries`
turns it into the entries, without touching the planner. ``~/status`` carries the
entries as they are; ``/diagnostics`` carries them named ``<node>: <entry>`` with the
robot as ``hardware_id`` (:func:`mpv_msgs_py.create_diagnostics`), as diagnostic
aggregators expect.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mpv_msgs_py as mm
from mpv_planner.planning.planner import RankResult
from mpv_planner.planning.recovery import RecoveryResult

if TYPE_CHECKING:
    from mpv_planner.ros.session import Active


@dataclass(frozen=True)
class StatusSnapshot:
    """What ``~/status`` reports, as it was when it was taken."""

    rank_result: RankResult | None
    """The last ranking (built or loaded), or None."""
    ranked: bool
    """Whether the planner holds a ranking."""
    ranking: bool
    """Whether a ``~/rank`` runs."""
    cache_note: str
    """What happened to ``roadmap.cache`` (loaded, saved, ignored and why)."""
    scenario_name: str
    """Scenario name (empty: none)."""
    robot_name: str
    """Robot name (also the ``hardware_id`` on ``/diagnostics``)."""
    world_frame: str
    """Planning frame."""
    obstacles: tuple[str, ...]
    """Obstacle names of the current world."""
    locked: Mapping[str, float]
    """Locked joints and their positions [rad or m]."""
    limited: Mapping[str, tuple[float, float]]
    """Joints with a cut range and that range [rad or m]."""
    free_joints: tuple[str, ...]
    """Joints the planner moves."""
    query_time_limit: float | None
    """Wall-clock limit of a recovery [s], None: none."""
    padding: float
    """The checker's padding in force [m] (``collision.padding`` applies at ``~/rank``)."""
    held: Mapping[str, float]
    """Joints outside the planning group and the values the planner holds them at [rad or m]."""
    held_measured: Mapping[str, float]
    """The latest usable ``/joint_states`` value of each held joint it names [rad or m]."""
    held_ranked: Mapping[str, float] | None
    """The values the ranking was built with [rad or m]; None: no ranking."""
    held_tolerance: float
    """``joint_states.held_tolerance`` [rad or m]."""
    held_continuous: frozenset[str]
    """The held joints without limits (compared the short way round)."""
    applied: Mapping[str, int]
    """Input messages accepted per topic since start."""
    last_apply_s: float
    """Receipt of the oldest message of the last applied batch to the batch applied [s]."""
    last_apply_parts: Mapping[str, float]
    """``last_apply_s`` in parts: conversion, wait, apply [s]."""
    last_batch: int
    """Messages in the last applied batch."""
    joint_state_entry: mm.StatusEntry
    """The ``joint_states`` entry."""
    has_joint_state: bool
    """Whether a joint state was accepted."""
    last_result: RecoveryResult | None
    """The last recovery's result, or None."""
    last_census: RecoveryResult | None
    """The census of the last publication, or None (not counted yet)."""
    last_trigger: str
    """What triggered the last recovery."""
    recovery_error: str
    """Why the last recovery failed (empty: it did not)."""
    recoveries: int
    """Recoveries run since start."""
    active: Active | None
    """The last published trajectory, or None."""
    active_valid: bool | None
    """Whether its path is valid in the current C-space (None: no trajectory)."""
    dropped: int
    """Input messages dropped because the queue was full."""
    input_entry: mm.StatusEntry
    """The ``input`` entry (last input and its verdict)."""
    qos_problems: tuple[str, ...] = ()
    """Publishers the inputs cannot hear, one sentence each (topic and QoS policy)."""


def _roadmap_entry(s: StatusSnapshot) -> mm.StatusEntry:
    rr = s.rank_result
    if s.ranked and rr is not None:
        return mm.status_entry(
            "roadmap",
            "OK",
            f"{rr.roadmap_nodes} nodes, {rr.ranked_paths} ranked paths"
            + (" (from cache)" if rr.from_cache else "")
            + ("; re-ranking" if s.ranking else ""),
            roadmap_nodes=rr.roadmap_nodes,
            roadmap_edges=rr.roadmap_edges,
            ranked_paths=rr.ranked_paths,
            diverse_paths=rr.diverse_paths,
            critical_points=rr.critical_points,
            rank_time_s=rr.time_s,
            from_cache=rr.from_cache,
            ranking=s.ranking,
            cache=s.cache_note,
        )
    return mm.status_entry(
        "roadmap",
        "WARN",
        "ranking in progress" if s.ranking else "no ranking yet: call ~/rank",
        roadmap_nodes=0,
        ranked_paths=0,
        ranking=s.ranking,
        cache=s.cache_note,
    )


def _world_entry(s: StatusSnapshot) -> mm.StatusEntry:
    js = s.joint_state_entry
    return mm.status_entry(
        "world",
        "OK",
        f"{len(s.obstacles)} obstacles, {len(s.locked)} locked, {len(s.limited)} limited joints",
        scenario=s.scenario_name,
        robot=s.robot_name,
        world_frame=s.world_frame,
        obstacle_count=len(s.obstacles),
        obstacles=list(s.obstacles),
        locked=dict(s.locked),
        limited={j: list(v) for j, v in s.limited.items()},
        joint_names=list(s.free_joints),
        query_time_limit=s.query_time_limit,
        padding=s.padding,
        applied=s.applied,
        last_apply_s=s.last_apply_s,
        last_apply_parts=s.last_apply_parts,
        last_batch_messages=s.last_batch,
        joint_states=(
            "none" if js.level == "OK" and not s.has_joint_state else "ok" if js.level == "OK" else js.message
        ),
    )


def _recovery_entry(s: StatusSnapshot) -> mm.StatusEntry:
    r, c, error = s.last_result, s.last_census, s.recovery_error
    if r is None and not error:
        return mm.status_entry("recovery", "OK", "no recovery yet", recoveries=s.recoveries)
    vals: dict[str, Any] = dict(recoveries=s.recoveries, trigger=s.last_trigger)
    if r is None:
        vals.update(method="failed", reason=error)
        return mm.status_entry("recovery", "ERROR", f"failed: {error}", **vals)
    src = c if c is not None else r
    vals.update(
        method="failed" if error else r.method,
        reason=error or r.reason,
        time_s=r.time_s,
        cost=r.cost if math.isfinite(r.cost) else None,
        nodes=r.nodes,
        reconfigurations=r.reconfigurations,
        path_rank=r.path_rank,
        ranked_paths=r.ranked_paths,
        valid_paths=src.valid_paths,
        feasible=src.feasible,
        mpv_bound=src.mpv_bound,
        checks=r.checks,
    )
    if error:
        return mm.status_entry("recovery", "ERROR", f"failed: {error}", **vals)
    # kept or a ranked path: nothing beyond the ranking was needed; other methods repaired or re-planned
    level = "OK" if r.method in ("kept", "ranked") else "WARN"
    return mm.status_entry(
        "recovery", level, f"{r.method}: {r.nodes} nodes, cost {r.cost:.3f}, {1e3 * r.time_s:.1f} ms", **vals
    )


def _trajectory_entry(s: StatusSnapshot) -> mm.StatusEntry:
    a = s.active
    if a is None:
        if s.recovery_error:
            return mm.status_entry(
                "trajectory",
                "ERROR",
                f"invalid: no trajectory for the current state (last recovery failed: {s.recovery_error})",
                active=False,
                valid=False,
            )
        return mm.status_entry("trajectory", "OK", "no trajectory published yet", active=False)
    path_valid = bool(s.active_valid)
    valid = path_valid and not s.recovery_error
    if valid:
        message = "active trajectory valid in the current C-space"
    elif path_valid:
        message = (
            "invalid for the current state: the last recovery failed "
            f"({s.recovery_error}); the last published trajectory is collision-free but not a plan from here"
        )
    else:
        message = (
            "invalid: the last published trajectory is INVALID in the current C-space and no valid "
            "replacement was found: do not execute it"
        )
    return mm.status_entry(
        "trajectory",
        "OK" if valid else "ERROR",
        message,
        active=True,
        valid=valid,
        path_valid=path_valid,
        points=a.points,
        duration_s=a.duration,
        vertices=a.vertices,
        method=a.method,
        joint_names=list(a.joint_names),
        stamp_ns=a.stamp_ns,
        applied=a.applied or {},
    )


def _held_entry(s: StatusSnapshot) -> mm.StatusEntry:
    """The joints outside the planning group: where they are held, measured and ranked.

    WARN for each one that ``/joint_states`` moved more than the tolerance away from the
    value the ranking was built with: the planner holds it at the measured value (a
    change of the C-space), but the ranking's diverse paths were found for the other.
    """
    values = dict(
        joints=list(s.held),
        values=dict(s.held),
        measured=dict(s.held_measured),
        ranked={} if s.held_ranked is None else dict(s.held_ranked),
        tolerance=s.held_tolerance,
    )
    if not s.held:
        return mm.status_entry("held", "OK", "every movable joint is planned", **values)
    stale = []
    for j, v in s.held.items():
        # the values in force move only by a change, which publishes the status: compared
        # with them, the warning is never left standing by a measurement that came later
        ranked = None if s.held_ranked is None else s.held_ranked.get(j)
        if ranked is None:
            continue
        d = v - ranked
        if j in s.held_continuous:
            d = (d + math.pi) % (2 * math.pi) - math.pi
        if abs(d) > s.held_tolerance:
            measured = s.held_measured.get(j, v)
            stale.append(
                f"held joint {j!r}: /joint_states measures {measured:.6g}, the ranking holds {ranked:.6g} "
                f"(tolerance {s.held_tolerance:g}); planning with it at {v:.6g} as a change of the "
                "C-space (every path validated again); call ~/rank to re-rank for it"
            )

    def where(j: str, v: float) -> str:
        m = s.held_measured.get(j)
        if m is None:
            return f"{j} = {v:.6g}"
        return f"{j} = {v:.6g} (/joint_states" + ("" if m == v else f": {m:.6g}") + ")"

    held = ", ".join(where(j, v) for j, v in s.held.items())
    if stale:
        return mm.status_entry("held", "WARN", "; ".join(stale) + f"; held: {held}", **values)
    return mm.status_entry("held", "OK", f"held: {held}", **values)


def _input_entry(s: StatusSnapshot) -> mm.StatusEntry:
    if not s.dropped:
        return s.input_entry
    e = s.input_entry
    return mm.status_entry(
        "input",
        "ERROR",
        f"{s.dropped} input messages DROPPED (queue full): the world may differ from what was sent; {e.message}",
        **{**e.values, "dropped": s.dropped},
    )


def status_entries(s: StatusSnapshot) -> list[mm.StatusEntry]:
    """The ``~/status`` entries: roadmap, world, recovery, trajectory, input, joint_states, held, qos.

    ``trajectory`` is ERROR ("invalid") whenever the last recovery failed for the current
    state, even when the last published path is still collision-free; ``joint_states``
    is WARN naming the joints of a state outside the current limits, each held joint
    whose value is outside its limits (value and limits; not used) and the joints the
    URDF does not have, and ERROR with the reason for a rejected message; ``held`` lists
    the joints outside the planning group and their values, WARN for each one measured
    beyond the tolerance from the ranking's value; ``qos`` is WARN naming every input
    publisher that cannot be heard (topic and policy).
    """
    return [
        _roadmap_entry(s),
        _world_entry(s),
        _recovery_entry(s),
        _trajectory_entry(s),
        _input_entry(s),
        s.joint_state_entry,
        _held_entry(s),
        _qos_entry(s),
    ]


def _qos_entry(s: StatusSnapshot) -> mm.StatusEntry:
    if not s.qos_problems:
        return mm.status_entry("qos", "OK", "every input publisher is heard", problems=[])
    return mm.status_entry("qos", "WARN", "; ".join(s.qos_problems), problems=list(s.qos_problems))
