"""Shortening of the chosen path before it is returned: the robot does not follow a
detour's subdivision or a raw roadmap polyline.

Every path a recovery chooses (not a ``kept`` one: that is the active path, already
shortened at rank time) goes through the deterministic furthest-vertex shortcut of
:func:`~mpv_planner.planning.shortcuts.furthest_shortcut` (from each kept vertex the
straight motion to the furthest later vertex that is valid at the guarantee) and the
straightening of its slow joints (:func:`~mpv_planner.planning.shortcuts.straighten_joints`:
a joint whose travel exceeds its net displacement moves linearly over ranges of
vertices, where that stays valid). A
``ranked`` or ``repaired`` path is a roadmap polyline, never shortened before; it gets
the rank-time chain of :func:`~mpv_planner.planning.path_shortening.shorten_path`
(partial shortcuts and smoothing after the furthest-vertex shortcut). The most
shortened version is taken whose deviation from the reference (the symmetric Hausdorff
distance of :func:`~mpv_planner.planning.distances.path_deviation`, measured on both
polylines densified at the checker's resolution r, so within r/2 of the continuous
distance) exceeds the chosen path's by at most r, so the choice's closeness holds for
what is returned to the precision it is measured at; it is never longer (each pass
only takes changes that shorten the path) and keeps the ends.

The work is bounded by a count of checked states (so the result does not depend on
the machine's speed) and by the query's deadline.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence

import numpy as np

from mpv_planner.planning.distances import path_deviation
from mpv_planner.planning.path_shortening import shorten_path, work_stop
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome
from mpv_planner.planning.shortcuts import straighten_joints

__all__ = ["ShortenStage", "FULL_METHODS"]

FULL_METHODS = ("ranked", "repaired")
"""Methods whose paths are roadmap polylines: they get the whole rank-time chain."""
_WORK = 20
"""The pass stops once it has checked this many times the chosen path's states at the
checker's resolution."""
_FULL_WORK = 50
"""The same for a ``ranked`` or ``repaired`` roadmap path checked by sampling (half the
budget of the active path's shortening at rank time,
:data:`~mpv_planner.planning.path_shortening._TOP_WORK`: it gets the same chain of
passes). Certified passes keep ``_WORK``: a certified motion counts a few states, a
sampled one about twice its length over r, so the same count buys them several times
the trial motions."""


class ShortenStage:
    """The chosen path shortened at the guarantee, at most one resolution step farther from the reference.

    Notes:
        :func:`~mpv_planner.planning.shortcuts.furthest_shortcut`: O(L log L) batches
        for L vertices; the full chain for roadmap paths adds O(rounds) batches over
        about the path's states, the slow-joint straightening of the others
        O(joints x passes x depth) levels of three batches; all capped at ``_WORK`` times the path's states at the
        resolution. The deviation check is O(m' k n) (:func:`path_deviation`).
    """

    name = "shorten"

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate]) -> StageOutcome:
        """``found`` holds the chosen path; the outcome holds it shortened when the
        shortening changed it and kept it as close to the reference (within r), else nothing."""
        if not found or not ctx.settings.shorten or found[0].name == "kept" or len(found[0].path) < 3:
            return StageOutcome()
        t0 = time.perf_counter()
        win, checker, cs = found[0], ctx.checker, ctx.cspace
        path = np.asarray(win.path, dtype=float)
        full = win.name in FULL_METHODS
        stop = work_stop(checker, path, _FULL_WORK if full and not checker.motion.certified else _WORK, ctx.expired)
        rng = np.random.default_rng(ctx.seed)

        def versions() -> Iterator[np.ndarray]:
            # most shortened first: a furthest-vertex shortcut that cuts a corner away
            # from the reference falls back to the path with only its slow joints straightened
            if full:
                # the whole chain's last version only: its earlier ones are much longer, and
                # when the gate refuses it the chain with certified motions does better
                yield shorten_path(path, checker, rng, stop=stop, full=True)[-1]
                return
            cut = shorten_path(path, checker, rng, stop=stop, full=False)[-1]
            yield straighten_joints(cut, checker, stop=stop)
            yield cut
            if not offered:  # a pass of its own: only when neither version above serves
                yield straighten_joints(path, checker, stop=stop)

        before = win.deviation
        if not math.isfinite(before):
            before = path_deviation(cs, path, ctx.ref.rest, checker.resolution)
        offered: list[Candidate] = []
        farther = False
        for v in versions():  # the shortened versions within r of the chosen deviation
            if any(len(v) == len(u) and np.array_equal(v, u) for u in (path, *(c.path for c in offered))):
                continue
            d = path_deviation(cs, v, ctx.ref.rest, checker.resolution)
            if d <= before + checker.resolution:
                offered.append(Candidate(win.name, v, cs.path_length(v), d, win.rank))
            else:
                farther = True
        if not offered:
            note = "shortening left out: it moved the path farther from the reference than r" if farther else ""
            return StageOutcome(note=note, time_s=time.perf_counter() - t0)
        short = offered[0].path
        note = f"shortened from {len(path)} to {len(short)} vertices"
        return StageOutcome(tuple(offered), note, 1, time.perf_counter() - t0)
