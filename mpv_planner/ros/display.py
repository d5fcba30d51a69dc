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
    from mpv_planner.ros.session import Active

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
