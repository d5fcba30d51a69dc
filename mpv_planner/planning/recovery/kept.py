"""The ``kept`` stage: the reference itself, when every state and motion of it is valid."""

from __future__ import annotations

import math
from collections.abc import Sequence

from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.selection import Candidate
from mpv_planner.planning.recovery.stage import StageOutcome

__all__ = ["KeptStage"]


class KeptStage:
    """The reference, when its check (:attr:`RecoveryContext.violation`) found no invalid stretch.

    Notes:
        O(1): the reference was checked once, in batches, when the context was opened.
    """

    name = "kept"

    def run(self, ctx: RecoveryContext, found: Sequence[Candidate] = ()) -> StageOutcome:
        """The reference's states as the one candidate, or nothing when a stretch is invalid."""
        if ctx.violation is None or ctx.violation.stretches:
            return StageOutcome()
        states = ctx.ref.states
        return StageOutcome(
            (Candidate(self.name, states, ctx.cspace.path_length(states), math.nan),),
            "the reference is valid in the changed C-space",
        )
