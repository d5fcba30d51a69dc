"""Exception hierarchy of mpv_planner.

Every error the library raises on bad input derives from :class:`MpvError`, so a
caller (the ROS node, the CLI) can catch one type and report the message. Messages
name the bad value and, where there is a closed set, the valid options.
"""

from __future__ import annotations


class MpvError(Exception):
    """Root of all mpv_planner errors."""


class RobotModelError(MpvError):
    """A URDF could not be parsed or describes something we cannot model."""


class UnknownJointError(MpvError, KeyError):
    """A joint name that the robot or C-space does not have."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


class ConfigurationError(MpvError):
    """A configuration (joint vector) of the wrong shape, NaN, or outside limits."""


class CSpaceError(MpvError):
    """An invalid C-space edit: lock value outside limits, lower > upper, ..."""


class WorldError(MpvError):
    """An invalid world edit: duplicate or unknown obstacle, bad size or pose."""


class ScenarioError(MpvError):
    """A scenario file that is missing, malformed or inconsistent."""


class RoadmapError(MpvError):
    """A roadmap that cannot be built, or a saved roadmap whose key differs."""


class PlanningError(MpvError):
    """A planning request that cannot be served (invalid start or goal, no ranking)."""


class MessageError(MpvError):
    """A ROS message that cannot be converted to a core type."""


class TrajectoryError(MpvError):
    """Bad timing limits, a bad path, or a path that cannot be timed or validated."""


def unknown_name(kind: str, name: object, valid: list[str] | tuple[str, ...]) -> str:
    """Format the message for an unknown name, listing the valid options."""
    return f"unknown {kind} {name!r}; valid {kind}s: {', '.join(map(str, valid)) or '(none)'}"
