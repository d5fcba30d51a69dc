"""Roadmap samplers: uniform, and three that find narrow passages, mixed by weight.

Every sampler returns valid configurations of the checker's C-space (inside its
current bounds, locked joints at their values) and checks its candidates in
batches on the compiled checker (:meth:`CollisionChecker.are_valid` on ``(B, n)``
arrays), so a sampler costs a few large checker calls, not one call per state.

* **uniform**: uniform in the bounds (PRM).
* **gaussian** (Boor, Overmars, van der Stappen, ICRA 1999): a uniform state and a
  Gaussian neighbour of it (standard deviation ``sigma`` per joint); when exactly one
  of the pair is valid it is kept. The kept states lie within about ``sigma`` of the
  obstacles' boundary in C-space.
* **bridge** (Hsu, Jiang, Reif, Sun, ICRA 2003): two invalid states a Gaussian
  distance apart whose midpoint is valid; the midpoint is kept. It samples the middle
  of passages narrower than about ``sigma`` and almost nothing in open space.
* **obstacle** (OBPRM, Amato, Bayazit, Dale, Jones, Vallejo, WAFR 1998): from an
  invalid uniform state, steps of ``sigma / 4`` along a random direction; the first
  valid one is kept: a state just outside an obstacle's boundary.
* **path** (:func:`samples_near`): Gaussian states about given configurations (the
  fallback planner's path), so the roadmap has alternatives near it.

:class:`SamplerMix` shares the requested count among the samplers by weight (largest
remainders); the part a narrow-passage sampler cannot fill within its attempts is
filled by uniform samples. A mix of ``uniform`` alone draws exactly the states of
:func:`uniform_samples`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import RoadmapError
from mpv_planner.model.settings import SAMPLERS

__all__ = ["SAMPLERS", "SamplerMix", "samples_near", "uniform_samples"]

_OBSTACLE_STEPS = 8
"""Steps of the obstacle-based sampler along its direction (each ``sigma / 4``)."""
_NARROW_ATTEMPTS = 60
"""A narrow-passage sampler gives up after this many candidates per sample wanted."""


def uniform_samples(checker: CollisionChecker, rng: np.random.Generator, samples: int, limit: int) -> np.ndarray:
    """``samples`` valid uniform samples of the checker's C-space, in batches.

    Raises:
        RoadmapError: fewer than ``samples`` valid ones among ``limit`` tries.

    Notes:
        Batches of ``max(256, min(20000, 2 * missing))`` states: O(tries) checks.
    """
    found: list[np.ndarray] = []
    have = tried = 0
    while have < samples:
        if tried >= limit:
            raise RoadmapError(f"only {have} valid samples out of {tried}; the free C-space is too small")
        batch = max(256, min(20000, 2 * (samples - have)))
        Q = checker.cspace.sample(rng, batch)
        tried += batch
        ok = Q[checker.are_valid(Q)]
        found.append(ok[: samples - have])
        have += len(found[-1])
    return np.vstack(found) if found else np.zeros((0, checker.cspace.dim))


def _clip(checker: CollisionChecker, Q: np.ndarray) -> np.ndarray:
    lo, hi = checker.cspace.bounds()
    return np.clip(Q, lo, hi)


def _gaussian_batch(checker: CollisionChecker, rng: np.random.Generator, batch: int, sigma: float) -> np.ndarray:
    cs = checker.cspace
    A = cs.sample(rng, batch)
    B = _clip(checker, cs.constrain(A + rng.normal(0.0, sigma, A.shape)))
    ok = checker.are_valid(np.vstack([A, B]))
    a, b = ok[:batch], ok[batch:]
    return np.vstack([A[a & ~b], B[b & ~a]])


def _bridge_batch(checker: CollisionChecker, rng: np.random.Generator, batch: int, sigma: float) -> np.ndarray:
    cs = checker.cspace
    A = cs.sample(rng, batch)
    B = _clip(checker, cs.constrain(A + rng.normal(0.0, sigma, A.shape)))
    ok = checker.are_valid(np.vstack([A, B]))
    both = ~ok[:batch] & ~ok[batch:]
    if not both.any():
        return np.zeros((0, cs.dim))
    M = cs.interpolate(A[both], B[both], 0.5)
    return M[checker.are_valid(M)]


def _obstacle_batch(checker: CollisionChecker, rng: np.random.Generator, batch: int, sigma: float) -> np.ndarray:
    cs = checker.cspace
    A = cs.sample(rng, batch)
    A = A[~checker.are_valid(A)]
    if len(A) == 0:
        return np.zeros((0, cs.dim))
    d = cs.constrain(rng.normal(0.0, 1.0, A.shape))
    d[:, cs.locked_mask] = 0.0
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    t = (sigma / 4.0) * np.arange(1, _OBSTACLE_STEPS + 1)
    S = _clip(checker, A[:, None, :] + t[None, :, None] * d[:, None, :]).reshape(-1, cs.dim)
    ok = checker.are_valid(S).reshape(len(A), _OBSTACLE_STEPS)
    rows = np.flatnonzero(ok.any(axis=1))
    return S.reshape(len(A), _OBSTACLE_STEPS, cs.dim)[rows, ok[rows].argmax(axis=1)]


_BATCHES = {"gaussian": _gaussian_batch, "bridge": _bridge_batch, "obstacle": _obstacle_batch}


def _narrow(checker: CollisionChecker, rng: np.random.Generator, kind: str, count: int, sigma: float) -> np.ndarray:
    """Up to ``count`` samples of a narrow-passage sampler, within ``_NARROW_ATTEMPTS * count`` candidates."""
    found: list[np.ndarray] = []
    have = tried = 0
    while have < count and tried < _NARROW_ATTEMPTS * count:
        batch = max(256, min(20000, 8 * (count - have)))
        got = _BATCHES[kind](checker, rng, batch, sigma)
        tried += batch
        found.append(got[: count - have])
        have += len(found[-1])
    return np.vstack(found) if found else np.zeros((0, checker.cspace.dim))


def samples_near(
    checker: CollisionChecker, rng: np.random.Generator, path: np.ndarray, count: int, sigma: float
) -> np.ndarray:
    """Up to ``count`` valid Gaussian samples about the states of ``path`` (the path sampler).

    The path is resampled at spacing ``sigma`` first, so long motions get as many
    samples as their length asks for.

    Args:
        checker: collision checker of the roadmap's C-space.
        rng: random generator.
        path: ``(m, n)`` full configurations.
        count: samples wanted.
        sigma: standard deviation per joint [rad].

    Returns:
        ``(c, n)`` valid configurations, ``c <= count`` (fewer when ``20 * count``
        candidates did not yield enough).

    Notes:
        O(count) checks in a few batches.
    """
    cs = checker.cspace
    if count <= 0 or len(path) == 0:
        return np.zeros((0, cs.dim))
    P = np.vstack([cs.discretize(a, b, sigma)[:-1] for a, b in zip(path[:-1], path[1:])] + [path[-1:]])
    found: list[np.ndarray] = []
    have = tried = 0
    while have < count and tried < 20 * count:
        batch = max(256, 4 * (count - have))
        C = P[rng.integers(0, len(P), batch)]
        Q = _clip(checker, cs.constrain(C + rng.normal(0.0, sigma, C.shape)))
        tried += batch
        found.append(Q[checker.are_valid(Q)][: count - have])
        have += len(found[-1])
    return np.vstack(found)


@dataclass(frozen=True)
class SamplerMix:
    """Weights of the samplers (:data:`SAMPLERS`) and their spread.

    Raises:
        RoadmapError: an unknown sampler, a negative or non-finite weight, weights that
            sum to zero, or a non-positive ``sigma``.
    """

    weights: tuple[tuple[str, float], ...] = (("uniform", 1.0),)
    """``(sampler, weight)`` pairs; shares are weight / total."""
    sigma: float = 0.25
    """Standard deviation per joint of the Gaussian and bridge neighbours, and the
    obstacle sampler's reach (``sigma`` in total) [rad]."""

    def __post_init__(self) -> None:
        total = 0.0
        for name, w in self.weights:
            if name not in SAMPLERS:
                raise RoadmapError(f"unknown sampler {name!r}; valid samplers: {', '.join(SAMPLERS)}")
            if not (isinstance(w, (int, float)) and math.isfinite(w) and w >= 0):
                raise RoadmapError(f"sampler {name!r} weight must be a finite number >= 0, got {w!r}")
            total += w
        if total <= 0:
            raise RoadmapError(f"sampler weights must not all be zero, got {dict(self.weights)}")
        if not (math.isfinite(self.sigma) and self.sigma > 0):
            raise RoadmapError(f"sampler sigma must be a positive number, got {self.sigma!r}")

    @property
    def uniform_only(self) -> bool:
        """Whether every weight but uniform's is zero."""
        return all(w == 0 for n, w in self.weights if n != "uniform")

    def shares(self, count: int) -> dict[str, int]:
        """``count`` split by weight (largest remainders; ties in :data:`SAMPLERS` order)."""
        w = dict(self.weights)
        total = sum(w.values())
        exact = {n: count * w.get(n, 0.0) / total for n in SAMPLERS}
        out = {n: int(math.floor(x)) for n, x in exact.items()}
        left = count - sum(out.values())
        for n in sorted(SAMPLERS, key=lambda n: (-(exact[n] - out[n]), SAMPLERS.index(n)))[:left]:
            out[n] += 1
        return out

    def sample(self, checker: CollisionChecker, rng: np.random.Generator, count: int, limit: int) -> np.ndarray:
        """``count`` valid samples drawn by the mix.

        Args:
            checker: collision checker of the roadmap's C-space.
            rng: random generator.
            count: valid samples wanted.
            limit: most uniform candidates (the uniform part and the fill-up).

        Raises:
            RoadmapError: the uniform sampler found too few valid states in ``limit`` tries.
        """
        if self.uniform_only:
            return uniform_samples(checker, rng, count, limit)
        share = self.shares(count)
        parts = [_narrow(checker, rng, n, share[n], self.sigma) for n in SAMPLERS[1:] if share[n] > 0]
        narrow = sum(len(p) for p in parts)
        parts.append(uniform_samples(checker, rng, count - narrow, limit))
        return np.vstack(parts)
