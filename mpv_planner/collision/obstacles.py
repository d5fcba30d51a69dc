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

from mpv_planner.collision.geometry import shape_geometry
from mpv_planner.collision.tables import SHAPE_CODE
from mpv_planner.model.changes import (
    AddObstacle,
    Change,
    ClearObstacles,
    MoveObstacle,
    PutObstacle,
    RemoveObstacle,
)
from mpv_planner.model.world import Obstacle, World

_MIN_CAPACITY = 16


_HALF = {
    "box": lambda size: (size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
    "sphere": lambda size: (size[0], size[0], size[0]),
    "cylinder": lambda size: (size[0], size[0], size[1] / 2.0),
}
"""Half extents of each shape's local bounding box, as
:func:`mpv_planner.collision.geometry.local_half_extents` (plain tuples: fast)."""


def _rotations(rpy: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw (m, 3) to rotation matrices (m, 3, 3): R = Rz(yaw) Ry(pitch) Rx(roll), vectorised."""
    cr, cp, cy = np.cos(rpy).T
    sr, sp, sy = np.sin(rpy).T
    R = np.empty((len(rpy), 3, 3))
    R[:, 0, 0] = cy * cp
    R[:, 0, 1] = cy * sp * sr - sy * cr
    R[:, 0, 2] = cy * sp * cr + sy * sr
    R[:, 1, 0] = sy * cp
    R[:, 1, 1] = sy * sp * sr + cy * cr
    R[:, 1, 2] = sy * sp * cr - cy * sr
    R[:, 2, 0] = -sp
    R[:, 2, 1] = cp * sr
    R[:, 2, 2] = cp * cr
    return R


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


class _LazyObjects:
    """The FCL objects of the slots, each made on first use (most obstacles never reach FCL)."""

    def __init__(self, obstacles: list[Obstacle]) -> None:
        self._obstacles = obstacles
        self.items: list[fcl.CollisionObject | None] = []

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, k: int) -> fcl.CollisionObject:
        obj = self.items[k]
        if obj is None:
            o = self._obstacles[k]
            obj = self.items[k] = fcl.CollisionObject(
                shape_geometry(o.shape, o.size), fcl.Transform(o.rotation, np.asarray(o.xyz, dtype=float))
            )
        return obj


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
        self.objects = _LazyObjects(self.obstacles)
        """The FCL object of each slot (``objects[k]``), posed in the world frame, made on first use."""
        self.put_many(list(obstacles))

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

    def slots_of(self, names: Iterable[str]) -> np.ndarray:
        """The slots (int64, in the order given) of the obstacles called ``names`` (each must be in the table)."""
        return np.array([self._slot[n] for n in names], dtype=np.int64)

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
        """Add ``o``, or replace the obstacle of its name."""
        self.put_many([o])

    def put_many(self, obstacles: Sequence[Obstacle]) -> None:
        """Add or replace ``obstacles`` (unique names); the slot arrays are written in one vectorised step.

        A replaced obstacle keeps its FCL object when only its pose changed (posed anew).
        """
        if not obstacles:
            return
        slots = []
        for o in obstacles:
            k = self._slot.get(o.name)
            if k is None:
                if self._n == len(self._R):
                    self._grow()
                k = self._n
                self._n += 1
                self._slot[o.name] = k
                self.obstacles.append(o)
                self.objects.items.append(None)
            else:
                old, obj = self.obstacles[k], self.objects.items[k]
                self.obstacles[k] = o
                if obj is not None and (old.shape, old.size) == (o.shape, o.size):
                    obj.setTransform(fcl.Transform(o.rotation, np.asarray(o.xyz, dtype=float)))
                else:
                    self.objects.items[k] = None
            slots.append(k)
        idx = np.asarray(slots, dtype=np.int64)
        c = np.array([o.xyz for o in obstacles], dtype=float)
        R = _rotations(np.array([o.rpy for o in obstacles], dtype=float))
        self._R[idx] = R
        self._c[idx] = c
        self._c_local[idx] = np.einsum("oj,oji->oi", c, R)  # R_o^T c_o
        self._half[idx] = [_HALF[o.shape](o.size) for o in obstacles]
        self._radius[idx] = [o.bounding_radius if o.shape != "sphere" else o.size[0] for o in obstacles]
        self._shape[idx] = [SHAPE_CODE[o.shape] for o in obstacles]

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
            self.obstacles[k], self.objects.items[k] = moved, self.objects.items[last]
            self._slot[moved.name] = k
        self.obstacles.pop()
        self.objects.items.pop()
        self._n = last

    def clear(self) -> None:
        """Remove every obstacle."""
        self._slot.clear()
        self.obstacles.clear()
        self.objects.items.clear()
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
            self.put_many(world.obstacles)
            return
        puts = []
        for name in changed:
            if name in world:
                o = world.get(name)
                k = self._slot.get(name)
                if k is None or self.obstacles[k] is not o:
                    puts.append(o)
            else:
                self.remove(name)
        self.put_many(puts)
