"""The allowed-collision matrix: link pairs whose self-collision is not checked.

From an SRDF, the pairs are its ``disable_collisions`` entries plus the adjacent
links. Without one they are computed as MoveIt's setup assistant does: adjacent
links, pairs colliding in the default configuration, pairs colliding in nearly every
random sample ("always") and pairs colliding in none of them ("never"). The computed
matrix is kept in memory and on disk (``$MPV_PLANNER_CACHE_DIR/acm`` or
``~/.cache/mpv_planner/acm``, one JSON file per URDF digest, sample count, seed and
format version), so a robot's first checker pays the sampling once per machine.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import fcl
import numpy as np

from mpv_planner.collision.geometry import fcl_geometry
from mpv_planner.errors import RobotModelError
from mpv_planner.model.robot import RobotModel

_MARGIN = 1e-9
REASONS = ("adjacent", "default", "always", "never", "srdf")
"""Why a pair is allowed: adjacent links; colliding in the default configuration;
colliding in at least ``always_fraction`` of the samples; in none of them; an SRDF
``disable_collisions`` entry."""


@dataclass(frozen=True)
class AllowedCollisions:
    """Allowed link pairs and why each was allowed."""

    pairs: frozenset[tuple[int, int]]
    """Pairs (i < j) of link indices (``RobotModel.link_names``)."""
    reasons: dict[tuple[int, int], str]
    """Per pair, one of :data:`REASONS` (the first that applies)."""
    samples: int
    """Random configurations sampled (0 from an SRDF)."""

    def report(self, robot: RobotModel) -> dict[str, list[tuple[str, str]]]:
        """Per reason, the allowed pairs as link names (for logs and the node's diagnostics)."""
        out: dict[str, list[tuple[str, str]]] = {r: [] for r in REASONS}
        names = robot.link_names
        for (a, b), why in sorted(self.reasons.items()):
            out[why].append((names[a], names[b]))
        return {k: v for k, v in out.items() if v}

    def summary(self, robot: RobotModel) -> str:
        """One line: how many pairs were disabled for each reason."""
        rep = self.report(robot)
        parts = [f"{len(v)} {k}" for k, v in rep.items()]
        return f"{len(self.pairs)} link pairs not checked for self-collision ({', '.join(parts) or 'none'})"


def _pair(a: int, b: int) -> tuple[int, int]:
    return (a, b) if a < b else (b, a)


def from_srdf(robot: RobotModel) -> AllowedCollisions:
    """The SRDF's ``disable_collisions`` pairs plus the adjacent links.

    Raises:
        RobotModelError: no SRDF, or an entry naming a link the robot does not have.
    """
    if robot.srdf is None:
        raise RobotModelError(f"robot {robot.name!r} has no SRDF")
    reasons = {p: "adjacent" for p in robot.adjacent_links}
    for l1, l2, _ in robot.srdf.disabled:
        try:
            key = _pair(robot.link_index(l1), robot.link_index(l2))
        except RobotModelError as e:
            raise RobotModelError(f"{robot.srdf.source}: <disable_collisions> {l1!r} / {l2!r}: {e}") from e
        reasons.setdefault(key, "srdf")
    return AllowedCollisions(frozenset(reasons), reasons, 0)


def compute(
    robot: RobotModel,
    samples: int = 2000,
    seed: int = 0,
    always_fraction: float = 0.95,
    mesh_model: str = "triangles",
) -> AllowedCollisions:
    """Allowed pairs as MoveIt's setup assistant computes them.

    A pair is allowed when the links are adjacent (share a joint, geometry-less links
    skipped), collide in the default configuration, never collide over ``samples``
    seeded random configurations, or collide in at least ``always_fraction`` of them.

    Args:
        robot: the robot.
        samples: number of random configurations.
        seed: seed of the sample.
        always_fraction: fraction of samples above which a pair counts as always colliding.
        mesh_model: the meshes' geometry (``"triangles"`` or ``"hulls"``, as
            :class:`~mpv_planner.collision.checker.CheckerSettings`): convex hulls of
            neighbouring links often overlap in every configuration where their
            triangles do not.

    Notes:
        Bounding-sphere tests in numpy decide most primitive pairs; FCL (meshes as
        BVH models) runs only where the spheres overlap, once per pair and state until
        the pair is found colliding. O(samples * P^2) numpy work for P primitives.
    """
    prims = robot.primitives
    reasons: dict[tuple[int, int], str] = {p: "adjacent" for p in robot.adjacent_links}
    links = sorted({p.link for p in prims})
    if len(links) < 2:
        return AllowedCollisions(frozenset(reasons), reasons, samples)
    rng = np.random.default_rng(seed)
    Q = rng.uniform(robot.lower, robot.upper, size=(samples, robot.dof))
    Q = np.vstack([robot.default_configuration()[None], Q])
    Rw, Cw = robot.primitive_poses(Q)
    radius = np.array([p.bounding_radius for p in prims])
    objs = [fcl.CollisionObject(fcl_geometry(p, mesh_model), fcl.Transform()) for p in prims]
    req = fcl.CollisionRequest()
    plink = np.array([p.link for p in prims])
    pair_hits: dict[tuple[int, int], np.ndarray] = {}
    for a in range(len(prims)):
        for b in range(a + 1, len(prims)):
            la, lb = int(plink[a]), int(plink[b])
            if la == lb:
                continue
            key = _pair(la, lb)
            if key in reasons:
                continue
            d = np.linalg.norm(Cw[:, a] - Cw[:, b], axis=-1)
            near = np.flatnonzero(d <= radius[a] + radius[b] + _MARGIN)
            hits = pair_hits.setdefault(key, np.zeros(len(Q), dtype=bool))
            for s in near:
                if hits[s]:
                    continue
                objs[a].setRotation(Rw[s, a])
                objs[a].setTranslation(Cw[s, a])
                objs[b].setRotation(Rw[s, b])
                objs[b].setTranslation(Cw[s, b])
                if fcl.collide(objs[a], objs[b], req, fcl.CollisionResult()) > 0:
                    hits[s] = True
    for key, hits in pair_hits.items():
        if hits[0]:
            reasons[key] = "default"
        elif not hits[1:].any():
            reasons[key] = "never"
        elif hits[1:].mean() >= always_fraction:
            reasons[key] = "always"
    return AllowedCollisions(frozenset(reasons), reasons, samples)


def cache_dir() -> Path:
    """Directory of the on-disk cache: ``$MPV_PLANNER_CACHE_DIR/acm``, else
    ``$XDG_CACHE_HOME/mpv_planner/acm`` or ``~/.cache/mpv_planner/acm``."""
    env = os.environ.get("MPV_PLANNER_CACHE_DIR")
    if env:
        return Path(env) / "acm"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "mpv_planner" / "acm"


def _load(path: Path, robot: RobotModel) -> AllowedCollisions | None:
    try:
        data = json.loads(path.read_text())
        index = {n: i for i, n in enumerate(robot.link_names)}
        reasons = {_pair(index[a], index[b]): str(why) for a, b, why in data["pairs"]}
        if not set(reasons.values()) <= set(REASONS):
            return None
        return AllowedCollisions(frozenset(reasons), reasons, int(data["samples"]))
    except (OSError, ValueError, KeyError, TypeError):
        return None  # absent or unreadable: computed again


def _store(path: Path, acm: AllowedCollisions, robot: RobotModel) -> None:
    names = robot.link_names
    data = {
        "robot": robot.name,
        "samples": acm.samples,
        "pairs": [[names[a], names[b], why] for (a, b), why in sorted(acm.reasons.items())],
    }
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # write then rename: a reader never sees half a file
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "w") as fh:
            json.dump(data, fh)
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only home: the matrix stays in memory only


_MEMORY: dict[tuple[str, int, int, str], AllowedCollisions] = {}
_FORMAT = 1
"""Version of :func:`compute` and of the cache files (part of their names: a change of
the algorithm never reads an older file)."""


def allowed_collisions(
    robot: RobotModel, samples: int = 2000, seed: int = 0, mesh_model: str = "triangles"
) -> AllowedCollisions:
    """The robot's allowed-collision matrix: from its SRDF when it has one, else
    :func:`compute`, cached in memory and on disk per URDF digest, samples, seed and mesh
    model."""
    if robot.srdf is not None:
        return from_srdf(robot)
    key = (robot.digest, samples, seed, mesh_model)
    if key in _MEMORY:
        return _MEMORY[key]
    model = "" if mesh_model == "triangles" or not robot.has_meshes else f"-{mesh_model}"
    path = cache_dir() / f"{robot.digest[:32]}-{samples}-{seed}{model}-v{_FORMAT}.json"
    acm = _load(path, robot)
    if acm is None:
        acm = compute(robot, samples, seed, mesh_model=mesh_model)
        _store(path, acm, robot)
    _MEMORY[key] = acm
    return acm


def compute_allowed_pairs(
    robot: RobotModel, samples: int = 2000, seed: int = 0, always_fraction: float = 0.95
) -> frozenset[tuple[int, int]]:
    """The pairs of :func:`compute` (no cache, SRDF ignored)."""
    return compute(robot, samples, seed, always_fraction).pairs


def allowed_pairs(
    robot: RobotModel, samples: int = 2000, seed: int = 0, mesh_model: str = "triangles"
) -> frozenset[tuple[int, int]]:
    """The pairs of :func:`allowed_collisions`."""
    return allowed_collisions(robot, samples, seed, mesh_model).pairs
