"""The checker's batched entries in one compiled call each (:mod:`mpv_planner.kernels.packed`).

:func:`states_free` serves :meth:`~.validity.StateValidity.are_valid` and the midpoint
states of :meth:`~.motion.MotionValidator.midpoints_valid`; :func:`rounds_status` the
coarse-to-fine rounds of :meth:`~.motion.MotionValidator.motions_status`. Each returns
None when it does not apply, and the caller runs its numpy version: a robot without
primitives, a padding (its clearance pass), a batch the settings split across threads,
or a value that is not finite (the numpy version raises, naming it). Otherwise the
verdicts, the states counted and the rounds are those of the numpy version; states the
kernels leave undecided are decided by FCL here (:meth:`~.validity.StateValidity._with_fcl`).

Notes:
    A call costs one compiled call (a few microseconds of argument unboxing) plus a
    few numpy operations, against 50-150 µs for the numpy versions on a small batch.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from mpv_planner import kernels
from mpv_planner.kernels import packed as kp

if TYPE_CHECKING:
    from mpv_planner.collision.validity import StateValidity

__all__ = ["applies", "states_free", "rounds_status"]


def applies(v: StateValidity) -> bool:
    """Whether the packed entries serve ``v``: a robot with primitives, no padding, one thread."""
    return bool(v.robot.primitives) and v.settings.padding <= 0.0 and v._threads() <= 1


def _rows(v: StateValidity, X: np.ndarray) -> np.ndarray | None:
    """``X`` as a C-contiguous (E, n) float array of the C-space's size, or None."""
    X = np.ascontiguousarray(X, dtype=float)
    if X.ndim == 1:
        X = X[None]
    return X if X.ndim == 2 and X.shape[1] == v.cspace.dim else None


def states_free(
    v: StateValidity, A: np.ndarray, B: np.ndarray | None = None, resolution: float = 0.0
) -> tuple[np.ndarray, np.ndarray] | None:
    """``(free, owner)``: whether each state is inside the bounds and collision-free, and
    the row it belongs to; the states are the rows of ``A`` (``B`` None), or the
    midpoint states of the motions ``A -> B`` at ``resolution`` [rad]
    (:func:`~mpv_planner.kernels.packed.states_check`); None when it does not apply.

    Counts every state in ``v.stats.states`` (as :meth:`~.validity.StateValidity.are_valid`)."""
    Am = _rows(v, A)
    Bm = Am if B is None else _rows(v, B)
    if Am is None or Bm is None or len(Bm) != len(Am):
        return None
    v._refresh_static()
    cs = v.cspace
    tables = v._tables()
    qref = np.ascontiguousarray(cs.reference, dtype=float)
    mode = 0 if B is None else 2
    status, Qr, owner, exact, checked = kernels.states_check(
        mode, Am, Bm, float(resolution), cs.continuous, qref, *tables, v._order, v.settings.lanes, v._hits
    )
    if len(status) == 0 and len(owner) == 1:
        return None  # a value that is not finite: the numpy version raises, naming it
    v.stats.states += len(status)
    v.stats.exact += exact
    v._checked(checked)  # the kernel counted their collisions into v._hits
    free = status == kernels.FREE
    todo = np.flatnonzero(status == kernels.UNDECIDED)
    if todo.size:
        free[todo] = ~v._with_fcl(Qr[todo], tables)
    return free, owner


_BOUNDS: dict[tuple[int, ...], np.ndarray] = {}


def rounds_status(
    v: StateValidity,
    A: np.ndarray,
    B: np.ndarray,
    resolution: float,
    ends_known_valid: bool,
    rounds: tuple[int, ...],
    one_batch: int,
    stop: bool,
    verified: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray] | None:
    """``(valid, decided)`` of the coarse-to-fine rounds of motions ``A -> B`` at
    ``resolution`` [rad] (:func:`~mpv_planner.kernels.packed.motions_rounds`); None when
    it does not apply. ``verified`` is read and updated in place as
    :meth:`~.motion.MotionValidator.motions_status` says."""
    Am, Bm = _rows(v, A), _rows(v, B)
    if Am is None or Bm is None or len(Am) != len(Bm):
        return None
    E = len(Am)
    if verified is not None and not (
        isinstance(verified, np.ndarray) and verified.shape == (E,) and verified.dtype == np.int64
        and verified.flags.c_contiguous and verified.flags.writeable
    ):  # fmt: skip
        return None
    bounds = _BOUNDS.get(rounds)
    if bounds is None:
        bounds = _BOUNDS[rounds] = np.array([*rounds, kp.BIG], dtype=np.int64)
    v._refresh_static()
    cs = v.cspace
    qref = np.ascontiguousarray(cs.reference, dtype=float)
    tables = v._tables()
    ok = np.ones(E, dtype=bool)
    decided = np.empty(E, dtype=bool)
    ver = verified if verified is not None else np.zeros(E, dtype=np.int64)
    io = np.zeros(8, dtype=np.int64)
    r0, post_hi, post_bad = 0, -1, False
    while True:
        und_m, und_q = kernels.motions_rounds(
            Am, Bm, float(resolution), bool(ends_known_valid), ok, bounds, r0, post_hi, post_bad, one_batch, stop,
            cs.continuous, qref, *tables, v._order, v.settings.lanes, v._hits, ver, decided, io,
        )  # fmt: skip
        if io[7] < 0:
            return None  # a value that is not finite: the numpy version raises, naming it
        v.stats.states += int(io[4])
        v.stats.exact += int(io[5])
        v._checked(int(io[6]))
        if io[0] != kp.NEED_FCL:
            return ok, decided
        hit = v._with_fcl(und_q, tables)
        ok[und_m[hit]] = False
        r0, post_hi, post_bad = int(io[1]), int(io[2]), bool(io[3]) or bool(hit.any())
