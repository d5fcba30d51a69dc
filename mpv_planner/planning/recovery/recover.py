"""Algorithm 2 with minimal violation: repair the path the robot follows only where it breaks.

Order of work:

1. **reference**: the active path (the top-ranked path, or the last path a recovery
   returned) is projected into the changed C-space with the locked joints held (Eq. 1)
   and, when the query starts from the robot's current state, cut at the point of it
   nearest that state (:mod:`~mpv_planner.planning.recovery.reference`);
2. **violation**: every state and motion of the reference is checked once, in batches,
   at the checker's resolution and at the midpoints between those states; when none is
   invalid the reference is the recovery (method ``kept``);
3. **candidates**: the reference with each invalid stretch replaced by a detour close to
   it (``local``, :mod:`~mpv_planner.planning.recovery.local`; a second ``local`` when
   pulling the detours towards a winding reference made them longer than the
   reference's cost bound allows: the same detours pulled only as far as keeps it); the
   first ranked path that survives the change (``ranked``; projected, validated lazily in batches, nodes
   first, joined to S_a and S_b by valid straight motions); and the shortest path
   through the roadmap with the invalid marks masked (``repaired``; searched only when
   the local repair failed, replaced more than half of the reference or costs more than
   the bound allows, and then only while it can be within the cost bound). Marks are
   shared by all three;
4. **choice**: among the candidates whose cost is at most ``cost_bound`` times the
   cheapest (or the reference's own cost, when that is more), the one with the smallest
   deviation (symmetric Hausdorff distance) from the reference
   (:mod:`~mpv_planner.planning.recovery.selection`);
5. **fallback**: when there is no candidate, a complete planner from OMPL in the reduced
   C-space, its range scaled to the checker's resolution, within the query time limit,
   optionally with its trees grown from the parts of the roadmap the start and the goal
   reach (:mod:`~mpv_planner.planning.recovery.fallback`);
6. **shorten** (setting ``shorten``, on by default): the chosen path (not a ``kept``
   one) without the vertices it does not need, by the furthest-vertex shortcut, and a
   ``ranked`` or ``repaired`` roadmap path by the rank-time chain of shortening passes,
   any other by the straightening of its slow joints too, taken only when at most one
   resolution step farther from the reference than the chosen path
   (:mod:`~mpv_planner.planning.recovery.shorten`);
7. **shortcut** (optional, setting ``shortcut``): the chosen path (not a ``kept`` one)
   is shortened by valid straight motions that do not take it farther from the
   reference (:mod:`~mpv_planner.planning.recovery.shortcut`); ``deviation`` and ``frechet`` are
   those of the returned path.

What is checked before a path is returned: every state of the path, and every motion
between consecutive states at states at most ``resolution`` apart and at the midpoints
between them (``kept``, ``local``, ``ranked``, ``repaired``: each motion when it was
first validated, then every state again at the end); a ``fallback`` path (the
planner's, spliced with roadmap routes when seeded) with
:meth:`CollisionChecker.path_valid` (every motion at ``resolution``) plus the midpoints.
Locked joints are held at their values in every state. A path that fails the final
check is never returned (method ``failed``).

The gate (:mod:`~mpv_planner.planning.recovery.gate`; the checker's ``gate``, by default
``"certified"``): every path a stage offers, the kept reference, the fallback's and the
shortening's and shortcut pass's included, passes through one place before it counts, where every motion
of it is certified free at every configuration on it. A path that fails is dropped as
invalid (the kept reference's failing motions become invalid stretches, to be repaired
locally); a stage all of whose paths fail runs again with every motion certified, and
the stages after it sample again (the gate certifies theirs). A shortened path that
fails twice leaves the unshortened one. The result's ``proof`` says which check
proved the path.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.model.settings import FallbackSettings, RecoverySettings
from mpv_planner.planning.distances import frechet, path_deviation
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.deadline import Deadline
from mpv_planner.planning.recovery.fallback import FallbackStage
from mpv_planner.planning.recovery.gate import Gate
from mpv_planner.planning.recovery.kept import KeptStage
from mpv_planner.planning.recovery.local import LocalStage
from mpv_planner.planning.recovery.ranked import RankedSet, RankedStage, census
from mpv_planner.planning.recovery.repaired import RepairedStage
from mpv_planner.planning.recovery.result import RecoveryResult
from mpv_planner.planning.recovery.selection import Candidate, choose, cost_limit
from mpv_planner.planning.recovery.shortcut import ShortcutStage
from mpv_planner.planning.recovery.shorten import ShortenStage
from mpv_planner.planning.recovery.stage import Stage, StageOutcome
from mpv_planner.planning.roadmap import Roadmap

__all__ = ["Stages", "recover", "theorem1_log_bound"]


def theorem1_log_bound(m: int, r: int) -> float:
    """Natural log of Theorem 1's bound r (m - r)! r! / m!; -inf when undefined (r <= 0 or m <= r)."""
    if r <= 0 or m <= r:
        return -math.inf
    return math.log(r) + math.lgamma(m - r + 1) + math.lgamma(r + 1) - math.lgamma(m + 1)


@dataclass(frozen=True)
class Stages:
    """The stages a recovery runs, in order (:class:`~mpv_planner.planning.recovery.stage.Stage`)."""

    kept: Stage
    """The reference itself, when it is valid."""
    candidates: tuple[Stage, ...]
    """The stages whose paths are chosen among (``local``, ``ranked``, ``repaired``); each
    after the first runs only while the deadline has not expired."""
    fallback: Stage | None
    """The complete planner, when no candidate survives; None for none."""
    shorten: Stage
    """The deterministic shortening of the chosen path."""
    shortcut: Stage
    """The optional random shortcut pass over the chosen path."""

    @classmethod
    def default(cls, ranked: RankedSet, fallback: FallbackSettings | None) -> Stages:
        """kept; local, ranked, repaired; the fallback planner of ``fallback`` (None: none); shorten; shortcut."""
        return cls(
            KeptStage(),
            (LocalStage(), RankedStage(ranked), RepairedStage()),
            None if fallback is None else FallbackStage(fallback),
            ShortenStage(),
            ShortcutStage(),
        )


def _deviation(ctx: RecoveryContext, path: np.ndarray) -> float:
    """The deviation of ``path`` from the rest of the reference [rad] (:func:`path_deviation`)."""
    return path_deviation(ctx.cspace, path, ctx.ref.rest, ctx.checker.resolution)


def recover(
    roadmap: Roadmap,
    ranked: RankedSet,
    checker: CollisionChecker,
    start: np.ndarray,
    goal: np.ndarray,
    settings: RecoverySettings,
    fallback: FallbackSettings | None,
    *,
    seed: int,
    reference: np.ndarray | None = None,
    deadline: Deadline | None = None,
    census_paths: bool = True,
    stages: Stages | None = None,
) -> RecoveryResult:
    """Algorithm 2 with minimal violation: a valid path from ``start`` to ``goal`` in the
    checker's (changed) C-space, as close to the reference as the cost bound allows.

    Args:
        roadmap: the roadmap; its marks must belong to the checker's C-space (reset them
            to ``UNKNOWN`` after every change).
        ranked: the ranked paths (Algorithm 1).
        checker: collision checker of the changed C-space.
        start, goal: full configurations; projected (locked joints set to their values).
        settings: the recovery's limits and weights.
        fallback: the fallback planner's settings; None for no fallback.
        seed: seed of the fallback planner and of the shortcut proposals.
        reference: (L, n) the path the robot follows (full configurations); None for the
            top-ranked path. Cut at its point nearest ``start``.
        deadline: when the query must stop; None for ``settings.time_limit`` from now.
        census_paths: after the path is found, count the valid ranked paths for
            ``valid_paths``, ``feasible`` and Theorem 1 (timed separately, in
            ``census_time_s``).
        stages: the stages to run; None for :meth:`Stages.default`.

    Returns:
        A :class:`RecoveryResult`; ``method == "failed"`` with a reason when no valid path
        was found.

    Raises:
        PlanningError: the projected start or goal is invalid in the changed C-space.

    Notes:
        Reference check: O(states of the reference) in three batches. Local repair: one
        lazy search per invalid stretch (more when its re-join points widen), A* over
        the roadmap, O(E log N) per round. Ranked stage: O(sum over examined paths of
        their states), usually only the first valid path. Global repair: the same lazy
        search from S_a to S_b, stopped once its lower bound leaves the cost bound.
        Paper: Definition 1, Algorithm 2 and Theorem 1.
    """
    t0 = time.perf_counter()
    deadline = Deadline(t0 + settings.time_limit) if deadline is None and settings.time_limit else deadline
    stages = stages or Stages.default(ranked, fallback)
    cs = checker.cspace
    checks0 = checker.stats.states
    active = roadmap.nodes[ranked.paths[0]] if reference is None else np.asarray(reference, dtype=float)
    ctx = RecoveryContext.open(roadmap, checker, start, goal, active, settings, deadline or Deadline.never(), seed)
    ref = ctx.ref
    path: np.ndarray | None = None
    method, rank, reason = "failed", -1, ""
    summaries: tuple[dict[str, Any], ...] = ()
    margin = math.nan
    deviation = math.nan
    gate = Gate(checker.gate, checker.proof)

    def run(stage: Stage, found: tuple[Candidate, ...], first: bool = False) -> StageOutcome:
        # the one place every candidate passes through: the gate (see recovery.gate);
        # ``first``: the candidates are versions of one path, most preferred first, and
        # only the first that passes counts
        out = stage.run(ctx, found)
        if first:
            passed, refused = gate.first(ctx, out.candidates)
            if not refused:
                return replace(out, candidates=passed)
        else:
            passed = gate.admit(ctx, out.candidates)
            if len(passed) == len(out.candidates):
                return out
            refused = [c for c in out.candidates if all(c is not k for k in passed)]
        bad = sum(len(gate.failing(ctx, c.path)) for c in refused)
        what = "the reference passed the sampled checks" if stage is stages.kept else out.note
        note = f"{what}; the gate refused {len(refused)} {stage.name} path(s) ({bad} motion(s) not certified)"
        if stage is stages.kept and ctx.violation is not None:
            # the reference's motions that failed are its invalid stretches now
            ctx.violation = ctx.violation.refuse(gate.failing(ctx, ctx.ref.states))
        if not passed and stage is not stages.kept and ctx.checker.gate == "certified":
            # sampling missed what certification found: this stage again with every
            # motion certified (the later stages sample, and the gate certifies theirs)
            sampled, ctx.checker = ctx.checker, ctx.checker.certifying()
            again = stage.run(ctx, found)
            ctx.checker = sampled
            passed = gate.first(ctx, again.candidates)[0] if first else gate.admit(ctx, again.candidates)
            note += f"; again with every motion certified: {again.note}" if again.note else ""
            return replace(out, candidates=passed, note=note, time_s=out.time_s + again.time_s)
        return replace(out, candidates=passed, note=note)

    kept = run(stages.kept, ())
    if kept.candidates:
        path, method, reason = kept.candidates[0].path, kept.candidates[0].name, kept.note
    else:
        assert ctx.violation is not None
        violation = ctx.violation
        reason = f"{len(violation.stretches)} invalid stretch(es) of the reference ({violation.violated_states} states)"
        if kept.note:
            reason = f"{kept.note}; {reason}"
        cands: list[Candidate] = []
        notes: list[str] = []
        for i, stage in enumerate(stages.candidates):
            if i and ctx.expired():
                continue
            out = run(stage, tuple(cands))
            cands.extend(out.candidates)
            if out.note:
                notes.append(out.note)
        if cands:
            bound, floor = settings.cost_bound, cs.path_length(ref.states)
            # deviations only of the candidates within the bound: the others cannot win
            limit = cost_limit([c.cost for c in cands], bound, floor)
            cands = [replace(c, deviation=_deviation(ctx, c.path) if c.cost <= limit else math.inf) for c in cands]
            best, margin = choose(cands, bound, floor)
            win = cands[best]
            path, method, rank, deviation = win.path, win.name, win.rank, win.deviation
            cheapest = max(min(c.cost for c in cands), floor)
            summaries = tuple(c.summary(cheapest, bound) for c in cands)
            listing = ", ".join(f"{c.name} (cost {c.cost:.3f}, deviation {c.deviation:.3f})" for c in cands)
            reason = f"{reason}; {'; '.join(notes)}; chose {win.name} of {listing}"
        else:
            reason = f"{reason}; {'; '.join(notes)}"
    if path is None and stages.fallback is not None:
        out = run(stages.fallback, ())
        if out.candidates:
            path, method = out.candidates[0].path, out.candidates[0].name
        reason = f"{reason}; {out.note}"
    shorten_s = 0.0
    if path is not None:
        chosen = (Candidate(method, path, cs.path_length(path), deviation, rank),)
        out = run(stages.shorten, chosen, first=True)  # a refused shortening runs again certified
        shorten_s = out.time_s
        # a shortened path the gate refuses twice leaves the unshortened one
        if out.candidates:
            path, deviation = out.candidates[0].path, out.candidates[0].deviation
        if out.note:
            reason = f"{reason}; {out.note}"
    shortcut_s, shortcuts = 0.0, 0
    if path is not None:
        out = run(stages.shortcut, (Candidate(method, path, cs.path_length(path), deviation, rank),))
        shortcut_s = out.time_s
        if out.candidates:
            shortcuts = out.taken
            path, deviation = out.candidates[0].path, math.nan  # measured again on the returned path
            reason = f"{reason}; {out.note}"
        elif out.taken:
            reason = f"{reason}; {out.note}; the unshortened path is returned"
    verified = path is not None and (
        checker.are_valid(path).all() if method != "fallback" else checker.path_valid(path)
    )
    if path is not None and not verified:
        reason = f"{reason}; the {method} path failed the final validity check"
        path, method = None, "failed"
    if path is not None and math.isnan(deviation):
        deviation = _deviation(ctx, path)
    elapsed = time.perf_counter() - t0
    checks = checker.stats.states - checks0
    ctx.checker = checker  # the census counts with the stages' own checks
    final = ctx.violation
    assert final is not None

    valid, census_t, m_valid = -1, 0.0, 0
    if census_paths and len(ranked):
        tc = time.perf_counter()
        valid, m_valid = census(ctx, ranked)
        census_t = time.perf_counter() - tc
    n = len(ranked)
    feasible = valid >= 0 and (n - (n - valid)) > (n - valid)
    if path is None:
        path = np.zeros((0, cs.dim))
        method = "failed"
    r = max(len(path) - 2, 1) if len(path) else 1
    logb = theorem1_log_bound(m_valid, r) if m_valid else -math.inf
    bound_value = math.exp(logb) if math.isfinite(logb) else 0.0
    return RecoveryResult(
        method=method,
        reason=reason,
        path=path,
        reduced_path=cs.project(path),
        joint_names=cs.free_joints,
        cost=cs.path_length(path) if len(path) else math.inf,
        nodes=len(path),
        reconfigurations=len(path) - len(ref.states) if len(path) else 0,
        ranked_paths=n,
        valid_paths=valid,
        path_rank=rank if method == "ranked" else -1,
        time_s=elapsed,
        checks=checks,
        mpv_bound=bound_value,
        mpv_log10_bound=logb / math.log(10) if math.isfinite(logb) else -math.inf,
        feasible=bool(feasible),
        census_time_s=census_t,
        attempts=ctx.attempts,
        deviation=deviation if len(path) else math.nan,
        frechet=frechet(cs, path, ref.rest, checker.resolution) if len(path) else math.nan,
        kept_fraction=ref.kept_fraction(cs, path),
        violated_stretches=len(final.stretches),
        violated_states=final.violated_states,
        candidates=summaries,
        margin=margin,
        reference=ref.rest,
        shortcuts=shortcuts if len(path) else 0,
        shortcut_time_s=shortcut_s,
        shorten_time_s=shorten_s,
        proof=gate.proof if len(path) else "",
        certified_motions=gate.motions,
        certify_time_s=gate.time_s,
        gate_rejected=tuple(gate.rejected),
    )
