"""Packed entry points of the state and motion checks: one compiled call per batch.

The checker's batched entries (:meth:`~mpv_planner.collision.validity.StateValidity.are_valid`,
:meth:`~mpv_planner.collision.motion.MotionValidator.motions_status` and
:meth:`~mpv_planner.collision.motion.MotionValidator.midpoints_valid`) cost tens of
numpy operations per call around the fused check, 50-150 µs on a small robot whose
states take under a microsecond each: more than the check whenever the batch is small,
which is most calls of a repair. These kernels do the same work in one call:

- :func:`states_check`: full configurations (given rows, or the midpoint states of
  motions) inside the bounds, written into robot configurations, then the fused check
  (:func:`~.batch.check_serial`'s range) of those inside;
- :func:`motions_rounds`: the coarse-to-fine rounds of a batch of motions (the same
  states, rounds and early stops as the numpy version), the states of each round
  generated, bounded and checked here.

Every state's verdict is the fused check's (``FREE``, ``COLLIDING``, ``UNDECIDED``)
or :data:`OUT` (outside the bounds); a state the kernels leave undecided goes back to
the caller for FCL with its robot configuration, so the verdicts are those of the
numpy version exactly. The tests that found collisions are counted into the caller's
``hits`` in place (it orders the tests, most often colliding first).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.batch import _check_range
from mpv_planner.kernels.codes import COLLIDING, UNDECIDED
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.layout import unpack
from mpv_planner.kernels.search import pairwise_sum

__all__ = ["OUT", "BIG", "NEED_FCL", "states_check", "motions_rounds"]

DEPENDS = (
    "batch.py", "broad.py", "codes.py", "gjk.py", "kinematics.py", "layout.py", "narrow.py", "pose.py", "search.py",
)  # fmt: skip
"""The kernel modules whose functions this file's kernels compile in."""
DEPENDS_DIGEST = "015b19b76259581d66eb03a29689f36fac1eee3d181b014358e5fdc01e965fcd"
"""SHA-256 of :data:`DEPENDS` (``test/test_kernels.py`` checks it)."""

OUT = 3
"""Verdict of a state outside the bounds (never checked for collision)."""
BIG = np.iinfo(np.int64).max
"""The last round's bound: every remaining state."""
NEED_FCL = 1
"""Code of :func:`motions_rounds`: a round left states undecided; resolve them and resume."""


@njit(**_OPTS)
def _check_rows(Q, qref, model, scene, order, lanes, hits, status, Qr):
    """Verdicts of the full configurations ``Q`` (S, n) into ``status`` (S,) int8, their
    robot configurations into ``Qr`` (S, dof) (rows of states outside the bounds are
    not written). Returns ``(exact tests, states checked for collision)``."""
    S, n = Q.shape
    ri, lo, hi, wrap, tol = scene.robot_index, scene.lo, scene.hi, scene.wrap, scene.tol
    two_pi = 2.0 * np.pi
    inside = np.empty(S, dtype=np.int64)
    m = 0
    for s in range(S):
        ok = True
        for i in range(n):
            x = Q[s, i]
            if wrap[i]:
                x = (x + np.pi) % two_pi - np.pi
            if not (x >= lo[i] - tol and x <= hi[i] + tol):
                ok = False
                break
        if ok:
            inside[m] = s
            m += 1
        else:
            status[s] = OUT
    if m == 0:
        return 0, 0
    dof = qref.shape[0]
    R = np.empty((m, dof))
    for j in range(m):
        s = inside[j]
        for k in range(dof):
            R[j, k] = qref[k]
        for i in range(n):
            R[j, ri[i]] = Q[s, i]
    st = np.empty(m, dtype=np.int8)
    hb = np.full(m, -1, dtype=np.int64)
    exact = _check_range(0, m, R, model, scene, order, lanes, st, hb)
    for j in range(m):
        s = inside[j]
        status[s] = st[j]
        for k in range(dof):
            Qr[s, k] = R[j, k]
        if hb[j] >= 0:
            hits[hb[j]] += 1
    return exact, m


@njit(**_OPTS)
def _wrap_cols(x, cont):
    """``x`` (n,) with the ``cont`` columns wrapped to [-pi, pi), in place."""
    two_pi = 2.0 * np.pi
    for i in range(x.shape[0]):
        if cont[i]:
            x[i] = (x[i] + np.pi) % two_pi - np.pi


@njit(**_OPTS)
def _finite(X):
    """Whether every value of ``X`` (E, n) is finite."""
    for e in range(X.shape[0]):
        for i in range(X.shape[1]):
            if not np.isfinite(X[e, i]):
                return False
    return True


@njit(**_OPTS)
def _motions(A, B, cont, res):
    """``(diff, steps, half)`` of motions A[e] -> B[e]: the difference (continuous joints
    along the shorter arc), the steps at most ``res`` and ``res / 2`` long (at least 1),
    as :meth:`~mpv_planner.collision.motion.MotionValidator._motions` computes them."""
    E, n = A.shape
    diff = np.empty((E, n))
    steps = np.empty(E, dtype=np.int64)
    half = np.empty(E, dtype=np.int64)
    sq = np.empty(n)
    for e in range(E):
        for i in range(n):
            diff[e, i] = B[e, i] - A[e, i]
        _wrap_cols(diff[e], cont)
        for i in range(n):
            sq[i] = diff[e, i] * diff[e, i]
        length = np.sqrt(pairwise_sum(sq))
        steps[e] = max(1, np.int64(np.ceil(length / res)))
        half[e] = max(1, np.int64(np.ceil(length / (0.5 * res))))
    return diff, steps, half


@njit(**_OPTS)
def states_check(mode, A, B, res, cont, qref, fb, ib, bb, meta, order, lanes, hits):
    """The verdicts of a batch of states, in one call.

    Args:
        mode: 0: the states are the rows of ``A``; 2: the midpoint states of the motions ``A[e] -> B[e]``
            (:meth:`~mpv_planner.collision.motion.MotionValidator.midpoints_valid`): at
            ``(k + 1/2) / s`` for k < s, s the motion's steps at the resolution ``res``,
            and the interior states of its grid at ``res / 2`` when that has not 2 s steps.
        A, B: (E, n) full configurations (mode 2: the motions' starts and ends; mode 0:
            ``B`` unused).
        res: the resolution [rad] (mode 2).
        cont: (n,) bool, continuous joints (wrapped after interpolation).
        qref: (dof,) the robot configuration's values of the non-planning joints.
        fb, ib, bb, meta: the packed tables; ``order`` the tests' order; ``lanes`` the
            block size.
        hits: (tests,) int64, counts of the collisions each test found (updated).

    Returns:
        ``(status, Qr, owner, exact, checked)``: (S,) int8 verdicts (``FREE``,
        ``COLLIDING``, ``UNDECIDED``, :data:`OUT`), (S, dof) robot configurations, (S,)
        the motion of each state (mode 0: the row), the exact tests and the states
        checked for collision; an empty ``status`` and ``owner == [-1]`` when a value is
        not finite.
    """
    model, scene = unpack(fb, ib, bb, meta)
    E, n = A.shape
    dof = qref.shape[0]
    if not _finite(A) or (mode == 2 and not _finite(B)):
        return np.zeros(0, dtype=np.int8), np.zeros((0, dof)), np.full(1, -1, dtype=np.int64), 0, 0
    if mode == 0:
        Q = A
        owner = np.arange(E)
    else:
        diff, steps, half = _motions(A, B, cont, res)
        # per motion its midpoints, and the half-resolution grid's interior states when
        # they are not the midpoints
        count = np.empty(E, dtype=np.int64)
        for e in range(E):
            count[e] = steps[e] + (0 if half[e] == 2 * steps[e] else half[e] - 1)
        Q = np.empty((count.sum(), n))
        owner = np.empty(Q.shape[0], dtype=np.int64)
        s = 0
        for e in range(E):
            for k in range(count[e]):
                if k < steps[e]:
                    t = (k + 0.5) / steps[e]
                else:
                    t = (k - steps[e] + 1) / half[e]
                for i in range(n):
                    Q[s, i] = A[e, i] + t * diff[e, i]
                _wrap_cols(Q[s], cont)
                owner[s] = e
                s += 1
    S = Q.shape[0]
    status = np.empty(S, dtype=np.int8)
    Qr = np.empty((S, dof))
    exact, checked = _check_rows(Q, qref, model, scene, order, lanes, hits, status, Qr)
    return status, Qr, owner, exact, checked


@njit(**_OPTS)
def _ctf_rank(c, rank, seen):
    """Position of each state 0..c-1 of a motion in the coarse-to-fine order (endpoints,
    then every 2^k-th state for decreasing k) into ``rank[:c]``."""
    if c <= 2:
        for i in range(c):
            rank[i] = i
        return
    for i in range(c):
        seen[i] = False
    rank[0], rank[c - 1] = 0, 1
    seen[0], seen[c - 1] = True, True
    pos = 2
    stride = 1
    while stride < c - 1:
        stride *= 2
    while stride >= 1:
        for i in range(0, c, stride):
            if not seen[i]:
                seen[i] = True
                rank[i] = pos
                pos += 1
        stride //= 2


@njit(**_OPTS)
def _in_round(ok, off, prio, first, lo, hi):
    """How many states of the motions still ``ok`` have a position p with ``lo <= p < hi``
    and ``p >= first`` of their motion."""
    count = 0
    for e in range(ok.shape[0]):
        if ok[e]:
            for k in range(off[e], off[e + 1]):
                p = prio[k]
                if p >= lo and p >= first[e] and p < hi:
                    count += 1
    return count


@njit(**_OPTS)
def motions_rounds(
    A, B, res, ends_known, ok, rounds, r0, post_hi, post_bad, one_batch, stop, cont, qref,
    fb, ib, bb, meta, order, lanes, hits, verified, decided, io,
):  # fmt: skip
    """The coarse-to-fine rounds of motions ``A[e] -> B[e]``, in one call.

    The states of motion e are its s + 1 states at fractions k / s (s its steps at the
    resolution ``res``), each with its coarse-to-fine position p (0, 1 the endpoints);
    those with p below ``max(verified[e], 2 if ends_known else 0)`` are known valid.
    Round r checks the states with ``lo <= p < rounds[r]`` of the motions still valid
    (``lo`` the last round's bound), all the remaining ones at once when they are at
    most ``one_batch`` and not ``stop``. After a round the call ends when no motion is
    valid or (``stop``) the round found an invalid one: the motions with states left
    are then undecided, and ``verified`` says how far they got. These are the numpy
    version's rounds, states and verdicts exactly.

    A round that leaves states undecided (pairs only FCL decides) returns
    :data:`NEED_FCL` with those states; the caller decides them, marks their motions
    in ``ok`` and calls again with ``r0``, ``post_hi`` and ``post_bad`` from ``io`` to
    finish that round and go on.

    Args:
        A, B: (E, n) starts and ends; ``res`` the resolution [rad].
        ends_known: whether the ends are known valid (positions 0 and 1 not checked).
        ok: (E,) bool, in/out: motions with no invalid state found.
        rounds: the rounds' bounds, the last :data:`BIG`.
        r0: the round to start at; ``post_hi`` >= 0: the bound of round ``r0 - 1``,
            checked already, to finish first, ``post_bad`` whether it found an invalid state.
        one_batch, stop: as above.
        cont, qref, fb, ib, bb, meta, order, lanes, hits: as :func:`states_check`.
        verified: (E,) int64, in/out: how far each motion's check got before (read),
            and how far each undecided motion got (written).
        decided: (E,) bool, out.
        io: (8,) int64, out: code (0 done, :data:`NEED_FCL`), next round, its bound,
            whether it found an invalid state, states counted, exact tests, states
            checked for collision, -1 for a non-finite value.

    Returns:
        ``(und_motion, und_Qr)``: the motions and robot configurations of the undecided states.
    """
    model, scene = unpack(fb, ib, bb, meta)
    E, n = A.shape
    dof = qref.shape[0]
    io[0], io[4], io[5], io[6], io[7] = 0, 0, 0, 0, 0
    none = (np.zeros(0, dtype=np.int64), np.zeros((0, dof)))
    if not (_finite(A) and _finite(B)):
        io[7] = -1
        return none
    diff, steps, _ = _motions(A, B, cont, res)
    first = np.empty(E, dtype=np.int64)
    for e in range(E):
        first[e] = max(2 if ends_known else 0, verified[e])
    total = 0
    cmax = 0
    for e in range(E):
        total += steps[e] + 1
        cmax = max(cmax, steps[e] + 1)
    prio = np.empty(total, dtype=np.int64)
    off = np.empty(E + 1, dtype=np.int64)
    seen = np.empty(cmax, dtype=np.bool_)
    o = 0
    for e in range(E):
        off[e] = o
        _ctf_rank(steps[e] + 1, prio[o:], seen)
        o += steps[e] + 1
    off[E] = o
    for e in range(E):
        decided[e] = True
    r = r0
    lo = post_hi if post_hi >= 0 else 0
    hi = post_hi
    bad_any = post_bad
    resume = post_hi >= 0
    while True:
        if not resume:
            if r >= rounds.shape[0]:
                break
            hi = rounds[r]
            r += 1
            if _in_round(ok, off, prio, first, lo, BIG) <= one_batch and not stop:
                hi = BIG
            nsel = _in_round(ok, off, prio, first, lo, hi)
            low, lo = lo, hi
            if nsel == 0:
                continue
            Q = np.empty((nsel, n))
            mot = np.empty(nsel, dtype=np.int64)
            s = 0
            for e in range(E):
                if ok[e]:
                    for k in range(off[e], off[e + 1]):
                        p = prio[k]
                        if p >= low and p >= first[e] and p < hi:
                            t = (k - off[e]) / steps[e]
                            for i in range(n):
                                Q[s, i] = A[e, i] + t * diff[e, i]
                            _wrap_cols(Q[s], cont)
                            mot[s] = e
                            s += 1
            io[4] += nsel
            status = np.empty(nsel, dtype=np.int8)
            Qr = np.empty((nsel, dof))
            exact, checked = _check_rows(Q, qref, model, scene, order, lanes, hits, status, Qr)
            io[5] += exact
            io[6] += checked
            bad_any = False
            und = 0
            for s in range(nsel):
                if status[s] == COLLIDING or status[s] == OUT:
                    ok[mot[s]] = False
                    bad_any = True
                elif status[s] == UNDECIDED:
                    und += 1
            if und:
                um = np.empty(und, dtype=np.int64)
                uq = np.empty((und, dof))
                j = 0
                for s in range(nsel):
                    if status[s] == UNDECIDED:
                        um[j] = mot[s]
                        uq[j] = Qr[s]
                        j += 1
                io[0], io[1], io[2], io[3] = NEED_FCL, r, hi, 1 if bad_any else 0
                return um, uq
        resume = False
        if hi == BIG:
            break
        anyok = False
        for e in range(E):
            if ok[e]:
                anyok = True
                break
        if not anyok or (stop and bad_any):
            for e in range(E):
                left = False
                if ok[e]:
                    for k in range(off[e], off[e + 1]):
                        if prio[k] >= hi and prio[k] >= first[e]:
                            left = True
                            break
                if left:
                    verified[e] = max(first[e], hi)
                    ok[e] = False
                    decided[e] = False
            return none
    return none
