"""Running one OMPL query: the planners by name, their problem definition, the solve
and the simplification, OMPL's log level and seed.

:func:`solve` takes the validity callbacks (:mod:`.validity`), the bounds and the
start and goal states of a query in the reduced space, runs the named planner and
returns the raw path; every OMPL object is local and released on return.

Notes:
    OMPL 2.0.1 Python API facts this module relies on (verified):

    * ``si.allocState()`` returns a state owned by Python (freed with the wrapper; do
      NOT call ``si.freeState`` on it: double free). ``space.allocState()`` leaks.
    * ``ou.RNG.setSeed`` re-seeds the global seed generator even after random numbers
      were drawn (OMPL logs an error, which we silence around the call). Each planner,
      sampler and simplifier creates its RNGs after the call, so a seeded call is
      reproducible whenever the planner stops on a solution rather than on the clock.
    * BITstar's ``getPlannerData`` leaks a reference cycle that keeps the
      ``SpaceInformation`` alive (nanobind reports it at exit), and AORRTC restarts
      its search so its planner data is usually empty. For both, ``tree_nodes`` is the
      number of states our validity checker accepted (their samples) instead.
    * AORRTC returns ``INVALID_GOAL`` ("zero-length path") when the straight line
      start -> goal is valid, and ignores cost thresholds; the bridge therefore
      returns a valid straight line directly (for every planner) and :func:`solve`
      stops optimal planners at their first solution with both a cost threshold and an
      exact-solution termination condition.
    * PRM and PRMstar check goal states beyond the first in a second C++ thread while
      holding their graph mutex; our Python callbacks then need the GIL the planning
      thread holds while it waits for that mutex: a deadlock. They get only the
      shorter-arc goal (:data:`SINGLE_GOAL`: they cannot cross the seam of a continuous
      joint); the first goal is added on the calling thread, which is safe.
    * Every OMPL object of a query is released before :func:`solve` returns, so no
      nanobind leak warning is printed at interpreter exit.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from mpv_planner.errors import PlanningError, unknown_name
from mpv_planner.ompl.validity import ValidityCallbacks, space_information

__all__ = [
    "PLANNERS",
    "OPTIMAL_PLANNERS",
    "SINGLE_GOAL",
    "STATUS_SOLVED",
    "STATUS_DNF",
    "STATUS_INVALID",
    "set_log_level",
    "seed_ompl",
    "solve",
]

_CANDIDATES = (
    "RRTConnect",
    "RRT",
    "PRM",
    "PRMstar",
    "RRTstar",
    "InformedRRTstar",
    "SORRTstar",
    "AORRTC",
    "BITstar",
    "ABITstar",
    "AITstar",
    "EITstar",
    "KPIECE1",
    "BKPIECE1",
    "LBKPIECE1",
    "EST",
    "BiEST",
    "ProjEST",
    "SBL",
    "STRIDE",
    "FMT",
    "BFMT",
    "LazyPRM",
    "LazyPRMstar",
    "LazyRRT",
    "TRRT",
    "BiTRRT",
)

PLANNERS: tuple[str, ...] = tuple(n for n in _CANDIDATES if isinstance(getattr(og, n, None), type))
"""OMPL geometric planners available in the installed bindings (checked at import)."""

OPTIMAL_PLANNERS: frozenset[str] = frozenset(
    n
    for n in (
        "PRMstar",
        "RRTstar",
        "InformedRRTstar",
        "SORRTstar",
        "AORRTC",
        "BITstar",
        "ABITstar",
        "AITstar",
        "EITstar",
        "FMT",
        "BFMT",
        "LazyPRMstar",
    )
    if n in PLANNERS
)
"""Asymptotically optimal planners among :data:`PLANNERS` (path-length objective)."""

_NO_PLANNER_DATA = frozenset({"BITstar", "AORRTC"})
"""Planners whose vertex count is taken from accepted states (see module notes)."""

SINGLE_GOAL = frozenset({"PRM", "PRMstar", "LazyPRM", "LazyPRMstar"})
"""Planners that check extra goal states in a second thread (deadlock with Python callbacks)."""

STATUS_SOLVED = "solved"
"""Status of a successful plan."""
STATUS_DNF = "DNF"
"""Status when no exact solution was found within the time limit (approximate ones included)."""
STATUS_INVALID = "invalid"
"""Status when the planner's path failed our final ``path_valid`` verification."""

_LOG_LEVELS = {
    "debug": ou.LOG_DEBUG,
    "info": ou.LOG_INFO,
    "warn": ou.LOG_WARN,
    "error": ou.LOG_ERROR,
    "none": ou.LOG_NONE,
}


def set_log_level(level: str = "error") -> None:
    """Set OMPL's console log level.

    Args:
        level: one of ``debug``, ``info``, ``warn``, ``error``, ``none``.

    Raises:
        PlanningError: an unknown level name.

    Notes:
        OMPL's log level is process-wide. Importing this module sets ``error``: OMPL's
        Info/Debug output stays off the console, and so do its warnings, which the
        :class:`PlanResult` reports in its own terms (and some of which our fast-failing
        checks after the time limit provoke, e.g. "Solution path may slightly touch on
        an invalid region" from AORRTC's internal simplifier).
    """
    key = str(level).lower()
    if key not in _LOG_LEVELS:
        raise PlanningError(unknown_name("log level", level, list(_LOG_LEVELS)))
    ou.setLogLevel(_LOG_LEVELS[key])


set_log_level("error")


def seed_ompl(seed: int) -> None:
    """Seed OMPL's global seed generator (``ou.RNG.setSeed``), quietly.

    Args:
        seed: a non-negative integer; mapped to OMPL's non-zero 32-bit seed range.

    Notes:
        OMPL logs an error when the seed is changed after random numbers were drawn,
        but still re-seeds its seed generator, from which every RNG created afterwards
        takes its seed. Planners, samplers and simplifiers of a :func:`solve` call are
        created after this call, so per-call seeds are reproducible for planners that
        stop on a solution; planners that stop on the clock differ run to run anyway.
    """
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % 4294967295 + 1)
    finally:
        ou.setLogLevel(level)


def solve(
    cb: ValidityCallbacks,
    lo: np.ndarray,
    hi: np.ndarray,
    starts: np.ndarray,
    goals: np.ndarray,
    name: str,
    *,
    time_limit: float,
    simplify: bool,
    objective: bool,
    stop_at_first: bool,
    step: float | None,
    resolution: float,
) -> tuple[np.ndarray | None, str, int, str]:
    """Run one OMPL query from any of ``starts`` to any of ``goals`` ((k, d) each).

    Args:
        cb: the query's validity callbacks (their ``deadline`` is set while OMPL runs).
        lo, hi: (d,) bounds of the reduced (unrolled) space.
        starts, goals: (k, d) start states and the states of the goal region.
        name: a planner of :data:`PLANNERS`.
        time_limit: planning time budget [s], and the simplifier's again.
        simplify: shorten the solution with OMPL's ``PathSimplifier.simplify``.
        objective: give the problem a path-length objective.
        stop_at_first: stop optimal planners at their first exact solution.
        step: the planner's range [rad] (``setRange``), or None for OMPL's default.
        resolution: the longest valid segment [rad] (:func:`~.validity.space_information`).

    Returns:
        ``(raw, status, tree_nodes, message)``: the solution's states (None without an
        exact solution), :data:`STATUS_SOLVED`, :data:`STATUS_DNF` or OMPL's status in
        lower case, the vertices of the planner's tree or roadmap, and a message.
    """
    d = cb.dim
    space, bounds, si, mv = space_information(cb, lo, hi, resolution)
    pdef = ob.ProblemDefinition(si)
    for q in np.atleast_2d(starts):  # the problem definition keeps copies
        s = si.allocState()
        for i in range(d):
            s[i] = float(q[i])
        pdef.addStartState(s)
        del s
    goal = ob.GoalStates(si)
    for q in goals:
        g = si.allocState()
        for i in range(d):
            g[i] = float(q[i])
        goal.addState(g)
        del g
    pdef.setGoal(goal)
    obj = None
    if objective:
        obj = ob.PathLengthOptimizationObjective(si)
        if stop_at_first:
            obj.setCostThreshold(ob.Cost(sys.float_info.max))
        pdef.setOptimizationObjective(obj)
    p = getattr(og, name)(si)
    if step is not None and hasattr(p, "setRange"):
        p.setRange(float(step))
    p.setProblemDefinition(pdef)
    p.setup()
    ptc = ob.timedPlannerTerminationCondition(time_limit)
    if stop_at_first:
        ptc = ob.plannerOrTerminationCondition(ptc, ob.exactSolnPlannerTerminationCondition(pdef))
    cb.deadline = time.perf_counter() + time_limit
    status = p.solve(ptc)
    cb.deadline = math.inf
    kind = status.getStatus()
    raw = None
    message = ""
    if kind == ob.PlannerStatus.EXACT_SOLUTION and pdef.hasExactSolution() and cb.error is None:
        path = pdef.getSolutionPath()
        if simplify:
            ps = og.PathSimplifier(si)
            cb.deadline = time.perf_counter() + time_limit
            ps.simplify(path, time_limit)
            cb.deadline = math.inf
            del ps
        raw = np.array([cb.values(path.getState(i)) for i in range(path.getStateCount())], dtype=float).reshape(-1, d)
        del path
        text = STATUS_SOLVED
    elif (
        kind in (ob.PlannerStatus.TIMEOUT, ob.PlannerStatus.APPROXIMATE_SOLUTION, ob.PlannerStatus.EXACT_SOLUTION)
        or cb.timed_out
    ):  # e.g. INVALID_START when even the start check came too late
        text = STATUS_DNF
        message = f"no exact solution within {time_limit} s" + (
            " (approximate solution discarded)" if kind == ob.PlannerStatus.APPROXIMATE_SOLUTION else ""
        )
    else:
        text = kind.name.lower()
        message = f"OMPL status {status.asString()}"
    if name in _NO_PLANNER_DATA:
        tree_nodes = cb.accepted
    else:
        pd = ob.PlannerData(si)
        p.getPlannerData(pd)
        tree_nodes = int(pd.numVertices())
        del pd
    del ptc, status, p, obj, goal, pdef, mv, si, space, bounds
    return raw, text, tree_nodes, message
