"""What the ``mpv_planner`` node shows: ``~/markers`` (end-effector traces) and ``~/status`` entries."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
from builtin_interfaces.msg import Time
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.planning.planner import MPVPlanner

if TYPE_CHECKING:
    from mpv_planner.ros.params import NodeConfig
    from mpv_planner.ros.session import Active, PlannerSession

TRACE_TOLERANCE_M = 0.005
"""Largest distance of a dropped point from a simplified ``~/markers`` trace [m] (line width: 4-12 mm)."""


def end_effector_trace(
    robot: RobotModel,
    cspace: ConfigurationSpace,
    path: np.ndarray,
    link: str | None = None,
    step: float = 0.1,
    max_per_segment: int = 20,
) -> np.ndarray:
    """Positions (m, 3) of ``link`` (default the end effector) along a full-configuration path.

    Each segment is densified to states at most ``step`` [rad] apart (at most
    ``max_per_segment`` per segment), interpolated as the checker does.
    """
    P = np.atleast_2d(np.asarray(path, dtype=float))
    if len(P) > 1:
        parts = []
        for a, b in zip(P[:-1], P[1:]):
            n = int(min(max_per_segment, max(1, math.ceil(float(cspace.distance(a, b)) / step))))
            parts.append(cspace.interpolate(a, b, np.arange(n) / n))
        parts.append(P[-1:])
        P = np.vstack(parts)
    return robot.link_positions(cspace.to_robot(P), link or robot.end_effector_link)


class PathMarkers:
    """Builds ``~/markers``: the ranked paths' traces in the current C-space and the active path.

    The ranked traces are memoised per ranking and locks, computed one path at a time
    so that the work can give way to input and resume where it stopped.
    """

    def __init__(self) -> None:
        self.cache: tuple[Any, list[np.ndarray]] | None = None
        """``(key, traces done so far)``; the key is the ranked set and the locks."""

    def forget(self) -> None:
        """Drop the memoised traces (a new ranking)."""
        self.cache = None

    @staticmethod
    def trace(robot: RobotModel, cspace: ConfigurationSpace, path: np.ndarray) -> np.ndarray:
        """The display trace of a full-configuration path."""
        return mm.simplify_trace(end_effector_trace(robot, cspace, path), TRACE_TOLERANCE_M)

    def ranked_traces(self, planner: MPVPlanner, robot: RobotModel, stop: Callable[[], bool] | None = None):
        """Traces of the ranked paths projected into the current C-space.

        ``stop`` is asked between paths; the traces done so far are kept for the next call.

        Returns:
            The traces in rank order, or None when ``stop`` said so.
        """
        cs = planner.cspace
        key = (id(planner.ranked_set), tuple(sorted(cs.locked.items())))
        if self.cache is None or self.cache[0] != key:
            self.cache = (key, [])
        done = self.cache[1]
        for path in planner.ranked_configurations()[len(done) :]:
            if stop is not None and stop():
                return None
            done.append(self.trace(robot, cs, cs.constrain(path)))
        return list(done)

    def message(
        self,
        planner: MPVPlanner,
        cfg: NodeConfig,
        active: Active | None,
        stamp: Callable[[], Time],
        stop: Callable[[], bool] | None = None,
    ) -> MarkerArray | None:
        """The ``~/markers`` message, or None when ``stop`` interrupted it.

        The active path is drawn as its rank (its trace replaces the ranked one) when it
        is a ranked path, else appended as one more trace (id = number of ranked paths).

        Raises:
            MpvError: the message cannot be built.
        """
        frame = cfg.world_frame
        if not planner.is_ranked:
            return mm.create_path_markers([], frame, stamp=stamp())
        traces = self.ranked_traces(planner, cfg.robot, stop)
        if traces is None or (stop is not None and stop()):
            return None
        index = None
        if active is not None:
            trace = self.trace(cfg.robot, planner.cspace, active.path)
            if active.method == "ranked" and 0 <= active.path_rank < len(traces):
                traces[active.path_rank] = trace
                index = active.path_rank
            else:
                traces.append(trace)
                index = len(traces) - 1
        return mm.create_path_markers(traces, frame, active=index, stamp=stamp())


def _roadmap_entry(s: PlannerSession) -> mm.StatusEntry:
    rr = s.rank_result
    if s.planner.is_ranked and rr is not None:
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


def _world_entry(s: PlannerSession) -> mm.StatusEntry:
    p, cfg = s.planner, s.cfg
    cs = p.cspace
    js = s.joint_state_entry
    return mm.status_entry(
        "world",
        "OK",
        f"{len(p.world)} obstacles, {len(cs.locked)} locked, {len(cs.limited)} limited joints",
        scenario=cfg.scenario_name,
        robot=cfg.robot.name,
        world_frame=cfg.world_frame,
        obstacle_count=len(p.world),
        obstacles=list(p.world.names),
        locked=dict(cs.locked),
        limited={j: list(v) for j, v in cs.limited.items()},
        joint_names=list(cs.free_joints),
        query_time_limit=p.time_limit,
        applied=s.applied,
        last_apply_s=s.last_apply_s,
        last_apply_parts=s.last_apply_parts,
        last_batch_messages=s.last_batch,
        joint_states=(
            "none" if js.level == "OK" and s.current_joint_state() is None else "ok" if js.level == "OK" else js.message
        ),
    )


def _recovery_entry(s: PlannerSession) -> mm.StatusEntry:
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


def _trajectory_entry(s: PlannerSession) -> mm.StatusEntry:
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
    path_valid = bool(s.active_valid())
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
        method=a.method,
        joint_names=list(a.joint_names),
        stamp_ns=a.stamp_ns,
        applied=a.applied or {},
    )


def _input_entry(s: PlannerSession) -> mm.StatusEntry:
    if not s.dropped:
        return s.input_entry
    e = s.input_entry
    return mm.status_entry(
        "input",
        "ERROR",
        f"{s.dropped} input messages DROPPED (queue full): the world may differ from what was sent; {e.message}",
        **{**e.values, "dropped": s.dropped},
    )


def status_entries(s: PlannerSession) -> list[mm.StatusEntry]:
    """The ``~/status`` entries of a session: roadmap, world, recovery, trajectory, input, joint_states.

    ``trajectory`` is ERROR ("invalid") whenever the last recovery failed for the current
    state, even when the last published path is still collision-free; ``joint_states``
    is WARN naming the joints of a state outside the current limits and ERROR with the
    reason for a rejected message.
    """
    return [_roadmap_entry(s), _world_entry(s), _recovery_entry(s), _trajectory_entry(s), _input_entry(s)] + [
        s.joint_state_entry
    ]
