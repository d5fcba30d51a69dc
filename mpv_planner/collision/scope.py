"""Validity against a subset of the obstacles: what a state or motion known valid in an
earlier world needs checked after obstacles were added or moved.

A :class:`Scope` says, per state or motion of a batch, whether it needs the full check
(group -1) or only the C-space bounds and its links against some obstacles (group
``i``: the slots ``slots[i]`` of the checker's obstacle table; an empty group is the
bounds alone). :class:`SubsetValidity` checks the second kind with the same compiled
kernels as every other check (:func:`~mpv_planner.kernels.check_batch`,
:func:`~mpv_planner.kernels.check_serial`), on tables packed with only those obstacles
and no self-collision pair (:func:`~mpv_planner.collision.tables.pack_tables`), and FCL
on the pairs the kernels leave undecided, as :class:`~.validity.StateValidity` does. A
state that was valid (bounds, self-collision, every obstacle) in a world and C-space
whose projection leaves it where it is has, in the changed world, the verdict of the full
check exactly when it is checked against the obstacles that differ: the self-collision
tests and the tests against the other obstacles are the same tests on the same poses.

:meth:`SubsetValidity.sweep_misses` culls whole motions before any state is posed: the
bounding sphere of each geometry link at either end of a motion, grown by half the
motion's travel bound for that link
(:func:`~mpv_planner.collision.certified.travel_table`: every point of the link moves at
most ``lam`` along the motion, so at any fraction it lies within ``lam / 2`` of its place
at the nearer end), against each obstacle's box. A motion none of whose grown spheres
reaches one of the obstacles is free of them at every state on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mpv_planner import kernels
from mpv_planner.collision.certified import travel_of
from mpv_planner.collision.tables import pack_tables
from mpv_planner.collision.validity import (
    _CHUNK,
    _MARGIN,
    _PARALLEL_MIN,
    _SAT_MARGIN,
    StateValidity,
    _parallel,
)

__all__ = ["Scope", "SubsetValidity"]

_SUBSET_PARALLEL_WORK = 65536
"""A subset check is split across threads from this many link-obstacle tests (states
times geometry links times obstacles) on: below it one thread is quicker than a parallel
launch (20-30 µs, more on a loaded machine)."""
SCOPE_MIN_WORK = 4096
"""Fewest primitive-states (states times robot primitives) a batch's scoped part must
have to be checked apart from its full part: below it the fixed cost of a second kernel
call (tens of microseconds) exceeds what the skipped tests save, and the scoped states
join the full check (the verdicts are the same either way)."""
_SWEEP_MEMO = 4096
"""Most motions whose sweep verdict is remembered (per world and C-space)."""
_SWEEP_SLACK = 1e-6
"""Added to the grown spheres of :meth:`SubsetValidity.sweep_misses` [m]: rounding of the
poses and the travel bound never clears an obstacle a link reaches."""


@dataclass(frozen=True)
class Scope:
    """What each state or motion of a batch needs checked (see the module)."""

    group: np.ndarray
    """(E,) int64 per item: -1 for the full check, else an index into :attr:`slots`."""
    slots: tuple[np.ndarray, ...]
    """Per group, the slots (int64) of the obstacles in the checker's table to check
    against, beside the C-space bounds; empty: the bounds alone."""

    def take(self, idx: np.ndarray) -> Scope:
        """The scope of the items ``idx`` of the batch."""
        return Scope(self.group[idx], self.slots)


class SubsetValidity:
    """Validity of states against some obstacles only, in the C-space and world of a
    :class:`~.validity.StateValidity` ``v`` (see the module). For one thread at a time."""

    def __init__(self, v: StateValidity) -> None:
        self.v = v
        self._base: tuple | None = None  # the full tables the cached subset tables go with
        self._packed: dict[bytes, tuple] = {}
        self._travel: np.ndarray | None = None
        self._sweep_base: tuple | None = None  # the full tables the remembered sweeps go with
        self._swept: dict[bytes, bool] = {}

    def _tables(self, slots: np.ndarray) -> tuple:
        """The kernels' tables with the obstacles ``slots`` only, no self-collision pair and
        every geometry link checked against them; packed once per change of world or
        C-space (when the full tables are)."""
        v = self.v
        v._refresh_static()
        base = v._tables()
        if base is not self._base:
            self._base, self._packed = base, {}
        key = slots.tobytes()
        out = self._packed.get(key)
        if out is None:
            out = self._packed[key] = pack_tables(
                v,
                np.zeros(len(v._lp_a), dtype=bool),
                np.ones(len(v._glinks), dtype=bool),
                _MARGIN,
                _SAT_MARGIN,
                obstacles=slots,
            )
        return out

    def valid_against(self, Q: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """Validity of full configurations that were valid before the obstacles ``slots``
        changed: inside the current bounds and free of those obstacles.

        Args:
            Q: (B, n) full configurations.
            slots: the obstacles' slots in the checker's table (int64).

        Returns:
            (B,) bool. Counted in the checker's statistics as ``B`` states, as a full check.

        Raises:
            ConfigurationError: wrong shape or non-finite values.
        """
        v = self.v
        Q = v.cspace.check_full(np.atleast_2d(np.asarray(Q, dtype=float)))
        out = v.cspace.within_bounds(Q)
        v.stats.states += len(Q)
        if not slots.size or not v.robot.primitives:
            return out
        idx = np.flatnonzero(out)
        for start in range(0, idx.size, _CHUNK):
            part = idx[start : start + _CHUNK]
            out[part] = self._free_of(Q[part], slots)
        return out

    def _free_of(self, Q_full: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """Whether each full configuration is free of the obstacles ``slots`` (True = free):
        the fused kernel on the subset tables, FCL on what it leaves undecided."""
        v = self.v
        tables = self._tables(slots)
        Q_robot = np.ascontiguousarray(v.cspace.to_robot(Q_full))
        B = len(Q_robot)
        # a state's work here is its forward kinematics and a few link-obstacle tests, a
        # fraction of a full check's: a parallel launch pays off only for large batches
        chunks = 1
        if B >= _PARALLEL_MIN and B * len(v._glinks) * len(slots) >= _SUBSET_PARALLEL_WORK:
            chunks = max(1, min(v._threads(), B // (_PARALLEL_MIN // 2)))
        if chunks > 1:
            status, exact, _ = _parallel(kernels.check_batch, Q_robot, *tables, v._order, v.settings.lanes, chunks)
        else:
            status = np.empty(B, dtype=np.int8)
            hit_by = np.empty(B, dtype=np.int64)
            exact = kernels.check_serial(Q_robot, *tables, v._order, v.settings.lanes, status, hit_by)
        v.stats.exact += exact
        colliding = status == kernels.COLLIDING
        todo = np.flatnonzero(status == kernels.UNDECIDED)
        if todo.size:
            Qr = np.ascontiguousarray(Q_robot[todo])
            RL, pL = v.robot.fk_rp(Qr)
            Rw, Cw = v.robot._primitive_poses_from(RL, pL)
            hit, world, pairs, exact = kernels.broad_phase(RL, pL, Rw, Cw, Qr, *tables, v._order)
            v.stats.exact += exact
            if len(world):
                world = world.copy()
                world[:, 2] = slots[world[:, 2]]  # subset index -> the table's slot, as _narrow reads it
                v._narrow(world, pairs[:0], Rw, Cw, hit)
            colliding[todo] = hit
        return ~colliding

    def valid_scoped(self, Q: np.ndarray, scope: Scope) -> np.ndarray:
        """Validity of each state of ``Q`` (B, n) as ``scope`` (one item per state) says:
        the full check for group -1, :meth:`valid_against` for the others (all in full when
        the others are too few to pay for a kernel call of their own, :data:`SCOPE_MIN_WORK`)."""
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        out = np.empty(len(Q), dtype=bool)
        full = scope.group < 0
        if np.count_nonzero(~full) * len(self.v._prim_radius) < SCOPE_MIN_WORK:
            return self.v.are_valid(Q)
        if full.any():
            out[full] = self.v.are_valid(Q[full])
        for g in np.unique(scope.group[~full]).tolist():
            sel = scope.group == g
            out[sel] = self.valid_against(Q[sel], scope.slots[g])
        return out

    def sweep_misses(self, A: np.ndarray, diff: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """Whether each straight motion ``A[e] -> A[e] + diff[e]`` (full configurations)
        keeps every geometry link away from the obstacles ``slots`` at every state on it
        (see the module): (E,) bool; False means "not proven", never "colliding".

        Notes:
            O(E (J + G O)) for J joints, G geometry links and O obstacles: the two end
            states' forward kinematics, then a sphere-box test per link, obstacle and end.
        """
        v = self.v
        E = len(A)
        if E == 0 or not slots.size or not v.robot.primitives:
            return np.ones(E, dtype=bool)
        # the midpoints pass after the motions pass asks again for the same motions
        base = v._tables()
        if base is not self._sweep_base or len(self._swept) > _SWEEP_MEMO:
            self._sweep_base, self._swept = base, {}
        key = slots.tobytes()
        rows = [key + a.tobytes() + d.tobytes() for a, d in zip(A, diff)]
        known = [self._swept.get(r) for r in rows]
        if all(k is not None for k in known):
            return np.array(known, dtype=bool)
        out = self._sweep(A, diff, slots)
        self._swept.update(zip(rows, out.tolist()))
        return out

    def _sweep(self, A: np.ndarray, diff: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """:meth:`sweep_misses` computed."""
        v = self.v
        E = len(A)
        if self._travel is None:
            self._travel = travel_of(v)
        G = len(v._glinks)
        cs = v.cspace
        Ar = cs.to_robot(A)
        Br = cs.to_robot(A + diff)
        lam = np.abs(Br - Ar) @ self._travel[:G].T  # (E, G) travel bound of each link [m]
        RL, pL = v.robot.fk_rp(np.ascontiguousarray(np.vstack([Ar, Br])))
        Rg, pg = RL[:, v._glinks], pL[:, v._glinks]  # (2E, G, 3, 3), (2E, G, 3)
        centre = pg + np.einsum("bgij,gj->bgi", Rg, v._glink_c)
        radius = v._glink_r[None, :] + 0.5 * np.vstack([lam, lam]) + (_MARGIN + _SWEEP_SLACK)
        oR, oc, oh = v._obs_R[slots], v._obs_c[slots], v._obs_half[slots]
        # each centre in each obstacle's frame, its excess over the box's half extents
        local = np.einsum("oji,bgoj->bgoi", oR, centre[:, :, None, :] - oc[None, None])
        excess = np.maximum(np.abs(local) - oh[None, None], 0.0)
        reach = np.einsum("bgoi,bgoi->bgo", excess, excess) <= (radius * radius)[:, :, None]
        hit = reach.reshape(2, E, -1).any(axis=(0, 2))
        return ~hit
