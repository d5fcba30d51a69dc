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
  (:func:`travel_table`): a point at the distance r from a revolute joint's axis moves
  at r per radian of it, so the bound sums over the joints on the link's chain the
  joint's travel times the farthest the link's geometry is from that joint's axis in
  any configuration (:func:`axis_reach`), plus the travel of prismatic joints; for a
  link pair, the sum over the joints on one chain and not the other (the joints they
  share move both rigidly, and the distance of two sets does not change under a rigid
  motion of both);
- a segment is free for a test when ``lam < (d0 - p) + (d1 - p)``; otherwise it is
  bisected, until every test is proven or a state's bound is not above the padding
  ``p`` (a collision fails the motion);
- without padding, a link pair with joint cells (:mod:`.joint_cells`) is proven on a
  segment when every cell the segment crosses is apart, and on a motion its primitives
  that every crossed cell spares are left out of its bounds;
- under the ``triangles`` mesh model, a link pair with a mesh piece that fails a
  motion (hulls overlap where the triangles need not) is decided by the same bisection
  on FCL's distance between the two links' triangles (:func:`certify`).

The proof is conservative: a motion it rejects may be free (contact, or hulls of a
link and an obstacle that overlap where the triangles do not), never the reverse.
"""

from __future__ import annotations

import fcl
import numpy as np

from mpv_planner import kernels
from mpv_planner.collision.geometry import hull_vertices, local_half_extents
from mpv_planner.collision.validity import StateValidity
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.urdf import Primitive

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


_SIDES = 16
"""Sides of the polygon about a cylinder's circles whose prism holds it."""


def _shape_points(prim: Primitive) -> list[tuple[np.ndarray, np.ndarray]]:
    """Covers of the set the distance bounds see for ``prim``, each as points (N, 3) in
    the link frame and radii (N,) [m] of balls about them: a box's corners, a mesh
    piece's hull vertices (its box's corners without a hull), a sphere's centre with its
    radius; a cylinder is held by its end centres with its radius, by the prism on the
    polygon of :data:`_SIDES` sides about its circles, and every shape by the ball about
    its centre. The distances from a point or a line and the size of a projection are
    convex, so over a polytope they are largest at a vertex."""
    R, p = prim.origin[:3, :3], prim.origin[:3, 3]
    h = local_half_extents(prim.shape, prim.size)
    ball = (p[None], np.array([prim.bounding_radius]))
    if prim.shape == "sphere":
        return [ball]
    if prim.shape == "cylinder":
        ends = np.array([[0.0, 0.0, -h[2]], [0.0, 0.0, h[2]]])
        t = 2.0 * np.pi * np.arange(_SIDES) / _SIDES
        rim = h[0] / np.cos(np.pi / _SIDES) * np.column_stack([np.cos(t), np.sin(t)])
        prism = np.vstack([np.column_stack([rim, np.full(_SIDES, z)]) for z in (-h[2], h[2])])
        return [(ends @ R.T + p, np.full(2, float(h[0]))), (prism @ R.T + p, np.zeros(len(prism))), ball]
    if prim.mesh is not None:
        pts = hull_vertices(prim.mesh)
    else:
        pts = np.array([[x, y, z] for x in (-h[0], h[0]) for y in (-h[1], h[1]) for z in (-h[2], h[2])])
    return [(pts @ R.T + p, np.zeros(len(pts))), ball]


def _reaches(covers: list[list[tuple[np.ndarray, np.ndarray]]], u: np.ndarray) -> tuple[float, float, float]:
    """Largest distance of the shapes (each its :func:`_shape_points` covers, in one
    frame) from the origin, from the line through it along the unit ``u``, and along
    ``u`` [m]: per shape the least over its covers."""
    out = np.zeros(3)
    for shape in covers:
        best = np.full(3, np.inf)
        for pts, extra in shape:
            along = pts @ u
            perp = np.linalg.norm(pts - along[:, None] * u, axis=1)
            cover = [np.linalg.norm(pts, axis=1), perp, np.abs(along)]
            best = np.minimum(best, [float(np.max(c + extra)) for c in cover])
        out = np.maximum(out, best)
    return float(out[0]), float(out[1]), float(out[2])


def _moved(covers: list[list[tuple[np.ndarray, np.ndarray]]], R: np.ndarray, p: np.ndarray) -> list:
    """The covers in the frame where their frame has rotation ``R`` and origin ``p``."""
    return [[(pts @ R.T + p, extra) for pts, extra in shape] for shape in covers]


def _line_ends(robot: RobotModel, j: int) -> tuple[np.ndarray, np.ndarray]:
    """Joint ``j``'s line in its parent link's frame: the (2, 3) positions its child
    frame's origin takes (one point twice for a revolute joint, the travel's ends for a
    prismatic one) and its unit direction."""
    jt = robot.joint_table
    u = jt.jR[j] @ jt.axis[j]
    ends = np.array([jt.jp[j], jt.jp[j]], dtype=float)
    if jt.kind[j] == kernels.PRISMATIC:
        i = int(jt.qidx[j])
        q = jt.qmul[j] * np.array([robot.lower[i], robot.upper[i]]) + jt.qoff[j]
        ends = ends + q[:, None] * u
    return ends, u


def axis_reach(robot: RobotModel, glinks: np.ndarray) -> np.ndarray:
    """Per geometry link g (link ``glinks[g]``) and joint table row j,
    an upper bound on the distance of g's geometry from joint j's axis over every
    configuration [m] (0 where j is not on g's chain or is not revolute).

    For each moving joint k on the chain three bounds are carried up from the link: the
    distance of the geometry from k's child frame origin (``rad``), from k's axis
    (``perp``) and along it (``along``). Below the last moving joint the geometry is
    rigid in k's child frame and they are exact (:func:`_shape_points`); for the next
    moving joint j above, with k's axis ``u`` and origin ``o`` in j's child frame
    (through the fixed joints between; for a prismatic k its travel's two ends), a
    point ``x = o + a u + w``, ``|a| <= along``, ``w`` perpendicular to ``u`` with
    ``|w| <= perp``, is at most ``|P o| + along sin t + perp`` from j's axis (``P`` the
    projection across j's axis ``e``, ``t`` the angle of ``u`` and ``e``), at most
    ``|e . o| + along |cos t| + perp sin t`` along it and at most ``|o| + rad`` from
    j's origin; each is also at most the last. A rotation about k's axis and a slide
    along it keep the three, so they hold at every value of k and the joints below.

    Notes:
        O(J^2 + H) for J joints and H geometry points per geometry link.
    """
    jt = robot.joint_table
    kind = jt.kind
    chains = _chains(robot)
    prims = robot.primitives
    out = np.zeros((len(glinks), len(kind)))
    for g, link in enumerate(glinks.tolist()):
        covers = [_shape_points(p) for p in prims if p.link == link]
        state = None  # (rad, perp, along, ends, u) of the last moving joint passed
        for j in reversed(chains[link]):
            e = jt.axis[j]
            if kind[j] == kernels.FIXED:
                if state is None:
                    covers = _moved(covers, jt.jR[j], jt.jp[j])
                else:
                    rad, perp, along, ends, u = state
                    state = (rad, perp, along, ends @ jt.jR[j].T + jt.jp[j], jt.jR[j] @ u)
                continue
            if state is None:
                rad, perp, along = _reaches(covers, e)
            else:
                rad_k, perp_k, along_k, ends, u = state
                cos = min(1.0, abs(float(e @ u)))
                sin = float(np.sqrt(max(0.0, 1.0 - cos * cos)))
                o_along = ends @ e
                o_perp = np.linalg.norm(ends - o_along[:, None] * e, axis=1)
                rad = float(np.max(np.linalg.norm(ends, axis=1))) + rad_k
                perp = min(rad, float(np.max(o_perp)) + min(rad_k, along_k * sin + perp_k))
                along = min(rad, float(np.max(np.abs(o_along))) + min(rad_k, along_k * cos + perp_k * sin))
            if kind[j] == kernels.REVOLUTE:
                out[g, j] = perp
            ends, u = _line_ends(robot, j)
            state = (rad, perp, along, ends, u)
    return out


def travel_of(v: StateValidity) -> np.ndarray:
    """:func:`travel_table` of ``v``'s robot and tests, built once per state validity
    (it depends on the robot's tables only; the certifying views of a checker share it)."""
    if v.travel_cache is None:
        v.travel_cache = travel_table(v.robot, v._glinks, v._lp_ga, v._lp_gb)
    return v.travel_cache


def travel_table(
    robot: RobotModel,
    glinks: np.ndarray,
    lp_ga: np.ndarray,
    lp_gb: np.ndarray,
) -> np.ndarray:
    """Per test (geometry link g against the world: row g; link pair k: row G + k) and
    robot joint i, an upper bound on how far any point of the test's links moves per
    unit of joint i [m per rad, or 1 for a prismatic joint] (see the module).

    A revolute joint j moves a point at the distance r from its axis at the speed
    r |dq_j|, so each contributes :func:`axis_reach` times its multiplier's size; a
    prismatic joint moves every point below it by its own travel.

    Notes:
        O((G + K) J) for J joints, after :func:`axis_reach`.
    """
    jt = robot.joint_table
    kind, qidx, qmul = jt.kind, jt.qidx, jt.qmul
    chains = _chains(robot)
    G, K, dof = len(glinks), len(lp_ga), robot.dof
    coef = axis_reach(robot, glinks) * np.abs(qmul)  # per geometry link and joint table row
    coef[:, kind == kernels.PRISMATIC] = np.abs(qmul[kind == kernels.PRISMATIC])
    on_chain = np.zeros_like(coef, dtype=bool)
    for g in range(G):
        on_chain[g, chains[int(glinks[g])]] = True
    coef = np.where(on_chain, coef, 0.0)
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


FCL_SLACK = 1e-5
"""Taken off FCL's distances [m]: its shape-to-triangle distances run GJK to a
tolerance, its triangle-to-triangle ones are exact to rounding."""
MAX_ROUNDS = 8
"""Rounds of :func:`certify` that hand a link pair's test over to the triangles."""


def triangle_distance(validity: StateValidity, la: int, lb: int, Rw: np.ndarray, Cw: np.ndarray) -> float:
    """A lower bound on the distance between links ``la`` and ``lb`` at the primitive
    poses ``Rw`` (P, 3, 3), ``Cw`` (P, 3) [m]: FCL's on their triangles (a link of mesh
    pieces only as one model of all its triangles) and other shapes, less
    :data:`FCL_SLACK`; 0 or less when they touch."""
    prims_a = [m for m, link in enumerate(validity._prim_link) if link == la]
    prims_b = [m for m, link in enumerate(validity._prim_link) if link == lb]
    best = np.inf
    done: set = set()
    for a in prims_a:
        oa, ka = validity._pose(a, Rw[a], Cw[a], 0)
        for b in prims_b:
            ob, kb = validity._pose(b, Rw[b], Cw[b], 1)
            if (ka, kb) in done:
                continue
            done.add((ka, kb))
            best = min(best, fcl.distance(oa, ob, validity._dreq, fcl.DistanceResult()))
    return float(best) - FCL_SLACK


def pair_on_triangles(
    validity: StateValidity, la: int, lb: int, a: np.ndarray, d: np.ndarray, lam: float, padding: float
) -> tuple[bool, int]:
    """Whether the links ``la`` and ``lb`` keep more than ``padding`` apart on the
    motion ``a + s d`` (robot configurations, s in [0, 1]) by their triangles, their
    relative travel on it at most ``lam`` [m]; and the states it took. The bisection of
    :func:`mpv_planner.kernels.certify_motions` on :func:`triangle_distance`.

    Notes:
        O(states) FCL distance calls on the two links, at most :data:`MAX_STATES`.
    """
    robot = validity.robot

    def bound(s: float) -> float:
        Rw, Cw = robot.primitive_poses((a + s * d)[None])
        return triangle_distance(validity, la, lb, Rw[0], Cw[0]) - padding

    d0, d1 = bound(0.0), bound(1.0)
    used = 2
    if not (d0 > 0.0 and d1 > 0.0):
        return False, used
    stack = [(0.0, 1.0, d0, d1)]
    while stack:
        s0, s1, b0, b1 = stack.pop()
        if lam * (s1 - s0) < b0 + b1:
            continue
        if used >= MAX_STATES:
            return False, used
        sm = 0.5 * (s0 + s1)
        bm = bound(sm)
        used += 1
        if not bm > 0.0:
            return False, used
        stack += [(s0, sm, b0, bm), (sm, s1, bm, b1)]
    return True, used


def certify(
    validity: StateValidity, travel: np.ndarray, leave: np.ndarray, Ar: np.ndarray, Dr: np.ndarray
) -> tuple[np.ndarray, int]:
    """Whether each motion ``Ar[e] + s Dr[e]`` (robot configurations) is certified free
    (see the module), and the states it took; ``leave`` (G + K,) bool, the link pairs
    decided on their triangles, grows with the pairs this finds.

    The kernel (:func:`mpv_planner.kernels.certify_motions`) bounds a mesh piece by its
    convex hull; a link pair whose hulls overlap where the triangles do not (the pieces
    of two links at a joint) would fail every motion. A motion it fails at a link pair
    with a mesh piece (under the ``triangles`` mesh model) is tried again with that
    pair left to :func:`pair_on_triangles`, for at most :data:`MAX_ROUNDS` rounds; a
    motion the kernel certifies is certified when each left pair also is.

    Notes:
        The kernel's cost, plus per motion and left pair O(states) FCL distance calls.
    """
    v = validity
    padding = float(v.settings.padding)
    tables = v._tables()
    proven, states, culprit = kernels.certify_motions(Ar, Dr, *tables, travel, padding, MAX_STATES, leave)
    used = int(states.sum())
    G = len(v._glinks)
    if v.settings.mesh_model == "triangles":
        mesh_link = np.zeros(len(v.robot.link_names), dtype=bool)
        mesh_link[np.asarray(v._prim_link)[v._prim_is_mesh]] = True
        mesh_pair = mesh_link[v._lp_a] | mesh_link[v._lp_b]
        for _ in range(MAX_ROUNDS):
            new = {
                int(t) for t in culprit[~proven] if t >= G and mesh_pair[t - G] and v._lp_active[t - G] and not leave[t]
            }
            if not new:
                break
            leave[list(new)] = True
            redo = np.flatnonzero(~proven & np.isin(culprit, list(new)))
            p, s, c = kernels.certify_motions(Ar[redo], Dr[redo], *tables, travel, padding, MAX_STATES, leave)
            proven[redo], culprit[redo] = p, c
            used += int(s.sum())
    left = np.flatnonzero(leave[G:] & v._lp_active)
    for e in np.flatnonzero(proven).tolist():
        absd = np.abs(Dr[e])
        for k in left.tolist():
            ok, n = pair_on_triangles(
                v, int(v._lp_a[k]), int(v._lp_b[k]), Ar[e], Dr[e], float(travel[G + k] @ absd), padding
            )
            used += n
            if not ok:
                proven[e] = False
                break
    return proven, used
