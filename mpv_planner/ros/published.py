"""What the node's planning state publishes through, and its record of the last published trajectory."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm


class Logger(Protocol):
    """What the session logs through (an rclpy logger fits)."""

    def info(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102
    def warn(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102
    def error(self, message: str, **kwargs: Any) -> Any: ...  # noqa: D102


@dataclass(frozen=True)
class Outputs:
    """Where the session sends what it produces (the node binds these to its publishers)."""

    trajectory: Callable[[JointTrajectory], None]
    """Publishes ``~/trajectory``."""
    status: Callable[[DiagnosticArray], None]
    """Publishes ``~/status``."""
    markers: Callable[[MarkerArray], None]
    """Publishes ``~/markers``."""
    diagnostics: Callable[[list[mm.StatusEntry]], None]
    """Sends the status entries on to ``/diagnostics``."""
    stamp: Callable[[], Time]
    """The node clock's current time as a message stamp."""
    clock_ns: Callable[[], int]
    """The node clock's current time [ns]."""
    logger: Logger
    """Log sink."""


@dataclass(eq=False)  # compared by identity (a state key); field equality would compare numpy arrays
class Active:
    """The last published trajectory."""

    path: np.ndarray
    """Full-configuration path it follows."""
    joint_names: tuple[str, ...]
    """Joints of the trajectory message (the movable ones)."""
    points: int
    """Points of the trajectory message."""
    duration: float
    """Duration of the trajectory [s]."""
    method: str
    """How the path was found (``ranked``, ``repaired``, ``fallback``)."""
    path_rank: int
    """Rank of the path in the ranking, -1 when not a ranked path."""
    stamp_ns: int = 0
    """``header.stamp`` of the trajectory message [ns]: which status entry describes which message."""
    applied: dict[str, int] | None = None
    """Input messages accepted per topic when it was planned: the world it is valid in."""
    timed: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
    """``(times [s], positions, velocities)`` of its samples, from ``stamp_ns`` on (a splice predicts from them)."""
    vertices: int = 0
    """Waypoints the trajectory was timed through (the path's vertices, duplicates merged)."""
