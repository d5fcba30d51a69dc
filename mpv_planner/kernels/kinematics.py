"""Compiled forward kinematics over the joint table, and primitive poses.

Per state the arithmetic is two small products per joint; compiled, a batch of one
state costs microseconds instead of numpy's few hundred of array overhead.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.codes import PRISMATIC, REVOLUTE  # noqa: F401


@njit(inline="always", **_OPTS)
def _fk_state(b, qb, Q, joints, held, R, p, A, Rot):
    """Forward kinematics of configuration ``Q[qb]`` into ``R[b]``, ``p[b]``, except the
    links with ``held`` set, whose poses the caller wrote (``A``, ``Rot``: (3, 3) scratch).

    ``joints``: the joint table (:func:`fk_rp`): a :class:`~.layout.Joints` or the
    :class:`~.layout.Model` that holds it (the same fields)."""
    parent, child, kind, jR, jp = joints.parent, joints.child, joints.kind, joints.jR, joints.jp
    axis, qidx, qmul, qoff = joints.axis, joints.qidx, joints.qmul, joints.qoff
    J = parent.shape[0]
    R[b, 0, 0, 0] = 1.0
    R[b, 0, 1, 1] = 1.0
    R[b, 0, 2, 2] = 1.0
    for j in range(J):
        pa = parent[j]
        ch = child[j]
        if held[ch]:
            continue
        for r in range(3):
            acc = p[b, pa, r]
            for c in range(3):
                acc += R[b, pa, r, c] * jp[j, c]
                A[r, c] = R[b, pa, r, 0] * jR[j, 0, c] + R[b, pa, r, 1] * jR[j, 1, c] + R[b, pa, r, 2] * jR[j, 2, c]
            p[b, ch, r] = acc
        k = kind[j]
        if k == REVOLUTE:
            q = qmul[j] * Q[qb, qidx[j]] + qoff[j]
            s = np.sin(q)
            v = 1.0 - np.cos(q)
            x, y, z = axis[j, 0], axis[j, 1], axis[j, 2]
            # I + s K + v K^2, K the cross-product matrix of the axis
            Rot[0, 0] = 1.0 - v * (y * y + z * z)
            Rot[0, 1] = -s * z + v * x * y
            Rot[0, 2] = s * y + v * x * z
            Rot[1, 0] = s * z + v * x * y
            Rot[1, 1] = 1.0 - v * (x * x + z * z)
            Rot[1, 2] = -s * x + v * y * z
            Rot[2, 0] = -s * y + v * x * z
            Rot[2, 1] = s * x + v * y * z
            Rot[2, 2] = 1.0 - v * (x * x + y * y)
            for r in range(3):
                for c in range(3):
                    R[b, ch, r, c] = A[r, 0] * Rot[0, c] + A[r, 1] * Rot[1, c] + A[r, 2] * Rot[2, c]
        else:
            for r in range(3):
                for c in range(3):
                    R[b, ch, r, c] = A[r, c]
            if k == PRISMATIC:
                q = qmul[j] * Q[qb, qidx[j]] + qoff[j]
                for r in range(3):
                    p[b, ch, r] += (A[r, 0] * axis[j, 0] + A[r, 1] * axis[j, 1] + A[r, 2] * axis[j, 2]) * q


@njit(**_OPTS)
def fk_rp(Q, joints):
    """Link poses of a batch of robot configurations.

    Args:
        Q: (B, dof) robot configurations.
        joints: the robot's joint table, a :class:`~.layout.Joints`:

            - ``parent``, ``child``: (J,) link indices of each joint, joints in
              breadth-first order;
            - ``kind``: (J,) FIXED, REVOLUTE or PRISMATIC;
            - ``jR``, ``jp``: (J, 3, 3), (J, 3) joint origin in the parent link frame;
            - ``axis``: (J, 3) unit joint axis in the joint frame;
            - ``qidx``: (J,) index into Q (ignored for fixed joints; a mimic joint's
              leader);
            - ``qmul``, ``qoff``: (J,) the joint value is ``qmul * Q[:, qidx] + qoff``
              (1 and 0 except for mimic joints);
            - ``n_links``: number of links.

    Returns:
        ``(R, p)``: (B, L, 3, 3) rotations and (B, L, 3) positions in the root frame.

    Notes:
        O(B J) with 3x3 products written out; rotations about the axis by Rodrigues'
        formula.
    """
    B = Q.shape[0]
    n_links = joints.n_links
    R = np.zeros((B, n_links, 3, 3))
    p = np.zeros((B, n_links, 3))
    A = np.empty((3, 3))
    Rot = np.empty((3, 3))
    held = np.zeros(n_links, dtype=np.bool_)
    for b in range(B):
        _fk_state(b, b, Q, joints, held, R, p, A, Rot)
    return R, p


@njit(inline="always", **_OPTS)
def _primitive_state(b, RL, pL, link, oR, op, Rw, Cw):
    """World poses of the primitives of state ``b`` into ``Rw[b]``, ``Cw[b]``."""
    for m in range(link.shape[0]):
        li = link[m]
        for r in range(3):
            acc = pL[b, li, r]
            for c in range(3):
                acc += RL[b, li, r, c] * op[m, c]
                Rw[b, m, r, c] = (
                    RL[b, li, r, 0] * oR[m, 0, c] + RL[b, li, r, 1] * oR[m, 1, c] + RL[b, li, r, 2] * oR[m, 2, c]
                )
            Cw[b, m, r] = acc


@njit(**_OPTS)
def primitive_poses(RL, pL, link, oR, op):
    """World poses of primitives fixed in their links: (B, P, 3, 3), (B, P, 3)."""
    B = RL.shape[0]
    P = link.shape[0]
    Rw = np.empty((B, P, 3, 3))
    Cw = np.empty((B, P, 3))
    for b in range(B):
        _primitive_state(b, RL, pL, link, oR, op, Rw, Cw)
    return Rw, Cw
