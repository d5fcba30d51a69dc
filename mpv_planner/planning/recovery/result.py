"""The outcome of one recovery query and its JSON form (the contract of ``docs/design.md``)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.jsonable import jsonable

__all__ = ["METHODS", "RecoveryResult"]

METHODS = ("kept", "local", "ranked", "repaired", "fallback", "failed")
"""Possible values of :attr:`RecoveryResult.method`."""


@dataclass(frozen=True)
class RecoveryResult:
    """Outcome of one recovery query (the fields of the JSON contract, ``docs/design.md``)."""

    method: str
    """``kept`` (the reference is valid), ``local`` (the reference with detours around its
    invalid stretches), ``ranked`` (a surviving ranked path), ``repaired`` (the shortest
    path through the roadmap), ``fallback`` (the OMPL planner) or ``failed``."""
    reason: str
    """Why this method was used (or why recovery failed)."""
    path: np.ndarray
    """(m, n) full configurations, locked joints at their values; empty when failed."""
    reduced_path: np.ndarray
    """(m, n_free) the same path over the movable joints."""
    joint_names: tuple[str, ...]
    """Movable (free) joints, the columns of ``reduced_path``."""
    cost: float
    """C-space length of the path [rad]."""
    nodes: int
    """Configurations in the path."""
    reconfigurations: int
    """Definition 1: |nodes(p')| - |nodes(p)|, p the reference (from the query start)."""
    ranked_paths: int
    """Size of the ranked set, n."""
    valid_paths: int
    """Ranked paths valid in the changed C-space (n - t); -1 when not counted."""
    path_rank: int
    """Rank (0-based) of the ranked path used (``ranked`` only); -1 for other methods."""
    time_s: float
    """Wall time of the query up to the returned path [s]."""
    checks: int
    """States checked by the collision checker during the query."""
    mpv_bound: float
    """Theorem 1: r (m - r)! r! / m! (computed in log space)."""
    mpv_log10_bound: float
    """log10 of ``mpv_bound`` (the bound itself underflows for large m)."""
    feasible: bool
    """Roadmap feasibility (n - t) > t; False when not counted."""
    census_time_s: float = 0.0
    """Time spent counting valid ranked paths after the path was found [s]."""
    attempts: int = 0
    """Ranked paths examined and lazy roadmap searches made."""
    deviation: float = math.nan
    """Symmetric Hausdorff distance between the path and the reference [rad] (each
    densified at the checker's resolution against the other's segments: within
    resolution / 2 of the continuous value); NaN when failed."""
    frechet: float = math.nan
    """Discrete Fréchet distance between the path and the reference, both resampled at
    ``FRECHET_STEPS`` (:mod:`~mpv_planner.planning.distances`) checker resolutions [rad]; NaN when failed."""
    kept_fraction: float = math.nan
    """Share of the reference's states (from its nearest point on) that the path keeps."""
    violated_stretches: int = -1
    """Maximal invalid stretches of the reference in the changed C-space."""
    violated_states: int = -1
    """Reference states invalid in the changed C-space (|Q'| of Definition 1)."""
    candidates: tuple[dict[str, Any], ...] = ()
    """Every candidate offered to the choice: name, cost [rad], deviation [rad] (inf, not
    computed, outside the cost bound), rank and whether it was within the cost bound;
    empty for ``kept`` and ``fallback``."""
    margin: float = math.nan
    """How much closer to the reference the chosen candidate is than the next one within
    the cost bound [rad]; inf when it was the only one, NaN without a choice."""
    reference: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    """(k, n) the reference the deviation is measured against (full configurations)."""
    shortcuts: int = 0
    """Shortcuts taken by the optional shortcut pass (setting ``shortcut``); 0 when off."""
    shortcut_time_s: float = 0.0
    """Time the shortcut pass took [s] (part of ``time_s``); 0 when off."""
    proof: str = ""
    """What the path is proven by (:mod:`~mpv_planner.planning.recovery.gate`):
    ``"certified"`` (every motion free at every configuration on it) or ``"sampled"``
    (free at its states at most the resolution apart and the midpoints between them);
    empty when failed."""
    certified_motions: int = 0
    """Motions the gate certified in this query, over every path it examined (each
    distinct motion once); 0 when it certifies nothing (``gate="sampled"``, or every
    motion certified when it was validated)."""
    certify_time_s: float = 0.0
    """Wall time of the gate's certification [s] (part of ``time_s``)."""
    gate_rejected: tuple[str, ...] = ()
    """Methods whose path the gate refused (a motion not certified), in order."""
    shorten_time_s: float = 0.0
    """Time the shortening of the chosen path took [s] (part of ``time_s``; setting
    ``shorten``, :mod:`~mpv_planner.planning.recovery.shorten`); 0 when off or ``kept``."""

    @property
    def success(self) -> bool:
        """Whether a path was returned."""
        return self.method != "failed"

    def to_dict(
        self,
        *,
        cspace: ConfigurationSpace,
        resolution: float,
        obstacles: list[dict[str, Any]],
        scenario: str,
        robot: str,
        urdf: str,
        initial_path: np.ndarray,
        rank_time_s: float,
    ) -> dict[str, Any]:
        """The JSON object of this recovery (``docs/design.md``, "JSON contract").

        Used by ``mpv recover --json`` and the node's ``~/query`` response. Non-finite
        numbers become None (:func:`mpv_planner.model.jsonable.jsonable`).

        Args:
            cspace: the C-space the recovery ran in (its joints, locks and limits).
            resolution: the checker's resolution in that C-space [rad].
            obstacles: the world's obstacles then (:meth:`World.to_list`).
            scenario: scenario name.
            robot: robot name.
            urdf: path of the URDF used (or a description of its source).
            initial_path: the top-ranked initial path (full configurations).
            rank_time_s: time the ranking took [s].
        """
        cs = cspace
        return jsonable(
            {
                "scenario": scenario,
                "robot": robot,
                "urdf": urdf,
                "resolution": float(resolution),
                "joint_names": list(cs.free_joints),
                "locked": {j: float(v) for j, v in cs.locked.items()},
                "limits": cs.limits_dict(),
                "initial_joint_names": list(cs.joint_names),
                "initial_path": np.asarray(initial_path, dtype=float),
                "path": np.asarray(self.reduced_path, dtype=float),
                "obstacles": list(obstacles),
                "method": self.method,
                "reason": self.reason,
                "cost": float(self.cost),
                "reconfigurations": int(self.reconfigurations),
                "nodes": int(self.nodes),
                "ranked_paths": int(self.ranked_paths),
                "valid_paths": int(self.valid_paths),
                "time_s": float(self.time_s),
                "rank_time_s": float(rank_time_s),
                "checks": int(self.checks),
                "mpv_bound": float(self.mpv_bound),
                "feasible": bool(self.feasible),
                "deviation": float(self.deviation),
                "frechet": float(self.frechet),
                "kept_fraction": float(self.kept_fraction),
                "violated_stretches": int(self.violated_stretches),
                "violated_states": int(self.violated_states),
                "candidates": [dict(c) for c in self.candidates],
                "margin": float(self.margin),
                "shortcuts": int(self.shortcuts),
                "shortcut_time_s": float(self.shortcut_time_s),
                "proof": self.proof,
                "certified_motions": int(self.certified_motions),
                "certify_time_ms": 1e3 * float(self.certify_time_s),
                "gate_rejected": list(self.gate_rejected),
                "shorten_time_s": float(self.shorten_time_s),
            }
        )
