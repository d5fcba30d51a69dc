"""How a planned path is timed: the ``trajectory`` settings group, frozen and validated.

:class:`TrajectorySettings` is what :func:`~mpv_planner.planning.trajectory_planning.plan_trajectory`
is given beyond the URDF velocity limits: the corner deviation, the velocity scaling and the
acceleration limit. A scenario's top-level ``trajectory:`` group uses its field names
(``trajectory: {max_deviation: 0.05, acceleration_limit: 1.5}``), read by
:meth:`TrajectorySettings.from_mapping`: an unknown key is an error listing the valid ones,
and a key that names one of them differently (MoveIt's ``path_tolerance``,
``max_velocity_scaling_factor``, ...: :data:`OTHER_NAMES`) is an error naming it. The node's
``trajectory.*`` parameters default to the scenario's values, and these defaults without one.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from mpv_planner.errors import TrajectoryError

DEFAULT_MAX_DEVIATION = 0.1
"""Default bound on a corner blend's distance to its vertex [rad] (MoveIt's TOTG uses 0.1)."""
DEFAULT_VELOCITY_SCALING = 1.0
"""Default factor applied to the URDF velocity limits [-]."""
DEFAULT_ACCELERATION_LIMIT = 2.0
"""Default acceleration limit of every joint [rad/s^2 or m/s^2]."""

RANGES: dict[str, str] = {
    "max_deviation": "a number >= 0 [rad] (0: stop at every vertex)",
    "velocity_scaling": "a number in (0, 1] [-]",
    "acceleration_limit": "a number > 0 [rad/s^2]",
}
"""The valid range of each field, as error messages state it."""

OTHER_NAMES: dict[str, str] = {
    "path_tolerance": "max_deviation",
    "deviation": "max_deviation",
    "blend_radius": "max_deviation",
    "max_velocity_scaling_factor": "velocity_scaling",
    "velocity_scaling_factor": "velocity_scaling",
    "acceleration": "acceleration_limit",
    "max_acceleration": "acceleration_limit",
}
"""Keys of a ``trajectory`` group that name a field by another name (MoveIt's and common
ones), and the field each one is: refused, naming it. MoveIt's
``max_acceleration_scaling_factor`` has no counterpart (the acceleration limit is absolute)
and is refused as unknown."""


def _checked(name: str, value: Any) -> float:
    """``value`` of field ``name`` as a float within :data:`RANGES`.

    Raises:
        TrajectoryError: a bool, a string or another non-number, NaN or infinity, or a
            value outside the range (the message names the field and its range).
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TrajectoryError(f"{name} must be {RANGES[name]}, got {value!r}")
    x = float(value)
    ok = {
        "max_deviation": x >= 0.0,
        "velocity_scaling": 0.0 < x <= 1.0,
        "acceleration_limit": x > 0.0,
    }[name]
    if not ok:
        raise TrajectoryError(f"{name} must be {RANGES[name]}, got {value!r}")
    return x


@dataclass(frozen=True)
class TrajectorySettings:
    """How a planned path is timed (the ``trajectory`` settings group).

    Raises:
        TrajectoryError: for a value outside its range (the message names the field and
            the range).
    """

    max_deviation: float = DEFAULT_MAX_DEVIATION
    """Largest distance of a corner blend to its vertex [rad], >= 0; 0 stops at every vertex."""
    velocity_scaling: float = DEFAULT_VELOCITY_SCALING
    """Factor in (0, 1] applied to the URDF velocity limits [-]."""
    acceleration_limit: float = DEFAULT_ACCELERATION_LIMIT
    """Acceleration limit of every joint [rad/s^2 or m/s^2], positive."""

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(self, f.name, _checked(f.name, getattr(self, f.name)))

    @classmethod
    def from_mapping(cls, values: Any, where: str = "trajectory") -> TrajectorySettings:
        """Settings from a mapping such as a scenario's ``trajectory:`` group (missing keys: the defaults).

        Args:
            values: field name -> value.
            where: what the mapping is, for the messages (a scenario passes
                ``"<file>: key 'trajectory'"``).

        Raises:
            TrajectoryError: not a mapping, a key under another name (naming the field),
                an unknown key (listing the valid ones), or a bad value (naming the key
                and its range); every message starts with ``where``.
        """
        valid = [f.name for f in fields(cls)]
        if not isinstance(values, Mapping):
            raise TrajectoryError(f"{where} must be a mapping of {', '.join(valid)}, got {values!r}")
        for key in values:
            if key in OTHER_NAMES:
                raise TrajectoryError(
                    f"{where}: key {key!r} is not a trajectory setting; it is {OTHER_NAMES[key]!r} "
                    f"({RANGES[OTHER_NAMES[key]]})"
                )
            if key not in valid:
                raise TrajectoryError(f"{where}: unknown key {key!r}; valid keys: {', '.join(valid)}")
        try:
            return cls(**values)
        except TrajectoryError as e:
            raise TrajectoryError(f"{where}: {e}") from e

    def as_dict(self) -> dict[str, float]:
        """The fields by name (the keys of a scenario's ``trajectory:`` group)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


__all__ = [
    "DEFAULT_ACCELERATION_LIMIT",
    "DEFAULT_MAX_DEVIATION",
    "DEFAULT_VELOCITY_SCALING",
    "OTHER_NAMES",
    "RANGES",
    "TrajectorySettings",
]
