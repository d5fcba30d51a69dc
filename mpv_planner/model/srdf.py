"""The parts of an SRDF (MoveIt's semantic robot description) the planner uses: planning
groups and ``disable_collisions`` entries.

A group is a list of joints, links (a link contributes the joint whose child it is),
chains (``base_link`` to ``tip_link``: the joints on the path) and subgroups, as
MoveIt reads them. Groups resolve to the robot's planning (movable, non-mimic) joints
in URDF order; fixed and mimic joints of a group are dropped.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from mpv_planner.errors import RobotModelError, unknown_name
from mpv_planner.model.uris import resolve_uri


class _Tree(Protocol):
    joint_names: tuple[str, ...]
    link_names: tuple[str, ...]

    def link_chain_joints(self, base: str, tip: str) -> list[str]: ...

    def parent_joint(self, link: str) -> str | None: ...


@dataclass(frozen=True)
class Group:
    """One ``<group>`` of an SRDF, as written."""

    name: str
    """Group name."""
    joints: tuple[str, ...] = ()
    """``<joint name>`` entries."""
    links: tuple[str, ...] = ()
    """``<link name>`` entries."""
    chains: tuple[tuple[str, str], ...] = ()
    """``<chain base_link tip_link>`` entries."""
    subgroups: tuple[str, ...] = ()
    """``<group name>`` entries (other groups included)."""


@dataclass(frozen=True)
class Srdf:
    """Groups and disabled collision pairs of an SRDF."""

    name: str
    """The ``<robot name>``."""
    groups: dict[str, Group] = field(default_factory=dict)
    """Groups by name, in document order."""
    disabled: tuple[tuple[str, str, str], ...] = ()
    """``(link1, link2, reason)`` of each ``<disable_collisions>``."""
    source: str = "SRDF"
    """Where it came from (for messages)."""

    @classmethod
    def from_xml(cls, xml: str, source: str = "SRDF") -> Srdf:
        """Parse SRDF text.

        Raises:
            RobotModelError: malformed XML, or an entry missing a required attribute.
        """
        try:
            root = ET.fromstring(xml.encode("utf-8") if isinstance(xml, str) else xml)
        except ET.ParseError as e:
            raise RobotModelError(f"cannot parse {source}: {e}") from e
        if root.tag != "robot":
            raise RobotModelError(f"{source}: the root element must be <robot>, got <{root.tag}>")

        def attr(el: ET.Element, key: str) -> str:
            v = el.get(key)
            if not v:
                raise RobotModelError(f"{source}: <{el.tag}> needs attribute {key!r}")
            return v

        groups: dict[str, Group] = {}
        for g in root.findall("group"):
            name = attr(g, "name")
            groups[name] = Group(
                name=name,
                joints=tuple(attr(e, "name") for e in g.findall("joint")),
                links=tuple(attr(e, "name") for e in g.findall("link")),
                chains=tuple((attr(e, "base_link"), attr(e, "tip_link")) for e in g.findall("chain")),
                subgroups=tuple(attr(e, "name") for e in g.findall("group")),
            )
        disabled = tuple(
            (attr(e, "link1"), attr(e, "link2"), e.get("reason", "")) for e in root.findall("disable_collisions")
        )
        return cls(name=root.get("name", ""), groups=groups, disabled=disabled, source=source)

    def group_joints(self, name: str, robot: _Tree) -> tuple[str, ...]:
        """The planning joints of group ``name``, in the robot's joint order.

        Raises:
            RobotModelError: unknown group, a cyclic subgroup, or a joint, link or chain
                the robot does not have.
        """
        found: set[str] = set()
        self._collect(name, robot, found, ())
        return tuple(j for j in robot.joint_names if j in found)

    def _collect(self, name: str, robot: _Tree, found: set[str], stack: tuple[str, ...]) -> None:
        if name not in self.groups:
            raise RobotModelError(f"{self.source}: {unknown_name('group', name, list(self.groups))}")
        if name in stack:
            raise RobotModelError(f"{self.source}: group {name!r} includes itself ({' -> '.join(stack + (name,))})")
        g = self.groups[name]
        found.update(g.joints)
        for link in g.links:
            if link not in robot.link_names:
                raise RobotModelError(f"{self.source}: group {name!r}: {unknown_name('link', link, robot.link_names)}")
            j = robot.parent_joint(link)
            if j is not None:
                found.add(j)
        for base, tip in g.chains:
            found.update(robot.link_chain_joints(base, tip))
        for sub in g.subgroups:
            self._collect(sub, robot, found, stack + (name,))


def load_srdf(srdf: Srdf | str | os.PathLike | None, package_paths: Sequence[str | os.PathLike] = ()) -> Srdf | None:
    """An :class:`Srdf` from an object, XML text, a file path or a ``package://`` /
    ``file://`` URI (None stays None).

    Raises:
        RobotModelError: an unreadable file or malformed SRDF.
    """
    if srdf is None or isinstance(srdf, Srdf):
        return srdf
    text = str(srdf)
    if text.lstrip().startswith("<"):
        return Srdf.from_xml(text)
    path = resolve_uri(text, None, package_paths) if "://" in text else Path(text)
    try:
        return Srdf.from_xml(path.read_text(), source=str(path))
    except OSError as e:
        raise RobotModelError(f"cannot read SRDF {path}: {e}") from e
