"""Planner settings: one frozen dataclass, validated on construction."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from mpv_planner.errors import MpvError
from mpv_planner.model.meshes import MESH_MODELS

FALLBACK_PLANNERS = (
    "RRTConnect",
    "RRT",
    "PRM",
    "PRMstar",
    "RRTstar",
    "InformedRRTstar",
    "SORRTstar",
    "AORRTC",
    "BITstar",
    "KPIECE1",
    "BKPIECE1",
    "LBKPIECE1",
    "FMT",
    "BFMT",
)
"""OMPL geometric planners accepted as fallback (all present in OMPL 2.0's Python bindings)."""


class SettingsError(MpvError):
    """A planner setting of the wrong type or out of range."""


@dataclass(frozen=True)
class PlannerSettings:
    """Everything that tunes ranking and recovery.

    Every field has a sensible default; scenarios override some.
    """

    seed: int = 1
    """Seed of every random choice (roadmap samples, ball placement, fallback)."""
    samples: int = 1500
    """Valid roadmap nodes to sample (start and goal come on top)."""
    k: int = 5
    """Connection attempts per node, K (the paper's value is 5)."""
    growth_steps: int = 3
    """Times the roadmap grows by ``samples / 2`` nodes while start and goal are unconnected; 0 never."""
    resolution: float = 0.05
    """C-space step between checked states of a motion [rad]."""
    max_paths: int = 20
    """Number of coarsely diverse paths to extract, n."""
    tau: float = 0.0
    """Discrete Fréchet threshold between kept paths [rad]; 0 derives it from the start-goal distance."""
    morse_k: float = 5.0
    """Exponent scale of the Morse function f = delta/(1+delta) exp(k d) [1/m]."""
    morse_eps: float = 0.0
    """Neighbourhood radius for the density delta [rad]; 0 derives it from the roadmap."""
    persistence: float = 0.0
    """Persistence below which critical points are pruned as noise (0 keeps every minimum but noise ties)."""
    fallback_planner: str = "RRTConnect"
    """OMPL planner called when no ranked or repaired path survives."""
    fallback_time_limit: float = 5.0
    """Time budget of the fallback planner [s]."""
    query_time_limit: float = 0.0
    """Wall-clock limit of one recovery query [s]; 0 for none."""
    connect_neighbours: int = 10
    """How many nearest path vertices recovery tries when connecting start and goal."""
    fallback_range: float = 0.0
    """Tree extension length of the fallback planner [rad]; 0 for ten checker resolutions
    (at most OMPL's default of a fifth of the reduced space's diagonal)."""
    fallback_seeded: bool = False
    """Grow the fallback planner's trees from the roadmap nodes the start and the goal
    reach through motions known valid (goal region: the goal and its nodes), not from
    the start and the goal alone (off: on the bundled problems it is not faster and its
    spliced paths are longer)."""
    detour_penalty: float = 2.0
    """Weight of the distance from the reference in the detour search [1/rad]: a motion
    of length l at distance o from the reference weighs l (1 + detour_penalty o)."""
    cost_bound: float = 1.5
    """Recovery returns the candidate closest to the reference among those costing at
    most this times the cheapest, or times the reference's own cost when that is more (>= 1)."""
    shortcut: bool = False
    """Shortcut the recovered path (:mod:`mpv_planner.planning.shortcut`): only valid
    straight motions that shorten it without taking it farther from the reference."""
    shortcut_time: float = 0.25
    """Time budget of the shortcut pass when ``shortcut`` is on [s] (capped by the query time limit)."""
    shorten_ranked: bool = True
    """Shorten every ranked path at rank time (:mod:`mpv_planner.planning.path_shortening`:
    furthest-vertex shortcut, partial shortcuts, smoothing, all validated at the
    checker's guarantee), keeping the set pairwise distinct by the diverse paths' Fréchet
    test; the active path is the shortened top-ranked path. Off: the raw roadmap paths."""
    shorten_time: float = 10.0
    """Safety cap on the rank-time shortening over all ranked paths [s]; its work is
    bounded by counts (the result does not depend on the machine's speed) unless this
    cap cuts it: a path it does not reach keeps its raw roadmap version."""

    mesh_model: str = "triangles"
    """The collision meshes' geometry: ``"triangles"`` (exact, as MoveIt) or ``"hulls"``
    (each mesh piece's convex hull: faster, a conservative cover; see
    :class:`~mpv_planner.collision.checker.CheckerSettings`)."""

    def __post_init__(self) -> None:
        def positive_int(name: str) -> None:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v <= 0:
                raise SettingsError(f"{name} must be a positive integer, got {v!r}")

        def nonneg(name: str, strict: bool = False) -> None:
            v = getattr(self, name)
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or not math.isfinite(v)
                or v < 0
                or (strict and v == 0)
            ):
                raise SettingsError(f"{name} must be a {'positive' if strict else 'non-negative'} number, got {v!r}")

        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise SettingsError(f"seed must be a non-negative integer, got {self.seed!r}")
        for n in ("samples", "k", "max_paths", "connect_neighbours"):
            positive_int(n)
        if isinstance(self.growth_steps, bool) or not isinstance(self.growth_steps, int) or self.growth_steps < 0:
            raise SettingsError(f"growth_steps must be a non-negative integer, got {self.growth_steps!r}")
        for n in ("tau", "morse_eps", "persistence", "query_time_limit", "fallback_range", "detour_penalty"):
            nonneg(n)
        nonneg("morse_k")
        for n in ("shortcut", "fallback_seeded", "shorten_ranked"):
            if not isinstance(getattr(self, n), bool):
                raise SettingsError(f"{n} must be true or false, got {getattr(self, n)!r}")
        for n in ("resolution", "fallback_time_limit", "shortcut_time", "shorten_time"):
            nonneg(n, strict=True)
        nonneg("cost_bound")
        if self.cost_bound < 1:
            raise SettingsError(f"cost_bound must be a number >= 1, got {self.cost_bound!r}")
        if self.mesh_model not in MESH_MODELS:
            raise SettingsError(f"mesh_model must be one of {', '.join(MESH_MODELS)}, got {self.mesh_model!r}")
        if self.fallback_planner not in FALLBACK_PLANNERS:
            raise SettingsError(
                f"unknown fallback_planner {self.fallback_planner!r}; valid planners: {', '.join(FALLBACK_PLANNERS)}"
            )

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "settings") -> PlannerSettings:
        """Settings from a mapping; unknown keys are errors naming ``where``.

        Raises:
            SettingsError: unknown key or invalid value.
        """
        names = {f.name for f in fields(cls)}
        unknown = [k for k in data if k not in names]
        if unknown:
            raise SettingsError(
                f"{where}: unknown planner setting {unknown[0]!r}; valid settings: {', '.join(sorted(names))}"
            )
        kwargs = dict(data)
        for f in fields(cls):
            if (
                f.name in kwargs
                and f.type in ("float",)
                and isinstance(kwargs[f.name], int)
                and not isinstance(kwargs[f.name], bool)
            ):
                kwargs[f.name] = float(kwargs[f.name])
        try:
            return cls(**kwargs)
        except SettingsError as e:
            raise SettingsError(f"{where}: {e}") from e

    def replace(self, **changes: Any) -> PlannerSettings:
        """A copy with some fields changed (validated)."""
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(changes)
        return PlannerSettings.from_dict(d)

    def as_dict(self) -> dict[str, Any]:
        """Fields as a dict."""
        return {f.name: getattr(self, f.name) for f in fields(self)}
