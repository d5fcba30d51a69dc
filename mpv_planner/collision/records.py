"""Validity records: what a verdict of the checker was decided against, and what must be
checked again after a change for the verdict to be the full check's.

A :class:`ValidityRecord` is a snapshot of what a checker checked against: its
obstacles by name, its C-space (locks, limits, held joints) and its identity (robot,
settings, allowed pairs). Something valid under a record (a state, a motion at the
resolution, the midpoints of a path) is, under the checker's current world and C-space:

- where the current C-space's projection of it equals the record's (bitwise; a lock or
  limit that does not move it): valid exactly when it is inside the current bounds and
  free of the obstacles that differ from the record's (added, moved or replaced;
  removed ones invalidate nothing). Its self-collision tests and its tests against the
  other obstacles are the same tests on the same poses. :func:`changed_slots` names
  those obstacles and :func:`unmoved` tests the projection;
- otherwise, or when the record does not cover the checker (another robot, settings,
  allowed pairs, planning joints or held-joint values; padding or certified motions,
  whose proofs span tests; a world edited in place since the checker read it):
  unknown, checked in full.

:class:`ValidityLedger` keeps the records of a roadmap's marks (per node and edge, the
last record it was valid under) and of the paths known valid, and turns them into the
:class:`~.scope.Scope` of a batch (:mod:`.scope`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.collision.scope import Scope
from mpv_planner.collision.settings import CheckerSettings
from mpv_planner.collision.validity import StateValidity
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import Obstacle

__all__ = ["ValidityLedger", "ValidityRecord", "changed_slots", "record_of", "unmoved"]

_MAX_PATHS = 16
"""Paths a ledger remembers (the most recent)."""
_MAX_RECORDS = 8
"""Records a ledger keeps before it drops those nothing refers to."""


@dataclass(frozen=True, eq=False)
class ValidityRecord:
    """What a checker checked against when a verdict was decided (see the module)."""

    obstacles: Mapping[str, Obstacle]
    """The obstacles by name."""
    cspace: ConfigurationSpace
    """A copy of the C-space."""
    robot: str
    """The robot's URDF digest."""
    settings: CheckerSettings
    """The checker's settings."""
    allowed: frozenset
    """The allowed self-collision link pairs."""


def record_of(checker: CollisionChecker) -> ValidityRecord | None:
    """The record of what ``checker`` checks against now; None when its world was edited in
    place after the checker read it (its obstacle table may differ from the world)."""
    v = checker.validity
    if v.world.version != v.world_version:
        return None
    return ValidityRecord({o.name: o for o in v.world}, v.cspace.copy(), v.robot.digest, v.settings, v.allowed)


def changed_slots(record: ValidityRecord, checker: CollisionChecker) -> np.ndarray | None:
    """The slots in ``checker``'s obstacle table of the obstacles that differ from
    ``record``'s (new or moved; int64, possibly empty), or None when the record does not
    cover the checker (see the module).

    Notes:
        O(n) for n obstacles: one identity (else equality) test per obstacle.
    """
    v = getattr(checker, "validity", None)
    if not isinstance(v, StateValidity):
        return None  # another kind of checker (a test double): nothing is known about it
    s = v.settings
    if s.padding > 0.0 or s.motion_check != "sampled":
        return None
    if record.robot != v.robot.digest or record.settings != s:
        return None
    if record.allowed is not v.allowed and record.allowed != v.allowed:
        return None
    if v.world.version != v.world_version:
        return None
    c0, c1 = record.cspace, v.cspace
    if (
        c0.joint_names != c1.joint_names
        or c0.robot_joint_names != c1.robot_joint_names
        or not np.array_equal(c0.continuous, c1.continuous)
        or not np.array_equal(np.asarray(c0.reference), np.asarray(c1.reference))
    ):
        return None
    old = record.obstacles
    names = []
    for o in v.world:
        was = old.get(o.name)
        if was is not o and was != o:
            names.append(o.name)
    return v._table.slots_of(names)


def unmoved(record: ValidityRecord, cspace: ConfigurationSpace, X: np.ndarray) -> np.ndarray:
    """Whether ``cspace`` projects each configuration of ``X`` (B, n) where the record's
    C-space did (locked joints held): (B,) bool."""
    X = np.atleast_2d(np.asarray(X, dtype=float))
    if record.cspace.locked == cspace.locked:
        return np.ones(len(X), dtype=bool)
    return np.all(record.cspace.constrain(X) == cspace.constrain(X), axis=1)


class ValidityLedger:
    """The records a roadmap's marks and the paths known valid were last valid under.

    Per roadmap node and edge, the index of the last record under which its mark was
    ``VALID`` (-1: none); a statement about an earlier world stays true, so a record is
    only ever replaced by a later one (:meth:`carry`). Per known path, its record and
    whether its midpoints were checked too.
    """

    def __init__(self) -> None:
        self.records: list[ValidityRecord] = []
        self.node_record = np.zeros(0, dtype=np.int64)
        """(N,) per roadmap node, its record (index into :attr:`records`), -1 for none."""
        self.edge_record = np.zeros(0, dtype=np.int64)
        """(E,) per roadmap edge, the same."""
        self.paths: list[tuple[np.ndarray, int, bool]] = []
        """``(path, record, midpoints checked)`` of the paths known valid, newest last."""
        self._slots: dict[int, tuple[object, int, object, int, np.ndarray | None]] = {}
        self._nodes: dict[int, tuple] = {}
        self._cover: tuple | None = None

    def _add(self, record: ValidityRecord) -> int:
        for i, r in enumerate(self.records):
            if r is record:
                return i
        self.records.append(record)
        self._slots.clear()
        self._nodes.clear()
        self._cover = None
        return len(self.records) - 1

    @staticmethod
    def _fit(a: np.ndarray, n: int) -> np.ndarray:
        return a[:n] if len(a) >= n else np.concatenate([a, np.full(n - len(a), -1, dtype=np.int64)])

    def carry(self, node_valid: np.ndarray, edge_valid: np.ndarray, record: ValidityRecord | None) -> None:
        """Before a change: the nodes and edges marked valid (bool masks) are valid under
        ``record`` (what the checker checked them against); the others keep their records."""
        self.node_record = self._fit(self.node_record, len(node_valid))
        self.edge_record = self._fit(self.edge_record, len(edge_valid))
        if record is None:
            return
        r = self._add(record)
        self.node_record[node_valid] = r
        self.edge_record[edge_valid] = r
        self._cover = None
        self._compact()

    def add_path(self, path: np.ndarray, record: ValidityRecord | None, midpoints: bool) -> None:
        """``path`` (full configurations) is valid under ``record``: its states and its
        motions at the resolution, and with ``midpoints`` its midpoints too."""
        if record is None:
            return
        self.paths = self.paths[-(_MAX_PATHS - 1) :]
        self.paths.append((np.array(path, dtype=float, copy=True), self._add(record), bool(midpoints)))
        self._compact()

    def path(self, path: np.ndarray) -> tuple[ValidityRecord, bool] | None:
        """The record of ``path`` (equal values) and whether its midpoints were checked, or None."""
        path = np.asarray(path, dtype=float)
        for p, r, mid in reversed(self.paths):
            if p.shape == path.shape and np.array_equal(p, path):
                return self.records[r], mid
        return None

    def _compact(self) -> None:
        """Drop the records nothing refers to once there are more than ``_MAX_RECORDS``."""
        if len(self.records) <= _MAX_RECORDS:
            return
        used = np.unique(np.concatenate([self.node_record, self.edge_record, [r for _, r, _ in self.paths]]))
        used = used[used >= 0].astype(np.int64)
        remap = np.full(len(self.records) + 1, -1, dtype=np.int64)  # last entry: -1 stays -1
        remap[used] = np.arange(used.size)
        self.records = [self.records[i] for i in used.tolist()]
        self.node_record = remap[self.node_record]
        self.edge_record = remap[self.edge_record]
        self.paths = [(p, int(remap[r]), m) for p, r, m in self.paths]
        self._slots.clear()
        self._nodes.clear()
        self._cover = None

    def slots(self, r: int, checker: CollisionChecker) -> np.ndarray | None:
        """:func:`changed_slots` of record ``r``, cached per world and C-space of the checker."""
        v = checker.validity
        hit = self._slots.get(r)
        if (
            hit is not None
            and hit[0] is v.world
            and hit[1] == v.world_version
            and hit[2] is v.cspace
            and hit[3] == v.cspace.version
        ):
            return hit[4]
        out = changed_slots(self.records[r], checker)
        self._slots[r] = (v.world, v.world_version, v.cspace, v.cspace.version, out)
        return out

    def scope(
        self, checker: CollisionChecker, cspace: ConfigurationSpace, records: np.ndarray, *raws: np.ndarray
    ) -> Scope | None:
        """The scope of a batch of items under their records ``records`` ((B,), -1 for
        none), each item the configurations ``raws[k][i]`` (raw, as the roadmap stores
        them) that must project unmoved; None when no item is covered."""
        if not isinstance(getattr(checker, "validity", None), StateValidity):
            return None
        if cspace is not checker.cspace or not np.any(records >= 0):
            return None
        group = np.full(len(records), -1, dtype=np.int64)
        slots: list[np.ndarray] = []
        for r in np.unique(records[records >= 0]).tolist():
            d = self.slots(r, checker)
            if d is None:
                continue
            sel = np.flatnonzero(records == r)
            ok = np.ones(sel.size, dtype=bool)
            for X in raws:
                ok &= unmoved(self.records[r], cspace, X[sel])
            if ok.any():
                group[sel[ok]] = len(slots)
                slots.append(d)
        return Scope(group, tuple(slots)) if slots else None

    def _unmoved_nodes(
        self, r: int, checker: CollisionChecker, cspace: ConfigurationSpace, nodes: np.ndarray
    ) -> np.ndarray | None:
        """(N,) whether each of ``nodes`` projects unmoved under record ``r``, or None when the
        record does not cover the checker or moves every node; once per record, world and
        C-space (a recovery asks for a few nodes or edges at a time, many times)."""
        v = checker.validity
        hit = self._nodes.get(r)
        if hit is not None and all(a is b for a, b in zip(hit[:4], (v.world, cspace, nodes, self.records[r]))):
            if hit[4] == (v.world_version, cspace.version):
                return hit[5]
        out = None
        if self.slots(r, checker) is not None:
            m = unmoved(self.records[r], cspace, nodes)
            out = m if m.any() else None
        self._nodes[r] = (v.world, cspace, nodes, self.records[r], (v.world_version, cspace.version), out)
        return out

    def _roadmap_scope(
        self,
        checker: CollisionChecker,
        cspace: ConfigurationSpace,
        nodes: np.ndarray,
        records: np.ndarray,
        ends: tuple[np.ndarray, ...],
    ) -> Scope | None:
        """The scope of roadmap items under ``records`` whose nodes ``ends`` (one or two index
        arrays) must all project unmoved."""
        if cspace is not checker.cspace or not np.any(records >= 0):
            return None
        group = np.full(len(records), -1, dtype=np.int64)
        slots: list[np.ndarray] = []
        for r in np.unique(records[records >= 0]).tolist():
            m = self._unmoved_nodes(r, checker, cspace, nodes)
            if m is None:
                continue
            ok = records == r
            for e in ends:
                ok &= m[e]
            if ok.any():
                group[ok] = len(slots)
                slots.append(self.slots(r, checker))  # type: ignore[arg-type]  # not None: m is not None
        return Scope(group, tuple(slots)) if slots else None

    def _covers(self, checker: CollisionChecker, cspace: ConfigurationSpace, nodes: np.ndarray) -> bool:
        """Whether any record covers the checker with some node unmoved: once per world and
        C-space, so that a recovery after a change nothing is known about since (a lock that
        moves every node) pays a few identity tests per batch."""
        v = getattr(checker, "validity", None)
        if not isinstance(v, StateValidity) or not len(self.records):
            return False
        key = (v.world, cspace, nodes, len(self.records))
        hit = self._cover
        if (
            hit is not None
            and all(a is b for a, b in zip(hit[0], key[:3]))
            and hit[1]
            == (
                v.world_version,
                cspace.version,
                key[3],
            )
        ):
            return hit[2]
        used = np.unique(np.concatenate([self.node_record, self.edge_record]))
        out = cspace is checker.cspace and any(
            self._unmoved_nodes(r, checker, cspace, nodes) is not None for r in used[used >= 0].tolist()
        )
        self._cover = (key[:3], (v.world_version, cspace.version, key[3]), out)
        return out

    def node_scope(
        self, checker: CollisionChecker, cspace: ConfigurationSpace, nodes: np.ndarray, idx: np.ndarray
    ) -> Scope | None:
        """The scope of the roadmap nodes ``idx`` (coordinates ``nodes``), or None."""
        if not self._covers(checker, cspace, nodes):
            return None
        idx = np.asarray(idx, dtype=np.int64)
        rec = self._fit(self.node_record, len(nodes))[idx]
        return self._roadmap_scope(checker, cspace, nodes, rec, (idx,))

    def edge_scope(
        self, checker: CollisionChecker, cspace: ConfigurationSpace, nodes: np.ndarray, edges: np.ndarray, idx
    ) -> Scope | None:
        """The scope of the roadmap edges ``idx`` (of ``edges`` between ``nodes``; an entry
        -1 is a motion that is no roadmap edge, checked in full), or None."""
        if not self._covers(checker, cspace, nodes):
            return None
        idx = np.asarray(idx, dtype=np.int64)
        on = idx >= 0
        rec = np.full(idx.size, -1, dtype=np.int64)
        rec[on] = self._fit(self.edge_record, len(edges))[idx[on]]
        e = edges[np.where(on, idx, 0)] if len(edges) else np.zeros((idx.size, 2), dtype=np.int64)
        return self._roadmap_scope(checker, cspace, nodes, rec, (e[:, 0], e[:, 1]))
