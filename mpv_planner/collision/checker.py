"""Collision checking with python-fcl, batched over configurations.

:class:`CollisionChecker` decides validity of configurations and motions of a
:class:`~mpv_planner.model.cspace.ConfigurationSpace`: inside the current joint bounds
(locks and restricted ranges included), no robot primitive touching an obstacle, and
no self-collision between link pairs outside the allowed set. It is the facade of three
parts, split as OMPL splits them:

- state validity (:class:`~mpv_planner.collision.validity.StateValidity`): the fused
  compiled check of states, FCL on the pairs the kernels cannot settle;
- motion validation (:class:`~mpv_planner.collision.motion.MotionValidator`): straight
  motions and paths at states at most ``resolution`` apart;
- clearance (:class:`~mpv_planner.collision.clearance.Clearance`): robot–obstacle
  distances.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable
from dataclasses import replace

import numpy as np

from mpv_planner.collision.acm import allowed_pairs, compute_allowed_pairs  # noqa: F401 (public here too)
from mpv_planner.collision.clearance import Clearance
from mpv_planner.collision.motion import MotionValidator
from mpv_planner.collision.scope import Scope
from mpv_planner.collision.settings import MAX_LANES, CheckerSettings, CollisionStats
from mpv_planner.collision.validity import StateValidity
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import World

__all__ = ["MAX_LANES", "CheckerSettings", "CollisionChecker", "CollisionStats", "allowed_pairs"]


class CollisionChecker:
    """State, batch and motion validity and clearance in one C-space and world.

    Args:
        robot: the robot model.
        world: obstacles (read when the checker is built: call :meth:`set_world`, or
            build a new checker, after the world changes).
        cspace: the C-space whose bounds, locks and restrictions define validity
            (read live: edits of the C-space apply at once).
        settings: resolution and self-collision options.
        allowed: allowed self-collision link pairs; computed (and cached) by default.

    Attributes:
        stats: :class:`CollisionStats` counting the checks made.
        validity: the state validity part.
        motion: the motion validation part.
        distances: the clearance part.

    A checker is for one thread at a time (its FCL objects are posed in place per
    query); different checkers may check at the same time, threaded batches included.
    """

    def __init__(
        self,
        robot: RobotModel,
        world: World,
        cspace: ConfigurationSpace,
        settings: CheckerSettings | None = None,
        allowed: Iterable[tuple[int, int]] | None = None,
    ) -> None:
        self.robot = robot
        self.settings = settings or CheckerSettings()
        self.stats = CollisionStats()
        self.validity = StateValidity(robot, world, cspace, self.settings, allowed, self.stats)
        self.motion = MotionValidator(self.validity)
        self.distances = Clearance(self.validity)
        self.allowed = self.validity.allowed

    @property
    def cspace(self) -> ConfigurationSpace:
        """The C-space whose bounds, locks and restrictions define validity (assignable:
        the checker reads the new one from the next query on)."""
        return self.validity.cspace

    @cspace.setter
    def cspace(self, cspace: ConfigurationSpace) -> None:
        self.validity.cspace = cspace

    @property
    def resolution(self) -> float:
        """C-space step between the checked states of a motion [rad]."""
        return self.settings.resolution

    @property
    def world(self) -> World:
        """The obstacles checked against."""
        return self.validity.world

    @property
    def world_version(self) -> int:
        """The version of :attr:`world` the checker read."""
        return self.validity.world_version

    @property
    def self_pairs(self) -> list[tuple[int, int]]:
        """Primitive index pairs checked for self-collision."""
        return self.validity.self_pairs

    def set_world(self, world: World, changed: Iterable[str] | None = None) -> None:
        """Use the obstacles of ``world`` from now on (see :meth:`StateValidity.set_world`)."""
        self.validity.set_world(world, changed)

    # ------------------------------------------------------------------ states
    def are_valid(self, Q: np.ndarray) -> np.ndarray:
        """Validity of a batch of full configurations: (B,) bool, inside the current
        bounds and collision-free (see :meth:`StateValidity.are_valid`)."""
        return self.validity.are_valid(Q)

    def is_valid(self, q: np.ndarray) -> bool:
        """Validity of one full configuration (see :meth:`are_valid`)."""
        return self.validity.is_valid(q)

    def are_valid_scoped(self, Q: np.ndarray, scope: Scope | None) -> np.ndarray:
        """:meth:`are_valid`, each state checked as ``scope`` says (:mod:`.scope`: states
        known valid before some obstacles changed need only the bounds and those); None
        checks every state in full. The verdicts are those of :meth:`are_valid`."""
        if scope is None:
            return self.are_valid(Q)
        return self.motion.subset.valid_scoped(Q, scope)

    def explain(self, q: np.ndarray) -> str:
        """Why one configuration is invalid (for error messages), or ``"valid"``."""
        return self.validity.explain(q)

    # ------------------------------------------------------------------ motions
    def motion_states(self, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
        """The states a motion check visits: endpoints included, at most ``resolution`` apart."""
        return self.motion.motion_states(q1, q2)

    def motion_valid(self, q1: np.ndarray, q2: np.ndarray) -> bool:
        """Whether the straight motion q1 -> q2 is valid (see :meth:`MotionValidator.motion_valid`)."""
        return self.motion.motion_valid(q1, q2)

    def motions_valid(self, A: np.ndarray, B: np.ndarray, *, ends_known_valid: bool = False) -> np.ndarray:
        """Validity of many straight motions A[i] -> B[i] at once: (E,) bool
        (see :meth:`MotionValidator.motions_status`)."""
        return self.motion.motions_valid(A, B, ends_known_valid=ends_known_valid)

    def motions_status(
        self,
        A: np.ndarray,
        B: np.ndarray,
        *,
        ends_known_valid: bool = False,
        stop_at_first_invalid: bool = False,
        verified: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Validity of many straight motions, possibly undecided: ``(valid, decided)``
        (see :meth:`MotionValidator.motions_status`)."""
        return self.motion.motions_status(
            A, B, ends_known_valid=ends_known_valid, stop_at_first_invalid=stop_at_first_invalid, verified=verified
        )

    def midpoints_valid(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """Validity of the states halfway between the states :meth:`motions_valid` checks
        (see :meth:`MotionValidator.midpoints_valid`)."""
        return self.motion.midpoints_valid(A, B)

    def certify(self, A: np.ndarray, B: np.ndarray, *, ends_known_valid: bool = False) -> np.ndarray:
        """Whether each straight motion A[i] -> B[i] is proven free at every configuration
        on it, whatever :attr:`settings` says: (E,) bool
        (see :meth:`MotionValidator.certify`)."""
        return self.motion.certify(A, B, ends_known_valid=ends_known_valid)

    @property
    def gate(self) -> str:
        """What a returned path must pass: ``"certified"`` when :attr:`CheckerSettings.gate`
        asks for certified motions and the motions are not certified already, else
        ``"sampled"`` (the sampled checks alone, or every check certified already)."""
        return "certified" if self.settings.gate == "certified" and not self.motion.certified else "sampled"

    @property
    def proof(self) -> str:
        """What a path that passed :attr:`gate` is proven by: ``"certified"`` (every
        motion free at every configuration on it) or ``"sampled"`` (at its states at
        most ``resolution`` apart and their midpoints)."""
        return "certified" if self.settings.gate == "certified" or self.motion.certified else "sampled"

    def set_gate(self, gate: str) -> None:
        """Use :attr:`CheckerSettings.gate` ``gate`` from the next query on (nothing else changes).

        Raises:
            SettingsError: not one of :data:`~mpv_planner.model.settings.GATES`.
        """
        self.settings = replace(self.settings, gate=gate)
        self.validity.settings = self.settings

    def certifying(self) -> CollisionChecker:
        """This checker with every motion certified (``motion_check="certified"``), sharing
        its state validity, world, C-space, counters and clearance: a view, not a copy."""
        if self.motion.certified:
            return self
        view = copy.copy(self)
        view.settings = replace(self.settings, motion_check="certified")
        view.motion = MotionValidator(self.validity, certified=True)
        return view

    def motions_status_scoped(
        self, A: np.ndarray, B: np.ndarray, scope: Scope | None, **options: bool | np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`motions_status` (same ``options``), each motion checked as ``scope``
        says (one item per motion; None: every motion in full). Same verdicts."""
        if scope is None:
            return self.motions_status(A, B, **options)  # type: ignore[arg-type]
        return self.motion.motions_status(A, B, scope=scope, **options)  # type: ignore[arg-type]

    def midpoints_valid_scoped(self, A: np.ndarray, B: np.ndarray, scope: Scope | None) -> np.ndarray:
        """:meth:`midpoints_valid`, each motion checked as ``scope`` says (None: in full). Same verdicts."""
        if scope is None:
            return self.midpoints_valid(A, B)
        return self.motion.midpoints_valid(A, B, scope=scope)

    def path_valid(self, path: np.ndarray) -> bool:
        """Whether every node and every segment of a full-configuration path is valid."""
        return self.motion.path_valid(path)

    # ------------------------------------------------------------------ clearance
    def clearances(self, Q: np.ndarray) -> np.ndarray:
        """Minimum robot–obstacle distance per configuration [m] (see :meth:`Clearance.clearances`)."""
        return self.distances.clearances(Q)

    def clearance(self, q: np.ndarray) -> float:
        """Minimum robot–obstacle distance of one configuration [m]."""
        return self.distances.clearance(q)
