"""Robot model: joints, limits and collision geometry from a URDF, with batched,
compiled forward kinematics.

yourdfpy parses the URDF; per-state FK through yourdfpy costs hundreds of
microseconds, so :meth:`RobotModel.fk` evaluates the kinematic tree for a whole batch
of configurations in one compiled call (:mod:`mpv_planner.kernels`), about a
microsecond per state.

Collision geometry is boxes, spheres, cylinders and meshes (STL, OBJ, DAE, with
scale; :mod:`mpv_planner.model.meshes`), their files named by ``package://``,
``file://`` or relative URIs (:mod:`mpv_planner.model.uris`). ``<mimic>`` joints
follow their leader (value = multiplier * leader + offset) and are not planning
joints. An optional SRDF (:mod:`mpv_planner.model.srdf`) supplies planning groups and
disabled collision pairs.

The module is longer than most (about 600 lines): the tree, its joints, its collision
elements and the kinematic tables are one model; resolving, reading and splitting
files lives in the modules above.
"""

from __future__ import annotations

import hashlib
import io
import math
import os
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import NamedTuple

import numpy as np

from mpv_planner import kernels
from mpv_planner.errors import RobotModelError, UnknownJointError, unknown_name
from mpv_planner.model.meshes import MESH_PIECES, MeshPiece, mesh_pieces, read_mesh
from mpv_planner.model.resources import ROBOT_NAMES, robot_path
from mpv_planner.model.srdf import Srdf, load_srdf
from mpv_planner.model.uris import resolve_uri

MOVABLE = ("revolute", "continuous", "prismatic")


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
class _Joint:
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


class RobotModel:
    """Kinematics and collision geometry of a robot described by a URDF.

    Build one with :meth:`from_file`, :meth:`from_xml` or :meth:`from_name`.

    Args:
        urdf_xml: the URDF text.
        source: the file it came from (relative mesh paths are resolved against its
            directory), or None.
        package_paths: extra directories searched first for ``package://`` URIs
            (see :func:`mpv_planner.model.uris.find_package`).
        srdf: an optional SRDF (:class:`Srdf`, its XML text, or a path to it).
        mesh_pieces: pieces each collision mesh is split into (see
            :mod:`mpv_planner.model.meshes`).

    Attributes:
        name: robot name from the URDF.
        joint_names: planning joints: movable joints (revolute, continuous, prismatic)
            that do not mimic another, in URDF order.
        mimic_joints: per mimic joint, ``(leader, multiplier, offset)``.
        lower, upper: position limits per movable joint [rad or m]; continuous joints
            get [-pi, pi].
        continuous: True where the joint is continuous (wrapped, no limits).
        velocity_limits: per movable joint [rad/s or m/s].
        link_names: every link, in kinematic (breadth-first) order; index 0 is the root.
        primitives: collision primitives of all links.
        urdf_xml: the URDF text the model was built from.
        source: the file it came from, or ``None`` for XML given as a string.
        srdf: the SRDF, or None.
        package_paths: the extra ``package://`` search paths.
    """

    def __init__(
        self,
        urdf_xml: str,
        source: str | None = None,
        *,
        package_paths: tuple[str, ...] | list[str] = (),
        srdf: Srdf | str | os.PathLike | None = None,
        mesh_pieces: int = MESH_PIECES,
    ) -> None:
        import yourdfpy  # deferred: parsing only

        self.urdf_xml = urdf_xml
        self.source = source
        self.package_paths = tuple(str(p) for p in package_paths)
        self._mesh_pieces = int(mesh_pieces)
        self._mesh_files: list[str] = []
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
        self.name = robot.name or "robot"
        self._parse(robot)
        self.srdf = load_srdf(srdf, self.package_paths)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_file(
        cls,
        path: str | os.PathLike,
        *,
        package_paths: tuple[str, ...] | list[str] = (),
        srdf: Srdf | str | os.PathLike | None = None,
        mesh_pieces: int = MESH_PIECES,
    ) -> RobotModel:
        """Load a URDF file (relative mesh paths are relative to its directory).

        Raises:
            RobotModelError: the file (or a mesh) is missing or malformed.
        """
        p = Path(path)
        try:
            xml = p.read_text()
        except OSError as e:
            raise RobotModelError(f"cannot read URDF {p}: {e}") from e
        return cls(xml, source=str(p.resolve()), package_paths=package_paths, srdf=srdf, mesh_pieces=mesh_pieces)

    @classmethod
    def from_xml(
        cls,
        xml: str,
        *,
        package_paths: tuple[str, ...] | list[str] = (),
        srdf: Srdf | str | os.PathLike | None = None,
        mesh_pieces: int = MESH_PIECES,
    ) -> RobotModel:
        """Parse URDF XML text (the ``robot_description`` parameter); ``package://`` mesh
        URIs are resolved through ``package_paths``, ``AMENT_PREFIX_PATH`` and
        ``ROS_PACKAGE_PATH``, relative paths against the working directory.

        Raises:
            RobotModelError: malformed XML or URDF, or a mesh that cannot be found or read.
        """
        if not isinstance(xml, str) or not xml.strip():
            raise RobotModelError("robot_description is empty")
        return cls(xml, package_paths=package_paths, srdf=srdf, mesh_pieces=mesh_pieces)

    @classmethod
    def from_name(cls, name: str) -> RobotModel:
        """Load a bundled robot: one of ``planar_3dof``, ``youbot``, ``pr2``.

        Raises:
            RobotModelError: unknown name.
        """
        return cls.from_file(robot_path(name))

    def _parse(self, robot) -> None:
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
        self.link_names = tuple(order)
        self.root_link = order[0]
        link_index = {n: k for k, n in enumerate(order)}

        # movable joints in URDF document order (as yourdfpy's actuated joints)
        movable = [j for j in robot.joints if j.type in MOVABLE and j.mimic is None]
        self.mimic_joints = _mimic_table(robot)
        bad = [f"{j.name} ({j.type})" for j in robot.joints if j.type not in MOVABLE + ("fixed",)]
        if bad:
            raise RobotModelError(f"unsupported joint types (use revolute, continuous, prismatic, fixed): {bad}")
        self.joint_names = tuple(j.name for j in movable)
        q_index = {n: k for k, n in enumerate(self.joint_names)}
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
        self.lower = np.array(lower, dtype=float)
        self.upper = np.array(upper, dtype=float)
        self.velocity_limits = np.array(vel, dtype=float)
        self.continuous = np.array(cont, dtype=bool)

        self._joints: list[_Joint] = []
        for j in joints_bfs:
            leader, mult, off = self.mimic_joints.get(j.name, (j.name, 1.0, 0.0))
            T = np.eye(4) if j.origin is None else np.asarray(j.origin, dtype=float)
            axis = np.array([1.0, 0.0, 0.0]) if j.axis is None else np.asarray(j.axis, dtype=float)
            nrm = np.linalg.norm(axis)
            if j.type in MOVABLE and not nrm > 0:
                raise RobotModelError(f"joint {j.name!r} has a zero axis")
            self._joints.append(
                _Joint(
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
        self._parent_link = {jt.child: jt.parent for jt in self._joints}

        prims: list[Primitive] = []
        base_dir = os.path.dirname(self.source) if self.source else None
        for lk in robot.links:
            for c in lk.collisions:
                g = c.geometry
                origin = np.eye(4) if c.origin is None else np.asarray(c.origin, dtype=float)
                if g.mesh is not None:
                    for piece in self._mesh(lk.name, g.mesh, origin, base_dir):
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
        self.primitives = tuple(prims)

    def _mesh(self, link: str, mesh, origin: np.ndarray, base_dir: str | None) -> list[MeshPiece]:
        """The pieces of one ``<mesh>`` element (file resolved, read, scaled and split)."""
        uri = str(mesh.filename or "")
        if not uri:
            raise RobotModelError(f"link {link!r}: <mesh> without a filename")
        try:
            path = resolve_uri(uri, base_dir, self.package_paths)
        except RobotModelError as e:
            raise RobotModelError(f"link {link!r}: collision mesh {uri!r}: {e}") from e
        scale = np.ones(3) if mesh.scale is None else np.broadcast_to(np.asarray(mesh.scale, dtype=float), (3,))
        if not np.all(np.isfinite(scale)) or np.any(scale == 0):
            raise RobotModelError(f"link {link!r}: collision mesh {uri!r} has an invalid scale {scale.tolist()}")
        v, f = read_mesh(path, scale, link=link, uri=uri)
        self._mesh_files.append(f"{path}:{os.path.getmtime(path)}:{scale.tolist()}")
        return mesh_pieces(v, f, origin, str(path), self._mesh_pieces)

    # ------------------------------------------------------------------ properties
    @property
    def dof(self) -> int:
        """Number of movable joints."""
        return len(self.joint_names)

    @cached_property
    def digest(self) -> str:
        """SHA-256 of the URDF text (identifies the model in cache keys); with meshes,
        of the text, the resolved mesh files (path, modification time, scale) and the
        pieces per mesh."""
        h = hashlib.sha256(self.urdf_xml.encode())
        if self._mesh_files:
            h.update(f"\0pieces={self._mesh_pieces}\0".encode())
            h.update("\0".join(self._mesh_files).encode())
        return h.hexdigest()

    @property
    def has_meshes(self) -> bool:
        """Whether any collision geometry is a mesh."""
        return any(p.mesh is not None for p in self.primitives)

    def parent_joint(self, link: str) -> str | None:
        """The joint whose child is ``link`` (None for the root).

        Raises:
            RobotModelError: unknown link.
        """
        k = self.link_index(link)
        for jt in self._joints:
            if jt.child == k:
                return jt.name
        return None

    def link_chain_joints(self, base: str, tip: str) -> list[str]:
        """The joints on the kinematic path from link ``base`` down to link ``tip``.

        Raises:
            RobotModelError: unknown link, or ``tip`` does not descend from ``base``.
        """
        b, t = self.link_index(base), self.link_index(tip)
        by_child = {jt.child: jt for jt in self._joints}
        out = []
        k = t
        while k != b:
            if k not in by_child:
                raise RobotModelError(f"link {tip!r} is not below link {base!r}: no chain between them")
            out.append(by_child[k].name)
            k = by_child[k].parent
        return out[::-1]

    def group_joints(self, group: str) -> tuple[str, ...]:
        """The planning joints of an SRDF group.

        Raises:
            RobotModelError: no SRDF, or an unknown group.
        """
        if self.srdf is None:
            raise RobotModelError(f"planning group {group!r} needs an SRDF; robot {self.name!r} has none")
        return self.srdf.group_joints(group, self)

    def resolve_joints(self, names: str | tuple[str, ...] | list[str]) -> tuple[str, ...]:
        """Planning joints from joint names and SRDF group names (a group expands to its
        joints), each joint once, in the order given.

        Raises:
            UnknownJointError: a name that is neither a planning joint nor a group.
        """
        out: list[str] = []
        for n in [names] if isinstance(names, str) else names:
            if n in self.joint_names:
                out.append(n)
            elif self.srdf is not None and n in self.srdf.groups:
                out += self.group_joints(n)
            else:
                groups = list(self.srdf.groups) if self.srdf is not None else []
                raise UnknownJointError(unknown_name("joint or group", n, list(self.joint_names) + groups))
        return tuple(dict.fromkeys(out))

    def joint_index(self, name: str) -> int:
        """Index of a movable joint.

        Raises:
            UnknownJointError: not a movable joint of this robot.
        """
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise UnknownJointError(unknown_name("joint", name, self.joint_names)) from None

    def link_index(self, name: str) -> int:
        """Index of a link.

        Raises:
            RobotModelError: unknown link (message lists the links).
        """
        try:
            return self.link_names.index(name)
        except ValueError:
            raise RobotModelError(unknown_name("link", name, self.link_names)) from None

    @cached_property
    def adjacent_links(self) -> frozenset[tuple[int, int]]:
        """Pairs (i < j) of links with geometry that touch through a joint.

        As MoveIt's setup assistant does, links without geometry are skipped: a link is
        adjacent to its nearest ancestor that has geometry.
        """
        has_geom = {p.link for p in self.primitives}
        pairs = set()
        for child in range(1, len(self.link_names)):
            if child not in has_geom:
                continue
            a = self._parent_link.get(child)
            while a is not None and a not in has_geom:
                a = self._parent_link.get(a)
            if a is not None:
                pairs.add((min(a, child), max(a, child)))
        return frozenset(pairs)

    @cached_property
    def link_joints(self) -> tuple[frozenset[str], ...]:
        """Per link (by index), the movable joints on its path from the root: the joints
        that move it relative to the root frame."""
        by_child = {jt.child: jt for jt in self._joints}
        out: list[frozenset[str]] = []
        for link in range(len(self.link_names)):
            names = set()
            while link in by_child:
                jt = by_child[link]
                if jt.kind in MOVABLE:
                    names.add(jt.name)
                link = jt.parent
            out.append(frozenset(names))
        return tuple(out)

    def default_configuration(self) -> np.ndarray:
        """Zeros clipped into the joint limits."""
        return np.clip(np.zeros(self.dof), self.lower, self.upper)

    # ------------------------------------------------------------------ kinematics
    def fk_rp(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Batched forward kinematics as rotations and positions.

        Args:
            Q: robot configurations, shape (B, dof) or (dof,).

        Returns:
            ``(R, p)`` with R of shape (B, L, 3, 3) and p of shape (B, L, 3): the pose of
            every link (``link_names`` order) in the root frame.

        Notes:
            One compiled pass over the joints in breadth-first order per state
            (:func:`kernels.fk_rp`): O(B L), about a microsecond per state and a few
            microseconds per call.
        """
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        if Q.ndim != 2 or Q.shape[-1] != self.dof:
            raise RobotModelError(f"expected configurations with {self.dof} joints, got shape {Q.shape}")
        return kernels.fk_rp(np.ascontiguousarray(Q), *self._fk_table, len(self.link_names))

    @cached_property
    def _fk_table(self) -> tuple[np.ndarray, ...]:
        """The joint table :func:`kernels.fk_rp` walks (breadth-first joint order)."""
        kinds = {"revolute": kernels.REVOLUTE, "continuous": kernels.REVOLUTE, "prismatic": kernels.PRISMATIC}
        js = self._joints
        return (
            np.array([j.parent for j in js], dtype=np.int64),
            np.array([j.child for j in js], dtype=np.int64),
            np.array([kinds.get(j.kind, kernels.FIXED) for j in js], dtype=np.int64),
            np.array([j.R for j in js], dtype=float).reshape(-1, 3, 3),
            np.array([j.p for j in js], dtype=float).reshape(-1, 3),
            np.array([j.axis for j in js], dtype=float).reshape(-1, 3),
            np.array([max(j.q_index, 0) for j in js], dtype=np.int64),
            np.array([j.multiplier for j in js], dtype=float),
            np.array([j.offset for j in js], dtype=float),
        )

    def fk(self, Q: np.ndarray) -> np.ndarray:
        """Batched forward kinematics as homogeneous transforms.

        Args:
            Q: robot configurations, shape (B, dof) or (dof,).

        Returns:
            Link poses in the root frame, shape (B, L, 4, 4), ``link_names`` order.
        """
        R, p = self.fk_rp(Q)
        T = np.zeros(R.shape[:2] + (4, 4))
        T[..., :3, :3] = R
        T[..., :3, 3] = p
        T[..., 3, 3] = 1.0
        return T

    def link_positions(self, Q: np.ndarray, link: str) -> np.ndarray:
        """Positions (B, 3) of one link's origin for a batch of configurations."""
        k = self.link_index(link)
        return self.fk_rp(Q)[1][:, k]

    @cached_property
    def end_effector_link(self) -> str:
        """A default end-effector link: the deepest link of the first (or only) chain.

        Bundled robots name theirs ``tool_link`` (planar, youBot) and
        ``r_gripper_tool_frame`` (PR2); those are preferred when present.
        """
        for name in ("tool_link", "r_gripper_tool_frame", "tool0", "ee_link"):
            if name in self.link_names:
                return name
        return self.link_names[-1]

    def primitive_poses(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World poses of every collision primitive: R (B, P, 3, 3), centre (B, P, 3)."""
        R, p = self.fk_rp(Q)
        return self._primitive_poses_from(R, p)

    @cached_property
    def _prim_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        links = np.array([pr.link for pr in self.primitives], dtype=np.int64)
        oR = np.array([pr.origin[:3, :3] for pr in self.primitives], dtype=float).reshape(-1, 3, 3)
        op = np.array([pr.origin[:3, 3] for pr in self.primitives], dtype=float).reshape(-1, 3)
        return links, oR, op

    def _primitive_poses_from(self, R: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return kernels.primitive_poses(R, p, *self._prim_arrays)


def load_robot(
    name_or_path: str,
    *,
    package_paths: tuple[str, ...] | list[str] = (),
    srdf: Srdf | str | os.PathLike | None = None,
) -> RobotModel:
    """A bundled robot by name, or a URDF file by path or ``package://`` / ``file://`` URI.

    Args:
        name_or_path: bundled name, file path or URI.
        package_paths: extra ``package://`` search paths (searched first).
        srdf: optional SRDF (object, XML text, path or URI).

    Raises:
        RobotModelError: neither a bundled name nor a readable URDF.
    """
    if name_or_path in ROBOT_NAMES:
        return RobotModel.from_file(robot_path(name_or_path), package_paths=package_paths, srdf=srdf)
    path = resolve_uri(name_or_path, None, package_paths) if "://" in name_or_path else Path(name_or_path)
    if path.exists():
        return RobotModel.from_file(path, package_paths=package_paths, srdf=srdf)
    raise RobotModelError(
        f"unknown robot {name_or_path!r}: not a file and not a bundled robot ({', '.join(ROBOT_NAMES)})"
    )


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
