"""Work counters of a :class:`~mpv_planner.collision.checker.CollisionChecker`; its settings
(:class:`~mpv_planner.model.settings.CheckerSettings`, the planner's ``collision`` group) are
re-exported here."""

from __future__ import annotations

from mpv_planner.model.settings import MAX_LANES, MAX_PADDING, MOTION_CHECKS, CheckerSettings

__all__ = ["MAX_LANES", "MAX_PADDING", "MOTION_CHECKS", "CheckerSettings", "CollisionStats"]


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
