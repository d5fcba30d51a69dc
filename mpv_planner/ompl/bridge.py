"""OMPL geometric planners in the reduced C-space, validated by our checker.

:func:`plan` solves one start -> goal query with an OMPL planner chosen by name, in
the *reduced* configuration space of the checker's :class:`ConfigurationSpace`
(locked joints removed, restricted ranges as bounds); :func:`plan_between` plans from
any of several start states to any of several goal states. OMPL never decides
validity itself: the state validity checker and the motion validator are ours
(:mod:`.validity`), so a path OMPL returns is valid at our checker's resolution.

The parts, each a module of this package:

* :mod:`.unrolled`: the space OMPL plans in, continuous joints unrolled, and the cut
  points that make the checker's wrapped interpolation follow OMPL's straight lines;
* :mod:`.validity`: the ``SpaceInformation`` of a query with our state and motion
  checks;
* :mod:`.solve`: the planners by name, the problem definition, the run and the
  simplification, OMPL's log level and seed.

**Returned path** (this module): the cut points are inserted as waypoints (every
consecutive pair moves a continuous joint by < pi), continuous joints are wrapped back
to [-pi, pi) and the ends are the caller's start and goal (projected), so
:meth:`CollisionChecker.path_valid` checks exactly the motions that were checked. The
lifted path is verified with ``path_valid`` before it is returned; a failure is
reported as status ``"invalid"``, never as a success.
"""

from __future__ import annotations

import gc
import math
import time
from dataclasses import dataclass, field

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ConfigurationError, PlanningError, unknown_name
from mpv_planner.model.cspace import TWO_PI, ConfigurationSpace, wrap_angle
from mpv_planner.ompl.solve import (
    OPTIMAL_PLANNERS,
    PLANNERS,
    SINGLE_GOAL,
    STATUS_DNF,
    STATUS_INVALID,
    STATUS_SOLVED,
    seed_ompl,
    set_log_level,
    solve,
)
from mpv_planner.ompl.unrolled import MAX_CONTINUOUS_STEP, goal_representatives, split_motion, split_path
from mpv_planner.ompl.validity import ValidityCallbacks

__all__ = [
    "PLANNERS",
    "OPTIMAL_PLANNERS",
    "MAX_CONTINUOUS_STEP",
    "STATUS_SOLVED",
    "STATUS_DNF",
    "STATUS_INVALID",
    "PlanResult",
    "SeededPlan",
    "plan",
    "plan_between",
    "split_motion",
    "split_path",
    "goal_representatives",
    "endpoints",
    "set_log_level",
    "seed_ompl",
]


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Outcome of one planning query (OMPL via :func:`plan`, or a baseline).

    Attributes:
        success: True when ``path`` is a valid path from start to goal.
        path: (m, n_full) full configurations from start to goal; (0, n_full) on failure.
        reduced_path: (m, n_reduced) the same path over the free joints.
        time_s: wall-clock time of the whole call [s] (argument and start/goal checks,
            the straight-line test, planning and the final verification).
        planner: planner name.
        status: ``"solved"``, ``"DNF"``, ``"invalid"``, or OMPL's status in lower case.
        tree_nodes: vertices of the planner's tree or roadmap.
        cost: C-space length of ``path`` [rad]; ``inf`` on failure.
        checks: states our checker checked while planning (the straight-line test
            included; the final verification of the returned path not).
    """

    success: bool
    path: np.ndarray
    reduced_path: np.ndarray
    time_s: float
    planner: str
    status: str
    tree_nodes: int
    cost: float
    checks: int
    message: str = field(default="")
    """Human-readable detail (why it failed, which workaround applied)."""

    @classmethod
    def failed(
        cls,
        cspace: ConfigurationSpace,
        time_s: float,
        planner: str,
        status: str,
        tree_nodes: int,
        checks: int,
        message: str,
    ) -> PlanResult:
        """A failed query: empty paths of the C-space's widths, infinite cost."""
        return cls(
            False,
            np.zeros((0, cspace.dim)),
            np.zeros((0, cspace.reduced_dim)),
            time_s,
            planner,
            status,
            int(tree_nodes),
            math.inf,
            int(checks),
            message,
        )


# ---------------------------------------------------------------------------- plan
def check_time_seed(time_limit: float, seed: int | None) -> None:
    """A planner's time limit (a positive number of seconds) and seed (None or >= 0), else PlanningError."""
    if (
        isinstance(time_limit, bool)
        or not isinstance(time_limit, (int, float))
        or not math.isfinite(time_limit)
        or time_limit <= 0
    ):
        raise PlanningError(f"time_limit must be a positive number of seconds, got {time_limit!r}")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0):
        raise PlanningError(f"seed must be None or a non-negative integer, got {seed!r}")


def _check_args(planner: str, time_limit: float, seed: int | None, range: float | None) -> None:
    if planner not in PLANNERS:
        raise PlanningError(unknown_name("planner", planner, PLANNERS))
    check_time_seed(time_limit, seed)
    if range is not None and (
        isinstance(range, bool) or not isinstance(range, (int, float)) or not math.isfinite(range) or range <= 0
    ):
        raise PlanningError(f"range must be None or a positive number [rad], got {range!r}")


def endpoints(
    checker: CollisionChecker, start_full: np.ndarray, goal_full: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Start and goal projected into the checker's C-space (Eq. 1) and checked.

    Args:
        checker: checker of the (possibly changed) C-space.
        start_full, goal_full: (n_full,) full configurations.

    Returns:
        ``(start, goal)`` as full configurations with locked joints at their lock values.

    Raises:
        PlanningError: wrong shape or non-finite values, every joint locked, or a start
            or goal that is invalid in the C-space (the message says why).
    """
    cs = checker.cspace
    out = []
    for what, q in (("start", start_full), ("goal", goal_full)):
        try:
            arr = cs.check_full(q, what)
        except ConfigurationError as e:
            raise PlanningError(str(e)) from None
        if arr.ndim != 1:
            raise PlanningError(f"{what} must be one configuration of {cs.dim} values, got shape {arr.shape}")
        out.append(cs.constrain(arr))
    if cs.reduced_dim == 0:
        raise PlanningError(f"every planning joint is locked ({sorted(cs.locked)}); nothing to plan")
    for what, q in zip(("start", "goal"), out):
        if not checker.is_valid(q):
            raise PlanningError(f"{what} configuration {np.round(q, 6).tolist()} is invalid: {checker.explain(q)}")
    return out[0], out[1]


def _result(checker, planner, status, t0, checks0, tree_nodes, reduced=None, message="", checks=None) -> PlanResult:
    cs = checker.cspace
    if reduced is None:
        return PlanResult.failed(
            cs,
            time.perf_counter() - t0,
            planner,
            status,
            tree_nodes,
            checker.stats.states - checks0 if checks is None else checks,
            message,
        )
    path = cs.lift(reduced)
    return PlanResult(
        True,
        path,
        reduced,
        time.perf_counter() - t0,
        planner,
        status,
        int(tree_nodes),
        float(cs.path_length(path)),
        int(checker.stats.states - checks0 if checks is None else checks),
        message,
    )


def plan(
    checker: CollisionChecker,
    start_full: np.ndarray,
    goal_full: np.ndarray,
    planner: str = "RRTConnect",
    time_limit: float = 5.0,
    seed: int | None = None,
    simplify: bool = False,
    optimizing_objective: bool = True,
    stop_at_first: bool = False,
    range: float | None = None,
) -> PlanResult:
    """Plan start -> goal with an OMPL planner in the checker's reduced C-space.

    Args:
        checker: collision checker of the current (possibly changed) C-space; its
            C-space's locks and restricted ranges define the reduced space and bounds.
        start_full: (n_full,) start; projected (locked joints set to their lock values).
        goal_full: (n_full,) goal; projected likewise.
        planner: a name from :data:`PLANNERS`.
        time_limit: planning time budget [s].
        seed: seeds OMPL's RNGs for this call (see :func:`seed_ompl`); None leaves
            OMPL's generator as it is.
        simplify: shorten the solution with OMPL's ``PathSimplifier.simplify`` (checked
            by our checker), for at most another ``time_limit`` seconds.
        optimizing_objective: give the problem a path-length objective (used by the
            asymptotically optimal planners in :data:`OPTIMAL_PLANNERS`).
        stop_at_first: stop optimal planners at their first exact solution instead of
            refining it until the time limit (OMPL's default, and ours).
        range: maximum motion length of tree extensions [rad], for planners that have
            ``setRange``; OMPL's default (a fraction of the space extent) when None.

    Returns:
        A :class:`PlanResult`. ``success`` is True only for an exact solution whose
        lifted path passes :meth:`CollisionChecker.path_valid`; status ``"DNF"`` when
        no exact solution was found in time (approximate solutions count as DNF),
        ``"invalid"`` when verification failed.

    Raises:
        PlanningError: unknown planner (the message lists :data:`PLANNERS`), bad
            ``time_limit``/``seed``/``range``, start or goal of the wrong shape or
            invalid, every joint locked, or an exception raised by the checker inside
            an OMPL callback.

    Notes:
        A valid straight line start -> goal is returned at once (tree_nodes 0): the
        optimum of every planner, and AORRTC cannot handle it. Optimal planners run for
        the whole ``time_limit`` unless ``stop_at_first``. Once the time limit has
        passed, every further check inside OMPL fails at once, so an iteration that
        checks many motions (RRT* rewiring) ends quickly. Cost is the C-space length
        (continuous joints wrapped) of the returned path. Time per motion check is one
        batched checker call; time per state check is one Python callback.
    """
    t0 = time.perf_counter()
    _check_args(planner, time_limit, seed, range)
    start, goal = endpoints(checker, start_full, goal_full)
    cs = checker.cspace
    checks0 = checker.stats.states
    free = cs.free_index
    d = free.size
    continuous = cs.continuous[free].copy()
    wrap = continuous & np.array([cs.joint_names[i] not in cs.limited for i in free], dtype=bool)
    rs, rg = cs.project(start), cs.project(goal)
    lo, hi = cs.reduced_bounds()
    lo[wrap], hi[wrap] = rs[wrap] - TWO_PI, rs[wrap] + TWO_PI  # unrolled continuous joints
    goals = goal_representatives(rs, rg, wrap, 1 if planner in SINGLE_GOAL else 16)
    cb = ValidityCallbacks(checker, d, continuous)
    if cb.motion_ok(rs, goals[0]):
        reduced = split_path(np.stack([rs, goals[0]]), continuous)
        reduced[1:-1, wrap] = wrap_angle(reduced[1:-1, wrap])
        reduced[-1] = rg
        return _result(checker, planner, STATUS_SOLVED, t0, checks0, 0, reduced, "straight line is valid")
    if seed is not None:
        seed_ompl(int(seed))
    raw, status, tree_nodes, message = solve(
        cb,
        lo,
        hi,
        rs[None],
        goals,
        planner,
        time_limit=float(time_limit),
        simplify=bool(simplify),
        objective=bool(optimizing_objective),
        stop_at_first=bool(stop_at_first),
        step=range,
        resolution=checker.resolution,
    )
    gc.collect()
    if cb.error is not None:
        raise PlanningError(f"the collision checker failed inside OMPL ({planner}): {cb.error!r}") from cb.error
    checks = checker.stats.states - checks0
    if raw is None:
        return _result(checker, planner, status, t0, checks0, tree_nodes, None, message, checks)
    reduced = split_path(raw, continuous)
    reduced[1:-1, wrap] = wrap_angle(reduced[1:-1, wrap])
    reduced[0], reduced[-1] = rs, rg  # the caller's ends (the goal may be a full turn away in R^n)
    if not checker.path_valid(cs.lift(reduced)):
        return _result(
            checker,
            planner,
            STATUS_INVALID,
            t0,
            checks0,
            tree_nodes,
            None,
            "the planner's path failed path_valid at the checker's resolution",
            checks,
        )
    return _result(checker, planner, STATUS_SOLVED, t0, checks0, tree_nodes, reduced, message, checks)


@dataclass(frozen=True, eq=False)
class SeededPlan:
    """Outcome of :func:`plan_between`: a path between two of the seed states."""

    result: PlanResult
    """The plan; its path runs from ``starts[start_index]`` to ``goals[goal_index]``."""
    start_index: int
    """Row of ``starts`` the path leaves from (0: the query start); -1 on failure."""
    goal_index: int
    """Row of ``goals`` the path arrives at (0: the query goal); -1 on failure."""


def plan_between(
    checker: CollisionChecker,
    starts_full: np.ndarray,
    goals_full: np.ndarray,
    planner: str = "RRTConnect",
    time_limit: float = 5.0,
    seed: int | None = None,
    range: float | None = None,
) -> SeededPlan:
    """Plan from any of several start states to any of several goal states.

    A tree planner grows its start tree from every start state and its goal tree from
    the goal states (the goal region is an ``ob.GoalStates``): the caller passes the
    query's start and goal first, then states it can reach them from by motions it
    knows are valid (roadmap nodes), so the trees start where the roadmap already
    reaches and only the gap between them is planned.

    Args:
        checker: collision checker of the current C-space.
        starts_full: (a, n_full) start states; row 0 is the query start. Projected.
        goals_full: (b, n_full) goal states; row 0 is the query goal. Projected.
        planner: a name from :data:`PLANNERS`; planners of ``SINGLE_GOAL`` get only
            the query goal's shorter-arc copy as goal (see the module notes).
        time_limit: planning time budget [s].
        seed: seeds OMPL's RNGs for this call (see :func:`seed_ompl`).
        range: maximum motion length of tree extensions [rad]; OMPL's default when None.

    Returns:
        A :class:`SeededPlan`; its path (full configurations) passed
        :meth:`CollisionChecker.path_valid` and its ends are exactly the projected seed
        rows it joins.

    Raises:
        PlanningError: as :func:`plan` (bad arguments, invalid query start or goal,
            every joint locked, a checker exception inside OMPL) and for seed arrays of
            the wrong shape.

    Notes:
        OMPL checks every start and goal state itself and drops invalid ones. Each seed
        of a continuous joint is offered on the shorter arc from the query start; the
        query goal with every copy :func:`goal_representatives` gives. Costs as
        :func:`plan`, plus one state check per seed.
    """
    t0 = time.perf_counter()
    _check_args(planner, time_limit, seed, range)
    cs = checker.cspace
    A = np.atleast_2d(np.asarray(starts_full, dtype=float))
    B = np.atleast_2d(np.asarray(goals_full, dtype=float))
    for what, X in (("starts", A), ("goals", B)):
        if X.ndim != 2 or X.shape[1] != cs.dim or len(X) == 0 or not np.all(np.isfinite(X)):
            raise PlanningError(f"{what} must be a non-empty finite (k, {cs.dim}) array, got shape {X.shape}")
    start, goal = endpoints(checker, A[0], B[0])
    checks0 = checker.stats.states
    free = cs.free_index
    continuous = cs.continuous[free].copy()
    wrap = continuous & np.array([cs.joint_names[i] not in cs.limited for i in free], dtype=bool)
    RA, RB = cs.project(cs.constrain(A)), cs.project(cs.constrain(B))
    RA[0], RB[0] = cs.project(start), cs.project(goal)
    rs = RA[0]
    lo, hi = cs.reduced_bounds()
    lo[wrap], hi[wrap] = rs[wrap] - TWO_PI, rs[wrap] + TWO_PI
    # OMPL's states: starts and goal seeds on the shorter arc from the query start
    SA, SB = RA.copy(), RB.copy()
    SA[:, wrap] = rs[wrap] + wrap_angle(SA[:, wrap] - rs[wrap])
    SB[:, wrap] = rs[wrap] + wrap_angle(SB[:, wrap] - rs[wrap])
    single = planner in SINGLE_GOAL
    reps = goal_representatives(rs, RB[0], wrap, 1 if single else 16)
    goals = reps if single else np.vstack([reps, SB[1:]])
    goal_row = np.concatenate([np.zeros(len(reps), dtype=np.int64), np.arange(1, len(SB))])[: len(goals)]
    if seed is not None:
        seed_ompl(int(seed))
    cb = ValidityCallbacks(checker, free.size, continuous)
    raw, status, tree_nodes, message = solve(
        cb,
        lo,
        hi,
        SA,
        goals,
        planner,
        time_limit=float(time_limit),
        simplify=False,
        objective=True,
        stop_at_first=False,
        step=range,
        resolution=checker.resolution,
    )
    gc.collect()
    if cb.error is not None:
        raise PlanningError(f"the collision checker failed inside OMPL ({planner}): {cb.error!r}") from cb.error
    checks = checker.stats.states - checks0
    if raw is None:
        return SeededPlan(_result(checker, planner, status, t0, checks0, tree_nodes, None, message, checks), -1, -1)
    i = int(np.argmin(np.linalg.norm(SA - raw[0], axis=1)))
    j = int(goal_row[int(np.argmin(np.linalg.norm(goals - raw[-1], axis=1)))])
    reduced = split_path(raw, continuous)
    reduced[1:-1, wrap] = wrap_angle(reduced[1:-1, wrap])
    reduced[0], reduced[-1] = RA[i], RB[j]  # the seeds as given (the tree's copies may be unrolled)
    if not checker.path_valid(cs.lift(reduced)):
        bad = "the planner's path failed path_valid at the checker's resolution"
        return SeededPlan(_result(checker, planner, STATUS_INVALID, t0, checks0, tree_nodes, None, bad, checks), -1, -1)
    return SeededPlan(_result(checker, planner, STATUS_SOLVED, t0, checks0, tree_nodes, reduced, message, checks), i, j)
