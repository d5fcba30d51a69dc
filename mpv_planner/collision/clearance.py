"""Clearance: the distance from the robot to the obstacles (OMPL's
``StateValidityChecker::clearance``), exact FCL distances only where bounds cannot
settle the minimum."""

from __future__ import annotations

import fcl
import numpy as np

from mpv_planner.collision.validity import _CHUNK, _MARGIN, StateValidity


class Clearance:
    """Robot–obstacle distances of configurations, on the tables and FCL objects of a
    :class:`~mpv_planner.collision.validity.StateValidity` (read live, so a change of
    its world applies at once)."""

    def __init__(self, validity: StateValidity) -> None:
        self.v = validity

    def _obstacle_distance_lb(self, Rw: np.ndarray, Cw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds on primitive–obstacle distances, each (B, P, O).

        The upper bound is the exact distance from the primitive's centre (inside it;
        for a mesh piece, plus its bounding radius) to the obstacle; the lower bound
        subtracts the primitive's bounding radius from that distance and is tightened
        with the obstacle bounding sphere against the primitive's box.
        """
        v = self.v
        # every obstacle at once: primitive centres in the obstacle frames (B, P, O, 3)
        B, P = Cw.shape[:2]
        O = len(v._obstacles)
        # R_o^T (c - c_o) for every obstacle o as one GEMM: (B P, 3) x (3, 3 O)
        local = (Cw.reshape(-1, 3) @ v._obs_R_cat).reshape(B, P, O, 3) - v._obs_c_local
        half = v._obs_half
        ex = np.maximum(np.abs(local) - half, 0.0)
        upper = np.sqrt(np.einsum("bpoi,bpoi->bpo", ex, ex))
        if v._obs_round.any():
            radial = np.maximum(np.hypot(local[..., 0], local[..., 1]) - half[:, 0], 0.0)
            cyl = np.hypot(radial, ex[..., 2])
            sph = np.maximum(np.linalg.norm(local, axis=-1) - half[:, 0], 0.0)
            upper = np.where(v._obs_is_cyl, cyl, np.where(v._obs_is_sph, sph, upper))
        # obstacle centres in each primitive's frame, against the primitive's box
        oc = v._obs_c @ Rw - (Cw[:, :, None, :] @ Rw)  # (B, P, O, 3): R_p^T (c_o - c_p)
        ex2 = np.maximum(np.abs(oc) - v._prim_half[:, None, :], 0.0)
        d2 = np.sqrt(np.einsum("bpoi,bpoi->bpo", ex2, ex2)) - v._obs_radius
        lower = np.maximum(upper - v._prim_radius[:, None], d2)
        if v._prim_is_mesh.any():
            # a mesh piece's box centre need not lie on the mesh: its points are within
            # the bounding radius of it, so that much more is an upper bound
            upper = upper + np.where(v._prim_is_mesh, v._prim_radius, 0.0)[:, None]
        return lower, upper

    def clearances(self, Q: np.ndarray) -> np.ndarray:
        """Minimum robot–obstacle distance per configuration [m].

        0 where the robot touches an obstacle, ``inf`` in an empty world. Exact FCL
        distances are computed only for the primitive–obstacle pairs whose lower bound
        can beat the best upper bound (exact centre-to-obstacle distance).
        """
        v = self.v
        Q = v.cspace.check_full(np.atleast_2d(np.asarray(Q, dtype=float)))
        out = np.full(len(Q), np.inf)
        if not len(v._obstacles) or not v.robot.primitives:
            return out
        objs, obs, dreq = v._prim_objs, v._obs_objs, v._dreq
        for start in range(0, len(Q), _CHUNK):
            part = slice(start, start + _CHUNK)
            Rw, Cw = v.robot.primitive_poses(v.cspace.to_robot(Q[part]))
            lower, upper = self._obstacle_distance_lb(Rw, Cw)
            best = upper.reshape(len(upper), -1).min(axis=1)
            cand = lower <= best[:, None, None] + _MARGIN
            s_idx, p_idx, o_idx = np.nonzero(cand)
            res = best.copy()
            order = np.argsort(lower[s_idx, p_idx, o_idx], kind="stable")
            for i in order.tolist():
                s, p, o = int(s_idx[i]), int(p_idx[i]), int(o_idx[i])
                if lower[s, p, o] >= res[s] or res[s] <= 0.0:
                    continue
                ob = objs[p]
                ob.setRotation(Rw[s, p])
                ob.setTranslation(Cw[s, p])
                d = fcl.distance(ob, obs[o], dreq, fcl.DistanceResult())
                v.stats.distance += 1
                res[s] = min(res[s], max(d, 0.0))
            out[part] = res
        return out

    def clearance(self, q: np.ndarray) -> float:
        """Minimum robot–obstacle distance of one configuration [m] (see :meth:`clearances`)."""
        return float(self.clearances(np.asarray(q, dtype=float)[None])[0])
