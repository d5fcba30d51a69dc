"""Compiled (numba) kernels: forward kinematics (:mod:`.kinematics`), the collision
broad phase (:mod:`.broad`, the poses of a block in :mod:`.pose`), its narrow phase per
pair of primitive kinds (:mod:`.narrow`, GJK in :mod:`.gjk`), the entry points of the
fused checks of a batch (threaded, in blocks of states), of a small batch and of one
state (:mod:`.batch`) on tables packed in a Model/Data split (:mod:`.layout`), the
checker's batched state, motion and midpoint entries in one call each (:mod:`.packed`),
the joint-cell proofs (:mod:`.cells`), certified motions (:mod:`.certify`, on the GJK
distance bounds of :mod:`.distance`), the repair search's graph and bounds kernels
(:mod:`.search`) and the vertex reduction's deviation bounds (:mod:`.deviation`).

Compiled once per machine (``cache=True`` keeps the machine code next to the modules,
or under ``NUMBA_CACHE_DIR``) and released from the GIL (``nogil=True``), so a ROS
executor thread keeps running while a check does. :func:`warm_up` loads them all.
"""

from __future__ import annotations

import numpy as np

from mpv_planner.kernels.batch import broad_phase, check_batch, check_one, check_serial
from mpv_planner.kernels.cells import cells_apart
from mpv_planner.kernels.certify import certify_motions, states_clear
from mpv_planner.kernels.codes import (
    BOX,
    COLLIDING,
    CYLINDER,
    FIXED,
    FREE,
    HULL,
    MESH,
    PRISMATIC,
    REVOLUTE,
    SPHERE,
    UNDECIDED,
)
from mpv_planner.kernels.deviation import drop_backward, motions_forward
from mpv_planner.kernels.distance import distance_lb
from mpv_planner.kernels.kinematics import fk_rp, primitive_poses
from mpv_planner.kernels.layout import SLOTS, Data, Joints, Model, Scene, one_buffers, one_views, pack
from mpv_planner.kernels.packed import motions_rounds, states_check
from mpv_planner.kernels.pose import LANES
from mpv_planner.kernels.search import (
    cheapest_motions,
    directed_hausdorff,
    discrete_frechet,
    masked_dijkstra,
    polyline_nearest,
    within_bounds,
)

__all__ = [
    "BOX",
    "COLLIDING",
    "CYLINDER",
    "FIXED",
    "FREE",
    "HULL",
    "LANES",
    "MESH",
    "PRISMATIC",
    "REVOLUTE",
    "SLOTS",
    "SPHERE",
    "UNDECIDED",
    "Data",
    "Joints",
    "Model",
    "Scene",
    "broad_phase",
    "certify_motions",
    "check_batch",
    "check_one",
    "check_serial",
    "cheapest_motions",
    "directed_hausdorff",
    "discrete_frechet",
    "distance_lb",
    "drop_backward",
    "fk_rp",
    "masked_dijkstra",
    "motions_forward",
    "motions_rounds",
    "one_buffers",
    "one_views",
    "pack",
    "polyline_nearest",
    "primitive_poses",
    "states_check",
    "states_clear",
    "warm_up",
    "within_bounds",
]

_WARM = False


def warm_up() -> None:
    """Load (or compile) every kernel now, on tiny inputs of the production types.

    A kernel's first call in a process costs up to a few hundred milliseconds even
    with its machine code cached on disk; a node calls this at start-up so that the
    first fault message does not pay it. Idempotent and cheap after the first call.
    """
    global _WARM
    if _WARM:
        return
    i64, f64 = np.int64, np.float64
    one = np.zeros(1, dtype=i64)
    Q = np.zeros((1, 1))
    R, p = fk_rp(
        Q,
        Joints(
            one,
            one + 1,
            np.ones(1, dtype=i64),
            np.eye(3)[None].copy(),
            np.zeros((1, 3)),
            np.array([[0.0, 0.0, 1.0]]),
            one,
            np.ones(1),
            np.zeros(1),
            2,
        ),
    )
    Rw, Cw = primitive_poses(R, p, one + 1, np.eye(3)[None].copy(), np.zeros((1, 3)))
    h = np.full((1, 3), 0.1)
    eye = np.eye(3)[None].copy()
    packed = pack(
        {
            "parent": one,
            "child": one + 1,
            "kind": np.ones(1, dtype=i64),
            "jR": eye,
            "jp": np.zeros((1, 3)),
            "axis": np.array([[0.0, 0.0, 1.0]]),
            "qidx": one,
            "qmul": np.ones(1),
            "qoff": np.zeros(1),
            "n_links": 2,
            "link": one + 1,
            "oR": eye,
            "op": np.zeros((1, 3)),
            "prim_half": h,
            "prim_radius": np.full(1, 0.2),
            "prim_shape": one,
            "hull_v": np.zeros((0, 3)),
            "hull_off": np.zeros(2, dtype=i64),
            "glinks": one + 1,
            "glink_c": np.zeros((1, 3)),
            "glink_r": np.full(1, 0.2),
            "glink_box_c": np.zeros((1, 3)),
            "glink_box_h": h,
            "glink_prims": np.zeros((1, 1), dtype=i64),
            "lp_ga": np.zeros(0, dtype=i64),
            "lp_gb": np.zeros(0, dtype=i64),
            "cell_n": np.zeros((0, 2), dtype=i64),
            "cell_q": np.zeros((0, 2), dtype=i64),
            "cell_lo": np.zeros((0, 2)),
            "cell_w": np.zeros((0, 2)),
            "cell_wrap": np.zeros((0, 2), dtype=np.bool_),
            "cell_off": np.zeros(0, dtype=i64),
            "cell_live": np.zeros((0, 1), dtype=np.bool_),
            "robot_index": np.zeros(1, dtype=i64),
            "lo": np.zeros(1),
            "hi": np.ones(1),
            "wrap": np.zeros(1, dtype=np.bool_),
            "tol": 1e-9,
            "held_link": np.zeros(2, dtype=np.bool_),
            "held_RL": np.tile(np.eye(3), (2, 1, 1)),
            "held_pL": np.zeros((2, 3)),
            "held_Rw": eye,
            "held_Cw": np.zeros((1, 3)),
            "glink_world": np.ones(1, dtype=np.bool_),
            "lp_active": np.zeros(0, dtype=np.bool_),
            "obs_R": eye,
            "obs_c": np.array([[0.0, 0.0, 0.1]]),
            "obs_half": h,
            "obs_shape": np.ones(1, dtype=i64) * CYLINDER,
            "margin": 1e-9,
            "sat_margin": 1e-6,
        }
    )
    order = np.arange(1, dtype=i64)
    broad_phase(R, p, Rw, Cw, Q, *packed, order)
    check_batch(np.zeros((2, 1)), *packed, order, LANES, 2)
    check_serial(np.zeros((1, 1)), *packed, order, LANES, np.zeros(1, dtype=np.int8), np.zeros(1, dtype=i64))
    check_one(np.zeros(1), *packed, order, *one_buffers(2, 1, 1, 1, 1))
    states_clear(np.zeros((1, 1)), *packed, 0.0)
    hits = np.zeros(1, dtype=i64)
    states_check(0, Q, Q, 0.1, wrap1 := np.zeros(1, dtype=np.bool_), np.zeros(1), *packed, order, LANES, hits)
    motions_rounds(
        Q, Q + 0.1, 0.1, False, np.ones(1, dtype=np.bool_), np.array([3, np.iinfo(i64).max], dtype=i64), 0, -1,
        False, 512, False, wrap1, np.zeros(1), *packed, order, LANES, hits, np.zeros(1, dtype=i64),
        np.zeros(1, dtype=np.bool_), np.zeros(8, dtype=i64),
    )  # fmt: skip
    certify_motions(
        np.zeros((1, 1)), np.full((1, 1), 0.1), *packed, np.ones((1, 1)), 0.0, 8, np.zeros(1, dtype=np.bool_)
    )
    distance_lb(
        (i64(0), eye[0], np.zeros(3), h[0], i64(0), i64(0)),
        (i64(0), eye[0], np.ones(3), h[0], i64(0), i64(0)),
        np.zeros((0, 3)),
        np.zeros((4, 3)),
        np.zeros(3, dtype=i64),
        f64(np.inf),
    )
    within_bounds(Q, np.zeros(1), np.ones(1), np.ones(1, dtype=np.bool_), f64(1e-9))
    cells_apart(
        np.zeros((0, 1, 3, 3)),
        np.zeros((0, 1, 3)),
        np.zeros(1, dtype=i64),
        np.zeros(1, dtype=i64),
        np.zeros((1, 1)),
        np.full(1, 0.2),
        h,
        one,
        np.zeros((0, 3)),
        np.zeros(2, dtype=i64),
    )
    cheapest_motions(
        np.zeros(2),
        np.zeros(2),
        one,
        one + 1,
        np.ones(1),
        np.ones(1, dtype=np.bool_),
        np.ones(2, dtype=np.bool_),
        0,
        1,
        1,
    )
    masked_dijkstra(
        np.array([0, 1, 2], dtype=i64),
        np.array([1, 0], dtype=i64),
        np.ones(2),
        np.zeros(2, dtype=i64),
        np.ones(2, dtype=np.bool_),
        np.ones(1, dtype=np.bool_),
        i64(0),
        i64(-1),
        np.zeros(2),
        f64(0.0),
    )
    wrap = np.zeros(1, dtype=np.bool_)
    line = np.zeros((2, 1))
    polyline_nearest(Q, line, wrap)
    directed_hausdorff(Q, line, wrap)
    discrete_frechet(Q, line, wrap)
    motions_forward(Q, Q + 0.1, line, 0.1, wrap)
    drop_backward(Q, np.zeros((3, 1)), one + 1, wrap)
    _WARM = True
