"""The collision kernels' tables in a Model/Data split, as pinocchio splits them.

- :class:`Model`: what the robot is, fixed per checker: the joint table, the
  primitives and their hulls, the geometry links with their bounding spheres and
  boxes, the link pairs checked for self-collision and their joint cells.
- :class:`Scene`: what the robot checks against, fixed per world and C-space: the
  C-space bounds, the links the locks hold (posed once) and their primitives' poses,
  the tests that can change their verdict, the obstacles and the filter margins.
- :class:`Data`: one thread's scratch and outputs (link and primitive poses, the
  lazy-pose stamps, the block screens, verdicts), written by the kernels.

Model and Scene cross into compiled code packed in three typed buffers and a table
of where each slot lies (:func:`pack`, slots :data:`SLOTS`): numba unboxes each array
argument of a compiled call (a few hundred nanoseconds each), so fifty separate tables
would cost a small robot's whole check per call. :func:`unpack` carves the views back
out inside the kernel, where the named tuples cost nothing (numba passes their fields
as the separate arrays they were).
"""

from __future__ import annotations

from collections import namedtuple
from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
from numba import njit

from mpv_planner.errors import MpvError
from mpv_planner.kernels.codes import OPTS as _OPTS

MODEL_FIELDS = (
    # joint table (:func:`~mpv_planner.kernels.kinematics.fk_rp`)
    "parent",
    "child",
    "kind",
    "jR",
    "jp",
    "axis",
    "qidx",
    "qmul",
    "qoff",
    "n_links",
    # primitives: link, pose in the link, half extents, bounding radius, shape, hulls
    "link",
    "oR",
    "op",
    "prim_half",
    "prim_radius",
    "prim_shape",
    "hull_v",
    "hull_off",
    # geometry links: link, bounding sphere, bounding box, primitives (-1 padded)
    "glinks",
    "glink_c",
    "glink_r",
    "glink_box_c",
    "glink_box_h",
    "glink_prims",
    # link pairs checked for self-collision (geometry link indices) and their joint cells
    "lp_ga",
    "lp_gb",
    "cell_n",
    "cell_q",
    "cell_lo",
    "cell_w",
    "cell_wrap",
    "cell_off",
    "cell_live",
)
SCENE_FIELDS = (
    # C-space bounds (:func:`~mpv_planner.kernels.search.within_bounds`)
    "robot_index",
    "lo",
    "hi",
    "wrap",
    "tol",
    # links held by the locks, posed once, and their primitives' poses
    "held_link",
    "held_RL",
    "held_pL",
    "held_Rw",
    "held_Cw",
    # tests whose verdict can change: geometry links against the world, link pairs
    "glink_world",
    "lp_active",
    # obstacles (rotation, centre, half extents, shape)
    "obs_R",
    "obs_c",
    "obs_half",
    "obs_shape",
    # slack of the conservative filters [m]
    "margin",
    "sat_margin",
)


class Joints(NamedTuple):
    """The robot's joint table, which :func:`~mpv_planner.kernels.kinematics.fk_rp`
    walks: the first fields of :class:`Model`, so the kinematics read either."""

    parent: np.ndarray
    """(J,) int64 parent link of each joint, joints in breadth-first order."""
    child: np.ndarray
    """(J,) int64 child link of each joint."""
    kind: np.ndarray
    """(J,) int64 FIXED, REVOLUTE or PRISMATIC."""
    jR: np.ndarray
    """(J, 3, 3) joint origin rotation in the parent link frame."""
    jp: np.ndarray
    """(J, 3) joint origin position in the parent link frame [m]."""
    axis: np.ndarray
    """(J, 3) unit joint axis in the joint frame."""
    qidx: np.ndarray
    """(J,) int64 index into the robot configuration (a mimic joint's leader's)."""
    qmul: np.ndarray
    """(J,) joint value multiplier (1 except for mimic joints)."""
    qoff: np.ndarray
    """(J,) joint value offset [rad or m] (0 except for mimic joints)."""
    n_links: int
    """Number of links."""


if Joints._fields != MODEL_FIELDS[: len(Joints._fields)]:
    raise MpvError(f"Joints {Joints._fields} must be the first fields of Model {MODEL_FIELDS}")
Model = namedtuple("Model", MODEL_FIELDS)  # type: ignore[misc]
Model.__doc__ = "The robot's immutable tables, views of the packed buffers (see the module)."
Scene = namedtuple("Scene", SCENE_FIELDS)  # type: ignore[misc]
Scene.__doc__ = "The world's and C-space's immutable tables, views of the packed buffers."
Data = namedtuple(
    "Data",
    (
        "RL",  # (L, links, 3, 3) link rotations, one lane per state of a block
        "pL",  # (L, links, 3) link positions
        "Rw",  # (1 or B, P, 3, 3) primitive rotations
        "Cw",  # (1 or B, P, 3) primitive centres
        "cready",  # (P,) stamp of the state each primitive centre was computed for
        "rready",  # (P,) the same for rotations
        "work",  # (45,) float scratch of the box tests and forward kinematics
        "iwork",  # (2 W,) int scratch: the primitives of a link pair near the other link
        "near",  # (K, L) block screen of the link pairs
        "nearw",  # (G, O, L) block screen of the links against the obstacles
        "seen",  # (G + K,) the block each test's screen was computed for
        "Clb",  # (G, 3, L) bounding-sphere centres of a block
        "status",  # (B,) int8 verdicts
        "hit_by",  # (B,) int64 test that found each collision
        "world",  # typed list of (state, primitive, obstacle) left for FCL
        "pairs",  # typed list of (state, primitive, primitive) left for FCL
    ),
)
Data.__doc__ = "One thread's scratch and outputs of the broad phase (fields commented in the source)."

_DIMS = {
    "robot_index": "i1",
    "lo": "f1",
    "hi": "f1",
    "wrap": "b1",
    "tol": "f0",
    "parent": "i1",
    "child": "i1",
    "kind": "i1",
    "jR": "f3",
    "jp": "f2",
    "axis": "f2",
    "qidx": "i1",
    "qmul": "f1",
    "qoff": "f1",
    "n_links": "i0",
    "link": "i1",
    "oR": "f3",
    "op": "f2",
    "held_link": "b1",
    "held_RL": "f3",
    "held_pL": "f2",
    "held_Rw": "f3",
    "held_Cw": "f2",
    "prim_half": "f2",
    "prim_radius": "f1",
    "prim_shape": "i1",
    "hull_v": "f2",
    "hull_off": "i1",
    "glinks": "i1",
    "glink_c": "f2",
    "glink_r": "f1",
    "glink_box_c": "f2",
    "glink_box_h": "f2",
    "glink_prims": "i2",
    "glink_world": "b1",
    "obs_R": "f3",
    "obs_c": "f2",
    "obs_half": "f2",
    "obs_shape": "i1",
    "lp_ga": "i1",
    "lp_gb": "i1",
    "lp_active": "b1",
    "cell_n": "i2",
    "cell_q": "i2",
    "cell_lo": "f2",
    "cell_w": "f2",
    "cell_wrap": "b2",
    "cell_off": "i1",
    "cell_live": "b2",
    "margin": "f0",
    "sat_margin": "f0",
}
SLOTS = tuple(f"{_DIMS[n]} {n}" for n in MODEL_FIELDS + SCENE_FIELDS)
"""The packed slots, in order (model fields, then scene fields): buffer (``f`` float64,
``i`` int64, ``b`` bool) and number of dimensions (0 for a scalar), then the name."""


def pack(values: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The packed buffers of the kernels' tables from their values by name (:data:`SLOTS`).

    Returns:
        ``(fbuf, ibuf, bbuf, meta)``: float64, int64 and bool buffers, and (K, 4) int64
        rows (offset, shape...) per slot.

    Raises:
        MpvError: a slot missing or unknown, or a value of the wrong number of dimensions.
    """
    names = [s.split()[1] for s in SLOTS]
    missing = sorted(set(names) - set(values))
    extra = sorted(set(values) - set(names))
    if missing or extra:
        raise MpvError(f"pack takes the slots {', '.join(names)}; missing {missing}, unknown {extra}")
    parts: dict[str, list[np.ndarray]] = {"f": [], "i": [], "b": []}
    size = {"f": 0, "i": 0, "b": 0}
    dtype = {"f": np.float64, "i": np.int64, "b": np.bool_}
    meta = np.zeros((len(SLOTS), 4), dtype=np.int64)
    for k, slot in enumerate(SLOTS):
        kind, ndim, name = slot[0], int(slot[1]), slot.split()[1]
        a: np.ndarray = np.asarray(values[name], dtype=dtype[kind])
        if a.ndim != ndim:
            raise MpvError(f"{name} has {a.ndim} dimensions, {ndim} expected")
        meta[k, 0] = size[kind]
        meta[k, 1 : 1 + ndim] = a.shape
        flat = a.reshape(-1)
        parts[kind].append(flat)
        size[kind] += flat.size
    bufs = [np.ascontiguousarray(np.concatenate(parts[c])) if parts[c] else np.zeros(0, dtype=dtype[c]) for c in "fib"]
    return bufs[0], bufs[1], bufs[2], meta


@njit(inline="always", **_OPTS)
def _s(buf, meta, k):
    return buf[meta[k, 0]]


@njit(inline="always", **_OPTS)
def _v1(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1]]


@njit(inline="always", **_OPTS)
def _v2(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1] * meta[k, 2]].reshape((meta[k, 1], meta[k, 2]))


@njit(inline="always", **_OPTS)
def _v3(buf, meta, k):
    o = meta[k, 0]
    return buf[o : o + meta[k, 1] * meta[k, 2] * meta[k, 3]].reshape((meta[k, 1], meta[k, 2], meta[k, 3]))


@njit(inline="always", **_OPTS)
def unpack(fb, ib, bb, meta):
    """``(model, scene)``: views of the packed buffers (:func:`pack`), slot by slot."""
    model = Model(
        _v1(ib, meta, 0),
        _v1(ib, meta, 1),
        _v1(ib, meta, 2),
        _v3(fb, meta, 3),
        _v2(fb, meta, 4),
        _v2(fb, meta, 5),
        _v1(ib, meta, 6),
        _v1(fb, meta, 7),
        _v1(fb, meta, 8),
        _s(ib, meta, 9),
        _v1(ib, meta, 10),
        _v3(fb, meta, 11),
        _v2(fb, meta, 12),
        _v2(fb, meta, 13),
        _v1(fb, meta, 14),
        _v1(ib, meta, 15),
        _v2(fb, meta, 16),
        _v1(ib, meta, 17),
        _v1(ib, meta, 18),
        _v2(fb, meta, 19),
        _v1(fb, meta, 20),
        _v2(fb, meta, 21),
        _v2(fb, meta, 22),
        _v2(ib, meta, 23),
        _v1(ib, meta, 24),
        _v1(ib, meta, 25),
        _v2(ib, meta, 26),
        _v2(ib, meta, 27),
        _v2(fb, meta, 28),
        _v2(fb, meta, 29),
        _v2(bb, meta, 30),
        _v1(ib, meta, 31),
        _v2(bb, meta, 32),
    )
    scene = Scene(
        _v1(ib, meta, 33),
        _v1(fb, meta, 34),
        _v1(fb, meta, 35),
        _v1(bb, meta, 36),
        _s(fb, meta, 37),
        _v1(bb, meta, 38),
        _v3(fb, meta, 39),
        _v2(fb, meta, 40),
        _v3(fb, meta, 41),
        _v2(fb, meta, 42),
        _v1(bb, meta, 43),
        _v1(bb, meta, 44),
        _v3(fb, meta, 45),
        _v2(fb, meta, 46),
        _v2(fb, meta, 47),
        _v1(ib, meta, 48),
        _s(fb, meta, 49),
        _s(fb, meta, 50),
    )
    return model, scene


def one_buffers(n_links: int, n_prims: int, n_glinks: int, width: int, dof: int) -> tuple[np.ndarray, np.ndarray]:
    """The Data buffers of :func:`~mpv_planner.kernels.batch.check_one`: ``(work, iwork)``
    (see :func:`one_views` for the caller's views of the robot configuration, verdict and
    test in them)."""
    return (
        np.zeros(12 * (n_links + n_prims) + 3 * n_glinks + 45 + dof),
        np.zeros(2 * n_prims + 2 * width + 2, dtype=np.int64),
    )


def one_views(work: np.ndarray, iwork: np.ndarray, dof: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Views of :func:`~mpv_planner.kernels.batch.check_one`'s buffers: the robot
    configuration (1, dof) it checks (its non-planning joints are the caller's to set),
    and the verdict (1,) int8 and the test that found a collision (1,) int64 it writes."""
    return work[work.shape[0] - dof :].reshape(1, dof), iwork[-2:-1].view(np.int8)[:1], iwork[-1:]
