"""Recovery (Algorithm 2 with minimal violation) as stages over one shared context.

:func:`recover` opens a :class:`RecoveryContext` (the query's ends, the reference and
its check, the roadmap's marks, the checker, the settings and the :class:`Deadline`)
and runs the stages behind one interface (:class:`Stage`): ``kept``
(:mod:`.kept`), ``local`` (:mod:`.local`, with the detours of :mod:`.detours` and the
lazy search of :mod:`.lazy`), ``ranked`` (:mod:`.ranked`), ``repaired``
(:mod:`.repaired`), the choice among their candidates (:mod:`.selection`), ``fallback``
(:mod:`.fallback`) and ``shortcut`` (:mod:`.shortcut`). Distances between a path and
the reference are in :mod:`mpv_planner.planning.distances` (shared with the
rank-time path shortening), repeated states in :mod:`.dedup`.
"""

from mpv_planner.planning.recovery.context import RecoveryContext
from mpv_planner.planning.recovery.deadline import Deadline
from mpv_planner.planning.recovery.ranked import RankedSet
from mpv_planner.planning.recovery.recover import Stages, recover, theorem1_log_bound
from mpv_planner.planning.recovery.result import METHODS, RecoveryResult
from mpv_planner.planning.recovery.selection import Candidate, choose
from mpv_planner.planning.recovery.shortcut import ShortcutResult, random_shortcut
from mpv_planner.planning.recovery.stage import Stage, StageOutcome

__all__ = [
    "METHODS",
    "Candidate",
    "Deadline",
    "RankedSet",
    "RecoveryContext",
    "RecoveryResult",
    "ShortcutResult",
    "Stage",
    "StageOutcome",
    "Stages",
    "choose",
    "random_shortcut",
    "recover",
    "theorem1_log_bound",
]
