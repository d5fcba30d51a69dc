"""Motion validation: straight motions checked at states at most ``resolution`` apart
(OMPL's ``DiscreteMotionValidator``), coarse-to-fine and batched over many motions, or
certified free at every configuration on them (:mod:`.certified`), as
:attr:`~mpv_planner.collision.settings.CheckerSettings.motion_check` says."""

from __future__ import annotations

import functools
import math

import numpy as np

from mpv_planner.collision import packed
from mpv_planner.collision.certified import certify, travel_of
from mpv_planner.collision.scope import SCOPE_MIN_WORK, Scope, SubsetValidity
from mpv_planner.collision.validity import StateValidity
from mpv_planner.errors import ConfigurationError
from mpv_planner.model.cspace import ConfigurationSpace, wrap_angle


class MotionValidator:
    """Validity of straight motions and paths, through the state checks of a
    :class:`~mpv_planner.collision.validity.StateValidity` at the resolution of its
    settings."""

    def __init__(self, validity: StateValidity, *, certified: bool | None = None) -> None:
        self.v = validity
        self.stats = validity.stats
        self._certified = certified  # None: as the settings' motion_check says
        self._travel: np.ndarray | None = None  # per test and robot joint (travel_table)
        self._leave = np.zeros(0, dtype=bool)  # the link pairs decided on their triangles (certify)
        self.subset = SubsetValidity(validity)
        """Validity against some obstacles only (:mod:`.scope`)."""

    @property
    def cspace(self) -> ConfigurationSpace:
        """The C-space of the motions (the state validity's)."""
        return self.v.cspace

    @property
    def resolution(self) -> float:
        """C-space step between the checked states of a motion [rad]."""
        return self.v.settings.resolution

    def are_valid(self, Q: np.ndarray) -> np.ndarray:
        """State validity of a batch (:meth:`StateValidity.are_valid`)."""
        return self.v.are_valid(Q)

    def is_valid(self, q: np.ndarray) -> bool:
        """State validity of one configuration (:meth:`StateValidity.is_valid`)."""
        return self.v.is_valid(q)

    @property
    def certified(self) -> bool:
        """Whether motions are certified (else sampled)."""
        if self._certified is not None:
            return self._certified
        return self.v.settings.motion_check == "certified"

    def certify(self, A: np.ndarray, B: np.ndarray, *, ends_known_valid: bool = False) -> np.ndarray:
        """Whether each straight motion A[i] -> B[i] is proven valid at every configuration
        on it: (E,) bool (see :mod:`mpv_planner.collision.certified`).

        The end states must be inside the bounds (not checked again with
        ``ends_known_valid``); the states between stay inside, the bounds being a box.
        Every state on the motion keeps each test's distance above the padding.
        """
        A, diff, _ = self._motions(A, B)
        E = len(A)
        out = np.zeros(E, dtype=bool)
        if E == 0:
            return out
        self.stats.motions += E
        v, cs = self.v, self.cspace
        ok = np.ones(E, dtype=bool)
        if not ends_known_valid:
            ends = cs.check_full(np.vstack([A, A + diff]))
            inside = cs.within_bounds(ends)
            ok = inside[:E] & inside[E:]
        if not v.robot.primitives:
            return ok
        v._refresh_static()
        if self._travel is None:
            self._travel = travel_of(v)
            self._leave = np.zeros(len(self._travel), dtype=bool)
        idx = np.flatnonzero(ok)
        Ar = np.ascontiguousarray(cs.to_robot(A[idx]))
        Dr = np.ascontiguousarray(cs.to_robot(A[idx] + diff[idx]) - Ar)
        proven, states = certify(v, self._travel, self._leave, Ar, Dr)
        self.stats.states += states
        out[idx] = proven
        return out

    def motion_states(self, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
        """The states a motion check visits: endpoints included, at most ``resolution`` apart."""
        return self.cspace.discretize(q1, q2, self.resolution)

    def motion_valid(self, q1: np.ndarray, q2: np.ndarray) -> bool:
        """Whether the straight motion q1 -> q2 is valid at every interpolated state.

        States are checked coarse-to-fine in batches, so an invalid motion usually
        stops after the first batch.
        """
        if self.certified:
            return bool(self.certify(np.asarray(q1, dtype=float)[None], np.asarray(q2, dtype=float)[None])[0])
        states = self.motion_states(q1, q2)
        self.stats.motions += 1
        order = _coarse_to_fine(len(states))
        for start in range(0, len(order), 256):
            if not np.all(self.are_valid(states[order[start : start + 256]])):
                return False
        return True

    def motions_valid(
        self, A: np.ndarray, B: np.ndarray, *, ends_known_valid: bool = False, scope: Scope | None = None
    ) -> np.ndarray:
        """Validity of many straight motions A[i] -> B[i] at once: (E,) bool.

        Every state of every motion is decided; see :meth:`motions_status`.
        """
        return self.motions_status(A, B, ends_known_valid=ends_known_valid, scope=scope)[0]

    def motions_status(
        self,
        A: np.ndarray,
        B: np.ndarray,
        *,
        ends_known_valid: bool = False,
        stop_at_first_invalid: bool = False,
        verified: np.ndarray | None = None,
        scope: Scope | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Validity of many straight motions A[i] -> B[i] at once, possibly undecided.

        Every motion is checked at every state at most ``resolution`` apart (the same
        states as :meth:`motion_states`), but coarse-to-fine and in a few batched rounds
        over all motions at once: endpoints and midpoints first, then ever finer
        bisection levels, each round only for the motions with no invalid state yet.
        An invalid motion usually stops after a handful of states, a valid one costs
        exactly its states; the verdicts are those of checking every state.

        Args:
            A, B: (E, n) start and end configurations.
            ends_known_valid: the caller has already checked every A[i] and B[i] (e.g.
                roadmap nodes with valid marks); they are not checked again.
            stop_at_first_invalid: the caller needs all motions valid or none (a
                path): rounds run whatever the batch size, and checking stops after
                the first round that finds an invalid motion.
            verified: optional (E,) int array, read and updated in place: the states
                of motion i whose coarse-to-fine position is below ``verified[i]`` are
                known valid (from an earlier call on the same motion that left it
                unfinished) and are not checked again; on return an unfinished
                motion's entry says how far this call got. Positions depend only on
                the number of states, so the entry stays meaningful for the same
                motion in the same C-space and world.
            scope: optional, one item per motion: the motions known valid before some
                obstacles changed, whose states need only the bounds and those obstacles
                (:class:`~.scope.Scope`; ignored under certified motions). The verdicts,
                the states counted and the rounds are those of the full check.

        Returns:
            ``(valid, decided)``, (E,) bool each: ``valid`` is True for a motion
            checked at every state and found valid; ``decided`` is False only for
            motions left unfinished by ``stop_at_first_invalid``.

        Raises:
            ConfigurationError: ``verified`` of the wrong shape.

        Notes:
            O(total states) checks in at most ``len(_ROUNDS) + 1`` batches; the round
            sizes trade the fixed cost of a batch against the states an early failure
            saves.
        """
        if self.certified:
            valid = self.certify(A, B, ends_known_valid=ends_known_valid)
            return valid, np.ones(len(valid), dtype=bool)
        if scope is None and packed.applies(self.v):
            # one compiled call: the same rounds, states and verdicts
            got = packed.rounds_status(
                self.v, A, B, self.resolution, ends_known_valid, _ROUNDS, _ONE_BATCH, stop_at_first_invalid, verified
            )
            if got is not None:
                self.stats.motions += len(got[0])
                return got
        A, diff, steps = self._motions(A, B)
        E = len(A)
        if E == 0:
            return np.zeros(0, dtype=bool), np.ones(0, dtype=bool)
        scope = self._swept(scope, A, diff, steps)
        self.stats.motions += E
        first = np.full(E, 2 if ends_known_valid else 0, dtype=np.int64)
        if verified is not None:
            if not (isinstance(verified, np.ndarray) and verified.shape == (E,)):
                raise ConfigurationError(
                    f"verified must be an ({E},) int array, got {getattr(verified, 'shape', type(verified).__name__)}"
                )
            np.maximum(first, verified, out=first)
        # priority of every state of every motion: its position in the coarse-to-fine
        # order of its motion (0, 1 = endpoints)
        counts = steps + 1
        offsets = np.cumsum(counts) - counts
        edge_of = np.repeat(np.arange(E), counts)
        index = np.arange(edge_of.size) - offsets[edge_of]
        prio = _priorities(counts)
        ok = np.ones(E, dtype=bool)
        todo = prio >= first[edge_of]
        lo: float = 0
        hi: float
        for hi in (*_ROUNDS, np.inf):
            rest = (prio >= lo) & todo & ok[edge_of]
            if np.count_nonzero(rest) <= _ONE_BATCH and not stop_at_first_invalid:
                hi = np.inf  # a batch has a fixed cost: finish small remainders at once
            sel = np.flatnonzero(rest & (prio < hi))
            lo = hi
            if sel.size == 0:
                continue
            e = edge_of[sel]
            bad = ~self._states_valid(self._along(A, diff, e, index[sel] / steps[e]), e, scope)
            ok[e[bad]] = False
            if hi == np.inf:
                break
            if not ok.any() or (stop_at_first_invalid and bad.any()):
                unfinished = np.bincount(edge_of[(prio >= lo) & todo & ok[edge_of]], minlength=E) > 0
                if verified is not None:
                    verified[unfinished] = np.maximum(first[unfinished], lo)
                return ok & ~unfinished, ~ok | ~unfinished
        return ok, np.ones(E, dtype=bool)

    def _swept(self, scope: Scope | None, A: np.ndarray, diff: np.ndarray, steps: np.ndarray) -> Scope | None:
        """``scope`` with the motions whose swept links miss their obstacles
        (:meth:`~.scope.SubsetValidity.sweep_misses`) moved to a group of the bounds alone;
        None (all in full) when the scoped motions' states are too few to pay for it
        (:data:`~.scope.SCOPE_MIN_WORK`)."""
        if scope is None or self.certified:
            return None
        if len(scope.group) != len(A):
            raise ConfigurationError(f"a scope of {len(scope.group)} items for {len(A)} motions")
        scoped = scope.group >= 0
        if int((steps[scoped] + 1).sum()) * len(self.v._prim_radius) < SCOPE_MIN_WORK:
            return None
        group = scope.group.copy()
        bounds_only = len(scope.slots)
        for g, slots in enumerate(scope.slots):
            sel = np.flatnonzero(group == g)
            if sel.size and slots.size:
                group[sel[self.subset.sweep_misses(A[sel], diff[sel], slots)]] = bounds_only
        return Scope(group, (*scope.slots, np.zeros(0, dtype=np.int64)))

    def _states_valid(self, Q: np.ndarray, motion: np.ndarray, scope: Scope | None) -> np.ndarray:
        """Validity of states ``Q`` of motions ``motion``: full, or as the motions' scope says."""
        if scope is None:
            return self.are_valid(Q)
        return self.subset.valid_scoped(Q, scope.take(motion))

    def midpoints_valid(self, A: np.ndarray, B: np.ndarray, scope: Scope | None = None) -> np.ndarray:
        """Validity of the states halfway between the states :meth:`motions_valid` checks,
        and of the states a check at half the resolution visits.

        Together with :meth:`motions_valid`, every motion is checked at states at most
        ``resolution / 2`` apart, and at exactly the states that a checker of resolution
        ``resolution / 2`` visits (:meth:`path_valid` there): a motion of ``s`` steps at
        ``resolution`` has ``ceil(2 L / resolution)`` steps at half of it, which is
        ``2 s`` or ``2 s - 1``; in the second case those states are not the midpoints and
        are checked too. So a path that passes both is valid when re-checked at half the
        resolution, at the cost of one or two more states per step.

        Args:
            A, B: (E, n) start and end configurations.
            scope: optional, one item per motion, as :meth:`motions_status` takes it.

        Returns:
            (E,) bool.
        """
        if self.certified:
            return self.certify(A, B)  # a certified motion is valid at every state between
        if scope is None and packed.applies(self.v):
            got = packed.states_free(self.v, A, B, self.resolution)  # one compiled call, the same states
            if got is not None:
                free, owner = got
                ok = np.ones(len(np.atleast_2d(A)), dtype=bool)
                ok[owner[~free]] = False
                return ok
        A, diff, steps = self._motions(A, B)
        E = len(A)
        if E == 0:
            return np.zeros(0, dtype=bool)
        scope = self._swept(scope, A, diff, steps)
        half = np.maximum(1, np.ceil(np.linalg.norm(diff, axis=-1) / (0.5 * self.resolution)).astype(int))
        # the half-resolution grid's interior states where they are not the midpoints
        extra = np.where(half == 2 * steps, 0, half - 1)
        count = steps + extra
        offsets = np.concatenate([[0], np.cumsum(count)[:-1]])
        edge_of = np.repeat(np.arange(E), count)
        k = np.arange(count.sum()) - offsets[edge_of]
        mid = k < steps[edge_of]
        t = np.where(mid, (k + 0.5) / steps[edge_of], (k - steps[edge_of] + 1) / np.maximum(half[edge_of], 1)).astype(
            float
        )
        return np.logical_and.reduceat(self._states_valid(self._along(A, diff, edge_of, t), edge_of, scope), offsets)

    def _motions(self, A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(A, B - A, steps)`` of straight motions: the difference respects continuous
        joints, ``steps`` is the number of intervals at most ``resolution`` long."""
        A = np.atleast_2d(np.asarray(A, dtype=float))
        diff = self.cspace.difference(A, np.atleast_2d(np.asarray(B, dtype=float)))
        steps = np.maximum(1, np.ceil(np.linalg.norm(diff, axis=-1) / self.resolution).astype(int))
        return A, diff, steps

    def _along(self, A: np.ndarray, diff: np.ndarray, motion: np.ndarray, t: np.ndarray) -> np.ndarray:
        """States at fractions ``t`` of motions ``motion``, continuous joints wrapped."""
        states = A[motion] + t[:, None] * diff[motion]
        cs = self.cspace
        if np.any(cs.continuous):
            states[:, cs.continuous] = wrap_angle(states[:, cs.continuous])
        return states

    def path_valid(self, path: np.ndarray) -> bool:
        """Whether every node and every segment of a full-configuration path is valid."""
        path = np.atleast_2d(np.asarray(path, dtype=float))
        if len(path) == 1:
            return self.is_valid(path[0])
        return bool(np.all(self.motions_valid(path[:-1], path[1:])))


def _coarse_to_fine(n: int) -> np.ndarray:
    """Indices 0..n-1: endpoints first, then every 2^k-th state for decreasing k."""
    if n <= 2:
        return np.arange(n)
    seen = np.zeros(n, dtype=bool)
    seen[[0, n - 1]] = True
    order = [np.array([0, n - 1])]
    stride = 1 << int(math.ceil(math.log2(n - 1)))
    while stride >= 1:
        idx = np.arange(0, n, stride)
        new = idx[~seen[idx]]
        seen[new] = True
        order.append(new)
        stride //= 2
    return np.concatenate(order)


_ROUNDS = (3, 8, 32)
"""Coarse-to-fine rounds of :meth:`MotionValidator.motions_valid`: a round checks the
states whose priority is below the bound (0, 1 endpoints, 2 the midpoint, ...)."""
_ONE_BATCH = 512
"""Remaining states of :meth:`MotionValidator.motions_valid` checked in one last batch:
below this a batch's fixed cost outweighs the states an early failure could save."""


@functools.lru_cache(maxsize=4096)
def _coarse_to_fine_rank(n: int) -> np.ndarray:
    """Position of each state 0..n-1 in :func:`_coarse_to_fine` order (read-only, cached)."""
    rank = np.empty(n, dtype=np.int64)
    rank[_coarse_to_fine(n)] = np.arange(n)
    rank.setflags(write=False)
    return rank


def _priorities(counts: np.ndarray) -> np.ndarray:
    """Concatenated :func:`_coarse_to_fine_rank` of many motions (one per distinct count)."""
    if counts.size <= 64:  # a lazy round's few motions: a unique() costs more than the lookups
        return np.concatenate([_coarse_to_fine_rank(c) for c in counts.tolist()])
    uniq, inv = np.unique(counts, return_inverse=True)
    ranks = [_coarse_to_fine_rank(int(c)) for c in uniq]
    return np.concatenate([ranks[i] for i in inv.tolist()])
