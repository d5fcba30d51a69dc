"""Shortcutting: a validated, time-bounded pass that replaces sub-paths by straight motions.

A shortcut replaces the states strictly between ``path[i]`` and ``path[j]`` (j >= i + 2)
by the straight motion ``path[i] -> path[j]``. It is taken only when

* it is shorter than the sub-path it replaces (the cost never increases);
* the motion is valid at the checker's guarantee: every state at most ``resolution``
  apart (:meth:`CollisionChecker.motions_status`) and the midpoints between them
  (:meth:`CollisionChecker.midpoints_valid`), in one batched call each per round;
* when a reference is given, the path's deviation from it (the symmetric Hausdorff
  distance of :func:`~mpv_planner.planning.distances.path_deviation`) does not increase.

Only existing states are kept or dropped; no state is created, so locked joints keep
their values bit for bit and the endpoints are those of the input. A shortcut motion
interpolates between two states whose locked coordinates are equal, so every state the
checker visits on it holds them too. The input path must be valid at the checker's
guarantee (every path recovery returns is): the output then is too.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ConfigurationError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.distances import distance_to_polyline, path_deviation, segment_distances
from mpv_planner.planning.metrics import densify
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome

__all__ = ["ShortcutResult", "ShortcutStage", "random_shortcut"]

_BATCH = 64
"""Most random (i, j) pairs proposed per round (their motions are checked in one call)."""
_MIN_BATCH = 4
"""Fewest pairs proposed per round: a round's size follows the time left and the time
the previous round took per pair, so the last round ends near the time limit."""
_STALL = 4
"""Rounds in a row without an accepted shortcut after which the pass stops."""
_MIN_GAIN = 1e-9
"""A shortcut must shorten the path by more than this [rad]."""


@dataclass(frozen=True)
class ShortcutResult:
    """Outcome of one shortcut pass."""

    path: np.ndarray
    """(m, n) full configurations: a subsequence of the input's states, same endpoints."""
    shortcuts: int
    """Shortcuts taken (sub-paths replaced by one straight motion)."""
    time_s: float
    """Wall time of the pass [s]."""
    deviation_before: float
    """Deviation of the input path from the reference [rad]; NaN without a reference."""
    deviation_after: float
    """Deviation of the returned path from the reference [rad] (<= ``deviation_before``);
    NaN without a reference."""
    rounds: int
    """Rounds of proposals made (each one batched checker call, plus one for the midpoints)."""


class _Deviation:
    """The deviation of a path from a fixed reference, and of the path with shortcuts.

    The reference side is densified once; its distance to every segment of the current
    path is a (K, S) table, so the reference-to-path distance after replacing segments
    i..j-1 by one motion is a minimum over the kept columns and the new segment's column.
    The path-to-reference side of a shortcut only adds the new segment's densified points.
    """

    def __init__(self, cs: ConfigurationSpace, reference: np.ndarray, resolution: float) -> None:
        self.cs, self.ref, self.res = cs, reference, resolution
        self.ref_points = densify(reference, resolution, cs.distance, cs.interpolate)

    def table(self, path: np.ndarray) -> np.ndarray:
        """(K, S) distance of each densified reference point to each segment of ``path``."""
        if len(path) == 1:
            return self.cs.distance(self.ref_points, path[0])[:, None]
        return segment_distances(self.cs, self.ref_points, path[:-1], path[1:])

    def forward(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """(C,) the largest distance of the densified motions A[c] -> B[c] to the reference."""
        # every motion's states at most ``res`` apart, ends included, in one array
        steps = np.maximum(1, np.ceil(self.cs.distance(A, B) / self.res).astype(np.int64))
        offsets = np.concatenate([[0], np.cumsum(steps + 1)[:-1]])
        of = np.repeat(np.arange(len(A)), steps + 1)
        t = (np.arange(of.size) - offsets[of]) / steps[of]
        pts = self.cs.interpolate(A[of], B[of], t)
        return np.maximum.reduceat(distance_to_polyline(self.cs, pts, self.ref), offsets)


def _pairs(L: int, rng: np.random.Generator, size: int) -> np.ndarray:
    """(C, 2) distinct (i, j), j >= i + 2: every such pair when there are at most
    ``size``, else ``size`` random draws (duplicates removed)."""
    total = (L - 1) * (L - 2) // 2
    if total <= size:
        i, j = np.triu_indices(L, k=2)
        return np.column_stack([i, j])
    i = rng.integers(0, L - 2, size=size)
    j = rng.integers(i + 2, L)
    return np.unique(np.column_stack([i, j]), axis=0)


def random_shortcut(
    path: np.ndarray,
    checker: CollisionChecker,
    *,
    reference: np.ndarray | None = None,
    time_limit: float,
    rng: np.random.Generator,
    max_rounds: int = 10_000,
    clock: Callable[[], float] = time.perf_counter,
) -> ShortcutResult:
    """Shorten a valid path by straight motions that are valid and keep it near a reference.

    Each round proposes up to ``_BATCH`` random pairs (i, j) (every pair when the path
    is short; fewer when the time left is short), keeps those that shorten the path
    and, with a reference, do not take it farther from the reference than it is,
    checks their motions in one batched call and the midpoints of the valid ones in
    another, then takes the valid shortcuts greedily by length saved, skipping any that
    overlaps one taken and re-checking the deviation of the path with every shortcut
    taken so far. A round whose path would deviate more than the path before it
    (rounding) is undone.

    Args:
        path: (L, n) full configurations, valid at the checker's guarantee.
        checker: collision checker of the C-space the path is valid in.
        reference: (k, n) full configurations the deviation is measured against; None
            to shortcut by cost alone.
        time_limit: wall-clock budget [s]; the clock is read before every round, and a
            round proposes only as many pairs as the previous round's time per pair
            says fit in the time left (at least ``_MIN_BATCH``), so a pass ends about
            when the budget does. 0 returns the input.
        rng: source of the proposals (a seeded generator makes the pass deterministic
            when it is not cut by the time limit).
        max_rounds: most rounds made whatever the time left.
        clock: the clock read against ``time_limit`` [s].

    Returns:
        A :class:`ShortcutResult`.

    Raises:
        ConfigurationError: ``path`` or ``reference`` of the wrong shape, or a negative
            or non-finite ``time_limit``.

    Notes:
        A round costs one :meth:`~CollisionChecker.motions_status` call over at most
        ``_BATCH`` motions, one :meth:`~CollisionChecker.midpoints_valid` call, and with
        a reference O(C K S) for C proposals, K densified reference points and S path
        segments. The pass stops after ``_STALL`` rounds in a row without a shortcut,
        after one exhaustive round without one, or when the path is one motion.
        Random shortcutting of sampling-based paths: Geraerts and Overmars, "Creating
        high-quality paths for motion planning", IJRR 2007.
    """
    t0 = clock()
    cs = checker.cspace
    P = np.array(cs.check_full(np.atleast_2d(np.asarray(path, dtype=float)), "path"), copy=True)
    if not (isinstance(time_limit, (int, float)) and math.isfinite(time_limit) and time_limit >= 0):
        raise ConfigurationError(f"shortcut time_limit must be a finite number >= 0 [s], got {time_limit!r}")
    dev: _Deviation | None = None
    before = math.nan
    if reference is not None:
        R = cs.check_full(np.atleast_2d(np.asarray(reference, dtype=float)), "reference")
        if len(R) == 0:
            raise ConfigurationError("shortcut reference must hold at least one configuration")
        dev = _Deviation(cs, R, checker.resolution)
        before = path_deviation(cs, P, R, checker.resolution) if len(P) else math.nan
    current, taken, rounds, stall = before, 0, 0, 0
    last: tuple[float, int] | None = None  # (start, pairs) of the previous round
    while len(P) >= 3 and rounds < max_rounds and stall < _STALL:
        now = clock()
        if now - t0 >= time_limit:
            break
        size = _BATCH
        if last is not None and now > last[0]:
            per_pair = (now - last[0]) / last[1]
            size = int(min(_BATCH, max(_MIN_BATCH, (time_limit - (now - t0)) / per_pair)))
        rounds += 1
        pairs = _pairs(len(P), rng, size)
        last = (now, len(pairs))
        exhaustive = len(pairs) == (len(P) - 1) * (len(P) - 2) // 2
        seg = cs.distance(P[:-1], P[1:])
        along = np.concatenate([[0.0], np.cumsum(seg)])
        I, J = pairs[:, 0], pairs[:, 1]
        gain = along[J] - along[I] - cs.distance(P[I], P[J])
        keep = gain > _MIN_GAIN
        table = None
        if dev is not None and keep.any():
            # a necessary test per shortcut on its own before any collision check: its
            # motion must stay within the current deviation of the reference
            fwd = np.full(len(pairs), math.inf)
            fwd[keep] = dev.forward(P[I[keep]], P[J[keep]])
            keep &= fwd <= current
        if keep.any():
            I, J, gain = I[keep], J[keep], gain[keep]
            # the path's states are valid: only the motions' inner states are checked
            ok, _ = checker.motions_status(P[I], P[J], ends_known_valid=True)
            if ok.any():
                ok[ok] = checker.midpoints_valid(P[I[ok]], P[J[ok]])
            I, J, gain = I[ok], J[ok], gain[ok]
        else:
            I = J = gain = np.zeros(0, dtype=np.int64)
        chosen: list[tuple[int, int]] = []
        if len(I):
            drop = np.zeros(len(P) - 1, dtype=bool)  # segments replaced so far
            if dev is not None:
                table = dev.table(P)
                cols = segment_distances(cs, dev.ref_points, P[I], P[J])
                extra = np.full(len(dev.ref_points), math.inf)  # nearest of the new motions
            for c in np.argsort(-gain, kind="stable"):
                i, j = int(I[c]), int(J[c])
                if drop[i:j].any():  # overlaps a shortcut taken (sharing an end is fine)
                    continue
                if dev is not None and table is not None:
                    mask = ~drop
                    mask[i:j] = False
                    near = np.minimum(extra, cols[:, c])
                    if mask.any():
                        near = np.minimum(near, table[:, mask].min(axis=1))
                    if near.max() > current:
                        continue
                    extra = np.minimum(extra, cols[:, c])
                drop[i:j] = True
                chosen.append((i, j))
        if chosen:
            inner = np.zeros(len(P), dtype=bool)
            for i, j in chosen:
                inner[i + 1 : j] = True
            Q = P[~inner]
            after = path_deviation(cs, Q, dev.ref, checker.resolution) if dev is not None else math.nan
            if dev is not None and after > current:
                chosen = []  # rounding put it above the current deviation: undo the round
            else:
                P, current, taken = Q, after, taken + len(chosen)
        stall = 0 if chosen else stall + 1
        if exhaustive and not chosen:
            break
    return ShortcutResult(
        path=P,
        shortcuts=taken,
        time_s=clock() - t0,
        deviation_before=before,
        deviation_after=current,
        rounds=rounds,
    )


class ShortcutStage:
    """The chosen path (not a ``kept`` one) shortened by :func:`random_shortcut` within
    the shortcut budget and the query's deadline, never farther from the reference.

    Notes:
        See :func:`random_shortcut`; the proposals are seeded with the context's seed.
    """

    name = "shortcut"

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate]) -> StageOutcome:
        """``found`` holds the chosen path; the outcome holds it shortened when a
        shortcut was taken (with the count and the pass's time), else nothing."""
        s, ref = ctx.settings, ctx.ref
        if not found or not s.shortcut or found[0].name == "kept" or len(found[0].path) < 3 or not len(ref.rest):
            return StageOutcome()
        budget = ctx.deadline.budget(s.shortcut_time)
        if not budget > 0:
            return StageOutcome()
        path = found[0].path
        sc = random_shortcut(
            path, ctx.checker, reference=ref.rest, time_limit=budget, rng=np.random.default_rng(ctx.seed)
        )
        if not sc.shortcuts:
            return StageOutcome(time_s=sc.time_s)
        short = Candidate(found[0].name, sc.path, ctx.cspace.path_length(sc.path), math.nan, found[0].rank)
        return StageOutcome((short,), f"{sc.shortcuts} shortcut(s) taken", sc.shortcuts, sc.time_s)
