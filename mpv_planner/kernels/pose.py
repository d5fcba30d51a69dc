"""Poses of a block of states in the collision kernels: forward kinematics into lanes,
the bounding-sphere columns of a block, a primitive's lazy pose, and the held links'
poses copied in once.

The functions here are inlined into the broad phase (:mod:`.broad`); they read the
packed tables of :mod:`.layout` (``model``, ``scene``) and write one thread's
``data``.
"""

from __future__ import annotations

from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS
from mpv_planner.kernels.kinematics import _fk_state

LANES = 32
"""Default states per block of the batch kernels (:func:`~.broad.broad_range`): eight
AVX2 registers of doubles per column of a block's bounding-sphere centres. Measured
against 4, 8, 16 and 64 (docs/performance.md): 4 and 8 gain little or lose, 16 to 64
gain alike."""

READY = 1 << 62
"""Stamp of a primitive pose that is valid for every state (a held link's, or one the
caller computed): the lazy poses of the broad phase are recomputed when their stamp is
below the current state's."""


@njit(inline="always", **_OPTS)
def centre(m, sb, model, data, sp):
    """Centre of primitive ``m`` in the world, from its link's pose in state buffer
    ``sb``, into ``data.Cw[sp, m]``."""
    RL, pL, op, Cw = data.RL, data.pL, model.op, data.Cw
    li = model.link[m]
    for r in range(3):
        Cw[sp, m, r] = (
            pL[sb, li, r] + RL[sb, li, r, 0] * op[m, 0] + RL[sb, li, r, 1] * op[m, 1] + RL[sb, li, r, 2] * op[m, 2]
        )


@njit(inline="always", **_OPTS)
def rotation(m, sb, model, data, sp):
    """Rotation of primitive ``m`` in the world, from its link's pose in state buffer
    ``sb``, into ``data.Rw[sp, m]``."""
    RL, oR, Rw = data.RL, model.oR, data.Rw
    li = model.link[m]
    for r in range(3):
        for c in range(3):
            Rw[sp, m, r, c] = (
                RL[sb, li, r, 0] * oR[m, 0, c] + RL[sb, li, r, 1] * oR[m, 1, c] + RL[sb, li, r, 2] * oR[m, 2, c]
            )


@njit(inline="always", **_OPTS)
def fk_block(lo, hi, Q, model, scene, data, A, Rot):
    """Forward kinematics of the block of states ``lo .. hi - 1``, state ``lo + b`` into
    lane ``b`` of ``data.RL``, ``data.pL`` (lanes past ``hi - lo`` keep an earlier
    block's poses, which are never read); ``A``, ``Rot``: (3, 3) scratch."""
    m = model
    for b in range(hi - lo):
        _fk_state(b, lo + b, Q, m, scene.held_link, data.RL, data.pL, A, Rot)


@njit(inline="always", **_OPTS)
def column(g, model, data, first, n):
    """Geometry link g's bounding-sphere centre in the ``n`` states of the block (poses
    ``RL[first + lane]``, ``pL[first + lane]``): the column ``data.Clb[g, :, lane]``."""
    RL, pL, Clb = data.RL, data.pL, data.Clb
    li = model.glinks[g]
    c0 = model.glink_c[g, 0]
    c1 = model.glink_c[g, 1]
    c2 = model.glink_c[g, 2]
    for b in range(n):
        i = first + b
        for r in range(3):
            Clb[g, r, b] = pL[i, li, r] + RL[i, li, r, 0] * c0 + RL[i, li, r, 1] * c1 + RL[i, li, r, 2] * c2


@njit(inline="always", **_OPTS)
def hold(model, scene, data):
    """Copy the held links' poses (and their primitives') into every lane of the state
    buffers, and mark every other primitive's pose as not computed."""
    held_link = scene.held_link
    RL, pL, Rw, Cw = data.RL, data.pL, data.Rw, data.Cw
    for li in range(model.n_links):
        if held_link[li]:
            for b in range(RL.shape[0]):
                RL[b, li] = scene.held_RL[li]
                pL[b, li] = scene.held_pL[li]
    link = model.link
    for m in range(link.shape[0]):
        if held_link[link[m]]:
            for b in range(Rw.shape[0]):
                Rw[b, m] = scene.held_Rw[m]
                Cw[b, m] = scene.held_Cw[m]
            data.cready[m] = READY
            data.rready[m] = READY
        else:
            data.cready[m] = 0
            data.rready[m] = 0
