"""Obstacle edits as ``visualization_msgs/MarkerArray`` (``~/obstacles``).

A marker's identity ``(ns, id)`` is the obstacle name (:func:`obstacle_name`,
:func:`marker_identity`); ADD/MODIFY puts a CUBE, SPHERE or CYLINDER, DELETE removes
one, DELETEALL clears the world. An array is converted as a whole or rejected as a
whole. Path traces (``~/markers``) are in :mod:`mpv_msgs_py.traces`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from mpv_msgs_py.cdr import MarkerArrayView, MarkerView
from mpv_planner.errors import MessageError, WorldError
from mpv_planner.model.changes import Change, ClearObstacles, PutObstacle, RemoveObstacle
from mpv_planner.model.world import Obstacle

from .conversions import stamp_or_zero

_INT32_MIN, _INT32_MAX = -(2**31), 2**31 - 1
_ID_SUFFIX = re.compile(r"^(.*)/(-?[1-9][0-9]*)$", re.DOTALL)

_SHAPE_OF_TYPE = {Marker.CUBE: "box", Marker.SPHERE: "sphere", Marker.CYLINDER: "cylinder"}
_TYPE_OF_SHAPE = {v: k for k, v in _SHAPE_OF_TYPE.items()}
_VALID_TYPES = "CUBE (1), SPHERE (2), CYLINDER (3)"
_VALID_ACTIONS = "ADD/MODIFY (0), DELETE (2), DELETEALL (3)"
_SCALE_TOLERANCE = 1e-9
"""Relative tolerance for the equal scale components of spheres (x=y=z) and cylinders (x=y)."""

OBSTACLE_COLOR = (0.85, 0.45, 0.15, 0.6)
"""RGBA of obstacle markers we create."""


# -------------------------------------------------------------------------- identity


def _split_suffix(name: str) -> tuple[str, int] | None:
    m = _ID_SUFFIX.match(name)
    if m is None:
        return None
    i = int(m.group(2))
    if not _INT32_MIN <= i <= _INT32_MAX:
        return None
    return m.group(1), i


def obstacle_name(ns: str, id: int) -> str:  # noqa: A002 - the marker field is called id
    """The obstacle name of marker identity ``(ns, id)``: ``ns`` if id is 0, else ``"ns/id"``.

    Inverse of :func:`marker_identity` for every identity this accepts.

    Args:
        ns: marker namespace.
        id: marker id (int32).

    Returns:
        The obstacle name.

    Raises:
        MessageError: if the name would be empty (ns "" and id 0), or ``ns`` itself
            ends in ``"/<nonzero int>"`` while id is 0 (ambiguous: it would be the same
            name as ``(ns_prefix, int)``).
    """
    if not isinstance(ns, str):
        raise MessageError(f"marker ns must be a string, got {ns!r}")
    if isinstance(id, bool) or not isinstance(id, (int, np.integer)) or not _INT32_MIN <= int(id) <= _INT32_MAX:
        raise MessageError(f"marker (ns={ns!r}) id must be an int32, got {id!r}")
    id = int(id)  # noqa: A001
    if id != 0:
        return f"{ns}/{id}"
    if not ns:
        raise MessageError("marker (ns='', id=0) has no identity: give a non-empty ns or a nonzero id")
    split = _split_suffix(ns)
    if split is not None:
        raise MessageError(
            f"marker (ns={ns!r}, id=0) is ambiguous with (ns={split[0]!r}, id={split[1]}); "
            f"use ns={split[0]!r}, id={split[1]}"
        )
    return ns


def marker_identity(name: str) -> tuple[str, int]:
    """The marker identity ``(ns, id)`` of an obstacle name.

    A trailing ``"/<nonzero int32>"`` (canonical decimal, no leading zeros or ``+``)
    is the id, everything before it the ns; any other name is ``(name, 0)``.

    Args:
        name: obstacle name (non-empty).

    Returns:
        ``(ns, id)`` with ``obstacle_name(ns, id) == name``.

    Raises:
        MessageError: for an empty or non-string name.
    """
    if not isinstance(name, str) or not name:
        raise MessageError(f"obstacle name must be a non-empty string, got {name!r}")
    split = _split_suffix(name)
    return split if split is not None else (name, 0)


def _label(marker: Marker | MarkerView) -> str:
    return f"marker (ns={marker.ns!r}, id={marker.id})"


# ---------------------------------------------------------------------------- poses


def _all_finite(*values: float) -> bool:
    # the sum is finite when every value is (one add per value); only an overflow needs the loop
    return math.isfinite(sum(values)) or all(math.isfinite(v) for v in values)


def quaternion_to_rpy(x: float, y: float, z: float, w: float) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw of a quaternion (normalised first): R = Rz(yaw) Ry(pitch) Rx(roll).

    Accurate also at gimbal lock (pitch = +-pi/2): yaw is taken first, the rest is
    decomposed from Rz(-yaw) R, so ``rpy_to_matrix`` of the result reproduces R to
    rounding error.

    Args:
        x, y, z, w: quaternion components.

    Returns:
        ``(roll, pitch, yaw)`` [rad], pitch in [-pi/2, pi/2].

    Raises:
        MessageError: for a non-finite or zero (norm < 1e-12) quaternion.
    """
    x, y, z, w = float(x), float(y), float(z), float(w)
    if not _all_finite(x, y, z, w):
        raise MessageError(f"quaternion must be finite, got (x, y, z, w) = {(x, y, z, w)}")
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if norm < 1e-12:
        raise MessageError(f"quaternion must be non-zero, got (x, y, z, w) = {(x, y, z, w)}")
    if x == y == z == 0.0:  # the usual marker orientation: no trigonometry needed
        return (0.0, 0.0, 0.0)
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    # plain floats, not numpy: a 10,000-marker message converts 10,000 of these
    r00 = 1 - 2 * (y * y + z * z)
    r10 = 2 * (x * y + w * z)
    yaw = math.atan2(r10, r00)
    # R' = Rz(-yaw) R = Ry(pitch) Rx(roll) = [[cp, sp sr, sp cr], [0, cr, -sr], [-sp, cp sr, cp cr]]
    r11 = 1 - 2 * (x * x + z * z)
    r02, r12 = 2 * (x * z + w * y), 2 * (y * z - w * x)
    r01 = 2 * (x * y - w * z)
    r20 = 2 * (x * z - w * y)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rp00 = cy * r00 + sy * r10
    rp11 = -sy * r01 + cy * r11
    rp12 = -sy * r02 + cy * r12
    pitch = math.atan2(-r20, rp00)
    roll = math.atan2(-rp12, rp11)
    return (roll, pitch, yaw)


def rpy_to_quaternion(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """Unit quaternion ``(x, y, z, w)`` of URDF roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).

    Args:
        roll, pitch, yaw: angles [rad].

    Returns:
        ``(x, y, z, w)`` with w >= 0.
    """
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    q = (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )
    return tuple(-v for v in q) if q[3] < 0 else q  # type: ignore[return-value]


# ------------------------------------------------------------------------ obstacles


def _read_obstacle(marker: Marker | MarkerView, name: str) -> Obstacle:
    # written for speed (a 10,000-marker message): no label or generator unless there is an error
    shape = _SHAPE_OF_TYPE.get(marker.type)
    if shape is None:
        raise MessageError(f"{_label(marker)}: unknown type {marker.type!r}; valid types: {_VALID_TYPES}")
    scale = marker.scale
    sx, sy, sz = float(scale.x), float(scale.y), float(scale.z)
    if not (_all_finite(sx, sy, sz) and sx > 0.0 and sy > 0.0 and sz > 0.0):
        raise MessageError(f"{_label(marker)}: scale must be positive and finite, got (x, y, z) = {(sx, sy, sz)}")
    tol = _SCALE_TOLERANCE
    if shape == "box":
        size: tuple[float, ...] = (sx, sy, sz)
    elif shape == "sphere":
        if abs(sx - sy) > tol * max(sx, sy) or abs(sx - sz) > tol * max(sx, sz):
            raise MessageError(
                f"{_label(marker)}: a SPHERE needs scale x = y = z (the diameter), got (x, y, z) = {(sx, sy, sz)}; "
                f"use a CUBE or equal scales"
            )
        size = (sx / 2.0,)
    else:
        if abs(sx - sy) > tol * max(sx, sy):
            raise MessageError(
                f"{_label(marker)}: a CYLINDER needs scale x = y (the diameter) and z = length, "
                f"got (x, y, z) = {(sx, sy, sz)}"
            )
        size = (sx / 2.0, sz)
    pose = marker.pose
    p = pose.position
    xyz = (float(p.x), float(p.y), float(p.z))
    if not _all_finite(*xyz):
        raise MessageError(f"{_label(marker)}: position must be finite, got (x, y, z) = {xyz}")
    o = pose.orientation
    try:
        rpy = quaternion_to_rpy(o.x, o.y, o.z, o.w)
    except MessageError as e:
        raise MessageError(f"{_label(marker)}: {e}") from e
    try:
        return Obstacle(name, shape, size, xyz, rpy)
    except WorldError as e:  # not expected after the checks above
        raise MessageError(f"{_label(marker)}: {e}") from e


def _check_frame(marker: Marker | MarkerView, world_frame: str, required: bool) -> None:
    frame = marker.header.frame_id
    if frame == world_frame or (not required and frame == ""):
        return
    raise MessageError(
        f"{_label(marker)}: header.frame_id {frame!r} is not the world frame; "
        f"expected frame_id {world_frame!r} (no transforms are applied)"
    )


def read_obstacle_markers(msg: MarkerArray | MarkerArrayView, world_frame: str) -> list[Change]:
    """The obstacle changes of a ``visualization_msgs/MarkerArray``, in array order.

    * ADD/MODIFY (0) -> :class:`PutObstacle`: CUBE (scale = full extents x, y, z),
      SPHERE (scale x = y = z = diameter), CYLINDER (scale x = y = diameter,
      z = length along the local z axis). The pose (position, quaternion, normalised)
      becomes xyz and URDF rpy. ``header.frame_id`` must be ``world_frame``.
    * DELETE (2) -> :class:`RemoveObstacle` of the marker's identity.
    * DELETEALL (3) with an empty ns -> :class:`ClearObstacles`. A DELETEALL with a
      non-empty ns (delete that namespace only) is rejected rather than widened to
      clear every obstacle.

    For DELETE and DELETEALL the frame is irrelevant: an empty ``frame_id`` is accepted,
    any other must still be ``world_frame``. Colour, lifetime and the rest are ignored.

    Args:
        msg: the received array, or its :func:`~mpv_msgs_py.cdr.read_marker_array_cdr` view.
        world_frame: the planning world frame (URDF root link).

    Returns:
        One change per marker.

    Raises:
        MessageError: for any malformed marker (unknown type or action, NaN, a
            non-positive size, unequal sphere/cylinder diameters, a zero quaternion,
            a wrong frame, an identity without a name); the message names the marker
            ``(ns, id)``, the bad value and the valid options. Nothing is returned
            for the other markers of the array.
    """
    changes: list[Change] = []
    for marker in msg.markers:
        action = marker.action
        if action == Marker.DELETEALL:
            _check_frame(marker, world_frame, required=False)
            if marker.ns:
                raise MessageError(
                    f"{_label(marker)}: DELETEALL of one namespace is not supported; "
                    f"send ns '' to clear all obstacles, or DELETE them by id"
                )
            changes.append(ClearObstacles())
            continue
        if action not in (Marker.ADD, Marker.DELETE):
            raise MessageError(f"{_label(marker)}: unknown action {action!r}; valid actions: {_VALID_ACTIONS}")
        try:
            name = obstacle_name(marker.ns, marker.id)
        except MessageError as e:
            raise MessageError(f"{_label(marker)}: {e}") from e
        if action == Marker.DELETE:
            _check_frame(marker, world_frame, required=False)
            changes.append(RemoveObstacle(name))
        else:
            _check_frame(marker, world_frame, required=True)
            changes.append(PutObstacle(_read_obstacle(marker, name)))
    return changes


def color(rgba: Sequence[float]) -> ColorRGBA:
    r, g, b, a = (float(v) for v in rgba)
    return ColorRGBA(r=r, g=g, b=b, a=a)


def header_marker(frame: str, stamp: Time | None) -> Marker:
    m = Marker()
    m.header.frame_id = str(frame)
    m.header.stamp = stamp_or_zero(stamp)
    return m


def create_obstacle_markers(obstacles: Sequence[Obstacle], frame: str, stamp: Time | None = None) -> MarkerArray:
    """ADD markers for obstacles; :func:`read_obstacle_markers` turns them back into equal obstacles.

    Args:
        obstacles: the obstacles.
        frame: ``header.frame_id`` (the world frame).
        stamp: header stamp; None gives a zero stamp.

    Returns:
        One CUBE, SPHERE or CYLINDER marker per obstacle, identity from its name.

    Raises:
        MessageError: for something that is not an :class:`Obstacle`.
    """
    out = MarkerArray()
    markers = []
    for ob in obstacles:
        if not isinstance(ob, Obstacle):
            raise MessageError(f"expected an Obstacle, got {type(ob).__name__}")
        m = header_marker(frame, stamp)
        m.ns, m.id = marker_identity(ob.name)
        m.type = _TYPE_OF_SHAPE[ob.shape]
        m.action = Marker.ADD
        if ob.shape == "box":
            sx, sy, sz = ob.size
        elif ob.shape == "sphere":
            sx = sy = sz = 2.0 * ob.size[0]
        else:
            sx = sy = 2.0 * ob.size[0]
            sz = ob.size[1]
        m.scale.x, m.scale.y, m.scale.z = float(sx), float(sy), float(sz)
        m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in ob.xyz)
        qx, qy, qz, qw = rpy_to_quaternion(*ob.rpy)
        m.pose.orientation.x, m.pose.orientation.y = float(qx), float(qy)
        m.pose.orientation.z, m.pose.orientation.w = float(qz), float(qw)
        m.color = color(OBSTACLE_COLOR)
        markers.append(m)
    out.markers = markers
    return out


def create_obstacle_deletions(names: Sequence[str], frame: str, stamp: Time | None = None) -> MarkerArray:
    """DELETE markers for obstacles by name.

    Args:
        names: obstacle names.
        frame: ``header.frame_id`` (the world frame).
        stamp: header stamp; None gives a zero stamp.

    Returns:
        One DELETE marker per name.

    Raises:
        MessageError: for an empty or non-string name.
    """
    if isinstance(names, str):
        raise MessageError(f"names must be a sequence of names, got the string {names!r}")
    out = MarkerArray()
    markers = []
    for name in names:
        m = header_marker(frame, stamp)
        m.ns, m.id = marker_identity(name)
        m.action = Marker.DELETE
        markers.append(m)
    out.markers = markers
    return out


def create_delete_all(frame: str, stamp: Time | None = None) -> MarkerArray:
    """A single DELETEALL marker (ns ''): clears every obstacle, or every RViz marker of a topic.

    Args:
        frame: ``header.frame_id``.
        stamp: header stamp; None gives a zero stamp.

    Returns:
        The array.
    """
    out = MarkerArray()
    out.markers = [delete_all_marker(frame, stamp)]
    return out


def delete_all_marker(frame: str, stamp: Time | None) -> Marker:
    m = header_marker(frame, stamp)
    m.action = Marker.DELETEALL
    return m


__all__ = [
    "OBSTACLE_COLOR",
    "color",
    "create_delete_all",
    "create_obstacle_deletions",
    "create_obstacle_markers",
    "delete_all_marker",
    "header_marker",
    "marker_identity",
    "obstacle_name",
    "quaternion_to_rpy",
    "read_obstacle_markers",
    "rpy_to_quaternion",
]
