"""The obstacle side of the collision checker, updated per obstacle.

:class:`ObstacleTable` keeps, for every obstacle of a world, one slot in dense arrays
(rotation, centre, half extents, shape code, bounding radius, centre in its own frame)
that the compiled kernels read as they are, and one cached FCL collision object. An
edit touches only the slots of the obstacles it names: adding, moving, replacing or
removing one obstacle costs O(1) (amortised: the arrays double when full), not a rebuild
over all n obstacles.

Notes:
    The slots stay dense (a removal moves the last slot into the hole), so the kernels
    see exactly the ``n`` live obstacles, in slot order. Slot order is not insertion
    order; nothing depends on it (verdicts are per obstacle, ``explain`` lists every hit).
    Rebuilding from scratch (:meth:`ObstacleTable.sync` with ``changed=None``) is O(n).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import fcl
import numpy as np

from mpv_planner import kernels
from mpv_planner.model.changes import (
    AddObstacle,
    Change,
    ClearObstacles,
    MoveObstacle,
    PutObstacle,
    RemoveObstacle,
)
from mpv_planner.model.world import Obstacle, World

_SHAPE_CODE = {"box": kernels.BOX, "sphere": kernels.SPHERE, "cylinder": kernels.CYLINDER}
_MIN_CAPACITY = 16


def fcl_geometry(shape: str, size: tuple[float, ...]):
    """The FCL primitive of a shape (box: full extents; sphere: radius; cylinder: radius, length)."""
    if shape == "box":
        return fcl.Box(*size)
    if shape == "sphere":
        return fcl.Sphere(size[0])
    return fcl.Cylinder(size[0], size[1])


def local_half_extents(shape: str, size: tuple[float, ...]) -> np.ndarray:
    """Half extents (3,) of a shape's bounding box in its own frame [m]."""
    if shape == "box":
        return np.asarray(size, dtype=float) / 2.0
    if shape == "sphere":
        return np.full(3, size[0])
    return np.array([size[0], size[0], size[1] / 2.0])


def changed_obstacles(changes: Sequence[Change]) -> set[str] | None:
    """Names of the obstacles ``changes`` add, move, replace or remove; None when one clears them all."""
    names: set[str] = set()
    for ch in changes:
        if isinstance(ch, (AddObstacle, PutObstacle)):
            names.add(ch.obstacle.name)
        elif isinstance(ch, (MoveObstacle, RemoveObstacle)):
            names.add(ch.name)
        elif isinstance(ch, ClearObstacles):
            return None
    return names


class ObstacleTable:
    """Dense per-obstacle arrays and FCL objects of a world's obstacles (see the module docstring).

    Args:
        obstacles: initial obstacles (unique names).

    The array properties are views of the live slots: re-read them after every edit
    (an edit may reallocate the arrays).
    """

    def __init__(self, obstacles: Iterable[Obstacle] = ()) -> None:
        self._n = 0
        self._R = np.zeros((_MIN_CAPACITY, 3, 3))
        self._c = np.zeros((_MIN_CAPACITY, 3))
        self._c_local = np.zeros((_MIN_CAPACITY, 3))
        self._half = np.zeros((_MIN_CAPACITY, 3))
        self._radius = np.zeros(_MIN_CAPACITY)
        self._shape = np.zeros(_MIN_CAPACITY, dtype=np.int64)
        self._slot: dict[str, int] = {}
        self.obstacles: list[Obstacle] = []
        """The obstacle in each slot."""
        self.objects: list[fcl.CollisionObject] = []
        """The FCL object of each slot, posed in the world frame."""
        for o in obstacles:
            self.put(o)

    def _arrays(self) -> tuple[np.ndarray, ...]:
        return (self._R, self._c, self._c_local, self._half, self._radius, self._shape)

    def _grow(self) -> None:
        """Double the capacity, keeping the live slots."""
        n = self._n

        def bigger(a: np.ndarray) -> np.ndarray:
            out = np.zeros((2 * len(a), *a.shape[1:]), dtype=a.dtype)
            out[:n] = a[:n]
            return out

        self._R, self._c, self._c_local, self._half, self._radius, self._shape = map(bigger, self._arrays())

    def __len__(self) -> int:
        return self._n

    def __contains__(self, name: object) -> bool:
        return name in self._slot

    # ------------------------------------------------------------------ views
    @property
    def R(self) -> np.ndarray:
        """Rotations (n, 3, 3) of the obstacle frames in the world frame."""
        return self._R[: self._n]

    @property
    def c(self) -> np.ndarray:
        """Centres (n, 3) in the world frame [m]."""
        return self._c[: self._n]

    @property
    def c_local(self) -> np.ndarray:
        """``R_o^T c_o`` (n, 3): each centre in its own obstacle's frame [m]."""
        return self._c_local[: self._n]

    @property
    def half(self) -> np.ndarray:
        """Half extents (n, 3) of the local bounding boxes [m]."""
        return self._half[: self._n]

    @property
    def radius(self) -> np.ndarray:
        """Bounding-sphere radii (n,) about the centres [m]."""
        return self._radius[: self._n]

    @property
    def shape(self) -> np.ndarray:
        """Kernel shape codes (n,) (:data:`mpv_planner.kernels.BOX` ...)."""
        return self._shape[: self._n]

    def R_cat(self) -> np.ndarray:
        """The rotations side by side, (3, 3 n): one GEMM poses points in every obstacle frame."""
        return np.ascontiguousarray(self.R.transpose(1, 0, 2).reshape(3, 3 * self._n))

    # ------------------------------------------------------------------ edits
    def put(self, o: Obstacle) -> None:
        """Add ``o``, or replace the obstacle of its name (its FCL object is kept when only the pose changed)."""
        k = self._slot.get(o.name)
        if k is None:
            if self._n == len(self._R):
                self._grow()
            k = self._n
            self._n += 1
            self._slot[o.name] = k
            self.obstacles.append(o)
            self.objects.append(fcl.CollisionObject(fcl_geometry(o.shape, o.size), fcl.Transform()))
        else:
            old = self.obstacles[k]
            self.obstacles[k] = o
            if (old.shape, old.size) != (o.shape, o.size):
                self.objects[k] = fcl.CollisionObject(fcl_geometry(o.shape, o.size), fcl.Transform())
        R = o.rotation
        c = np.asarray(o.xyz, dtype=float)
        self.objects[k].setTransform(fcl.Transform(R, c))
        self._R[k] = R
        self._c[k] = c
        self._c_local[k] = c @ R
        self._half[k] = local_half_extents(o.shape, o.size)
        self._radius[k] = o.bounding_radius
        self._shape[k] = _SHAPE_CODE[o.shape]

    def remove(self, name: str) -> None:
        """Remove the obstacle called ``name`` (no-op when absent): the last slot moves into its place."""
        k = self._slot.pop(name, None)
        if k is None:
            return
        last = self._n - 1
        if k != last:
            for arr in self._arrays():
                arr[k] = arr[last]
            moved = self.obstacles[last]
            self.obstacles[k], self.objects[k] = moved, self.objects[last]
            self._slot[moved.name] = k
        self.obstacles.pop()
        self.objects.pop()
        self._n = last

    def clear(self) -> None:
        """Remove every obstacle."""
        self._slot.clear()
        self.obstacles.clear()
        self.objects.clear()
        self._n = 0

    def sync(self, world: World, changed: Iterable[str] | None = None) -> None:
        """Make the table hold the obstacles of ``world``.

        Args:
            world: the world to mirror.
            changed: the names that may differ from the table (added, moved, replaced or
                removed since it last mirrored a world); None re-reads every obstacle.
                Cost: O(len(changed)), or O(n) for None.
        """
        if changed is None:
            self.clear()
            for o in world:
                self.put(o)
            return
        for name in changed:
            if name in world:
                o = world.get(name)
                k = self._slot.get(name)
                if k is None or self.obstacles[k] is not o:
                    self.put(o)
            else:
                self.remove(name)
