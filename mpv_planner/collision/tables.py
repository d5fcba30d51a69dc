"""What the broad phase reads about a robot: primitive sizes and shapes, convex hulls of
mesh pieces, candidate self-collision pairs and the per-link grouping, built once per
robot and allowed pairs and shared by every checker of that robot (a change of world
or C-space never rebuilds them)."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from mpv_planner import kernels
from mpv_planner.collision.geometry import hull_vertices, local_half_extents, primitive_corners
from mpv_planner.model.cspace import _BOUNDS_TOL
from mpv_planner.model.robot import RobotModel

SHAPE_CODE = {"box": kernels.BOX, "sphere": kernels.SPHERE, "cylinder": kernels.CYLINDER, "mesh": kernels.MESH}
"""Kernel shape code of each primitive shape."""


class RobotTables(NamedTuple):
    """What the broad phase reads about a robot, shared by every checker of the same
    robot and allowed pairs (each change of world or C-space builds a new checker).
    Never written after it is built."""

    prim_radius: np.ndarray
    prim_half: np.ndarray
    prim_shape: np.ndarray
    hull_v: np.ndarray
    hull_off: np.ndarray
    self_a: np.ndarray
    self_b: np.ndarray
    lp_a: np.ndarray
    lp_b: np.ndarray
    glinks: np.ndarray
    glink_c: np.ndarray
    glink_r: np.ndarray
    glink_box_c: np.ndarray
    glink_box_h: np.ndarray
    glink_prims: np.ndarray
    lp_ga: np.ndarray
    lp_gb: np.ndarray


_CACHE: dict[tuple, RobotTables] = {}


def robot_tables(robot: RobotModel, allowed: frozenset, self_collision: bool) -> RobotTables:
    """:class:`RobotTables` of ``robot``, cached per URDF text, allowed pairs and option.

    Notes:
        O(P^2) for P primitives (the candidate self-collision pairs); 10-20 ms on the
        PR2, paid once instead of at every change.
    """
    key = (robot.digest, allowed, bool(self_collision))
    if key in _CACHE:
        return _CACHE[key]
    prims = robot.primitives
    prim_radius = np.array([p.bounding_radius for p in prims])
    prim_half = np.array([local_half_extents(p.shape, p.size) for p in prims]).reshape(-1, 3)
    prim_shape = np.array([SHAPE_CODE[p.shape] for p in prims], dtype=np.int64)
    # convex hull vertices of the mesh pieces, concatenated; primitive m owns
    # hull_v[hull_off[m]:hull_off[m + 1]] (none for the other shapes)
    hulls = [hull_vertices(p.mesh) if p.mesh is not None else np.zeros((0, 3)) for p in prims]
    hull_off = np.concatenate([[0], np.cumsum([len(h) for h in hulls])]).astype(np.int64)
    hull_v = np.ascontiguousarray(np.vstack(hulls) if hulls else np.zeros((0, 3)), dtype=float)
    link_of = np.array([p.link for p in prims], dtype=int)
    n_links = len(robot.link_names)
    if self_collision and len(prims) > 1:
        pa, pb = np.triu_indices(len(prims), 1)
        la, lb = link_of[pa], link_of[pb]
        pair_key = np.minimum(la, lb) * n_links + np.maximum(la, lb)
        allowed_keys = np.array([a * n_links + b for a, b in allowed], dtype=int)
        keep = (la != lb) & ~np.isin(pair_key, allowed_keys)
        pa, pb = pa[keep], pb[keep]
    else:
        pa = pb = np.zeros(0, dtype=int)
    # the checked link pairs (each once, lower link first): the allowed set is per
    # link pair, so the broad phase pairs every primitive of one with every
    # primitive of the other, after link-level tests discard most of them
    lp_key = np.unique(np.minimum(link_of[pa], link_of[pb]) * n_links + np.maximum(link_of[pa], link_of[pb]))
    lp_a, lp_b = lp_key // n_links, lp_key % n_links
    geom_links = sorted(set(link_of.tolist()))
    glinks = np.array(geom_links, dtype=int)
    glink_pos = {l: i for i, l in enumerate(geom_links)}
    centre, radius = [], []
    for l in geom_links:
        members = np.flatnonzero(link_of == l)
        pts = np.array([prims[m].origin[:3, 3] for m in members])
        c = pts.mean(axis=0)
        centre.append(c)
        radius.append(max(np.linalg.norm(prims[m].origin[:3, 3] - c) + prim_radius[m] for m in members))
    glink_c = np.array(centre).reshape(-1, 3)
    glink_r = np.array(radius)
    # link boxes: the link-frame box around all of a link's primitives
    box_c, box_h = [], []
    for l in geom_links:
        pts = np.vstack([primitive_corners(prims[m]) for m in np.flatnonzero(link_of == l)])
        box_c.append((pts.max(0) + pts.min(0)) / 2)
        box_h.append((pts.max(0) - pts.min(0)) / 2)
    glink_box_c = np.array(box_c).reshape(-1, 3)
    glink_box_h = np.array(box_h).reshape(-1, 3)
    link_members = [np.flatnonzero(link_of == l) for l in geom_links]
    width = max((len(m) for m in link_members), default=1)
    glink_prims = np.full((len(geom_links), width), -1, dtype=int)
    for i, m in enumerate(link_members):
        glink_prims[i, : len(m)] = m
    lp_ga = np.array([glink_pos[l] for l in lp_a.tolist()], dtype=int)
    lp_gb = np.array([glink_pos[l] for l in lp_b.tolist()], dtype=int)
    tables = RobotTables(
        prim_radius,
        prim_half,
        prim_shape,
        hull_v,
        hull_off,
        pa.astype(np.int64),
        pb.astype(np.int64),
        lp_a,
        lp_b,
        glinks,
        glink_c,
        glink_r,
        glink_box_c,
        glink_box_h,
        glink_prims,
        lp_ga,
        lp_gb,
    )
    _CACHE[key] = tables
    return tables


def pack_tables(
    v: Any,
    lp_active: np.ndarray,
    glink_world: np.ndarray,
    margin: float,
    sat_margin: float,
    obstacles: np.ndarray | None = None,
) -> tuple:
    """The compiled kernels' tables packed (:func:`mpv_planner.kernels.pack`): the robot's
    (a :class:`~mpv_planner.collision.validity.StateValidity` ``v``'s tables), its C-space
    bounds and held links, the obstacles (only the slots ``obstacles`` of its table when
    given, in that order), the link pairs ``lp_active`` and geometry links ``glink_world``
    to check, and the filter margins [m]."""
    robot, cs = v.robot, v.cspace
    obs = slice(None) if obstacles is None else np.asarray(obstacles, dtype=np.int64)
    joints = robot.joint_table._asdict()
    prims = dict(zip(("link", "oR", "op"), robot._prim_arrays))
    cells = dict(zip(("cell_n", "cell_q", "cell_lo", "cell_w", "cell_wrap", "cell_off", "cell_live"), v._cells))
    return kernels.pack(
        {
            **joints,
            **prims,
            "prim_half": v._prim_half,
            "prim_radius": v._prim_radius,
            "prim_shape": v._prim_shape,
            "hull_v": v._hull_v,
            "hull_off": v._hull_off,
            "glinks": v._glinks,
            "glink_c": v._glink_c,
            "glink_r": v._glink_r,
            "glink_box_c": v._glink_box_c,
            "glink_box_h": v._glink_box_h,
            "glink_prims": v._glink_prims,
            "lp_ga": v._lp_ga,
            "lp_gb": v._lp_gb,
            **cells,
            "robot_index": cs._robot_index,
            "lo": cs._lo,
            "hi": cs._hi,
            "wrap": cs._wrap_mask,
            "tol": _BOUNDS_TOL,
            "held_link": v._held_link,
            "held_RL": v._held_RL,
            "held_pL": v._held_pL,
            "held_Rw": v._held_Rw,
            "held_Cw": v._held_Cw,
            "glink_world": glink_world,
            "lp_active": lp_active,
            "obs_R": v._obs_R[obs],
            "obs_c": v._obs_c[obs],
            "obs_half": v._obs_half[obs],
            "obs_shape": v._obs_shape[obs],
            "margin": margin,
            "sat_margin": sat_margin,
        }
    )
