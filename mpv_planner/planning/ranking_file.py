"""A ranking on disk: the roadmap's file (:meth:`Roadmap.save`) with the ranked paths,
their scores, the paths the robot follows and the query, under the ranking's key.

:meth:`MPVPlanner.save <mpv_planner.planning.planner.MPVPlanner.save>` writes one and
:meth:`~mpv_planner.planning.planner.MPVPlanner.load` reads it back (``roadmap.cache``).
The followed (shortened) paths are stored, not recomputed: a shortening cut by its
time budget would not come out the same.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from mpv_planner.planning.ranking import RankedPaths
from mpv_planner.planning.roadmap import Roadmap

__all__ = ["SavedRanking", "save_ranking", "load_ranking"]


class SavedRanking(NamedTuple):
    """A ranking read by :func:`load_ranking`."""

    roadmap: Roadmap
    """The roadmap, its marks as saved."""
    ranked: RankedPaths
    """The ranked roadmap paths and their scores (Algorithm 1)."""
    followed: list[np.ndarray]
    """The ranked paths as the robot follows them (full configurations), rank order."""
    shortened_paths: int
    """Ranked paths that kept a shortened version."""
    tau: float
    """Fréchet threshold of the diverse paths [rad]."""


def save_ranking(
    path: str | Path,
    roadmap: Roadmap,
    ranked: RankedPaths,
    followed: Sequence[np.ndarray],
    start: np.ndarray,
    goal: np.ndarray,
    shortened: tuple[int, float],
) -> None:
    """Save a ranking to ``path`` (.npz) with its roadmap's key.

    Args:
        path: the file.
        roadmap: the roadmap (its key identifies the ranking).
        ranked: the ranked roadmap paths.
        followed: the paths the robot follows, rank order.
        start, goal: the query.
        shortened: ``(shortened_paths, tau)`` of the ranking (:class:`SavedRanking`).
    """
    r = ranked
    lengths = np.array([len(p) for p in r.paths], dtype=np.int64)
    roadmap.save(
        path,
        extra={
            "paths": np.concatenate([np.asarray(p, dtype=np.int64) for p in r.paths]),
            "path_lengths": lengths,
            "order": r.order,
            "cost": r.cost,
            "visibility_score": r.visibility_score,
            "expansiveness_score": r.expansiveness_score,
            "n_nodes": r.n_nodes,
            "n_edges": r.n_edges,
            "scalars": np.array([r.D, r.K, r.cost_tolerance, r.expansive_min_length]),
            "start": start,
            "goal": goal,
            "followed": np.concatenate(followed),
            "followed_lengths": np.array([len(p) for p in followed], dtype=np.int64),
            "shortened": np.array(shortened),
        },
    )


def load_ranking(path: str | Path, key: dict) -> SavedRanking:
    """The ranking :func:`save_ranking` wrote to ``path``, if its key is ``key``.

    Raises:
        RoadmapError: missing file, or a key that differs (:meth:`Roadmap.load`).
    """
    roadmap, extra = Roadmap.load(path, key=key)
    split = np.cumsum(extra["path_lengths"])[:-1]
    paths = [p.tolist() for p in np.split(extra["paths"], split)]
    D, K, tol, eml = extra["scalars"].tolist()
    ranked = RankedPaths(
        order=extra["order"],
        paths=paths,
        cost=extra["cost"],
        visibility_score=extra["visibility_score"],
        expansiveness_score=extra["expansiveness_score"],
        n_nodes=extra["n_nodes"],
        n_edges=extra["n_edges"],
        D=D,
        K=int(K),
        cost_tolerance=tol,
        expansive_min_length=eml,
    )
    fsplit = np.cumsum(extra["followed_lengths"])[:-1]
    followed = list(np.split(extra["followed"], fsplit))
    return SavedRanking(roadmap, ranked, followed, int(extra["shortened"][0]), float(extra["shortened"][1]))
