"""Collision meshes: reading STL, OBJ and DAE files, and splitting a mesh into pieces
that each carry a tight oriented bounding box.

A link's mesh becomes :data:`MESH_PIECES` (at most) pieces: the triangles are split
recursively at the median of their centroids along the longest axis of their box.
Each piece keeps its own triangles (the union of the pieces is the mesh, triangle for
triangle) and an oriented box that contains every vertex of them, hence every point
of its triangles: a conservative cover by construction. The collision checker's
compiled broad phase tests the boxes and their bounding spheres; FCL decides what
they cannot on the pieces' triangles (:mod:`mpv_planner.collision.meshes`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from mpv_planner.errors import RobotModelError

MESH_PIECES = 4
"""Pieces a mesh is split into (at most; a power of two). More pieces fit the mesh
more tightly (fewer FCL calls near it) but cost more broad-phase tests per link."""
MESH_MODELS = ("triangles", "hulls")
"""What a collision mesh's true geometry is for the collision checker: its triangles
(FCL BVH models, as MoveIt), or the convex hull of each of its pieces (decided exactly
by the compiled GJK; a cover of the triangles, so it may call colliding a state whose
triangles are free)."""
_MIN_HALF = 1e-6
"""Smallest half extent of a piece's box [m] (a flat mesh still gets a solid box)."""


@dataclass(frozen=True, eq=False)
class MeshPiece:
    """Triangles of one piece of a collision mesh, in the frame of their bounding box.

    Compared and hashed by identity (a piece is built once per URDF element).
    """

    vertices: np.ndarray
    """(V, 3) vertex positions in the piece's box frame [m]."""
    faces: np.ndarray
    """(F, 3) int vertex indices of the triangles."""
    half_extents: np.ndarray
    """(3,) half extents of the box about the frame's origin [m]."""
    origin: np.ndarray
    """(4, 4) pose of the box frame in the link frame."""
    source: str
    """The mesh file (for messages)."""

    @property
    def radius(self) -> float:
        """Radius of the sphere about the box centre that contains every vertex [m]."""
        return float(np.sqrt((self.vertices**2).sum(axis=1).max())) if len(self.vertices) else 0.0


@lru_cache(maxsize=256)
def _read(path: str, mtime: float) -> tuple[np.ndarray, np.ndarray]:
    import trimesh  # deferred: only robots with meshes need it

    mesh = trimesh.load(path, force="mesh", process=False)
    if not isinstance(mesh, trimesh.Trimesh):
        raise ValueError(f"no triangles in {path}")
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    if not len(f):
        raise ValueError(f"no triangles in {path}")
    v.setflags(write=False)
    f.setflags(write=False)
    return v, f


def read_mesh(path: Path, scale: np.ndarray, *, link: str, uri: str) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (scaled) and faces of a mesh file (STL, OBJ, DAE, ... as trimesh reads).

    Raises:
        RobotModelError: the file is missing, unreadable or has no triangles; the message
            names the link, the file and the URI.
    """
    where = f"link {link!r}: collision mesh {str(path)!r} (from {uri!r})"
    if not path.is_file():
        raise RobotModelError(f"{where} does not exist")
    try:
        v, f = _read(str(path), os.path.getmtime(path))
    except Exception as e:  # trimesh and its loaders raise many types
        raise RobotModelError(f"{where} cannot be read: {e}") from e
    return v * np.asarray(scale, dtype=float), f


def _box_of(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(R, centre, half)`` of a tight oriented box of the points: the smaller of the
    box along their principal axes and the box along the frame's axes."""
    best = None
    candidates = [np.eye(3)]
    if len(points) >= 3:
        cov = np.cov((points - points.mean(axis=0)).T)
        if np.all(np.isfinite(cov)):
            _, vecs = np.linalg.eigh(cov)
            if np.linalg.det(vecs) < 0:
                vecs[:, 0] = -vecs[:, 0]
            candidates.append(vecs)
    for R in candidates:
        local = points @ R
        lo, hi = local.min(axis=0), local.max(axis=0)
        half = np.maximum((hi - lo) / 2.0, _MIN_HALF)
        vol = float(np.prod(half))
        if best is None or vol < best[0]:
            best = (vol, R, R @ ((hi + lo) / 2.0), half)
    assert best is not None
    return best[1], best[2], best[3]


def split_mesh(vertices: np.ndarray, faces: np.ndarray, pieces: int = MESH_PIECES) -> list[np.ndarray]:
    """Face index sets of up to ``pieces`` pieces (median splits along the longest axis)."""
    groups = [np.arange(len(faces))]
    centroids = vertices[faces].mean(axis=1)
    while len(groups) < pieces:
        nxt: list[np.ndarray] = []
        for g in groups:
            if len(g) < 8:
                nxt.append(g)
                continue
            R, _, half = _box_of(vertices[np.unique(faces[g])])
            axis = R[:, int(np.argmax(half))]
            t = centroids[g] @ axis
            order = np.argsort(t, kind="stable")
            mid = len(g) // 2
            nxt += [g[order[:mid]], g[order[mid:]]]
        if len(nxt) == len(groups):
            break
        groups = nxt
    return groups


def mesh_pieces(
    vertices: np.ndarray, faces: np.ndarray, origin: np.ndarray, source: str, pieces: int = MESH_PIECES
) -> list[MeshPiece]:
    """A mesh (vertices in the collision element's frame, at ``origin`` in the link frame)
    as :class:`MeshPiece` objects with their boxes.

    Notes:
        O(F log F) per split level for F triangles (sorting the centroids), plus one
        3x3 eigen-decomposition per box.
    """
    out = []
    for g in split_mesh(vertices, faces, pieces):
        used, inverse = np.unique(faces[g], return_inverse=True)
        pts = vertices[used]
        R, centre, half = _box_of(pts)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = centre
        local = (pts - centre) @ R
        out.append(
            MeshPiece(
                vertices=np.ascontiguousarray(local),
                faces=inverse.reshape(-1, 3).astype(np.int64),
                half_extents=half,
                origin=origin @ T,
                source=source,
            )
        )
    return out
