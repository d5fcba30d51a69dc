"""OMPL geometric planners in the reduced C-space, validated by our checker.

:func:`plan` solves one start -> goal query with an OMPL planner chosen by name, in
the *reduced* configuration space of the checker's :class:`ConfigurationSpace`
(locked joints removed, restricted ranges as bounds). OMPL never decides validity
itself: the state validity checker and the motion validator are ours, so a path
OMPL returns is valid at our checker's resolution.

How validity is wired (``ompl`` 2.0, nanobind bindings):

* **Space**: a ``RealVectorStateSpace`` over the free joints with their current
  bounds. A continuous joint (unrestricted) is *unrolled*: bounds ``start +- 2 pi``,
  and the goal is given as ``ob.GoalStates`` holding its copies reached either way
  round (:func:`goal_representatives`), so paths may cross the +-pi seam while the
  metric stays the C-space's Euclidean one. (An SO2 compound space would wrap
  natively, but OMPL's informed samplers (InformedRRTstar, SORRTstar, AORRTC,
  BITstar) reject compound spaces and the KPIECE family needs a projection, and its
  metric would be a sum over subspaces.)
* **States**: a Python callable on the ``SpaceInformation``; it lifts the reduced
  state to a full configuration and calls :meth:`CollisionChecker.is_valid` (which
  wraps continuous joints itself).
* **Motions**: a Python subclass of ``ob.MotionValidator``. A motion a -> b is OMPL's
  straight line in R^n. It is cut into ``k`` equal pieces so that no piece moves a
  continuous joint by more than :data:`MAX_CONTINUOUS_STEP` (< pi) and the pieces are
  checked with :meth:`CollisionChecker.motions_valid` in one batch: states at most
  ``checker.resolution`` apart, both ends included. On such a piece the checker's
  wrapped (shorter-arc) interpolation is the straight line, so the motion checked is
  the motion OMPL plans with.
* **Returned path**: the same cut points are inserted as waypoints (every
  consecutive pair moves a continuous joint by < pi), continuous joints are wrapped
  back to [-pi, pi) and the ends are the caller's start and goal (projected), so
  :meth:`CollisionChecker.path_valid` checks exactly the motions that were checked.
  The lifted path is verified with ``path_valid`` before it is returned; a failure
  is reported as status ``"invalid"``, never as a success.
* OMPL's longest valid segment is set to ``checker.resolution`` (as a fraction of the
  space's maximum extent), so OMPL-side interpolation (path simplification,
  ``PathGeometric.interpolate``) uses the same step.

One module of about 830 lines: the space, the validity wiring, planner set-up and path
conversion are one contract with OMPL's bindings, shared by :func:`plan` and
:func:`plan_between` (several start and goal states) through its private helpers.

Notes:
    OMPL 2.0.1 Python API facts this module relies on (verified):

    * ``ob.MotionValidator`` exposes only ``checkMotion(s1, s2)``; the C++ overload
      with ``lastValid`` calls it and leaves ``lastValid`` untouched. Planners that use
      the valid prefix (LBKPIECE1) then lose it (and may keep a bad state, which the
      final ``path_valid`` verification catches). None of the planners the baselines
      use needs it.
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
      start -> goal is valid, and ignores cost thresholds; :func:`plan` therefore
      returns a valid straight line directly (for every planner) and stops optimal
      planners at their first solution with both a cost threshold and an
      exact-solution termination condition.
    * PRM and PRMstar check goal states beyond the first in a second C++ thread while
      holding their graph mutex; our Python callbacks then need the GIL the planning
      thread holds while it waits for that mutex: a deadlock. They get only the
      shorter-arc goal (they cannot cross the seam of a continuous joint); the first
      goal is added on the calling thread, which is safe.
    * Callbacks must not reference OMPL objects: a Python callable held by C++ that
      refers back to the ``SpaceInformation`` forms a cycle the garbage collector
      cannot see. Every OMPL object of a query is released before :func:`plan`
      returns, so no nanobind leak warning is printed at interpreter exit.
"""

from __future__ import annotations

import gc
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ConfigurationError, PlanningError, unknown_name
from mpv_planner.model.cspace import TWO_PI, ConfigurationSpace, wrap_angle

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

_SINGLE_GOAL = frozenset({"PRM", "PRMstar", "LazyPRM", "LazyPRMstar"})
"""Planners that check extra goal states in a second thread (deadlock with Python callbacks)."""

MAX_CONTINUOUS_STEP: float = 3.0
"""Largest change of a continuous joint within one checked piece of a motion [rad] (< pi)."""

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
        takes its seed. Planners, samplers and simplifiers of a :func:`plan` call are
        created after this call, so per-call seeds are reproducible for planners that
        stop on a solution; planners that stop on the clock differ run to run anyway.
    """
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % 4294967295 + 1)
    finally:
        ou.setLogLevel(level)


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


# ---------------------------------------------------------------------------- geometry
def split_motion(a: np.ndarray, b: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """Cut the straight line a -> b in R^n so no piece moves a continuous joint by > 3 rad.

    The checker interpolates continuous joints along the shorter arc; OMPL plans
    straight lines in R^n. On a piece that moves every continuous joint by less than pi
    the two coincide, so a motion is checked (and returned) as such pieces.

    Args:
        a, b: (d,) configurations (continuous joints unwrapped: any real value).
        continuous: (d,) bool, True for continuous joints.

    Returns:
        (k + 1, d) waypoints ``a + (i / k) (b - a)``, first exactly ``a``, last exactly
        ``b``; ``k = 1`` unless a continuous joint moves by more than
        :data:`MAX_CONTINUOUS_STEP`.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    k = 1
    if np.any(continuous):
        k = max(1, int(math.ceil(float(np.max(np.abs(b[continuous] - a[continuous]))) / MAX_CONTINUOUS_STEP)))
    if k == 1:
        return np.stack([a, b])
    W = a + (np.arange(k + 1, dtype=float) / k)[:, None] * (b - a)
    W[0], W[-1] = a, b
    return W


def split_path(path: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """A path in R^n with the :func:`split_motion` waypoints of every pair inserted.

    Args:
        path: (m, d) configurations (continuous joints unwrapped).
        continuous: (d,) bool, True for continuous joints.

    Returns:
        (m', d) path, m' >= m, on which the checker's wrapped interpolation follows the
        straight R^n segments (so :meth:`CollisionChecker.path_valid` checks them).
    """
    P = np.atleast_2d(np.asarray(path, dtype=float))
    if len(P) < 2 or not np.any(continuous):
        return P.copy()
    out = [P[:1]]
    for i in range(len(P) - 1):
        out.append(split_motion(P[i], P[i + 1], continuous)[1:])
    return np.vstack(out)


def goal_representatives(start: np.ndarray, goal: np.ndarray, wrap: np.ndarray, limit: int = 16) -> np.ndarray:
    """Copies of ``goal`` in the unrolled space: each wrapping joint reached either way round.

    For a wrapping continuous joint, the goal angle is represented once on the shorter
    arc from the start (``start + wrap(goal - start)``) and once on the longer arc (a
    full turn less or more), both within ``start +- 2 pi``.

    Args:
        start: (d,) start.
        goal: (d,) goal.
        wrap: (d,) bool, the wrapping continuous joints.
        limit: at most this many representatives; the longer arc is offered for the
            joints with the longest shorter arc first.

    Returns:
        (r, d) goal states, the shorter-arc one first.
    """
    near = np.asarray(goal, dtype=float).copy()
    near[wrap] = start[wrap] + wrap_angle(near[wrap] - start[wrap])
    reps = [near]
    idx = np.flatnonzero(wrap)
    delta = near[idx] - start[idx]
    for i in idx[np.argsort(-np.abs(delta), kind="stable")].tolist():
        dv = near[i] - start[i]
        if dv == 0.0 or 2 * len(reps) > limit:
            continue
        more = []
        for r in reps:
            q = r.copy()
            q[i] = near[i] - math.copysign(TWO_PI, dv)
            more.append(q)
        reps.extend(more)
    return np.array(reps)


# ---------------------------------------------------------------------------- callbacks
class _MotionValidator(ob.MotionValidator):
    """OMPL motion validator delegating to a Python function of two states."""

    def __init__(self, si: ob.SpaceInformation, fn: Callable[[ob.State, ob.State], bool]) -> None:
        super().__init__(si)
        self._fn = fn

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:  # noqa: N802 (OMPL name)
        return self._fn(s1, s2)


class _Callbacks:
    """Validity callbacks in the reduced space; holds no OMPL object (no C++ cycles)."""

    def __init__(self, checker: CollisionChecker, dim: int, continuous: np.ndarray) -> None:
        self.checker = checker
        self.cspace = checker.cspace
        self.dim = dim
        self.continuous = continuous
        self.accepted = 0
        self.error: BaseException | None = None
        self.deadline = math.inf
        """After this time (``time.perf_counter``) every check fails fast, so a planner
        iteration that checks many motions cannot overrun the time limit by much."""
        self.timed_out = False
        """Whether a check was refused because the deadline had passed."""

    def values(self, state: ob.State) -> np.ndarray:
        return np.fromiter((state[i] for i in range(self.dim)), dtype=float, count=self.dim)

    def motion_ok(self, a: np.ndarray, b: np.ndarray) -> bool:
        W = self.cspace.lift(split_motion(a, b, self.continuous))
        return bool(np.all(self.checker.motions_valid(W[:-1], W[1:])))

    def expired(self) -> bool:
        if time.perf_counter() > self.deadline:
            self.timed_out = True
            return True
        return False

    def state(self, s: ob.State) -> bool:
        if self.error is not None or self.expired():
            return False
        try:
            ok = self.checker.is_valid(self.cspace.lift(self.values(s)))
        except Exception as e:  # surfaced after solve()
            self.error = e
            return False
        self.accepted += ok
        return ok

    def motion(self, s1: ob.State, s2: ob.State) -> bool:
        if self.error is not None or self.expired():
            return False
        try:
            return self.motion_ok(self.values(s1), self.values(s2))
        except Exception as e:  # surfaced after solve()
            self.error = e
            return False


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
    goals = goal_representatives(rs, rg, wrap, 1 if planner in _SINGLE_GOAL else 16)
    cb = _Callbacks(checker, d, continuous)
    if cb.motion_ok(rs, goals[0]):
        reduced = split_path(np.stack([rs, goals[0]]), continuous)
        reduced[1:-1, wrap] = wrap_angle(reduced[1:-1, wrap])
        reduced[-1] = rg
        return _result(checker, planner, STATUS_SOLVED, t0, checks0, 0, reduced, "straight line is valid")
    if seed is not None:
        seed_ompl(int(seed))
    raw, status, tree_nodes, message = _solve(
        cb,
        lo,
        hi,
        rs[None],
        goals,
        planner,
        float(time_limit),
        bool(simplify),
        bool(optimizing_objective),
        bool(stop_at_first),
        range,
        checker.resolution,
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
        planner: a name from :data:`PLANNERS`; planners of ``_SINGLE_GOAL`` get only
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
    single = planner in _SINGLE_GOAL
    reps = goal_representatives(rs, RB[0], wrap, 1 if single else 16)
    goals = reps if single else np.vstack([reps, SB[1:]])
    goal_row = np.concatenate([np.zeros(len(reps), dtype=np.int64), np.arange(1, len(SB))])[: len(goals)]
    if seed is not None:
        seed_ompl(int(seed))
    cb = _Callbacks(checker, free.size, continuous)
    raw, status, tree_nodes, message = _solve(
        cb, lo, hi, SA, goals, planner, float(time_limit), False, True, False, range, checker.resolution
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


def _solve(
    cb: _Callbacks, lo, hi, starts, goals, name, time_limit, simplify, objective, stop_at_first, step, resolution
) -> tuple[np.ndarray | None, str, int, str]:
    """Run one OMPL query from any of ``starts`` to any of ``goals`` ((k, d) each); every
    OMPL object is local and released on return."""
    d = cb.dim
    space = ob.RealVectorStateSpace(d)
    bounds = ob.RealVectorBounds(d)
    for i in range(d):
        a, b = float(lo[i]), float(hi[i])
        if b - a < 1e-9:  # a joint restricted to a single value: OMPL needs an interval
            a, b = a - 5e-10, b + 5e-10
        bounds.setLow(i, a)
        bounds.setHigh(i, b)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(cb.state)
    mv = _MotionValidator(si, cb.motion)
    si.setMotionValidator(mv)
    si.setStateValidityCheckingResolution(min(1.0, max(1e-9, resolution / max(space.getMaximumExtent(), 1e-12))))
    si.setup()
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
