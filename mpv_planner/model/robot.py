"""Robot model: joints, limits and collision geometry from a URDF, with batched,
compiled forward kinematics.

The URDF's tree is read and checked by :mod:`mpv_planner.model.urdf` (yourdfpy parses
the XML; meshes are resolved, read and split by :mod:`mpv_planner.model.uris` and
:mod:`mpv_planner.model.meshes`). Per-state FK through yourdfpy costs hundreds of
microseconds, so :meth:`RobotModel.fk` evaluates the kinematic tree for a whole batch
of configurations in one compiled call (:mod:`mpv_planner.kernels`), about a
microsecond per state. An optional SRDF (:mod:`mpv_planner.model.srdf`) supplies
planning groups and disabled collision pairs.
"""

from __future__ import annotations

import hashlib
import os
from functools import cached_property
from pathlib import Path

import numpy as np

from mpv_planner import kernels
from mpv_planner.errors import RobotModelError, UnknownJointError, unknown_name
from mpv_planner.model.meshes import MESH_PIECES
from mpv_planner.model.resources import ROBOT_NAMES, robot_path
from mpv_planner.model.srdf import Srdf, load_srdf
from mpv_planner.model.urdf import MOVABLE, read_urdf
from mpv_planner.model.uris import resolve_uri

__all__ = ["RobotModel", "load_robot"]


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
        self.urdf_xml = urdf_xml
        self.source = source
        self.package_paths = tuple(str(p) for p in package_paths)
        self._mesh_pieces = int(mesh_pieces)
        tree = read_urdf(urdf_xml, source, self.package_paths, self._mesh_pieces)
        self.name = tree.name
        self.link_names = tree.link_names
        self.root_link = tree.link_names[0]
        self.mimic_joints = tree.mimic_joints
        self.joint_names = tree.joint_names
        self.lower = tree.lower
        self.upper = tree.upper
        self.velocity_limits = tree.velocity_limits
        self.continuous = tree.continuous
        self._joints = list(tree.joints)
        self._parent_link = {jt.child: jt.parent for jt in self._joints}
        self.primitives = tree.primitives
        self._mesh_files = list(tree.mesh_files)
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
        return kernels.fk_rp(np.ascontiguousarray(Q), self.joint_table)

    @cached_property
    def joint_table(self) -> kernels.Joints:
        """The joint table :func:`kernels.fk_rp` walks (breadth-first joint order), and the
        collision kernels' tables hold."""
        kinds = {"revolute": kernels.REVOLUTE, "continuous": kernels.REVOLUTE, "prismatic": kernels.PRISMATIC}
        js = self._joints
        return kernels.Joints(
            np.array([j.parent for j in js], dtype=np.int64),
            np.array([j.child for j in js], dtype=np.int64),
            np.array([kinds.get(j.kind, kernels.FIXED) for j in js], dtype=np.int64),
            np.array([j.R for j in js], dtype=float).reshape(-1, 3, 3),
            np.array([j.p for j in js], dtype=float).reshape(-1, 3),
            np.array([j.axis for j in js], dtype=float).reshape(-1, 3),
            np.array([max(j.q_index, 0) for j in js], dtype=np.int64),
            np.array([j.multiplier for j in js], dtype=float),
            np.array([j.offset for j in js], dtype=float),
            len(self.link_names),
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
