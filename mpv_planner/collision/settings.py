"""Settings and work counters of a :class:`~mpv_planner.collision.checker.CollisionChecker`."""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpv_planner import kernels
from mpv_planner.errors import MpvError
from mpv_planner.model.meshes import MESH_MODELS

MAX_LANES = 64
"""Most states per block of :attr:`CheckerSettings.lanes`."""
MAX_PADDING = 1.0
"""Largest :attr:`CheckerSettings.padding` accepted [m]: more than any robot's reach
margin, so a larger value is a unit mistake (mm for m)."""
MOTION_CHECKS = ("sampled", "certified")
"""Values of :attr:`CheckerSettings.motion_check`."""


class CollisionStats:
    """Counters of the work a checker did (reset with :meth:`reset`)."""

    __slots__ = ("states", "motions", "narrow", "exact", "distance")

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """Set every counter to zero."""
        self.states = 0
        self.motions = 0
        self.narrow = 0
        self.exact = 0
        self.distance = 0

    def as_dict(self) -> dict[str, int]:
        """Counters as a dict."""
        return {
            "states": self.states,
            "motions": self.motions,
            "narrow": self.narrow,
            "exact": self.exact,
            "distance": self.distance,
        }


@dataclass(frozen=True)
class CheckerSettings:
    """Settings of a :class:`CollisionChecker`."""

    resolution: float = 0.05
    """C-space step between checked states of a motion [rad (or m for prismatic joints)]."""
    self_collision: bool = True
    """Check link pairs against each other (outside the allowed set)."""
    allowed_samples: int = 2000
    """Random configurations used to compute the allowed self-collision pairs."""
    threads: int = 0
    """Threads a large batch (16 states and 4096 primitive-states on) is split across; 0
    for numba's thread count (``NUMBA_NUM_THREADS``, by default every core), 1 for none."""

    joint_cells: bool = True
    """Skip the self-collision test of two links a joint or two apart where the joints
    between them are in a cell proven free (:mod:`mpv_planner.collision.joint_cells`):
    exact, computed once per robot."""
    mesh_model: str = "triangles"
    """What a collision mesh is: ``"triangles"`` (its triangles, FCL BVH models, as MoveIt:
    the compiled GJK proves pieces free on their convex hulls and FCL decides the pieces
    whose hulls overlap) or ``"hulls"`` (the convex hull of each of its pieces, decided
    exactly in the compiled kernels; a conservative cover: states whose triangles are
    free may collide)."""
    lanes: int = kernels.LANES
    """States a batch check lays out side by side as a structure of arrays (1 to
    :data:`MAX_LANES`): their forward kinematics in one block, and each test's
    bounding-sphere screen computed for the whole block at once, then every state's
    exact tests with an exit at its first collision. 1 checks one state at a time.
    Verdicts do not depend on it."""

    padding: float = 0.0
    """Clearance every state and motion keeps from the obstacles and from the links it may
    hit (outside the allowed pairs), as MoveIt's padding [m]: a state is valid only when
    a lower bound on each of those distances (GJK on the convex shapes,
    :func:`mpv_planner.kernels.states_clear`) exceeds it. 0 checks collision only."""
    motion_check: str = "sampled"
    """How a motion is validated: ``"sampled"`` (its states at most ``resolution`` apart,
    as MoveIt and OMPL do) or ``"certified"`` (proven free at every configuration on it,
    :mod:`mpv_planner.collision.certified`)."""

    def __post_init__(self) -> None:
        if self.mesh_model not in MESH_MODELS:
            raise MpvError(f"mesh_model must be one of {', '.join(MESH_MODELS)}, got {self.mesh_model!r}")
        if not (isinstance(self.resolution, (int, float)) and math.isfinite(self.resolution) and self.resolution > 0):
            raise MpvError(f"resolution must be a positive number [rad], got {self.resolution!r}")
        if (
            isinstance(self.padding, bool)
            or not isinstance(self.padding, (int, float))
            or not math.isfinite(self.padding)
            or not 0.0 <= self.padding <= MAX_PADDING
        ):
            raise MpvError(f"padding must be a distance from 0 to {MAX_PADDING} [m], got {self.padding!r}")
        if self.motion_check not in MOTION_CHECKS:
            raise MpvError(f"motion_check must be one of {', '.join(MOTION_CHECKS)}, got {self.motion_check!r}")
        if isinstance(self.threads, bool) or not isinstance(self.threads, int) or self.threads < 0:
            raise MpvError(f"threads must be a non-negative integer (0 for every core), got {self.threads!r}")
        if isinstance(self.lanes, bool) or not isinstance(self.lanes, int) or not 1 <= self.lanes <= MAX_LANES:
            raise MpvError(
                f"lanes must be an integer from 1 to {MAX_LANES} (1: one state at a time), got {self.lanes!r}"
            )
