"""Certified motion validation: a straight motion is valid only when it is proven free
of collision (and of contact nearer than the padding) at every configuration on it, not
only at samples (Schwarzer, Saha and Latombe, adaptive dynamic collision checking,
IEEE T-RO 2005; the compiled bisection is :func:`mpv_planner.kernels.certify_motions`).

What is proven, for a motion from ``q0`` to ``q1`` (linear in the joints, continuous
joints the short way round):

- per state, for every test the checker makes (a geometry link against the obstacles,
  a link pair outside the allowed set), a lower bound ``d`` on the distance: from the
  bounding spheres for far pairs, from GJK on the convex shapes for near ones (a mesh
  piece's convex hull holds its triangles, so its bound holds for the triangles);
- per motion, an upper bound ``lam`` on how far any point of the test's links travels
  (:func:`travel_table`): for each joint on the link's chain, the joint's travel times
  the farthest the link's geometry can be from that joint's origin (a point of its
  axis), plus the travel of prismatic joints; for a link pair, the sum over the joints
  on one chain and not the other (joints they share move both rigidly);
- a segment is free for a test when ``lam < (d0 - p) + (d1 - p)``; otherwise it is
  bisected, until every test is proven or a state's bound is not above the padding
  ``p`` (a collision fails the motion).

The proof is conservative: a motion it rejects may be free (contact, or hulls that
overlap where the triangles do not), never the reverse.
"""

from __future__ import annotations

import numpy as np

from mpv_planner import kernels
from mpv_planner.model.robot import RobotModel

MAX_STATES = 4096
"""Most states one motion's certification evaluates; a motion that needs more (it
passes within micrometres of contact) is not certified."""


def _chains(robot: RobotModel) -> list[list[int]]:
    """Per link, the indices (in the joint table) of the joints from the root to it."""
    parent, child = robot.joint_table.parent, robot.joint_table.child
    chains: list[list[int]] = [[] for _ in robot.link_names]
    for j in range(len(parent)):  # breadth-first: a parent's chain is complete first
        chains[int(child[j])] = chains[int(parent[j])] + [j]
    return chains


def travel_table(
    robot: RobotModel,
    radius: np.ndarray,
    glinks: np.ndarray,
    glink_prims: np.ndarray,
    lp_ga: np.ndarray,
    lp_gb: np.ndarray,
) -> np.ndarray:
    """Per test (geometry link g against the world: row g; link pair k: row G + k) and
    robot joint i, an upper bound on how far any point of the test's links moves per
    unit of joint i [m per rad, or 1 for a prismatic joint] (see the module).

    The farthest point of link g from the origin of joint j on its chain is bounded by
    the joint offsets after j along the chain (plus the largest extension of the
    prismatic joints among them) and the radius of g's geometry about its own origin
    (each primitive's centre distance plus its bounding radius ``radius``). A mimic joint adds
    its multiplier times its leader's travel.

    Notes:
        O((G + K) J) for J joints.
    """
    jt = robot.joint_table
    kind, jp, qidx, qmul, qoff = jt.kind, jt.jp, jt.qidx, jt.qmul, jt.qoff
    op = robot._prim_arrays[2]
    chains = _chains(robot)
    G, K, dof = len(glinks), len(lp_ga), robot.dof
    ext = np.linalg.norm(jp, axis=1)
    for j in np.flatnonzero(kind == kernels.PRISMATIC).tolist():
        i = int(qidx[j])
        ends = qmul[j] * np.array([robot.lower[i], robot.upper[i]]) + qoff[j]
        ext[j] += float(np.max(np.abs(ends)))
    coef = np.zeros((G, len(kind)))  # per geometry link and joint table row
    for g in range(G):
        prims = glink_prims[g][glink_prims[g] >= 0]
        rho = float(np.max(np.linalg.norm(op[prims], axis=1) + radius[prims])) if prims.size else 0.0
        chain = chains[int(glinks[g])]
        reach = rho
        for j in reversed(chain):  # from the link back to the root
            if kind[j] == kernels.REVOLUTE:
                coef[g, j] = reach * abs(qmul[j])
            elif kind[j] == kernels.PRISMATIC:
                coef[g, j] = abs(qmul[j])
            reach += ext[j]
    out = np.zeros((G + K, dof))
    for g in range(G):
        for j in chains[int(glinks[g])]:
            if coef[g, j]:
                out[g, qidx[j]] += coef[g, j]
    for k in range(K):
        a, b = int(lp_ga[k]), int(lp_gb[k])
        ca, cb = set(chains[int(glinks[a])]), set(chains[int(glinks[b])])
        for g, own, other in ((a, ca, cb), (b, cb, ca)):
            for j in own - other:
                if coef[g, j]:
                    out[G + k, qidx[j]] += coef[g, j]
    return out
