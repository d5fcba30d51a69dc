"""The gate every path of a recovery passes before it may be returned: certified motions.

The stages validate motions as the checker's ``motion_check`` says (by default sampled:
states at most ``r`` apart and the midpoints between them, which a thin obstacle
between two of those states escapes). With the checker's ``gate="certified"``
(:attr:`~mpv_planner.model.settings.CheckerSettings.gate`, the default), every motion
of every path a stage offers (``kept``, ``local``, ``ranked``, ``repaired``,
``fallback`` and the shortcut pass's) is certified free at every configuration on it
(:meth:`~mpv_planner.collision.checker.CollisionChecker.certify`) before the path
counts as a candidate; a path with a motion that is not certified is dropped as if it
were invalid, and the motions that failed are marked ``INVALID`` where they are
roadmap edges, so that the stages after it do not offer them again. A stage all of
whose paths it refuses runs again with every motion certified
(:func:`~mpv_planner.planning.recovery.recover.recover`); the stages after it sample.
With ``motion_check="certified"`` every motion was certified when it was validated:
the gate adds no second pass.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np

from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.reference import match_nodes
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.roadmap import INVALID

__all__ = ["Gate"]


class Gate:
    """The gate of one recovery query: which check a path must pass, and what it did.

    Args:
        kind: ``"certified"`` (certify every motion) or ``"sampled"`` (let every path pass:
            it passed the stages' own checks), as :attr:`CollisionChecker.gate` says.
        proof: what a path that passes is proven by (:attr:`CollisionChecker.proof`).

    Each distinct motion is certified once per query (kept by its end states), so
    candidates that share most of their motions with the reference cost only their new
    ones.
    """

    def __init__(self, kind: str, proof: str) -> None:
        self.kind = kind
        self.proof = proof
        self.motions = 0
        """Motions certified by the gate (each distinct motion once)."""
        self.time_s = 0.0
        """Wall time of its certification [s]."""
        self.rejected: list[str] = []
        """Methods whose path it refused, in order."""
        self._known: dict[bytes, bool] = {}

    @property
    def certifies(self) -> bool:
        """Whether the gate certifies motions (else every path passes)."""
        return self.kind == "certified"

    def admit(self, ctx: RecoveryContext, candidates: Sequence[Candidate]) -> tuple[Candidate, ...]:
        """The candidates whose every motion is certified, in order; the others are counted
        in :attr:`rejected` and their failing motions marked ``INVALID`` where they are
        roadmap edges.

        Notes:
            One batch of the motions not certified before in this query: O(new motions
            times certification's states per motion).
        """
        if not self.certifies:
            return tuple(candidates)
        out = []
        for c in candidates:
            bad = self.failing(ctx, c.path)
            if bad.size:
                self.rejected.append(c.name)
                self._mark(ctx, c.path, bad)
            else:
                out.append(c)
        return tuple(out)

    def first(
        self, ctx: RecoveryContext, candidates: Sequence[Candidate]
    ) -> tuple[tuple[Candidate, ...], list[Candidate]]:
        """``(passed, refused)``: the first of ``candidates`` (in order of preference)
        whose every motion is certified (none when none is), and those refused before
        it, counted and marked as :meth:`admit` does; the ones after it are not certified."""
        if not self.certifies:
            return tuple(candidates[:1]), []
        refused: list[Candidate] = []
        for c in candidates:
            bad = self.failing(ctx, c.path)
            if not bad.size:
                return (c,), refused
            self.rejected.append(c.name)
            self._mark(ctx, c.path, bad)
            refused.append(c)
        return (), refused

    def failing(self, ctx: RecoveryContext, path: np.ndarray) -> np.ndarray:
        """Indices of the motions ``path[i] -> path[i + 1]`` that are not certified."""
        X = np.atleast_2d(np.asarray(path, dtype=float))
        if len(X) < 2:
            return np.zeros(0, dtype=np.int64)
        keys = [X[i : i + 2].tobytes() for i in range(len(X) - 1)]
        todo = [i for i, k in enumerate(keys) if k not in self._known]
        if todo:
            t0 = time.perf_counter()
            idx = np.array(todo)
            ok = ctx.checker.certify(X[idx], X[idx + 1], ends_known_valid=True)
            self.time_s += time.perf_counter() - t0
            self.motions += len(todo)
            for i, v in zip(todo, ok.tolist(), strict=True):
                self._known[keys[i]] = bool(v)
        return np.array([i for i, k in enumerate(keys) if not self._known[k]], dtype=np.int64)

    def _mark(self, ctx: RecoveryContext, path: np.ndarray, bad: np.ndarray) -> None:
        """Mark the failing motions that are roadmap edges ``INVALID``."""
        rm = ctx.roadmap
        if rm.n_edges == 0:
            return
        ends = np.unique(np.r_[bad, bad + 1])
        nodes = np.full(len(path), -1, dtype=np.int64)
        nodes[ends] = match_nodes(ctx.cspace, ctx.P, np.asarray(path, dtype=float)[ends])
        lookup = rm.edge_lookup()
        for i in bad.tolist():
            e = lookup.get((int(nodes[i]), int(nodes[i + 1])), -1) if nodes[i] >= 0 and nodes[i + 1] >= 0 else -1
            if e >= 0:
                rm.edge_mark[e] = INVALID
