"""The planning world: named primitive obstacles with poses.

The world is expressed in the URDF root frame of the robot (``frame``). Every edit
validates first and mutates only when valid, so a rejected edit leaves the world as
it was; ``version`` increases on every accepted edit so caches can tell when the
world changed.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import cast

import numpy as np

from mpv_planner.errors import WorldError, unknown_name

Vec3 = tuple[float, float, float]
"""Three coordinates [m or rad]."""

SHAPES = ("box", "sphere", "cylinder")
"""Obstacle shapes we support (FCL primitives)."""


_SIZE_VALUES = {"box": 3, "sphere": 1, "cylinder": 2}


def _finite_vector(value: Sequence[float], n: int, name: str, field_name: str) -> tuple[float, ...]:
    """``value`` as a tuple of ``n`` finite floats (the error names obstacle ``name`` and its field)."""
    if type(value) is tuple and len(value) == n:
        try:  # the common case without numpy: a 10,000-obstacle message builds 30,000 of these
            t = tuple(map(float, value))
        except (TypeError, ValueError):
            t = None
        if t is not None and math.isfinite(sum(t)):  # a NaN or an infinity makes the sum non-finite
            return t  # (a sum that overflows falls through to the exact check below)
    what = f"obstacle {name!r} {field_name}"
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError) as e:
        raise WorldError(f"{what} must be {n} numbers, got {value!r}") from e
    if arr.size != n:
        raise WorldError(f"{what} must have {n} values, got {arr.size}: {value!r}")
    if not np.all(np.isfinite(arr)):
        raise WorldError(f"{what} must be finite, got {value!r}")
    return tuple(float(x) for x in arr)


@dataclass(frozen=True)
class Obstacle:
    """A primitive obstacle.

    Construction validates every field, so an ``Obstacle`` that exists is usable.
    """

    name: str
    """Unique name in the world."""
    shape: str
    """One of ``"box"``, ``"sphere"``, ``"cylinder"``."""
    size: tuple[float, ...]
    """Box: full extents (x, y, z) [m]; sphere: (radius,) [m]; cylinder: (radius, length) [m],
    the axis along the obstacle's local z."""
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Position of the centre in the world frame [m]."""
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Orientation as roll, pitch, yaw (fixed axes x, y, z, as in URDF) [rad]."""

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise WorldError(f"obstacle name must be a non-empty string, got {self.name!r}")
        if self.shape not in SHAPES:
            raise WorldError(f"obstacle {self.name!r}: unknown shape {self.shape!r}; valid shapes: {', '.join(SHAPES)}")
        size = _finite_vector(self.size, _SIZE_VALUES[self.shape], self.name, "size")
        if min(size) <= 0.0:
            raise WorldError(f"obstacle {self.name!r}: sizes must be positive, got {size}")
        object.__setattr__(self, "size", size)
        object.__setattr__(self, "xyz", _finite_vector(self.xyz, 3, self.name, "xyz"))
        object.__setattr__(self, "rpy", _finite_vector(self.rpy, 3, self.name, "rpy"))

    @property
    def rotation(self) -> np.ndarray:
        """Rotation matrix (3, 3) of the obstacle frame in the world frame."""
        return rpy_to_matrix(self.rpy)

    @property
    def half_extents(self) -> np.ndarray:
        """Half extents (3,) of the obstacle's local bounding box [m]."""
        if self.shape == "box":
            return np.asarray(self.size) / 2.0
        if self.shape == "sphere":
            return np.full(3, self.size[0])
        r, length = self.size
        return np.array([r, r, length / 2.0])

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest sphere about the centre that contains the obstacle [m]."""
        if self.shape == "sphere":
            return self.size[0]
        return float(np.linalg.norm(self.half_extents))

    def to_dict(self) -> dict:
        """The JSON form (docs/design.md, JSON contract): name, type, size or radius (+ length), xyz, rpy."""
        d: dict = {"name": self.name, "type": self.shape}
        if self.shape == "box":
            d["size"] = list(self.size)
        elif self.shape == "sphere":
            d["radius"] = self.size[0]
        else:
            d["radius"], d["length"] = self.size
        d["xyz"] = list(self.xyz)
        d["rpy"] = list(self.rpy)
        return d


def rpy_to_matrix(rpy: Sequence[float]) -> np.ndarray:
    """URDF roll-pitch-yaw to a rotation matrix: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


@dataclass
class World:
    """Named obstacles in one frame.

    Args:
        frame: name of the frame the obstacles are expressed in (the URDF root link).
        obstacles: initial obstacles.

    Raises:
        WorldError: on duplicate names.
    """

    frame: str = "world"
    _obstacles: dict[str, Obstacle] = field(default_factory=dict, repr=False)
    version: int = 0
    """Increases by one on every accepted edit."""

    @classmethod
    def from_obstacles(cls, obstacles: Sequence[Obstacle], frame: str = "world") -> World:
        """A world holding ``obstacles`` (version 0)."""
        world = cls(frame=frame)
        for o in obstacles:
            world.add(o)
        world.version = 0
        return world

    def __len__(self) -> int:
        return len(self._obstacles)

    def __iter__(self) -> Iterator[Obstacle]:
        return iter(self._obstacles.values())

    def __contains__(self, name: object) -> bool:
        return name in self._obstacles

    @property
    def names(self) -> tuple[str, ...]:
        """Obstacle names in insertion order."""
        return tuple(self._obstacles)

    @property
    def obstacles(self) -> tuple[Obstacle, ...]:
        """Obstacles in insertion order."""
        return tuple(self._obstacles.values())

    def get(self, name: str) -> Obstacle:
        """The obstacle called ``name``.

        Raises:
            WorldError: when there is none.
        """
        try:
            return self._obstacles[name]
        except KeyError:
            raise WorldError(unknown_name("obstacle", name, self.names)) from None

    def add(self, obstacle: Obstacle) -> None:
        """Add a new obstacle.

        Raises:
            WorldError: when the name is taken or ``obstacle`` is not an Obstacle.
        """
        if not isinstance(obstacle, Obstacle):
            raise WorldError(f"expected an Obstacle, got {type(obstacle).__name__}")
        if obstacle.name in self._obstacles:
            raise WorldError(f"obstacle {obstacle.name!r} already exists; use move() or remove() it first")
        self._obstacles[obstacle.name] = obstacle
        self.version += 1

    def put(self, obstacle: Obstacle) -> None:
        """Add ``obstacle`` or replace the one with its name (ROS ADD/MODIFY semantics)."""
        if not isinstance(obstacle, Obstacle):
            raise WorldError(f"expected an Obstacle, got {type(obstacle).__name__}")
        self._obstacles[obstacle.name] = obstacle
        self.version += 1

    def move(self, name: str, xyz: Sequence[float], rpy: Sequence[float] | None = None) -> None:
        """Move an existing obstacle to a new pose (orientation kept when ``rpy`` is None).

        Raises:
            WorldError: unknown name or non-finite pose.
        """
        old = self.get(name)
        # cast: Obstacle.__post_init__ checks that each is three finite numbers
        new = replace(old, xyz=cast(Vec3, tuple(xyz)), rpy=old.rpy if rpy is None else cast(Vec3, tuple(rpy)))
        self._obstacles[name] = new
        self.version += 1

    def remove(self, name: str) -> Obstacle:
        """Remove and return the obstacle called ``name``.

        Raises:
            WorldError: when there is none.
        """
        obstacle = self.get(name)
        del self._obstacles[name]
        self.version += 1
        return obstacle

    def clear(self) -> None:
        """Remove every obstacle."""
        self._obstacles.clear()
        self.version += 1

    def same_obstacles(self, other: World) -> bool:
        """Whether both worlds hold equal obstacles under the same names (frame and version ignored).

        Cost: O(n) dictionary comparisons, each an identity check for obstacles shared by copies.
        """
        return self._obstacles == other._obstacles

    def copy(self) -> World:
        """An independent copy (obstacles are immutable, so a shallow copy suffices)."""
        return World(frame=self.frame, _obstacles=dict(self._obstacles), version=self.version)

    def to_list(self) -> list[dict]:
        """Obstacles in the JSON form of :meth:`Obstacle.to_dict`."""
        return [o.to_dict() for o in self]
