"""The one interface of the stages of a recovery.

A stage reads the :class:`~mpv_planner.planning.recovery.context.RecoveryContext` and
the candidates found so far and offers valid paths: ``kept`` (the reference itself),
``local`` (the reference with detours), ``ranked`` (a surviving ranked path),
``repaired`` (the shortest path through the masked roadmap), ``fallback`` (a complete
planner) and ``shortcut`` (the chosen path, shortened). :func:`~mpv_planner.planning.recovery.recover.recover`
runs them in that order and chooses among their candidates
(:mod:`mpv_planner.planning.recovery.selection`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.selection import Candidate

__all__ = ["Stage", "StageOutcome"]


@dataclass(frozen=True)
class StageOutcome:
    """What one stage found."""

    candidates: tuple[Candidate, ...] = ()
    """Valid paths the stage offers (none when it found none)."""
    note: str = ""
    """What the stage did, for the recovery's reason; empty when it did not run."""
    taken: int = 0
    """Changes the stage made to the path it was given (shortcuts taken); 0 for the others."""
    time_s: float = 0.0
    """Wall time of the stage when it is reported on its own (the shortcut pass) [s]."""


class Stage(Protocol):
    """A stage of a recovery."""

    name: str
    """The method name of the paths it offers (:data:`~mpv_planner.planning.recovery.result.METHODS`)."""

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate]) -> StageOutcome:
        """The stage's paths, given the context and the candidates found before it."""
        ...
