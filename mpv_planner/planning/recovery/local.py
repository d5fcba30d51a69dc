"""Local repair: the reference with each invalid stretch replaced by a detour close to it.

For each invalid stretch of the reference (:class:`~mpv_planner.planning.recovery.reference.Violation`)
a detour is searched through the roadmap from the last valid reference state before
the stretch to the first valid one after it (:func:`~mpv_planner.planning.recovery.lazy.lazy_route`,
edges weighted by their length plus a penalty for their distance from the reference).
When no detour exists, the re-join points are widened along the reference (1, 2, 4, ...
states each way, merging with neighbouring stretches) until one does or the whole
reference has been replaced. The rest of the reference is kept as it is. Every detour
is shortened before it is spliced in (:func:`~mpv_planner.planning.vertex_reduction.shorten_detour`:
the vertices it does not need dropped, no farther from the reference).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from mpv_planner.planning.distances import distance_to_polyline
from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.dedup import merge_repeats
from mpv_planner.planning.recovery.detours import BEND_SHARE, bend, pull
from mpv_planner.planning.recovery.lazy import lazy_route
from mpv_planner.planning.recovery.reference import Reference
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome
from mpv_planner.planning.vertex_reduction import shorten_detour

__all__ = ["LocalStage", "greedy_shortcut", "local_repair", "node_offsets"]

_PLAN_TIME = 0.2
"""Time budget of the complete planner for one stretch's detour [s]."""
_PLAN_RANGE_STEPS = 10
"""Tree extension length of that planner, in checker resolutions."""


def greedy_shortcut(ctx: RecoveryContext, X: np.ndarray) -> np.ndarray:
    """Greedy validated shortcuts of the path ``X``: from each kept state, the farthest
    later state reachable by one valid motion (at the resolution and the midpoints).

    Notes:
        One batch of motions per kept state: O(k) batches for k states. A shortcut
        replaces a polyline by the straight motion between two of its states.
    """
    out = [X[0]]
    i = 0
    while i < len(X) - 1:
        if ctx.expired():
            return np.vstack([np.array(out), X[i + 1 :]])
        js = np.arange(len(X) - 1, i + 1, -1)
        cand = js[ctx.checker.motions_valid(np.repeat(X[i][None], js.size, axis=0), X[js], ends_known_valid=True)]
        if cand.size:
            cand = cand[ctx.checker.midpoints_valid(np.repeat(X[i][None], cand.size, axis=0), X[cand])]
        i = int(cand[0]) if cand.size else i + 1
        out.append(X[i])
    return np.array(out)


def _planned(ctx: RecoveryContext, ya: np.ndarray, yb: np.ndarray, seed: int) -> np.ndarray | None:
    """A detour ``ya -> yb`` by the complete planner (RRTConnect at a range of a few
    checker resolutions, at most ``_PLAN_TIME`` seconds), shortcut; None when it finds none."""
    from mpv_planner.ompl.bridge import plan

    budget = ctx.deadline.budget(_PLAN_TIME)
    if budget <= 0:
        return None
    step = _PLAN_RANGE_STEPS * ctx.checker.resolution
    res = plan(ctx.checker, ya, yb, planner="RRTConnect", time_limit=budget, seed=seed, range=step)
    if not res.success:
        return None
    X = merge_repeats(ctx.cspace, ctx.cspace.constrain(res.path))
    if len(X) > 1 and not ctx.checker.midpoints_valid(X[:-1], X[1:]).all():
        return None
    return greedy_shortcut(ctx, X)


def node_offsets(ctx: RecoveryContext, ref: Reference) -> np.ndarray:
    """(N,) distance of every projected roadmap node from the reference polyline [rad]."""
    return distance_to_polyline(ctx.cspace, ctx.P, ref.states)


def local_repair(
    ctx: RecoveryContext, *, offsets: Callable[[], np.ndarray], max_cost: float = math.inf
) -> tuple[np.ndarray | None, str, int, np.ndarray | None]:
    """The reference with every invalid stretch replaced by a detour.

    The context gives the reference and its check, the roadmap nodes a detour may use
    (not the travelled part), the detour penalty [1/rad] and whether to try bends
    (:func:`~mpv_planner.planning.recovery.detours.bend`: a stretch's invalid part
    shifted off the obstacle, before the roadmap is searched) and planned detours (when
    no bend serves, the complete planner between the same re-join points,
    :func:`_planned`, and every detour pulled towards the stretch it replaces,
    :func:`~mpv_planner.planning.recovery.detours.pull`).

    Args:
        ctx: the recovery context, opened.
        offsets: returns :func:`node_offsets` of the reference (called once, when a
            roadmap detour is first searched).
        max_cost: the cost the repaired reference should stay within [rad]: each of the
            k stretches' pulled detours may be longer than the stretch (or than the
            unpulled detour) by at most 1/k of what the reference leaves of it.

    Returns:
        ``(path, reason, widenings, within)``: the repaired path (None when no detour
        exists even around the whole reference, or time ran out), why, how many times a
        re-join point was moved, and the repaired path with each detour pulled only as
        far as ``max_cost`` allows (the same as ``path`` when that limit never bound;
        None with ``path``).

    Notes:
        One :func:`lazy_route` per stretch and widening: O(log m) searches per stretch
        at worst for m reference states. Reference states other than the two re-join
        points are not offered to a detour, so the path never passes a reference state
        twice. Paper: Definition 1 (keep the reference's vertices where they are valid).
    """
    ref, violation, allowed = ctx.ref, ctx.violation, ctx.allowed
    assert violation is not None  # set by RecoveryContext.open
    penalty = ctx.settings.detour_penalty
    bends, plan_detours = ctx.settings.bends, ctx.settings.planned_detours
    Y, nodes = ref.states, ref.nodes
    m = len(Y)
    total = ctx.cspace.path_length(Y)
    node_off: np.ndarray | None = None
    pending = list(violation.stretches)
    slack = max(0.0, max_cost - total) / max(1, len(pending)) if math.isfinite(max_cost) else math.inf
    done: list[tuple[int, int, np.ndarray, np.ndarray]] = []
    widenings = 0
    while pending:
        a, b = pending.pop(0)
        step = 1
        why = ""
        while True:
            ok = allowed.copy()
            outside = nodes[np.r_[0:a, b + 1 : m]]
            ok[outside[outside >= 0]] = False
            for end in (a, b):
                if nodes[end] >= 0:
                    ok[nodes[end]] = True
            # a bend only where the stretch is a minor part of the reference: a stretch
            # that long is rarely bent off its obstacles by one shift, and the batch of
            # trial motions costs about as much as the roadmap search
            short = ctx.cspace.path_length(Y[a : b + 1]) <= BEND_SHARE * total
            path = bend(ctx, Y, a, b, seed=a * 7919 + b) if bends and short else None
            if path is not None:
                path = shorten_detour(path, ctx.checker, Y[a : b + 1], Y, stop=ctx.expired)
                done.append((a, b, path, path))
                break
            if path is None:
                if node_off is None:
                    node_off = offsets()
                ends_off = distance_to_polyline(ctx.cspace, Y[[a, b]], Y)
                path, why = lazy_route(
                    ctx,
                    Y[a],
                    Y[b],
                    allowed=ok,
                    penalty=penalty,
                    node_offset=node_off,
                    offset_a=ends_off[0],
                    offset_b=ends_off[1],
                )
            if path is None and step == 1 and plan_detours and not ctx.expired():
                # no roadmap detour: the complete planner between the same re-join points
                path = _planned(ctx, Y[a], Y[b], seed=a * 7919 + b)
            if path is not None:
                alt = path
                if plan_detours:
                    stretch = Y[a : b + 1]
                    path, alt = pull(ctx, path, stretch, max_length=ctx.cspace.path_length(stretch) + slack)
                # without the vertices it does not need (the subdivision of the pull among them)
                reduced = shorten_detour(path, ctx.checker, Y[a : b + 1], Y, stop=ctx.expired)
                alt = reduced if alt is path else shorten_detour(alt, ctx.checker, Y[a : b + 1], Y, stop=ctx.expired)
                done.append((a, b, reduced, alt))
                break
            if ctx.expired() or (a == 0 and b == m - 1):
                return None, f"no detour for reference states {a}..{b}: {why}", widenings, None
            # widen both re-join points, merging the stretches and detours they reach
            widenings += 1
            a, b = max(0, a - step), min(m - 1, b + step)
            step *= 2
            while done and a <= done[-1][1]:
                a = min(a, done.pop()[0])
            while pending and pending[0][0] <= b:
                b = max(b, pending.pop(0)[1])

    def assemble(bounded: bool) -> np.ndarray:
        parts: list[np.ndarray] = []
        prev = 0
        for a, b, pulled, within in done:
            parts.append(Y[prev:a])
            parts.append(within if bounded else pulled)
            prev = b + 1
        parts.append(Y[prev:])
        return np.vstack([p for p in parts if len(p)])

    return (
        assemble(False),
        f"{len(violation.stretches)} invalid stretch(es) of the reference replaced by {len(done)} detour(s)",
        widenings,
        assemble(True),
    )


class LocalStage:
    """The reference with each invalid stretch replaced by a detour close to it
    (:func:`local_repair`), and a second ``local`` candidate when pulling the detours
    towards a winding reference made them longer than the reference's cost bound
    allows: the same detours pulled only as far as keeps it.

    Notes:
        One lazy search per invalid stretch (more when its re-join points widen), A*
        over the roadmap, O(E log N) per round.
    """

    name = "local"

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate] = ()) -> StageOutcome:
        """The repaired reference (one or two candidates), and why."""
        cs = ctx.cspace
        local, why, _, within = local_repair(
            ctx,
            offsets=lambda: node_offsets(ctx, ctx.ref),
            max_cost=ctx.settings.cost_bound * cs.path_length(ctx.ref.states),
        )
        note = f"local: {why}"
        if local is None:
            return StageOutcome((), note)
        out = [Candidate(self.name, local, cs.path_length(local), math.nan)]
        if within is not None and within is not local and not np.array_equal(within, local):
            # the detours pulled only as far as keeps the reference's cost bound: in
            # the choice when the fully pulled ones are too long
            out.append(Candidate(self.name, within, cs.path_length(within), math.nan))
        return StageOutcome(tuple(out), note)
