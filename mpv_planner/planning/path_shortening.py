"""Path shortening of the ranked paths at the validity guarantee: versions of a path,
each shorter than the one before, kept pairwise distinct.

:func:`shorten_path` chains the passes of :mod:`.shortcuts` and :mod:`.vertex_reduction`
into versions of a ranked path (raw, shortcut, partial, smoothed); every version is
valid at the guarantee with the same ends, and no longer than the one before.
A path valid at that guarantee gives a path valid at it; a roadmap path (its edges
checked at the resolution only) gives a path whose motions are all valid at the
guarantee except the roadmap edges kept because no valid motion replaces them.
:func:`distinct_versions` keeps a set of ranked paths pairwise distinct by the Fréchet
test of the diverse paths; :func:`shorten_ranked_paths` does both for a ranking
(docs/design.md, "Ranking": shortened ranked paths).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.kernels.search import discrete_frechet
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.metrics import densify
from mpv_planner.planning.path_metric import PathMetric, length_metric
from mpv_planner.planning.shortcuts import (
    MIN_GAIN,
    furthest_shortcut,
    never,
    partial_shortcuts,
    smooth,
    straighten_joints,
)
from mpv_planner.planning.vertex_reduction import reduce_vertices

__all__ = ["shorten_path", "distinct_versions", "shorten_ranked_paths", "work_stop"]

_PARTIAL_BLOCKS = 4
"""Blocks of partial shortcuts, each followed by a vertex reduction, at most."""
_FRECHET_STEPS = 4
"""The Fréchet test resamples both paths at ``tau`` / this."""
_TOP_WORK = 100
"""The top-ranked path's shortening stops once it has checked this many times the states
of the roadmap path at the checker's resolution (a count, so the result does not depend
on the machine's speed)."""


def work_stop(checker: CollisionChecker, path: np.ndarray, times: int, also: Callable[[], bool]) -> Callable[[], bool]:
    """A ``stop`` for the shortening passes: true once ``checker`` has checked ``times``
    the states of ``path`` at its resolution (its vertices counted too) from now, or when
    ``also`` says so. A count, so the result does not depend on the machine's speed."""
    states = int(math.ceil(checker.cspace.path_length(path) / checker.resolution)) + len(path)
    cap = checker.stats.states + times * states

    def stop() -> bool:
        return checker.stats.states >= cap or also()

    return stop


def shorten_path(
    path: np.ndarray,
    checker: CollisionChecker,
    rng: np.random.Generator,
    *,
    stop: Callable[[], bool] = never,
    full: bool = True,
    metric: PathMetric | None = None,
) -> list[np.ndarray]:
    """Versions of a valid path, each shorter than the one before (or the same) in
    ``metric`` (default the C-space length; :mod:`.path_metric`).

    ``[raw, shortcut, partial, smoothed]``: the input; its :func:`furthest_shortcut`;
    that with blocks of :func:`partial_shortcuts`, each followed by a vertex reduction
    (at most ``_PARTIAL_BLOCKS``, while a block shortens the path), then its slow joints
    straightened (:func:`straighten_joints`, kept when no longer); that smoothed
    (:func:`smooth`) and reduced again (:func:`reduce_vertices`); with ``full`` False
    only ``[raw, shortcut]``. Every version is valid
    at the guarantee with the same ends; a version cut by ``stop`` is the previous
    one's best so far.

    Notes:
        The sum of the four steps' costs, dominated by the furthest-vertex batches
        (O(L) batches, O(L^2) motions) and the partial rounds.
    """
    raw = np.asarray(path, dtype=float)
    cost = metric or length_metric(checker.cspace)
    L = cost.length
    out = [raw]
    a = furthest_shortcut(raw, checker, stop=stop)
    out.append(a)
    if not full:
        return out
    b = a
    for _ in range(_PARTIAL_BLOCKS):
        # partial shortcuts add two vertices each: reduce between blocks, so that the
        # next proposals span few vertices
        c = reduce_vertices(partial_shortcuts(b, checker, rng, stop=stop, metric=cost), checker, stop=stop)
        if not L(c) < L(b) - MIN_GAIN:
            break
        b = c
    s = straighten_joints(b, checker, stop=stop)
    b = s if L(s) <= L(b) else b
    out.append(b)
    c = reduce_vertices(smooth(b, checker, stop=stop, metric=cost), checker, stop=stop)
    out.append(c if L(c) <= L(b) else b)
    return out


def distinct_versions(cs: ConfigurationSpace, versions: Sequence[Sequence[np.ndarray]], tau: float) -> list[int]:
    """Per ranked path, the most shortened version that keeps the set pairwise distinct.

    Paths are taken in rank order, each from its raw version (index 0); path i moves to
    the highest version whose :func:`~.distances.resampled_frechet` distance (at ``tau`` / 4) to the current
    version of every other path is above ``tau``, or, for a pair whose raw versions were
    already at most ``tau`` apart by this test, no smaller than the raw pair's. Each move
    keeps that invariant for every pair, so the final set holds it and a higher-ranked
    path is shortened first.

    Args:
        cs: the C-space of the paths.
        versions: per ranked path (rank order) its versions, raw first.
        tau: the diverse paths' Fréchet threshold [rad].

    Returns:
        The version index chosen per path.

    Notes:
        O(n^2 V) Fréchet tests for n paths of V versions at most, each O(m k n).
    """
    n = len(versions)
    step = max(float(tau) / _FRECHET_STEPS, 1e-3)
    dense: dict[tuple[int, int], np.ndarray] = {}

    def pts(i: int, v: int) -> np.ndarray:
        if (i, v) not in dense:
            dense[i, v] = np.ascontiguousarray(densify(versions[i][v], step, cs.distance, cs.interpolate))
        return dense[i, v]

    def fd(i: int, v: int, j: int, w: int) -> float:
        return float(discrete_frechet(pts(i, v), pts(j, w), cs.continuous))

    raw: dict[tuple[int, int], float] = {}  # the raw pairs' distances, when needed
    level = [0] * n
    for i in range(n):
        for v in range(len(versions[i]) - 1, 0, -1):
            ok = True
            for j in range(n):
                if j == i:
                    continue
                f = fd(i, v, j, level[j])
                if f > tau:
                    continue
                key = (min(i, j), max(i, j))
                if key not in raw:
                    raw[key] = fd(i, 0, j, 0)
                if not (raw[key] <= tau and f >= raw[key]):
                    ok = False
                    break
            if ok:
                level[i] = v
                break
    return level


def shorten_ranked_paths(
    paths: Sequence[np.ndarray],
    checker: CollisionChecker,
    tau: float,
    *,
    rng: np.random.Generator,
    time_limit: float,
    metric: PathMetric | None = None,
) -> tuple[list[np.ndarray], list[int]]:
    """The top-ranked path shortened inside its corridor, the set kept pairwise distinct.

    The top-ranked path (the one the robot follows) gets every :func:`shorten_path`
    version, until it has checked ``_TOP_WORK`` times its roadmap path's states at the
    checker's resolution. The other ranked paths keep their roadmap polylines: recovery
    follows only the active path as geometry, and searches the others as roadmap paths
    (the ``ranked`` stage validates them lazily on the roadmap's marks and returns the
    roadmap path), so their shortening would cost rank time (about a shortcut pass's
    checks per path, seconds on a mesh robot) for display only. ``time_limit`` is a
    safety cap: a shortening it cuts keeps what it has so far (then the result depends
    on the machine's speed). :func:`distinct_versions` then picks the most shortened
    version of the top path that keeps it distinct from every other path by the
    Fréchet test at ``tau``.

    Args:
        paths: the ranked roadmap paths (full configurations), rank order.
        checker: checker of the ranking C-space.
        tau: the diverse paths' Fréchet threshold [rad].
        rng: the partial shortcuts' source (seeded: deterministic).
        time_limit: safety cap [s].
        metric: what the shortening minimises (:func:`shorten_path`; default the C-space length).

    Returns:
        ``(shortened, levels)``: the chosen version per path and its index (0 = raw,
        1 = furthest-vertex shortcut, 2 = with partial shortcuts, 3 = smoothed; 0 for
        every path but the first).

    Notes:
        :func:`shorten_path` of the top path, bounded by its work cap (O(``_TOP_WORK``
        m) states checked for m states of its roadmap path), plus :func:`distinct_versions`
        (O(n V) Fréchet tests for n paths).
    """
    deadline = time.perf_counter() + float(time_limit)

    def late() -> bool:
        return time.perf_counter() >= deadline

    versions: list[list[np.ndarray]] = [[np.asarray(p, dtype=float)] for p in paths]
    if versions:
        raw = versions[0][0]
        versions[0] = shorten_path(raw, checker, rng, stop=work_stop(checker, raw, _TOP_WORK, late), metric=metric)
    levels = distinct_versions(checker.cspace, versions, tau)
    return [v[k] for v, k in zip(versions, levels)], levels
