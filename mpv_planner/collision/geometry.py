"""FCL geometry and bounding boxes of the robot's collision primitives.

A mesh piece becomes an FCL BVH model (OBBRSS) of its triangles, built once per piece
and shared by every collision object posed from it (python-fcl keeps the geometry
alive with the object and never frees it twice). FCL treats a BVH model as its
triangles: two meshes, or a mesh and a shape, collide when a triangle touches the
other geometry, as in MoveIt; a shape entirely inside a closed mesh without touching
a triangle does not count. Under the checker's ``mesh_model="hulls"`` a piece is
instead the FCL convex polytope of its hull (:func:`mesh_convex`), which contains
the triangles.
"""

from __future__ import annotations

import weakref

import fcl
import numpy as np

from mpv_planner.model.meshes import MESH_MODELS, MeshPiece  # noqa: F401 (public here too)
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.urdf import Primitive

_BVH: weakref.WeakKeyDictionary[MeshPiece, fcl.BVHModel] = weakref.WeakKeyDictionary()
_HULL: weakref.WeakKeyDictionary[MeshPiece, np.ndarray] = weakref.WeakKeyDictionary()
_HULL_FACES: weakref.WeakKeyDictionary[MeshPiece, np.ndarray] = weakref.WeakKeyDictionary()
_CONVEX: weakref.WeakKeyDictionary[MeshPiece, fcl.Convex] = weakref.WeakKeyDictionary()


def hull_vertices(piece: MeshPiece) -> np.ndarray:
    """The vertices (H, 3) of a mesh piece's convex hull, in the piece's frame (cached;
    every vertex when the piece is flat and has no 3-D hull)."""
    h = _HULL.get(piece)
    if h is None:
        from scipy.spatial import ConvexHull, QhullError

        try:
            h = piece.vertices[ConvexHull(piece.vertices).vertices]
        except (QhullError, ValueError):
            h = piece.vertices
        h = np.ascontiguousarray(h, dtype=float)
        _HULL[piece] = h
    return h


def hull_faces(piece: MeshPiece) -> np.ndarray:
    """Triangles (T, 3) of a mesh piece's convex hull, as indices into
    :func:`hull_vertices` (cached with them; a fan over the vertices of a flat piece)."""
    f = _HULL_FACES.get(piece)
    if f is None:
        from scipy.spatial import ConvexHull, QhullError

        v = hull_vertices(piece)
        try:
            f = ConvexHull(v).simplices
        except (QhullError, ValueError):
            n = len(v)  # flat: FCL's convex support needs only the vertices
            f = np.array([[0, i, i + 1] for i in range(1, n - 1)] or [[0, 0, 0]])
        f = np.ascontiguousarray(f, dtype=np.int64)
        _HULL_FACES[piece] = f
    return f


def mesh_convex(piece: MeshPiece) -> fcl.Convex:
    """The (cached) FCL convex polytope of a mesh piece's hull, in the piece's frame: the
    piece's geometry under ``mesh_model="hulls"``."""
    m = _CONVEX.get(piece)
    if m is None:
        v, f = hull_vertices(piece), hull_faces(piece)
        flat = np.hstack([np.full((len(f), 1), 3, dtype=np.int64), f]).ravel()
        m = fcl.Convex(v, len(f), flat)
        _CONVEX[piece] = m
    return m


def mesh_bvh(piece: MeshPiece) -> fcl.BVHModel:
    """The (cached) FCL BVH model of a mesh piece, in the piece's frame."""
    m = _BVH.get(piece)
    if m is None:
        m = fcl.BVHModel()
        m.beginModel(len(piece.vertices), len(piece.faces))
        m.addSubModel(piece.vertices, piece.faces)
        m.endModel()
        _BVH[piece] = m
    return m


def shape_geometry(shape: str, size: tuple[float, ...]):
    """FCL geometry of a box, sphere or cylinder (``size`` as :class:`Primitive`'s)."""
    if shape == "box":
        return fcl.Box(*size)
    if shape == "sphere":
        return fcl.Sphere(size[0])
    return fcl.Cylinder(size[0], size[1])


def fcl_geometry(p: Primitive, mesh_model: str = "triangles"):
    """FCL geometry of a robot primitive (for a mesh piece, a BVH model of its triangles,
    or its convex hull with ``mesh_model="hulls"``)."""
    if p.mesh is not None:
        return mesh_convex(p.mesh) if mesh_model == "hulls" else mesh_bvh(p.mesh)
    return shape_geometry(p.shape, p.size)


def local_half_extents(shape: str, size: tuple[float, ...]) -> np.ndarray:
    """Half extents of the box the kernels test for a shape, in its frame [m]."""
    if shape in ("box", "mesh"):
        return np.asarray(size, dtype=float) / 2.0
    if shape == "sphere":
        return np.full(3, size[0])
    return np.array([size[0], size[0], size[1] / 2.0])


def primitive_corners(p: Primitive) -> np.ndarray:
    """Corners (8, 3) of a primitive's box in its link frame."""
    h = local_half_extents(p.shape, p.size)
    c = np.array([[x, y, z] for x in (-h[0], h[0]) for y in (-h[1], h[1]) for z in (-h[2], h[2])])
    return c @ p.origin[:3, :3].T + p.origin[:3, 3]


_LINK_BVH: weakref.WeakKeyDictionary[RobotModel, dict[int, fcl.BVHModel]] = weakref.WeakKeyDictionary()


def link_meshes(robot: RobotModel) -> dict[int, fcl.BVHModel]:
    """Per link whose collision geometry is two or more mesh pieces and nothing else, one
    FCL BVH model of all its triangles in the link frame (cached per robot).

    One FCL call on two such links decides what the calls on each pair of their pieces
    would: the triangles are the same.
    """
    out = _LINK_BVH.get(robot)
    if out is None:
        out = {}
        by_link: dict[int, list[Primitive]] = {}
        for p in robot.primitives:
            by_link.setdefault(p.link, []).append(p)
        for link, prims in by_link.items():
            if len(prims) < 2 or any(p.mesh is None for p in prims):
                continue
            verts, faces, base = [], [], 0
            for p in prims:
                assert p.mesh is not None
                verts.append(p.mesh.vertices @ p.origin[:3, :3].T + p.origin[:3, 3])
                faces.append(p.mesh.faces + base)
                base += len(p.mesh.vertices)
            v, f = np.vstack(verts), np.vstack(faces)
            m = fcl.BVHModel()
            m.beginModel(len(v), len(f))
            m.addSubModel(v, f)
            m.endModel()
            out[link] = m
        _LINK_BVH[robot] = out
    return out
