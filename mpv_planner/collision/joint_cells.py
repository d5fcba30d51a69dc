"""Joint cells: where two kinematically close links are proven apart.

Links a joint or two apart (a forearm and the gripper palm between its fork, a shoulder
and the upper arm) are near each other in every configuration, so their self-collision
test never stops at a bounding sphere or box and costs most of a free state's check.
Yet their relative pose depends only on the one or two movable joints on the kinematic
path between them. For such a link pair the joints' range (the robot's limits, which a
C-space can only narrow) is cut into a grid of cells; a cell is marked *apart* when
every primitive pair of the two links is proven separated throughout it:

* at the cell's centre, the pair is more than its slack apart: bounding spheres, or a
  GJK separating direction (:func:`mpv_planner.kernels.cells.cells_apart`);
* the slack bounds how far the primitives can move relative to each other within the
  cell: a rotation by at most h about a joint axis moves a point r from the axis by at
  most r h, and r is bounded by the kinematic chain from the joint to the primitive
  (the joint origins' offsets and the primitive's centre and radius), whatever the
  other joints are; a prismatic joint moves it by at most h.

The fused check then skips the link pair in an apart cell (a table lookup from the two
joint values); elsewhere it runs the pair's tests as before. A proof, not a sample: no
verdict changes.

Notes:
    Per link pair O(C p_a p_b) sphere tests and GJK calls for C cells (at most the
    last of :data:`LEVELS`) and p primitives per link, once per robot (kept per URDF
    digest in memory).
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from pathlib import Path
from typing import NamedTuple

import numpy as np

from mpv_planner.collision.acm import cache_dir as _acm_cache_dir
from mpv_planner.collision.tables import SHAPE_CODE, RobotTables
from mpv_planner.kernels.cells import cells_apart
from mpv_planner.model.robot import RobotModel

LEVELS = ((0.003, 8192), (0.001, 65536))
"""Grids tried in turn, as (target slack per joint axis [m], most cells): the cell width
is chosen so that the farthest primitive moves at most the slack within a cell; the
finer grid is built only when some primitive of the pair is spared in no cell of the
coarser one (a gap of a few millimetres that the coarse slack cannot prove)."""
MAX_PER_AXIS = 256
"""Most cells along one joint."""
_NEAR_AXIS = 1e-3
"""Offset [m] and tilt (sine) up to which a sphere or cylinder counts as nearly round
about a joint axis (:func:`_about_axis`); URDF angles such as ``1.5708`` tilt a
cylinder by a few 1e-7."""
_EDGE = 1e-6
"""Widening of a grid beyond the joint's limits [rad or m], covering the bounds
tolerance of the C-space."""


class JointCells(NamedTuple):
    """Per checked link pair (the broad phase's order), its grid over the joints between
    the two links, and which cells are apart. A pair without a grid has ``n`` zero."""

    n: np.ndarray
    """(K, 2) int64 cells along each axis (0, 0 for no grid; for a single joint the
    second axis is one cell spanning every value)."""
    q: np.ndarray
    """(K, 2) int64 index of each axis' joint in the robot configuration."""
    lo: np.ndarray
    """(K, 2) lower end of each axis [rad or m]."""
    width: np.ndarray
    """(K, 2) cell width along each axis [rad or m]."""
    wrap: np.ndarray
    """(K, 2) bool: the axis is a continuous joint (values wrapped to [-pi, pi))."""
    offset: np.ndarray
    """(K,) int64 start of each pair's cells in ``live`` (row-major over the two axes)."""
    live: np.ndarray
    """(C, 2 W + 1) bool, W the most primitives of a link: per cell, the primitives of
    the pair's first link (columns ``i < W``, in the broad phase's ``glink_prims``
    order) and of its second (``W + j``) that are in some pair not proven apart
    throughout the cell, then whether any is (column ``2 W``): a primitive not live is
    skipped there, a cell with none skips the pair."""


_CACHE: dict[tuple, JointCells] = {}
_FORMAT = 1
"""Version of the tables' algorithm and files (part of the file names)."""


def cache_dir() -> Path:
    """Directory of the on-disk tables: ``cells`` next to the allowed-collision cache
    (:func:`mpv_planner.collision.acm.cache_dir`)."""
    return _acm_cache_dir().parent / "cells"


def _file(robot: RobotModel, tables: RobotTables, mesh_model: str) -> Path:
    pairs = hashlib.sha256(tables.lp_a.tobytes() + tables.lp_b.tobytes() + repr(LEVELS).encode()).hexdigest()
    return cache_dir() / f"{robot.digest[:32]}-{pairs[:16]}-{mesh_model}-v{_FORMAT}.npz"


def _load(path: Path) -> JointCells | None:
    try:
        with np.load(path) as data:
            return JointCells(*(data[f] for f in JointCells._fields))
    except (OSError, ValueError, KeyError):
        return None  # absent or unreadable: computed again


def _store(path: Path, cells: JointCells) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # write then rename: a reader never sees half a file
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz")
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **cells._asdict())
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only home: the tables stay in memory only


def no_cells(K: int) -> JointCells:
    """:class:`JointCells` of ``K`` link pairs none of which has a grid."""
    return JointCells(
        np.zeros((K, 2), dtype=np.int64),
        np.zeros((K, 2), dtype=np.int64),
        np.zeros((K, 2)),
        np.ones((K, 2)),
        np.zeros((K, 2), dtype=bool),
        np.zeros(K, dtype=np.int64),
        np.zeros((0, 1), dtype=bool),
    )


def _path(robot: RobotModel, a: int, b: int) -> tuple[list, list]:
    """The joints from the common ancestor of links ``a`` and ``b`` down to each (root
    side first)."""
    by_child = {jt.child: jt for jt in robot._joints}

    def chain(link: int) -> list:
        out = []
        while link in by_child:
            jt = by_child[link]
            out.append(jt)
            link = jt.parent
        return out[::-1]

    ca, cb = chain(a), chain(b)
    k = 0
    while k < min(len(ca), len(cb)) and ca[k] is cb[k]:
        k += 1
    return ca[k:], cb[k:]


def _reach(joints: list, j: int, centre: np.ndarray, radius: float, robot: RobotModel) -> float:
    """Bound on the distance from the axis of ``joints[j]`` to a primitive of the last
    link of ``joints`` (centre in that link's frame, radius), in any configuration."""
    rest = joints[j + 1 :]
    if all(jt.kind == "fixed" for jt in rest):
        # the axis is fixed in the primitive's link: the exact distance of its centre
        R, p = np.eye(3), np.zeros(3)
        for jt in rest:
            R, p = R @ jt.R, R @ jt.p + p
        c = R @ centre + p  # in the frame of joints[j], whose axis is through its origin
        u = np.asarray(joints[j].axis, dtype=float)
        return float(np.linalg.norm(c - (c @ u) * u)) + radius
    r = float(np.linalg.norm(centre)) + radius
    for jt in rest:
        r += float(np.linalg.norm(jt.p))
        if jt.kind == "prismatic":
            k = robot.joint_names.index(jt.name)
            r += max(abs(robot.lower[k]), abs(robot.upper[k]))
    return r


def _cell_configurations(idx, lows, widths, counts, ref) -> np.ndarray:
    """Robot configurations (C, dof) at the centre of each cell of one grid (row-major
    over its axes): ``ref`` with the grid's joints ``idx`` set."""
    centres = [lo_ + w * (np.arange(c) + 0.5) for lo_, w, c in zip(lows, widths, counts)]
    grid = np.stack(np.meshgrid(*centres, indexing="ij"), axis=-1).reshape(-1, len(idx))
    Q = np.tile(ref, (len(grid), 1))
    Q[:, idx] = grid
    return Q


def _live(robot, tables, shape, pa, pb, reach_a, reach_b, round_a, round_b, widths, Q):
    """The live primitives (:func:`mpv_planner.kernels.cells.cells_apart`) of each cell of
    one grid, whose centres are the configurations ``Q``: poses by batched forward
    kinematics, each pair's slack from the reaches and round solids
    (:func:`_about_axis`) and the cell's half widths."""
    Rw, Cw = robot.primitive_poses(Q)
    # per axis the least of three bounds on how far the pair moves apart or together:
    # the moving primitive's reach, or either one's motion as a nearly round solid
    slack = sum(
        w
        / 2
        * np.minimum(
            reach_a[ax][:, None] + reach_b[ax][None, :],
            np.minimum(round_a[ax][:, None], round_b[ax][None, :]),
        )
        for ax, w in enumerate(widths)
    )
    live = cells_apart(
        np.ascontiguousarray(Rw),
        np.ascontiguousarray(Cw),
        pa.astype(np.int64),
        pb.astype(np.int64),
        np.ascontiguousarray(slack, dtype=float),
        tables.prim_radius,
        tables.prim_half,
        shape,
        tables.hull_v,
        tables.hull_off,
    )
    return live, float(np.max(slack, initial=0.0))


def _about_axis(robot: RobotModel, m: int, jt, R: np.ndarray, p: np.ndarray) -> float:
    """How far primitive ``m`` moves per radian of joint ``jt`` when it is (nearly) a
    solid of revolution about the joint's axis [m/rad]; ``inf`` otherwise.

    A sphere centred on the axis, or a cylinder along it, is the same set at every
    angle. One off the axis by ``e`` [m], or tilted from it by an angle whose sine is
    ``t``, moves by at most ``e + 2 t r`` per radian (r its bounding radius): a rotation
    about the joint axis is one about its own axis, which leaves it unchanged, and the
    difference of the two. Read from the link poses ``R`` (L, 3, 3), ``p`` (L, 3) of one
    configuration, for joints fixed relative to the primitive's link.
    """
    prim = robot.primitives[m]
    if prim.shape not in ("sphere", "cylinder"):
        return math.inf
    pose_R, pose_p = R[prim.link] @ prim.origin[:3, :3], R[prim.link] @ prim.origin[:3, 3] + p[prim.link]
    u = R[jt.child] @ np.asarray(jt.axis, dtype=float)
    d = pose_p - p[jt.child]
    off_axis = float(np.linalg.norm(d - (d @ u) * u))
    tilt = 0.0 if prim.shape == "sphere" else float(np.linalg.norm(np.cross(pose_R[:, 2], u)))
    if off_axis > _NEAR_AXIS or tilt > _NEAR_AXIS:
        return math.inf
    return off_axis + 2.0 * tilt * prim.bounding_radius


def _triangles_apart(robot, la, lb, objs, live, slack, Q) -> None:
    """Under the triangle model, clear the cells (centres ``Q``) where two links made only
    of mesh pieces (``objs``: :func:`_link_object` of each) have their triangles more
    than ``slack`` apart at the cell centre (one FCL distance on each link's BVH model):
    their convex hulls may overlap where the triangles do not (concave links at a
    joint). In place on ``live``."""
    import fcl

    todo = np.flatnonzero(live.any(axis=1))
    R, p = robot.fk_rp(Q[todo])
    req = fcl.DistanceRequest()
    for row, c in enumerate(todo):
        for (obj, origin), link in zip(objs, (la, lb)):
            Rl, pl = R[row, link], p[row, link]
            obj.setTransform(fcl.Transform(Rl @ origin[:3, :3], Rl @ origin[:3, 3] + pl))
        if fcl.distance(objs[0][0], objs[1][0], req, fcl.DistanceResult()) > slack:
            live[c] = False


def _link_object(robot: RobotModel, link: int):
    """An FCL object of all the triangles of a link made only of mesh pieces and its pose
    (4, 4) in the link frame; None for a link with any other geometry."""
    import fcl

    from mpv_planner.collision.geometry import fcl_geometry, link_meshes

    prims = [p for p in robot.primitives if p.link == link]
    if not prims or any(p.mesh is None for p in prims):
        return None
    model = link_meshes(robot).get(link)
    if model is not None:
        return fcl.CollisionObject(model, fcl.Transform()), np.eye(4)
    if len(prims) != 1:
        return None
    # one piece: its BVH model, at the piece's origin in the link frame
    return fcl.CollisionObject(fcl_geometry(prims[0], "triangles"), fcl.Transform()), prims[0].origin


def joint_cells(robot: RobotModel, tables: RobotTables, mesh_model: str = "triangles") -> JointCells:
    """:class:`JointCells` of the link pairs of ``tables``.

    A link pair gets a grid when one or two movable joints, none of them a mimic
    joint, lie on the kinematic path between its links. Kept in memory and on disk
    (:func:`cache_dir`, one file per URDF digest, link pairs and format version), so a
    robot's first checker computes them once per machine.
    """
    key = (robot.digest, tables.lp_a.tobytes(), tables.lp_b.tobytes(), mesh_model)
    if key in _CACHE:
        return _CACHE[key]
    path = _file(robot, tables, mesh_model)
    cells = _load(path)
    if cells is None or len(cells.n) != len(tables.lp_a):
        cells = _compute(robot, tables, mesh_model)
        _store(path, cells)
    _CACHE[key] = cells
    return cells


def _compute(robot: RobotModel, tables: RobotTables, mesh_model: str) -> JointCells:
    """The tables of :func:`joint_cells`, computed."""
    K = len(tables.lp_a)
    n = np.zeros((K, 2), dtype=np.int64)
    qi = np.zeros((K, 2), dtype=np.int64)
    lo = np.zeros((K, 2))
    width = np.ones((K, 2))
    wrap = np.zeros((K, 2), dtype=bool)
    offset = np.zeros(K, dtype=np.int64)
    chunks: list[np.ndarray] = []
    size = 0
    prims = robot.primitives
    W = tables.glink_prims.shape[1]
    link_of = np.array([p.link for p in prims], dtype=int)
    # the original shapes (a mesh piece as MESH): a pair apart on hulls is apart on triangles too
    shape = np.array([SHAPE_CODE[p.shape] for p in prims], dtype=np.int64)
    ref = robot.default_configuration()
    R0, p0 = robot.fk_rp(ref)  # the link poses _about_axis reads
    for k in range(K):
        la, lb = int(tables.lp_a[k]), int(tables.lp_b[k])
        side_a, side_b = _path(robot, la, lb)
        moving = [(s, j) for s, side in ((0, side_a), (1, side_b)) for j, jt in enumerate(side) if jt.kind != "fixed"]
        if not 1 <= len(moving) <= 2:
            continue
        joints = [(side_a, side_b)[s][j] for s, j in moving]
        if any(jt.multiplier != 1.0 or jt.offset != 0.0 or jt.name not in robot.joint_names for jt in joints):
            continue
        pa = np.flatnonzero(link_of == la)
        pb = np.flatnonzero(link_of == lb)
        # per axis, each primitive's reach from the axis (0 for the link the joint does not move)
        reach_a = np.zeros((len(moving), len(pa)))
        reach_b = np.zeros((len(moving), len(pb)))
        # per axis, how far a (nearly) round primitive about it moves: inf for the others
        round_a = np.full((len(moving), len(pa)), np.inf)
        round_b = np.full((len(moving), len(pb)), np.inf)
        # the path from link a to link b, and where each moving joint is on it
        path = side_a[::-1] + side_b
        where = [len(side_a) - 1 - j if s == 0 else len(side_a) + j for s, j in moving]
        for ax, (s, j) in enumerate(moving):
            side = (side_a, side_b)[s]
            members, out = (pa, reach_a) if s == 0 else (pb, reach_b)
            for i, m in enumerate(members):
                c = prims[m].origin[:3, 3]
                out[ax, i] = 1.0 if side[j].kind == "prismatic" else _reach(side, j, c, prims[m].bounding_radius, robot)
            if side[j].kind == "prismatic":
                continue
            # a solid of revolution about the axis, with no other moving joint between it
            # and the axis, is (nearly) the same set at every angle
            before_a = [path[i].kind != "fixed" for i in range(where[ax])]
            after_b = [path[i].kind != "fixed" for i in range(where[ax] + 1, len(path))]
            if not any(before_a):
                for i, m in enumerate(pa):
                    round_a[ax, i] = _about_axis(robot, int(m), side[j], R0[0], p0[0])
            if not any(after_b):
                for i, m in enumerate(pb):
                    round_b[ax, i] = _about_axis(robot, int(m), side[j], R0[0], p0[0])
        idx = [robot.joint_names.index(jt.name) for jt in joints]
        lows = [robot.lower[i] - _EDGE for i in idx]
        highs = [robot.upper[i] + _EDGE for i in idx]
        reach = [max(reach_a[ax].max(initial=0.0), reach_b[ax].max(initial=0.0)) for ax in range(len(moving))]
        objs = (_link_object(robot, la), _link_object(robot, lb)) if mesh_model == "triangles" else (None, None)
        triangles = objs[0] is not None and objs[1] is not None
        for slack, most in LEVELS:
            counts = [
                min(MAX_PER_AXIS, max(1, math.ceil((hi - lo_) * r / (2 * slack))))
                for lo_, hi, r in zip(lows, highs, reach)
            ]
            while math.prod(counts) > most:
                big = int(np.argmax(counts))
                counts[big] = max(1, counts[big] // 2)
            widths = [(hi - lo_) / c for lo_, hi, c in zip(lows, highs, counts)]
            Q = _cell_configurations(idx, lows, widths, counts, ref)
            live, most_slack = _live(robot, tables, shape, pa, pb, reach_a, reach_b, round_a, round_b, widths, Q)
            if triangles and live.any():
                _triangles_apart(robot, la, lb, objs, live, most_slack, Q)
                break  # an FCL distance per cell: the finer grid would cost seconds per pair
            if not live.all(axis=0).any():
                break  # every primitive is spared somewhere: no finer grid needed
        # worth a table where some cell spares a primitive's tests
        if live.all():
            continue
        rows = np.zeros((len(live), 2 * W + 1), dtype=bool)
        rows[:, : len(pa)] = live[:, : len(pa)]
        rows[:, W : W + len(pb)] = live[:, len(pa) :]
        rows[:, 2 * W] = live.any(axis=1)
        n[k, : len(idx)] = counts
        qi[k, : len(idx)] = idx
        lo[k, : len(idx)] = lows
        width[k, : len(idx)] = widths
        if len(idx) == 1:  # a second axis of one cell that every value falls in
            n[k, 1], lo[k, 1], width[k, 1] = 1, -1e300, 2e300
        wrap[k, : len(idx)] = [bool(robot.continuous[i]) for i in idx]
        offset[k] = size
        chunks.append(rows)
        size += len(rows)
    return JointCells(
        n,
        qi,
        lo,
        width,
        wrap,
        offset,
        np.concatenate(chunks) if chunks else np.zeros((0, 2 * W + 1), dtype=bool),
    )
