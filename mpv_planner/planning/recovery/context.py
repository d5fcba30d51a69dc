"""What every stage of a recovery shares: the query, the reference, the marks, the limits.

One :class:`RecoveryContext` is opened per query (:meth:`RecoveryContext.open`) and passed
to every stage (:mod:`mpv_planner.planning.recovery.stage`). The roadmap's node and edge
marks it holds are shared by every stage and by later queries in the same C-space.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import PlanningError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.settings import RecoverySettings
from mpv_planner.planning.recovery.deadline import Deadline
from mpv_planner.planning.recovery.reference import Reference, Violation, check_reference, make_reference
from mpv_planner.planning.roadmap import Roadmap

__all__ = ["RecoveryContext"]


@dataclass
class RecoveryContext:
    """One recovery query: the roadmap and its marks, the changed C-space's checker, the
    projected ends, the reference and its check, the settings and the deadline."""

    roadmap: Roadmap
    """The roadmap; its node and edge marks belong to the checker's C-space."""
    checker: CollisionChecker
    """Collision checker of the changed C-space."""
    Sa: np.ndarray
    """Projected start (valid)."""
    Sb: np.ndarray
    """Projected goal (valid)."""
    settings: RecoverySettings = field(default_factory=RecoverySettings)
    """The limits and weights of the stages."""
    deadline: Deadline = field(default_factory=Deadline.never)
    """When the query must stop."""
    seed: int = 1
    """Seed of the stages' random choices (the fallback planner, the shortcut proposals)."""
    reference: Reference | None = None
    """The reference (set by :meth:`open`)."""
    violation: Violation | None = None
    """Which parts of the reference are valid (set by :meth:`open`)."""
    attempts: int = 0
    """Ranked paths examined and lazy searches made."""
    P: np.ndarray = field(init=False)
    """(N, n) the roadmap's nodes projected into the changed C-space."""
    lengths: np.ndarray = field(init=False)
    """(E,) the roadmap's edge lengths in the changed C-space [rad]."""

    def __post_init__(self) -> None:
        rm, cs = self.roadmap, self.cspace
        self.P = cs.constrain(rm.nodes)
        e = rm.edges
        # with joints locked an edge can be much shorter than it was: the repaired path
        # should be short in the reduced space
        self.lengths = cs.distance(self.P[e[:, 0]], self.P[e[:, 1]]) if len(e) else np.zeros(0)

    @classmethod
    def open(
        cls,
        roadmap: Roadmap,
        checker: CollisionChecker,
        start: np.ndarray,
        goal: np.ndarray,
        active: np.ndarray,
        settings: RecoverySettings,
        deadline: Deadline,
        seed: int,
    ) -> RecoveryContext:
        """The context of a query from ``start`` to ``goal`` that follows ``active``.

        The ends are projected (locked joints held) and checked, the reference is made
        from ``active`` (:func:`~mpv_planner.planning.recovery.reference.make_reference`)
        and checked once (:func:`~mpv_planner.planning.recovery.reference.check_reference`).

        Raises:
            PlanningError: the projected start or goal is invalid in the changed C-space.
        """
        cs = checker.cspace
        Sa = cs.constrain(cs.check_full(start, "start"))
        Sb = cs.constrain(cs.check_full(goal, "goal"))
        ends_ok = checker.are_valid(np.stack([Sa, Sb]))
        for what, x, ok in (("start", Sa, ends_ok[0]), ("goal", Sb, ends_ok[1])):
            if not ok:
                raise PlanningError(f"{what} is invalid in the changed C-space: {checker.explain(x)}")
        ctx = cls(roadmap, checker, Sa, Sb, settings, deadline, seed)
        ctx.reference = make_reference(cs, active, Sa, Sb, ctx.P)
        # the active path's record (if the roadmap's ledger has one) spares re-checking
        # what did not change since it was valid (recovery.incremental)
        ctx.violation = check_reference(checker, roadmap, ctx.reference, active if settings.incremental else None)
        return ctx

    @property
    def cspace(self) -> ConfigurationSpace:
        """The changed C-space (the checker's)."""
        return self.checker.cspace

    @property
    def connect(self) -> int:
        """Path vertices tried when attaching the start and goal to a ranked path (>= 1)."""
        return max(1, int(self.settings.connect_neighbours))

    @property
    def ref(self) -> Reference:
        """The reference (after :meth:`open`)."""
        if self.reference is None:
            raise PlanningError("the recovery context has no reference: open it with RecoveryContext.open")
        return self.reference

    @property
    def allowed(self) -> np.ndarray:
        """(N,) bool: roadmap nodes a path may use (not the travelled part of the reference)."""
        allowed = np.ones(self.roadmap.n_nodes, dtype=bool)
        if self.reference is not None:
            allowed[self.reference.travelled_nodes] = False
        return allowed

    def expired(self) -> bool:
        """Whether the query must stop (:meth:`Deadline.expired`)."""
        return self.deadline.expired()
