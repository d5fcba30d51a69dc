"""Reading a URDF's kinematic tree: links in breadth-first order, joints with their
limits and mimics, and collision primitives (meshes read and split).

yourdfpy parses the XML; :func:`read_urdf` checks the tree and turns it into the
tables a :class:`~mpv_planner.model.robot.RobotModel` holds (:class:`UrdfTree`).
Collision geometry is boxes, spheres, cylinders and meshes (STL, OBJ, DAE, with scale;
:mod:`mpv_planner.model.meshes`), their files named by ``package://``, ``file://`` or
relative URIs (:mod:`mpv_planner.model.uris`). ``<mimic>`` joints follow their leader
(value = multiplier * leader + offset) and are not planning joints.
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from mpv_planner.errors import RobotModelError
from mpv_planner.model.meshes import MeshPiece, mesh_pieces, read_mesh
from mpv_planner.model.uris import resolve_uri

__all__ = ["MOVABLE", "Joint", "Primitive", "UrdfTree", "read_urdf"]

MOVABLE = ("revolute", "continuous", "prismatic")
"""The joint types that move (the others a URDF may hold here: ``fixed``)."""


class Primitive(NamedTuple):
    """One collision primitive attached to a link."""

    link: int
    """Index of the link in ``RobotModel.link_names``."""
    shape: str
    """``"box"``, ``"sphere"``, ``"cylinder"`` or ``"mesh"`` (one piece of a mesh)."""
    size: tuple[float, ...]
    """Box full extents (x, y, z) [m]; sphere (radius,) [m]; cylinder (radius, length) [m];
    mesh: full extents of the piece's bounding box [m]."""
    origin: np.ndarray
    """Pose (4, 4) of the primitive (a mesh piece: its bounding box) in its link frame."""
    mesh: MeshPiece | None = None
    """The triangles of a mesh piece, in the primitive's frame; None for the other shapes."""

    @property
    def bounding_radius(self) -> float:
        """Radius of the sphere about the primitive's centre that contains it [m]."""
        if self.mesh is not None:
            return self.mesh.radius
        if self.shape == "sphere":
            return self.size[0]
        if self.shape == "box":
            return 0.5 * math.sqrt(sum(s * s for s in self.size))
        r, length = self.size
        return math.sqrt(r * r + 0.25 * length * length)


@dataclass(frozen=True)
class Joint:
    """One joint of the tree, in breadth-first order (the compiled kinematics' table)."""

    name: str
    kind: str
    parent: int
    child: int
    R: np.ndarray  # origin rotation (3, 3)
    p: np.ndarray  # origin translation (3,)
    axis: np.ndarray  # unit axis (3,)
    q_index: int  # index into the robot configuration (the leader's for a mimic joint), -1 for fixed
    multiplier: float = 1.0  # joint value = multiplier * q[q_index] + offset
    offset: float = 0.0


class UrdfTree(NamedTuple):
    """A URDF's kinematic tree and collision geometry, checked (:func:`read_urdf`)."""

    name: str
    """Robot name from the URDF (``robot`` when it has none)."""
    link_names: tuple[str, ...]
    """Every link, in breadth-first order from the root (index 0)."""
    joint_names: tuple[str, ...]
    """Planning joints: movable joints that do not mimic another, in URDF order."""
    mimic_joints: dict[str, tuple[str, float, float]]
    """Per mimic joint, ``(leader, multiplier, offset)``, chains resolved."""
    lower: np.ndarray
    """Lower position limit per planning joint [rad or m]; -pi for continuous joints."""
    upper: np.ndarray
    """Upper position limit per planning joint [rad or m]; pi for continuous joints."""
    velocity_limits: np.ndarray
    """Velocity limit per planning joint [rad/s or m/s]."""
    continuous: np.ndarray
    """True where the planning joint is continuous."""
    joints: tuple[Joint, ...]
    """Every joint, in breadth-first order."""
    primitives: tuple[Primitive, ...]
    """Collision primitives of all links (a mesh as its pieces)."""
    mesh_files: tuple[str, ...]
    """Identity of each collision mesh file read: path, modification time, scale."""


def read_urdf(urdf_xml: str, source: str | None, package_paths: tuple[str, ...], pieces: int) -> UrdfTree:
    """The checked tree of a URDF.

    Args:
        urdf_xml: the URDF text.
        source: the file it came from (relative mesh paths are resolved against its
            directory), or None.
        package_paths: extra directories searched first for ``package://`` URIs.
        pieces: pieces each collision mesh is split into.

    Raises:
        RobotModelError: malformed XML or URDF (not one tree, duplicate links,
            unsupported joint types, missing limits, zero axes, bad collision sizes), or
            a mesh that cannot be found or read.
    """
    import yourdfpy  # deferred: parsing only

    try:
        urdf = yourdfpy.URDF.load(
            # bytes: lxml refuses str input that carries an encoding declaration,
            # which robot_description strings often do
            io.BytesIO(urdf_xml.encode("utf-8")),
            build_scene_graph=False,
            load_meshes=False,
            build_collision_scene_graph=False,
        )
    except Exception as e:  # yourdfpy raises many types (lxml, ValueError, ...)
        raise RobotModelError(f"cannot parse URDF{' ' + source if source else ''}: {e}") from e
    robot = urdf.robot
    if robot is None or not robot.links:
        raise RobotModelError(f"URDF{' ' + source if source else ''} has no links")
    links = [lk.name for lk in robot.links]
    if len(set(links)) != len(links):
        raise RobotModelError("URDF has duplicate link names")
    children = {j.child for j in robot.joints}
    roots = [lk for lk in links if lk not in children]
    if len(roots) != 1:
        raise RobotModelError(f"URDF must form one tree; root candidates: {roots}")
    by_parent: dict[str, list] = {}
    for j in robot.joints:
        if j.parent not in links or j.child not in links:
            raise RobotModelError(f"joint {j.name!r} connects unknown links {j.parent!r} -> {j.child!r}")
        by_parent.setdefault(j.parent, []).append(j)
    order = [roots[0]]
    joints_bfs = []
    i = 0
    while i < len(order):
        for j in by_parent.get(order[i], []):
            order.append(j.child)
            joints_bfs.append(j)
        i += 1
    if len(order) != len(links):
        raise RobotModelError("URDF has links not connected to the root")
    link_names = tuple(order)
    link_index = {n: k for k, n in enumerate(order)}

    # movable joints in URDF document order (as yourdfpy's actuated joints)
    movable = [j for j in robot.joints if j.type in MOVABLE and j.mimic is None]
    mimic_joints = _mimic_table(robot)
    bad = [f"{j.name} ({j.type})" for j in robot.joints if j.type not in MOVABLE + ("fixed",)]
    if bad:
        raise RobotModelError(f"unsupported joint types (use revolute, continuous, prismatic, fixed): {bad}")
    joint_names = tuple(j.name for j in movable)
    q_index = {n: k for k, n in enumerate(joint_names)}
    lower, upper, vel, cont = [], [], [], []
    for j in movable:
        lim = j.limit
        if j.type == "continuous":
            lo, hi = -math.pi, math.pi
        else:
            if lim is None or lim.lower is None or lim.upper is None:
                raise RobotModelError(f"joint {j.name!r} ({j.type}) needs <limit lower upper>")
            lo, hi = float(lim.lower), float(lim.upper)
            if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
                raise RobotModelError(f"joint {j.name!r} has invalid limits [{lo}, {hi}]")
        v = float(lim.velocity) if lim is not None and lim.velocity else float("nan")
        if not (math.isfinite(v) and v > 0):
            raise RobotModelError(f"joint {j.name!r} needs a positive velocity limit, got {v}")
        lower.append(lo)
        upper.append(hi)
        vel.append(v)
        cont.append(j.type == "continuous")

    joints: list[Joint] = []
    for j in joints_bfs:
        leader, mult, off = mimic_joints.get(j.name, (j.name, 1.0, 0.0))
        T = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
        axis = np.array([1.0, 0.0, 0.0]) if j.axis is None else np.asarray(j.axis, dtype=float)
        nrm = np.linalg.norm(axis)
        if j.type in MOVABLE and not nrm > 0:
            raise RobotModelError(f"joint {j.name!r} has a zero axis")
        joints.append(
            Joint(
                name=j.name,
                kind=j.type,
                parent=link_index[j.parent],
                child=link_index[j.child],
                R=T[:3, :3].copy(),
                p=T[:3, 3].copy(),
                axis=axis / (nrm if nrm > 0 else 1.0),
                q_index=q_index.get(leader, -1),
                multiplier=mult,
                offset=off,
            )
        )

    prims: list[Primitive] = []
    base_dir = os.path.dirname(source) if source else None
    mesh_files: list[str] = []
    for lk in robot.links:
        for c in lk.collisions:
            g = c.geometry
            origin = np.eye(4) if c.origin is None else np.asarray(c.origin, dtype=float)
            if g.mesh is not None:
                for piece in _mesh(lk.name, g.mesh, origin, base_dir, package_paths, pieces, mesh_files):
                    size = tuple(float(2 * h) for h in piece.half_extents)
                    prims.append(Primitive(link_index[lk.name], "mesh", size, piece.origin, piece))
                continue
            if g.box is not None:
                shape, size = "box", tuple(float(s) for s in g.box.size)
            elif g.sphere is not None:
                shape, size = "sphere", (float(g.sphere.radius),)
            elif g.cylinder is not None:
                shape, size = "cylinder", (float(g.cylinder.radius), float(g.cylinder.length))
            else:
                raise RobotModelError(
                    f"link {lk.name!r}: a <collision> needs a box, sphere, cylinder or mesh <geometry>"
                )
            if any(not (math.isfinite(s) and s > 0) for s in size):
                raise RobotModelError(f"link {lk.name!r}: collision sizes must be positive, got {size}")
            prims.append(Primitive(link_index[lk.name], shape, size, origin))
    return UrdfTree(
        name=robot.name or "robot",
        link_names=link_names,
        joint_names=joint_names,
        mimic_joints=mimic_joints,
        lower=np.array(lower, dtype=float),
        upper=np.array(upper, dtype=float),
        velocity_limits=np.array(vel, dtype=float),
        continuous=np.array(cont, dtype=bool),
        joints=tuple(joints),
        primitives=tuple(prims),
        mesh_files=tuple(mesh_files),
    )


def _mesh(
    link: str,
    mesh,
    origin: np.ndarray,
    base_dir: str | None,
    package_paths: tuple[str, ...],
    pieces: int,
    files: list[str],
) -> list[MeshPiece]:
    """The pieces of one ``<mesh>`` element (file resolved, read, scaled and split);
    appends the file's identity (path, modification time, scale) to ``files``."""
    uri = str(mesh.filename or "")
    if not uri:
        raise RobotModelError(f"link {link!r}: <mesh> without a filename")
    try:
        path = resolve_uri(uri, base_dir, package_paths)
    except RobotModelError as e:
        raise RobotModelError(f"link {link!r}: collision mesh {uri!r}: {e}") from e
    scale = np.ones(3) if mesh.scale is None else np.broadcast_to(np.asarray(mesh.scale, dtype=float), (3,))
    if not np.all(np.isfinite(scale)) or np.any(scale == 0):
        raise RobotModelError(f"link {link!r}: collision mesh {uri!r} has an invalid scale {scale.tolist()}")
    v, f = read_mesh(path, scale, link=link, uri=uri)
    files.append(f"{path}:{os.path.getmtime(path)}:{scale.tolist()}")
    return mesh_pieces(v, f, origin, str(path), pieces)


def _mimic_table(robot) -> dict[str, tuple[str, float, float]]:
    """Per mimic joint, ``(leader, multiplier, offset)`` with chains of mimics resolved to
    the planning joint at their end.

    Raises:
        RobotModelError: a mimic of an unknown or non-movable joint, or a cycle.
    """
    by_name = {j.name: j for j in robot.joints}
    direct = {}
    for j in robot.joints:
        if j.type in MOVABLE and j.mimic is not None:
            leader = j.mimic.joint
            if leader not in by_name or by_name[leader].type not in MOVABLE:
                raise RobotModelError(f"joint {j.name!r} mimics {leader!r}, which is not a movable joint")
            mult = 1.0 if j.mimic.multiplier is None else float(j.mimic.multiplier)
            off = 0.0 if j.mimic.offset is None else float(j.mimic.offset)
            direct[j.name] = (leader, mult, off)
    out = {}
    for name in direct:
        leader, mult, off = direct[name]
        seen = {name}
        while leader in direct:  # a mimic of a mimic: compose the affine maps
            if leader in seen:
                raise RobotModelError(f"mimic joints form a cycle through {sorted(seen)}")
            seen.add(leader)
            nxt, m2, o2 = direct[leader]
            mult, off, leader = mult * m2, mult * o2 + off, nxt
        out[name] = (leader, mult, off)
    return out
