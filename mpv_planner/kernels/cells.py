"""Compiled proof that two links are apart in a cell of the joints between them (see
:mod:`mpv_planner.collision.joint_cells`).

Numba caches a kernel's machine code keyed by its own file only; this file inlines
:func:`mpv_planner.kernels.gjk.pair_verdict`, so it records ``gjk.py``'s digest
(``_GJK_DIGEST``, checked by ``test/test_joint_cells.py``) and must be edited with it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import FREE
from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.gjk import pair_verdict

_GJK_DIGEST = "f7a0180bcb934cb3549a4b21912736bad1e5d81aa8586ab8fab9256de6202e28"
"""SHA-256 of ``gjk.py``, whose functions :func:`cells_apart` inlines."""


@njit(**_OPTS)
def cells_apart(Rw, Cw, pa, pb, slack, prim_radius, prim_half, prim_shape, hull_v, hull_off):
    """Which primitives of two links can touch in each cell.

    Args:
        Rw, Cw: (N, P, 3, 3), (N, P, 3) primitive poses at the centre of each of N cells.
        pa, pb: primitive indices of the two links.
        slack: (len(pa), len(pb)) how far each pair can move relative to each other
            within a cell [m]: a pair is apart in the cell when the two are more than
            ``slack[i, j]`` apart at its centre.
        prim_radius, prim_half, prim_shape, hull_v, hull_off: the primitives (as
            :func:`~mpv_planner.kernels.broad_phase`).

    Returns:
        (N, len(pa) + len(pb)) bool: per cell, the primitives (of ``pa``, then ``pb``)
        in some pair not proven apart (bounding spheres, else GJK's separating
        direction, :func:`~mpv_planner.kernels.gjk.pair_verdict`); a cell without any
        is apart.

    Notes:
        O(N |pa| |pb|) sphere tests, and GJK on the pairs whose spheres are within slack.
    """
    N = Rw.shape[0]
    na = pa.shape[0]
    live = np.zeros((N, na + pb.shape[0]), dtype=np.bool_)
    for c in range(N):
        for i in range(na):
            a = pa[i]
            for j in range(pb.shape[0]):
                b = pb[j]
                if live[c, i] and live[c, na + j]:
                    continue  # both already live: nothing left to learn
                m = slack[i, j]
                dx = Cw[c, a, 0] - Cw[c, b, 0]
                dy = Cw[c, a, 1] - Cw[c, b, 1]
                dz = Cw[c, a, 2] - Cw[c, b, 2]
                r = prim_radius[a] + prim_radius[b] + m
                if dx * dx + dy * dy + dz * dz > r * r:
                    continue
                v = pair_verdict(
                    (prim_shape[a], Rw[c, a], Cw[c, a], prim_half[a], hull_off[a], hull_off[a + 1]),
                    (prim_shape[b], Rw[c, b], Cw[c, b], prim_half[b], hull_off[b], hull_off[b + 1]),
                    hull_v,
                    m,
                )
                if v != FREE:
                    live[c, i] = True
                    live[c, na + j] = True
    return live
