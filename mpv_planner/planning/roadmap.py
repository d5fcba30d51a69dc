"""PRM roadmap over the planning joints, with validity marks.

:meth:`Roadmap.build` samples valid configurations, connects each to its K nearest
neighbours with straight motions checked in one batch, and records each node's
visibility j (successful connections out of its K attempts; Proposition 2). The
result is a plain object tests can inspect; planning consumes it.

Validity is kept as marks (``VALID``, ``INVALID``, ``UNKNOWN``) on nodes and edges.
A C-space change never deletes anything: it resets the marks of the changed C-space
to ``UNKNOWN`` and they are filled in lazily as recovery checks what it needs, so
removing an obstacle again restores every node and edge it had blocked. The
:attr:`Roadmap.ledger` remembers what each node and edge was last valid under
(:mod:`mpv_planner.collision.records`): deciding an unknown mark then checks only what
changed since (the obstacles added or moved), with the full check's verdict.
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.collision.records import ValidityLedger
from mpv_planner.errors import RoadmapError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.planning.sampling import SamplerMix

UNKNOWN: int = -1
"""Mark: not checked in the current C-space."""
INVALID: int = 0
"""Mark: invalid in the current C-space."""
VALID: int = 1
"""Mark: valid in the current C-space."""

FORMAT_VERSION = 1


def kdtree_coordinates(cspace: ConfigurationSpace, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Coordinates and ``boxsize`` for a periodic cKDTree matching the C-space metric.

    Continuous joints are periodic with period 2 pi; other joints get a box larger than
    twice their range, which makes the periodic metric equal the plain one.
    """
    lo, hi = cspace.nominal_lower, cspace.nominal_upper
    span = np.maximum(hi - lo, 1e-9)
    X = np.asarray(Q, dtype=float) - lo
    box = 3.0 * span + 1.0
    box[cspace.continuous] = 2.0 * math.pi
    X[:, cspace.continuous] = np.mod(X[:, cspace.continuous], 2.0 * math.pi)
    X = np.minimum(np.maximum(X, 0.0), np.nextafter(box, 0))
    return X, box


def _connect(
    checker: CollisionChecker, nodes: np.ndarray, first: int, k: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Valid edges from ``nodes[first:]`` to their K nearest nodes (all of ``nodes``).

    Every node must be a checked valid configuration (its ends are not re-checked).

    Returns:
        ``(edges, visibility, lengths)``: (E, 2) unique pairs i < j, the successful
        connections out of each of ``nodes[first:]``'s own K attempts, and edge lengths.
    """
    cs = checker.cspace
    N = len(nodes)
    X, box = kdtree_coordinates(cs, nodes)
    kk = min(k + 1, N)
    _, nbr = cKDTree(X, boxsize=box).query(X[first:], k=kk)
    nbr = np.asarray(nbr).reshape(N - first, kk)[:, 1:]
    src = np.repeat(np.arange(first, N), nbr.shape[1])
    dst = nbr.reshape(-1)
    keep = dst < N
    src, dst = src[keep], dst[keep]
    a, b = np.minimum(src, dst), np.maximum(src, dst)
    pairs = np.unique(np.stack([a, b], axis=1), axis=0)
    good = pairs[checker.motions_valid(nodes[pairs[:, 0]], nodes[pairs[:, 1]], ends_known_valid=True)]
    good_set = set(map(tuple, good.tolist()))
    success = np.array([(x, y) in good_set for x, y in zip(a.tolist(), b.tolist())], dtype=bool)
    visibility = np.bincount(src[success] - first, minlength=N - first).astype(int)
    lengths = np.asarray(cs.distance(nodes[good[:, 0]], nodes[good[:, 1]]), dtype=float).reshape(-1)
    return good.astype(np.int64), visibility, lengths


def cs_distance(checker: CollisionChecker, nodes: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """C-space lengths of the motions ``nodes[pairs[:, 0]] -> nodes[pairs[:, 1]]`` [rad]."""
    if len(pairs) == 0:
        return np.zeros(0)
    return np.asarray(checker.cspace.distance(nodes[pairs[:, 0]], nodes[pairs[:, 1]]), dtype=float).reshape(-1)


@dataclass
class Roadmap:
    """A PRM roadmap.

    Attributes:
        nodes: (N, n) full configurations; node 0 is the start, node 1 the goal.
        edges: (E, 2) node index pairs (i < j), all valid when built.
        lengths: (E,) C-space edge lengths [rad].
        visibility: (N,) successful connections out of K attempts per node (j).
        k: connection attempts per node (K).
        node_mark, edge_mark: validity marks in the current C-space.
        key: what the roadmap was built for (robot, world, C-space, settings).
        build_time: seconds spent in :meth:`build`.
        checks: states checked while building.
        ledger: the records the marks were last valid under, and of the paths known
            valid (:class:`~mpv_planner.collision.records.ValidityLedger`; filled by the
            planner, empty by default: every unknown mark is then checked in full).
    """

    nodes: np.ndarray
    edges: np.ndarray
    lengths: np.ndarray
    visibility: np.ndarray
    k: int
    key: dict = field(default_factory=dict)
    build_time: float = 0.0
    checks: int = 0
    # None (the default) means every mark VALID, filled in by __post_init__
    node_mark: np.ndarray = field(default=None)  # type: ignore[arg-type]
    edge_mark: np.ndarray = field(default=None)  # type: ignore[arg-type]
    start: int = 0
    goal: int = 1
    ledger: ValidityLedger = field(default_factory=ValidityLedger, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.node_mark is None:
            self.node_mark = np.full(len(self.nodes), VALID, dtype=np.int8)
        if self.edge_mark is None:
            self.edge_mark = np.full(len(self.edges), VALID, dtype=np.int8)

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return len(self.nodes)

    @property
    def n_edges(self) -> int:
        """Number of edges."""
        return len(self.edges)

    # ------------------------------------------------------------------ build
    @classmethod
    def build(
        cls,
        checker: CollisionChecker,
        start: np.ndarray,
        goal: np.ndarray,
        samples: int,
        k: int = 5,
        seed: int = 1,
        key: dict | None = None,
        max_attempts_factor: int = 200,
        sampler: SamplerMix | None = None,
    ) -> Roadmap:
        """Sample and connect a PRM in the checker's C-space (Algorithm 1's dense graph G).

        Args:
            checker: collision checker of the initial C-space.
            start, goal: full configurations, become nodes 0 and 1.
            samples: valid nodes to sample besides start and goal.
            k: nearest neighbours to attempt per node (K).
            seed: seed of the samples.
            key: identity stored with the roadmap (see :func:`roadmap_key`).
            max_attempts_factor: give up after ``samples * factor`` samples.
            sampler: the sampler mix; None for uniform samples.

        Returns:
            The roadmap, every node and edge marked valid.

        Raises:
            RoadmapError: start or goal invalid, or not enough valid samples.

        Notes:
            Sampling and edge checks are batched: O(samples · K · L / resolution) states
            through the batched checker; neighbour search with a periodic cKDTree.
        """
        t0 = time.perf_counter()
        checks0 = checker.stats.states
        cs = checker.cspace
        start = cs.check_full(start, "start")
        goal = cs.check_full(goal, "goal")
        for what, q in (("start", start), ("goal", goal)):
            if not checker.is_valid(q):
                raise RoadmapError(f"{what} configuration is invalid: {checker.explain(q)}")
        rng = np.random.default_rng(seed)
        limit = max(1000, samples * max_attempts_factor)
        drawn = (sampler or SamplerMix()).sample(checker, rng, samples, limit)
        nodes = np.vstack([start[None], goal[None], drawn])
        good, visibility, lengths = _connect(checker, nodes, 0, k)
        rm = cls(
            nodes=nodes,
            edges=good,
            lengths=lengths,
            visibility=visibility,
            k=int(k),
            key=dict(key or {}),
        )
        rm.build_time = time.perf_counter() - t0
        rm.checks = checker.stats.states - checks0
        return rm

    def grow(
        self,
        checker: CollisionChecker,
        samples: int,
        seed: int,
        max_attempts_factor: int = 200,
        sampler: SamplerMix | None = None,
    ) -> int:
        """Add ``samples`` valid nodes, each connected to its K nearest nodes (PRM growth).

        Used when the first roadmap leaves start and goal unconnected. Existing nodes
        keep their visibility (their own K attempts were made at build time); marks of
        the new nodes and edges are ``VALID`` (the checker's C-space must be the one the
        roadmap was built in).

        Args:
            checker: collision checker of the roadmap's C-space.
            samples: valid nodes to add.
            seed: seed of the new samples (use a different one per growth step).
            max_attempts_factor: give up after ``samples * factor`` samples.
            sampler: the sampler mix; None for uniform samples.

        Returns:
            Number of edges added.

        Raises:
            RoadmapError: not enough valid samples.

        Notes:
            O(samples · K · L / resolution) states checked; the cKDTree is rebuilt
            over all nodes.
        """
        t0 = time.perf_counter()
        checks0 = checker.stats.states
        rng = np.random.default_rng(seed)
        new = (sampler or SamplerMix()).sample(checker, rng, samples, max(1000, samples * max_attempts_factor))
        self.build_time += time.perf_counter() - t0
        self.checks += checker.stats.states - checks0
        return self.add_nodes(checker, new)

    def add_nodes(self, checker: CollisionChecker, new: np.ndarray, edges: np.ndarray | None = None) -> int:
        """Add valid configurations as nodes, each connected to its K nearest nodes.

        Args:
            checker: collision checker of the roadmap's C-space.
            new: ``(m, n)`` configurations the checker found valid (not re-checked);
                they become nodes ``n_nodes .. n_nodes + m - 1``.
            edges: optional ``(e, 2)`` node pairs (new ids included) of motions the
                caller wants as edges as well (a planner's path): each is checked at
                the checker's resolution here and added once.

        Returns:
            Number of edges added.

        Raises:
            RoadmapError: one of ``edges`` is not a valid motion or names no node.

        Notes:
            As :meth:`grow` without the sampling: O(m · K · L / resolution) states.
        """
        t0 = time.perf_counter()
        checks0 = checker.stats.states
        nodes = np.vstack([self.nodes, np.asarray(new, dtype=float).reshape(-1, self.nodes.shape[1])])
        good, visibility, lengths = _connect(checker, nodes, self.n_nodes, self.k)
        if edges is not None and len(edges):
            extra = np.sort(np.asarray(edges, dtype=np.int64).reshape(-1, 2), axis=1)
            if extra.min() < 0 or extra.max() >= len(nodes) or np.any(extra[:, 0] == extra[:, 1]):
                raise RoadmapError(
                    f"edges to add must join two different nodes among {len(nodes)}, got {extra.tolist()}"
                )
            extra = np.unique(extra, axis=0)
            have = set(map(tuple, np.vstack([self.edges, good]).tolist()))
            extra = extra[[tuple(e) not in have for e in extra.tolist()]]
            ok = checker.motions_valid(nodes[extra[:, 0]], nodes[extra[:, 1]], ends_known_valid=True)
            if not ok.all():
                bad = extra[~ok][0].tolist()
                raise RoadmapError(f"the motion between nodes {bad[0]} and {bad[1]} is invalid; it cannot be an edge")
            good = np.vstack([good, extra])
            lengths = np.concatenate([lengths, np.asarray(cs_distance(checker, nodes, extra), dtype=float)])
        added = len(nodes) - self.n_nodes
        self.nodes = nodes
        self.edges = np.vstack([self.edges, good]).astype(np.int64)
        self.lengths = np.concatenate([self.lengths, lengths])
        self.visibility = np.concatenate([self.visibility, visibility])
        self.node_mark = np.concatenate([self.node_mark, np.full(added, VALID, dtype=self.node_mark.dtype)])
        self.edge_mark = np.concatenate([self.edge_mark, np.full(len(good), VALID, dtype=self.edge_mark.dtype)])
        self.build_time += time.perf_counter() - t0
        self.checks += checker.stats.states - checks0
        return len(good)

    def edge_lookup(self) -> dict[tuple[int, int], int]:
        """``{(i, j): edge id}`` in both orders (built once, cached on the roadmap)."""
        cached = getattr(self, "_lookup", None)
        if cached is None or cached[0] != self.n_edges:
            from mpv_planner.planning.graph import edge_index

            cached = (self.n_edges, edge_index(self.edges))
            self._lookup = cached
        return cached[1]

    # ------------------------------------------------------------------ marks
    def reset_marks(self, valid: bool = False) -> None:
        """Set every mark to ``VALID`` (the C-space the roadmap was built in) or ``UNKNOWN``."""
        v = VALID if valid else UNKNOWN
        self.node_mark[:] = v
        self.edge_mark[:] = v

    def mark_nodes(self, checker: CollisionChecker, cspace: ConfigurationSpace, idx: np.ndarray) -> np.ndarray:
        """Check the still-unknown nodes among ``idx`` (projected into ``cspace``) in one batch.

        Returns:
            (len(idx),) bool validity of the nodes in ``idx``.
        """
        idx = np.asarray(idx, dtype=int)
        todo = idx[self.node_mark[idx] == UNKNOWN]
        if todo.size:
            todo = np.unique(todo)
            scope = self.ledger.node_scope(checker, cspace, self.nodes, todo)
            X = cspace.constrain(self.nodes[todo])
            ok = checker.are_valid(X) if scope is None else checker.are_valid_scoped(X, scope)
            self.node_mark[todo] = np.where(ok, VALID, INVALID)
        return self.node_mark[idx] == VALID

    def mark_out_of_bounds(self, cspace: ConfigurationSpace) -> int:
        """Mark the unknown nodes outside ``cspace``'s bounds (projected) invalid.

        A bounds test costs no collision check, so after a joint's range is cut this
        marks all the nodes it excludes at once, and a lazy search never offers them.

        Returns:
            The number of nodes newly marked invalid.
        """
        todo = np.flatnonzero(self.node_mark == UNKNOWN)
        if todo.size == 0:
            return 0
        out = todo[~cspace.within_bounds(cspace.constrain(self.nodes[todo]))]
        self.node_mark[out] = INVALID
        return int(out.size)

    def mark_edges(
        self,
        checker: CollisionChecker,
        cspace: ConfigurationSpace,
        eidx: np.ndarray,
        stop_at_first_invalid: bool = False,
    ) -> np.ndarray:
        """Check the still-unknown edges among ``eidx`` (projected into ``cspace``) in one batch.

        An edge with an invalid end is invalid without a motion check. With
        ``stop_at_first_invalid`` (the edges of one path: all or nothing) checking stops
        once one edge is found invalid, and unfinished edges stay ``UNKNOWN``.

        Returns:
            (len(eidx),) bool validity of the edges in ``eidx``.
        """
        eidx = np.asarray(eidx, dtype=int)
        todo = np.unique(eidx[self.edge_mark[eidx] == UNKNOWN])
        if todo.size:
            ends = self.edges[todo]
            nodes_ok = self.mark_nodes(checker, cspace, ends.reshape(-1)).reshape(-1, 2).all(axis=1)
            self.edge_mark[todo[~nodes_ok]] = INVALID
            rest = todo[nodes_ok]
            if rest.size:
                A = cspace.constrain(self.nodes[self.edges[rest, 0]])
                B = cspace.constrain(self.nodes[self.edges[rest, 1]])
                scope = self.ledger.edge_scope(checker, cspace, self.nodes, self.edges, rest)
                stop = stop_at_first_invalid
                if scope is None:
                    ok, decided = checker.motions_status(A, B, ends_known_valid=True, stop_at_first_invalid=stop)
                else:
                    ok, decided = checker.motions_status_scoped(
                        A, B, scope, ends_known_valid=True, stop_at_first_invalid=stop
                    )
                self.edge_mark[rest[decided]] = np.where(ok[decided], VALID, INVALID)
        return self.edge_mark[eidx] == VALID

    # ------------------------------------------------------------------ persistence
    def save(self, path: str | Path, extra: dict[str, np.ndarray] | None = None) -> None:
        """Write the roadmap (and ``extra`` arrays) to an ``.npz`` file with its key."""
        arrays: dict[str, Any] = dict(
            nodes=self.nodes,
            edges=self.edges,
            lengths=self.lengths,
            visibility=self.visibility,
            meta=np.array(
                json.dumps(
                    {
                        "format": FORMAT_VERSION,
                        "k": self.k,
                        "key": self.key,
                        "build_time": self.build_time,
                        "checks": self.checks,
                    }
                )
            ),
        )
        for name, arr in (extra or {}).items():
            arrays["extra_" + name] = arr
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "wb") as f:
            np.savez_compressed(f, **arrays)

    @staticmethod
    def stored_key(path: str | Path) -> dict:
        """The key a roadmap file was saved with (:func:`roadmap_key`), read without its arrays.

        Raises:
            RoadmapError: unreadable file or another format.
        """
        try:
            with np.load(Path(path), allow_pickle=False) as z:
                meta = json.loads(str(z["meta"]))
        except (OSError, KeyError, ValueError) as e:
            raise RoadmapError(f"cannot read roadmap {path}: {e}") from e
        if meta.get("format") != FORMAT_VERSION:
            raise RoadmapError(f"roadmap {path} has format {meta.get('format')}, expected {FORMAT_VERSION}")
        return dict(meta.get("key", {}))

    @classmethod
    def load(cls, path: str | Path, key: dict | None = None) -> tuple[Roadmap, dict[str, np.ndarray]]:
        """Read a roadmap written by :meth:`save`.

        Args:
            path: the ``.npz`` file.
            key: when given, the key the roadmap must have been built for.

        Returns:
            The roadmap (marks valid) and the ``extra`` arrays.

        Raises:
            RoadmapError: unreadable file, or a key that differs (names the differing fields).
        """
        try:
            with np.load(Path(path), allow_pickle=False) as z:
                meta = json.loads(str(z["meta"]))
                data = {n: z[n] for n in z.files}
        except (OSError, KeyError, ValueError) as e:
            raise RoadmapError(f"cannot read roadmap {path}: {e}") from e
        if meta.get("format") != FORMAT_VERSION:
            raise RoadmapError(f"roadmap {path} has format {meta.get('format')}, expected {FORMAT_VERSION}")
        stored = meta.get("key", {})
        if key is not None and _canonical(stored) != _canonical(key):
            diff = sorted(k for k in set(stored) | set(key) if _canonical(stored.get(k)) != _canonical(key.get(k)))
            raise RoadmapError(
                f"roadmap {path} was built for a different problem (differs in: {', '.join(diff)}); "
                "rebuild it with rank"
            )
        rm = cls(
            nodes=data["nodes"],
            edges=data["edges"],
            lengths=data["lengths"],
            visibility=data["visibility"],
            k=int(meta["k"]),
            key=stored,
            build_time=float(meta.get("build_time", 0.0)),
            checks=int(meta.get("checks", 0)),
        )
        extra = {n[len("extra_") :]: v for n, v in data.items() if n.startswith("extra_")}
        return rm, extra


def _canonical(obj: Any) -> str:
    return json.dumps(obj, sort_keys=True, default=float)


def roadmap_key(robot, world, cspace: ConfigurationSpace, settings: dict, start, goal) -> dict:
    """The identity of a roadmap: robot (URDF digest), world, C-space, settings, start, goal."""
    return {
        "robot": robot.digest,
        "world": hashlib.sha256(_canonical(world.to_list()).encode()).hexdigest(),
        "cspace": cspace.key(),
        "settings": settings,
        "start": [round(float(x), 9) for x in np.asarray(start)],
        "goal": [round(float(x), 9) for x in np.asarray(goal)],
    }
