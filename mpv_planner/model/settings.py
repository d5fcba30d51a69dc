"""Planner settings: frozen groups, validated on construction.

:class:`PlannerSettings` holds the seed and five groups: :class:`RoadmapSettings`,
:class:`RankingSettings`, :class:`RecoverySettings`, :class:`FallbackSettings` and the
collision checker's :class:`CheckerSettings`. A scenario's ``planner:`` block uses the
same keys, grouped (``planner: {roadmap: {samples: 800, neighbours: 12}}``); a flat key
(``k``, ``tau``, ``samples``, ...) is an error that names its grouped key
(:data:`FLAT_KEYS`), and so is a key that is gone (:data:`GONE_KEYS`) and a key of the
scenario's own ``trajectory:`` group (:mod:`mpv_planner.model.trajectory_settings`). A
field that is None is derived, as its docstring says.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

from mpv_planner import kernels
from mpv_planner.errors import MpvError
from mpv_planner.model.meshes import MESH_MODELS
from mpv_planner.model.trajectory_settings import TrajectorySettings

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

SAMPLERS = ("uniform", "gaussian", "bridge", "obstacle")
"""Roadmap samplers a ``sampler`` mix may weigh (:mod:`mpv_planner.planning.sampling`)."""


MAX_LANES = 64
"""Most states per block of :attr:`CheckerSettings.lanes`."""
MAX_PADDING = 1.0
"""Largest :attr:`CheckerSettings.padding` accepted [m]: more than any robot's reach
margin, so a larger value is a unit mistake (mm for m)."""
MOTION_CHECKS = ("sampled", "certified")
"""Values of :attr:`CheckerSettings.motion_check`."""
GATES = ("certified", "sampled")
"""Values of :attr:`CheckerSettings.gate`."""
SHORTEN_METRICS = ("time", "length")
"""Values of :attr:`RankingSettings.shorten_metric` (:mod:`mpv_planner.planning.path_metric`)."""


class SettingsError(MpvError):
    """A planner setting of the wrong type or out of range."""


def _check_int(obj: Any, name: str, low: int) -> None:
    v = getattr(obj, name)
    if isinstance(v, bool) or not isinstance(v, int) or v < low:
        what = "a positive integer" if low == 1 else f"an integer >= {low}"
        raise SettingsError(f"{name} must be {what}, got {v!r}")


def _check_number(obj: Any, name: str, low: float, strict: bool = False, optional: bool = False) -> None:
    v = getattr(obj, name)
    if optional and v is None:
        return
    if (
        isinstance(v, bool)
        or not isinstance(v, (int, float))
        or not math.isfinite(v)
        or v < low
        or (strict and v == low)
    ):
        what = f"a number {'>' if strict else '>='} {low:g}" + (" (or null for derived)" if optional else "")
        raise SettingsError(f"{name} must be {what}, got {v!r}")


def _check_bool(obj: Any, name: str) -> None:
    if not isinstance(getattr(obj, name), bool):
        raise SettingsError(f"{name} must be true or false, got {getattr(obj, name)!r}")


@dataclass(frozen=True)
class RecoverySettings:
    """How a recovery repairs the path the robot follows (Algorithm 2 with minimal violation)."""

    connect_neighbours: int = 10
    """Path vertices tried when the start and the goal are joined to a ranked path (>= 1)."""
    detour_penalty: float = 2.0
    """Weight of the distance from the reference in the detour search [1/rad]: a motion
    of length l at distance o from the reference weighs l (1 + detour_penalty o)."""
    cost_bound: float = 1.5
    """The choice keeps the candidates costing at most this times the cheapest, or times
    the reference's own cost when that is more, and returns the one closest to the
    reference (>= 1)."""
    time_limit: float | None = None
    """Wall-clock limit of one recovery query [s]; None for none."""
    bends: bool = True
    """Try to bend an invalid stretch of the reference off its obstacle (its invalid part
    shifted by offsets of growing radius) before searching the roadmap for a detour."""
    planned_detours: bool = True
    """When no roadmap detour serves a stretch, ask the complete planner for one, and pull
    every detour towards the stretch it replaces."""
    shorten: bool = True
    """Shorten the chosen path (not a ``kept`` one) before it is returned
    (:mod:`mpv_planner.planning.recovery.shorten`): the furthest-vertex shortcut, and for
    ``ranked`` and ``repaired`` roadmap paths the rank-time chain too, every new motion
    validated at the guarantee; taken only when it keeps the path as close to the
    reference. Off: the chosen path as its method built it."""
    shortcut: bool = False
    """Shortcut the recovered path (:mod:`mpv_planner.planning.recovery.shortcut`): only
    valid straight motions that shorten it without taking it farther from the reference."""
    shortcut_time: float = 0.25
    """Time budget of the shortcut pass when ``shortcut`` is on [s] (capped by the query time limit)."""
    incremental: bool = True
    """Check after a change only what it can invalidate: the active path and the roadmap
    marks that were valid before it are checked against the obstacles added or moved
    since, states a lock or limit does not move keep their collision verdicts
    (:mod:`mpv_planner.collision.records`); the verdicts are the full check's. Off: every
    state and motion is checked against the whole world after each change."""

    def __post_init__(self) -> None:
        _check_int(self, "connect_neighbours", 1)
        _check_number(self, "detour_penalty", 0.0)
        _check_number(self, "cost_bound", 1.0)
        _check_number(self, "time_limit", 0.0, strict=True, optional=True)
        for name in ("bends", "planned_detours", "shorten", "shortcut", "incremental"):
            _check_bool(self, name)
        _check_number(self, "shortcut_time", 0.0, strict=True)


@dataclass(frozen=True)
class FallbackSettings:
    """The complete planner a recovery falls back to when no candidate survives."""

    planner: str = "RRTConnect"
    """OMPL geometric planner (one of :data:`FALLBACK_PLANNERS`)."""
    time_limit: float = 5.0
    """Time budget of the fallback planner [s] (capped by the query time limit)."""
    range: float | None = None
    """Tree extension length [rad]; None derives it: ten checker resolutions, at most
    OMPL's default of a fifth of the reduced space's diagonal."""
    seeded: bool = False
    """Grow the planner's trees from the roadmap nodes the start and the goal reach
    through motions known valid (goal region: the goal and its nodes), not from the
    start and the goal alone (off: on the bundled problems it is not faster and its
    spliced paths are longer)."""

    def __post_init__(self) -> None:
        if self.planner not in FALLBACK_PLANNERS:
            raise SettingsError(f"unknown planner {self.planner!r}; valid planners: {', '.join(FALLBACK_PLANNERS)}")
        _check_number(self, "time_limit", 0.0, strict=True)
        _check_number(self, "range", 0.0, strict=True, optional=True)
        _check_bool(self, "seeded")


@dataclass(frozen=True)
class RoadmapSettings:
    """The PRM roadmap G the ranking is built on."""

    samples: int = 1500
    """Valid roadmap nodes to sample (the start and the goal come on top)."""
    neighbours: int = 5
    """Connection attempts per node: its nearest neighbours tried by a straight motion
    (the paper's K; its value is 5)."""
    sampler: tuple[tuple[str, float], ...] = (("uniform", 1.0),)
    """Mix of roadmap samplers as ``(name, weight)`` pairs, written as a mapping in
    YAML (``{uniform: 0.5, gaussian: 0.2, bridge: 0.2, obstacle: 0.1}``); names from
    :data:`SAMPLERS`, shares are weight / total [1]."""
    sampler_sigma: float = 0.25
    """Spread of the narrow-passage samplers (gaussian, bridge) and of the samples about
    the fallback planner's path: standard deviation per joint [rad] (> 0)."""

    def __post_init__(self) -> None:
        _check_int(self, "samples", 1)
        _check_int(self, "neighbours", 1)
        object.__setattr__(self, "sampler", _sampler_mix(self.sampler))
        _check_number(self, "sampler_sigma", 0.0, strict=True)


@dataclass(frozen=True)
class RankingSettings:
    """The topology, the coarsely diverse paths and their ranking (Algorithm 1)."""

    max_paths: int = 20
    """Coarsely diverse paths to extract (the paper's n)."""
    frechet_threshold: float | None = None
    """Discrete Fréchet distance a path must keep from every kept path [rad] (the
    paper's tau); None derives it from the start-goal distance."""
    clearance_scale: float = 5.0
    """Scale of the clearance in the Morse function f = delta / (1 + delta) exp(k d)
    [1/m] (the paper's k; d the clearance [m], delta the density)."""
    density_radius: float | None = None
    """Neighbourhood radius of the density delta of the Morse function [rad] (the
    paper's epsilon); None derives it: the median roadmap edge length."""
    persistence: float = 0.0
    """Persistence below which critical points are pruned as noise (0 keeps every
    minimum but noise ties)."""
    time_limit: float = 10.0
    """Budget for connecting the start and the goal while ranking [s] (> 0): while they
    are unconnected the roadmap grows by ``roadmap.samples / 2`` nodes per step for up to
    a quarter of it (the build counts), then the fallback planner gets what is left to
    plan between their components, and its path joins the roadmap
    (:mod:`mpv_planner.planning.connection`)."""
    path_samples: int = 200
    """Valid roadmap nodes sampled about the fallback planner's path once it joins the
    roadmap while ranking, so the diverse paths have alternatives near it (>= 0; 0 none)."""
    shorten: bool = True
    """Shorten the ranked paths at rank time inside their corridors
    (:mod:`mpv_planner.planning.path_shortening`: furthest-vertex shortcut, partial
    shortcuts, smoothing, every new motion validated at the checker's guarantee), the
    set kept pairwise distinct by the diverse paths' Fréchet test; the active path is
    the shortened top-ranked path. Off: the raw roadmap paths."""
    shorten_time: float = 10.0
    """Safety cap on the rank-time shortening of all ranked paths [s] (> 0); the work is
    bounded by counts, so the result does not depend on the machine's speed unless
    this cap cuts it: a path it does not reach keeps its raw roadmap version."""
    shorten_metric: str = "length"
    """What the rank-time shortening minimises: ``"length"``, the C-space length [rad],
    or ``"time"``, each joint's travel weighed by the inverse of its URDF velocity limit
    [s] (:mod:`mpv_planner.planning.path_metric`)."""

    def __post_init__(self) -> None:
        _check_int(self, "max_paths", 1)
        _check_bool(self, "shorten")
        _check_number(self, "shorten_time", 0.0, strict=True)
        if self.shorten_metric not in SHORTEN_METRICS:
            raise SettingsError(
                f"shorten_metric must be one of {', '.join(SHORTEN_METRICS)}, got {self.shorten_metric!r}"
            )
        _check_number(self, "frechet_threshold", 0.0, optional=True)
        _check_number(self, "clearance_scale", 0.0)
        _check_number(self, "density_radius", 0.0, strict=True, optional=True)
        _check_number(self, "persistence", 0.0)
        _check_number(self, "time_limit", 0.0, strict=True)
        _check_int(self, "path_samples", 0)


@dataclass(frozen=True)
class CheckerSettings:
    """Settings of a :class:`~mpv_planner.collision.checker.CollisionChecker`: the ``collision`` group."""

    resolution: float = 0.05
    """C-space step between checked states of a motion [rad (or m for prismatic joints)]."""
    self_collision: bool = True
    """Check link pairs against each other (outside the allowed set)."""
    allowed_samples: int = 2000
    """Random configurations used to compute the allowed self-collision pairs."""
    threads: int = 1
    """Threads a large batch (16 states and 4096 primitive-states on) is split across; 1
    for none (the default: recovery's batches are small, and a pool of threads waits on
    any core another process holds; ``docs/results/threads_recovery.txt``), 0 for
    numba's thread count (``NUMBA_NUM_THREADS``, by default every core)."""

    joint_cells: bool = True
    """Skip the self-collision test of two links a joint or two apart where the joints
    between them are in a cell proven free (:mod:`mpv_planner.collision.joint_cells`):
    exact, computed once per robot."""
    mesh_model: str = "triangles"
    """What a collision mesh is: ``"triangles"`` (its triangles, FCL BVH models, as MoveIt:
    the compiled GJK proves pieces free on their convex hulls and FCL decides the pieces
    whose hulls overlap) or ``"hulls"`` (the convex hull of each of its pieces, decided
    exactly in the compiled kernels; a conservative cover: states whose triangles are
    free may collide)."""
    lanes: int = kernels.LANES
    """States a batch check lays out side by side as a structure of arrays (1 to
    :data:`MAX_LANES`): their forward kinematics in one block, and each test's
    bounding-sphere screen computed for the whole block at once, then every state's
    exact tests with an exit at its first collision. 1 checks one state at a time.
    Verdicts do not depend on it."""
    padding: float = 0.0
    """Clearance every state and motion keeps from the obstacles and from the links it may
    hit (outside the allowed pairs), as MoveIt's padding [m]: a state is valid only when
    a lower bound on each of those distances (GJK on the convex shapes,
    :func:`mpv_planner.kernels.states_clear`) exceeds it. 0 checks collision only."""
    motion_check: str = "sampled"
    """How a motion is validated: ``"sampled"`` (its states at most ``resolution`` apart,
    as MoveIt and OMPL do) or ``"certified"`` (proven free at every configuration on it,
    :mod:`mpv_planner.collision.certified`)."""
    gate: str = "certified"
    """What a path must pass before it is returned, and a trajectory before it is published:
    ``"certified"`` (every motion of the path, and every chord of the executed blends,
    proven free at every configuration on it, :meth:`CollisionChecker.certify`; a path
    that fails is refused as invalid and the recovery goes on to its next method) or
    ``"sampled"`` (the sampled checks of ``motion_check`` alone). With
    ``motion_check="certified"`` every motion is certified already and the gate adds
    nothing."""

    def __post_init__(self) -> None:
        for name, options in (("mesh_model", MESH_MODELS), ("motion_check", MOTION_CHECKS), ("gate", GATES)):
            if getattr(self, name) not in options:
                raise SettingsError(f"{name} must be one of {', '.join(options)}, got {getattr(self, name)!r}")
        if (
            isinstance(self.padding, bool)
            or not isinstance(self.padding, (int, float))
            or not math.isfinite(self.padding)
            or not 0.0 <= self.padding <= MAX_PADDING
        ):
            raise SettingsError(f"padding must be a distance from 0 to {MAX_PADDING} [m], got {self.padding!r}")
        _check_number(self, "resolution", 0.0, strict=True)
        _check_bool(self, "self_collision")
        _check_int(self, "allowed_samples", 1)
        if isinstance(self.threads, bool) or not isinstance(self.threads, int) or self.threads < 0:
            raise SettingsError(f"threads must be a non-negative integer (0 for every core), got {self.threads!r}")
        _check_bool(self, "joint_cells")
        if isinstance(self.lanes, bool) or not isinstance(self.lanes, int) or not 1 <= self.lanes <= MAX_LANES:
            raise SettingsError(
                f"lanes must be an integer from 1 to {MAX_LANES} (1: one state at a time), got {self.lanes!r}"
            )


GROUPS: dict[str, type] = {
    "roadmap": RoadmapSettings,
    "ranking": RankingSettings,
    "recovery": RecoverySettings,
    "fallback": FallbackSettings,
    "collision": CheckerSettings,
}
"""The groups of :class:`PlannerSettings`, by key."""

FLAT_KEYS: dict[str, str] = {
    "samples": "roadmap.samples",
    "k": "roadmap.neighbours",
    "rank_time_limit": "ranking.time_limit",
    "sampler": "roadmap.sampler",
    "sampler_sigma": "roadmap.sampler_sigma",
    "path_samples": "ranking.path_samples",
    "max_paths": "ranking.max_paths",
    "tau": "ranking.frechet_threshold",
    "morse_k": "ranking.clearance_scale",
    "morse_eps": "ranking.density_radius",
    "persistence": "ranking.persistence",
    "shorten_ranked": "ranking.shorten",
    "shorten_time": "ranking.shorten_time",
    "connect_neighbours": "recovery.connect_neighbours",
    "detour_penalty": "recovery.detour_penalty",
    "cost_bound": "recovery.cost_bound",
    "query_time_limit": "recovery.time_limit",
    "shortcut": "recovery.shortcut",
    "shortcut_time": "recovery.shortcut_time",
    "fallback_planner": "fallback.planner",
    "fallback_time_limit": "fallback.time_limit",
    "fallback_range": "fallback.range",
    "fallback_seeded": "fallback.seeded",
    "resolution": "collision.resolution",
    "mesh_model": "collision.mesh_model",
}
"""Flat planner keys and the grouped key each one is (a flat key is refused, naming it)."""

GONE_KEYS: dict[str, str] = {
    "growth_steps": "ranking.time_limit",
    "roadmap.growth_steps": "ranking.time_limit",
}
"""Planner keys that are no setting any more, flat or grouped, and the grouped key that
does their work (refused, naming it): the roadmap grows while the start and the goal are
unconnected for as long as ``ranking.time_limit`` allows, not a fixed number of steps."""


_TRAJECTORY_FIELDS = frozenset(f.name for f in fields(TrajectorySettings))


def _group(cls: type, data: Any, where: str) -> Any:
    """A settings group from a mapping; unknown keys and bad values are errors naming ``where``."""
    if isinstance(data, cls):
        return data
    if not isinstance(data, Mapping):
        raise SettingsError(f"{where} must be a mapping of settings, got {data!r}")
    names = {f.name: f for f in fields(cls)}
    unknown = [k for k in data if k not in names]
    if unknown:
        raise SettingsError(f"{where}: unknown setting {unknown[0]!r}; valid settings: {', '.join(sorted(names))}")
    kwargs = dict(data)
    for name, v in kwargs.items():
        # YAML and JSON write 2 for 2.0: a whole number is a float where a float is asked for
        if str(names[name].type).startswith("float") and isinstance(v, int) and not isinstance(v, bool):
            kwargs[name] = float(v)
    try:
        return cls(**kwargs)
    except SettingsError as e:
        raise SettingsError(f"{where}.{e}") from e


@dataclass(frozen=True)
class PlannerSettings:
    """Everything that tunes ranking and recovery: the seed and five groups.

    Every field has a sensible default; scenarios override some.
    """

    seed: int = 1
    """Seed of every random choice (roadmap samples, ball placement, fallback, shortcuts)."""
    roadmap: RoadmapSettings = field(default_factory=RoadmapSettings)
    """The PRM roadmap."""
    ranking: RankingSettings = field(default_factory=RankingSettings)
    """Topology, diverse paths and ranking."""
    recovery: RecoverySettings = field(default_factory=RecoverySettings)
    """Recovery by minimal violation."""
    fallback: FallbackSettings = field(default_factory=FallbackSettings)
    """The complete planner recovery falls back to."""
    collision: CheckerSettings = field(default_factory=CheckerSettings)
    """The collision checker (its resolution and mesh model among them)."""

    def __post_init__(self) -> None:
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise SettingsError(f"seed must be a non-negative integer, got {self.seed!r}")
        for key, cls in GROUPS.items():
            if not isinstance(getattr(self, key), cls):
                raise SettingsError(f"{key} must be a {cls.__name__}, got {getattr(self, key)!r}")

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "settings") -> PlannerSettings:
        """Settings from a mapping of ``seed`` and groups (each a mapping of its fields).

        Raises:
            SettingsError: a flat key (the message names its grouped key), an unknown
                key, or an invalid value; every message names ``where`` and the key.
        """
        if not isinstance(data, Mapping):
            raise SettingsError(f"{where} must be a mapping of planner settings, got {data!r}")
        valid = ["seed", *GROUPS]
        for key in data:
            gone = [key] if key in GONE_KEYS else []
            if key in GROUPS and isinstance(data[key], Mapping):
                gone = [f"{key}.{name}" for name in data[key] if f"{key}.{name}" in GONE_KEYS]
            if gone:
                group, name = GONE_KEYS[gone[0]].split(".")
                raise SettingsError(
                    f"{where}: planner key {gone[0]!r} is gone: the roadmap grows while the start and the "
                    f"goal are unconnected, within {GONE_KEYS[gone[0]]!r} [s] (write {group}: {{{name}: ...}})"
                )
            if key == "trajectory" or key in _TRAJECTORY_FIELDS:
                name = "max_deviation" if key == "trajectory" else key
                raise SettingsError(
                    f"{where}: planner key {key!r} is not a planner setting; the trajectory settings are the "
                    f"scenario's top-level group 'trajectory' (write trajectory: {{{name}: ...}} beside planner:)"
                )
            if key in FLAT_KEYS:
                group, name = FLAT_KEYS[key].split(".")
                raise SettingsError(
                    f"{where}: planner key {key!r} is not a setting; it is {FLAT_KEYS[key]!r} "
                    f"(write {group}: {{{name}: ...}})"
                )
            if key not in valid:
                raise SettingsError(f"{where}: unknown planner setting {key!r}; valid settings: {', '.join(valid)}")
        kwargs: dict[str, Any] = {k: _group(c, data[k], f"{where}: {k}") for k, c in GROUPS.items() if k in data}
        try:
            return cls(seed=data.get("seed", 1), **kwargs)
        except SettingsError as e:
            raise SettingsError(f"{where}: {e}") from e

    def replace(self, **changes: Any) -> PlannerSettings:
        """A copy with some fields changed (validated): ``seed=2``, or a group given as a
        group object or as a mapping of the fields to change (``roadmap={"samples": 10}``)."""
        d: dict[str, Any] = {"seed": self.seed}
        for key, v in changes.items():
            if key in GROUPS and isinstance(v, Mapping):
                changes[key] = {**_fields(getattr(self, key)), **v}
        d.update({k: _fields(getattr(self, k)) for k in GROUPS})
        d.update(changes)
        return PlannerSettings.from_dict(d)

    def as_dict(self) -> dict[str, Any]:
        """The seed and every group's fields, as nested dicts (the grouped YAML keys)."""
        return {"seed": self.seed, **{k: _fields(getattr(self, k)) for k in GROUPS}}

    def ranking_key(self) -> dict[str, Any]:
        """The settings a ranking depends on, by name (part of a saved ranking's key).

        The collision settings a state's validity depends on are among them: a loaded
        roadmap's edges are taken for valid, so they must have been checked with the same.
        """
        r, k, c = self.roadmap, self.ranking, self.collision
        return {
            "seed": self.seed,
            "samples": r.samples,
            "neighbours": r.neighbours,
            "sampler": dict(r.sampler),
            "sampler_sigma": r.sampler_sigma,
            "rank_time_limit": k.time_limit,
            "path_samples": k.path_samples,
            "resolution": c.resolution,
            "padding": c.padding,
            "motion_check": c.motion_check,
            "mesh_model": c.mesh_model,
            "self_collision": c.self_collision,
            "allowed_samples": c.allowed_samples,
            "max_paths": k.max_paths,
            "frechet_threshold": k.frechet_threshold,
            "clearance_scale": k.clearance_scale,
            "density_radius": k.density_radius,
            "persistence": k.persistence,
            "shorten": k.shorten,
            "shorten_time": k.shorten_time,
            "shorten_metric": k.shorten_metric,
        }


def _fields(group: Any) -> dict[str, Any]:
    """A group's fields by name, the sampler mix as a mapping (as in YAML)."""
    d = {f.name: getattr(group, f.name) for f in fields(group)}
    if isinstance(group, RoadmapSettings):
        d["sampler"] = dict(group.sampler)
    return d


def _sampler_mix(value: Any) -> tuple[tuple[str, float], ...]:
    """A sampler mix (mapping or ``(name, weight)`` pairs) as pairs in :data:`SAMPLERS` order.

    Raises:
        SettingsError: not a mapping, an unknown sampler, a weight that is not a finite
            number >= 0, or weights summing to zero.
    """
    if isinstance(value, Mapping):
        items = list(value.items())
    elif isinstance(value, (tuple, list)) and all(isinstance(p, (tuple, list)) and len(p) == 2 for p in value):
        items = [tuple(p) for p in value]
    else:
        raise SettingsError(f"sampler must be a mapping sampler -> weight over {', '.join(SAMPLERS)}, got {value!r}")
    mix: dict[str, float] = {}
    for name, w in items:
        if name not in SAMPLERS:
            raise SettingsError(f"sampler: unknown sampler {name!r}; valid samplers: {', '.join(SAMPLERS)}")
        if isinstance(w, bool) or not isinstance(w, (int, float)) or not math.isfinite(w) or w < 0:
            raise SettingsError(f"sampler: weight of {name!r} must be a finite number >= 0, got {w!r}")
        mix[name] = float(w)
    if sum(mix.values()) <= 0:
        raise SettingsError(f"sampler: the weights must not all be zero, got {dict(items)}")
    return tuple((n, mix[n]) for n in SAMPLERS if n in mix)
