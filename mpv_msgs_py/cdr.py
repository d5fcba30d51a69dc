"""A fast reader of serialized ``visualization_msgs/MarkerArray`` messages (CDR), for ``~/obstacles``.

rclpy turns a received MarkerArray into Python objects field by field: 10,000 markers
take seconds before a callback sees them. :func:`read_marker_array_cdr` reads the
serialized bytes of a raw subscription directly into light views that have the
attributes :func:`mpv_msgs_py.read_obstacle_markers` reads (``ns``, ``id``, ``type``,
``action``, ``header.frame_id``, ``pose``, ``scale``); every other field is parsed to
find the next marker, not kept. It understands plain CDR (XCDR1, either byte order),
what ROS 2 Jazzy's middlewares send; for anything else it returns None and the caller
deserializes with rclpy.

Notes:
    Layout (``ros2 interface show visualization_msgs/msg/Marker``): after the 4-byte
    encapsulation header, every primitive is aligned to its size relative to the start
    of the payload; strings are a uint32 length (NUL included) and the bytes;
    sequences a uint32 count and the elements. Cost: O(bytes), a few struct calls per
    marker.
"""

from __future__ import annotations

import struct
from typing import NamedTuple

_CDR_BE, _CDR_LE = b"\x00\x00", b"\x00\x01"


class Vec(NamedTuple):
    """``x, y, z`` of a Point or Vector3."""

    x: float
    y: float
    z: float


class Quat(NamedTuple):
    """``x, y, z, w`` of a Quaternion."""

    x: float
    y: float
    z: float
    w: float


class Pose(NamedTuple):
    """``position`` and ``orientation`` of a Pose."""

    position: Vec
    orientation: Quat


class Header(NamedTuple):
    """``frame_id`` of a Header (the stamp is read past)."""

    frame_id: str


class MarkerView(NamedTuple):
    """The fields of a Marker that obstacle reading uses."""

    header: Header
    ns: str
    id: int
    type: int
    action: int
    pose: Pose
    scale: Vec


class MarkerArrayView(NamedTuple):
    """``markers`` of a MarkerArray."""

    markers: list[MarkerView]


class _Truncated(Exception):
    pass


def read_marker_array_cdr(data: bytes) -> MarkerArrayView | None:
    """The markers of a serialized MarkerArray, or None when the encoding is not plain CDR.

    Args:
        data: the serialized message (encapsulation header included), as a raw
            subscription receives it.

    Returns:
        The views in array order; None for an encoding this does not read (then
        deserialize with ``rclpy.serialization.deserialize_message``) or bytes that end
        early.
    """
    rep = bytes(data[:2])
    if rep not in (_CDR_BE, _CDR_LE) or len(data) < 8:
        return None
    e = "<" if rep == _CDR_LE else ">"
    buf = memoryview(data)[4:]
    u32 = struct.Struct(e + "I").unpack_from
    i32x3 = struct.Struct(e + "iii").unpack_from
    f64x3 = struct.Struct(e + "3d").unpack_from
    f64x7 = struct.Struct(e + "7d").unpack_from
    n_buf = len(buf)
    pos = 0

    def string(pos: int) -> tuple[str, int]:
        pos += -pos % 4
        (n,) = u32(buf, pos)
        end = pos + 4 + n
        if end > n_buf:
            raise _Truncated
        return bytes(buf[pos + 4 : end - 1]).decode("utf-8", "replace") if n else "", end

    def skip_seq(pos: int, size: int, align: int) -> int:
        pos += -pos % 4
        (n,) = u32(buf, pos)
        pos += 4
        if n:
            pos += -pos % align
        return pos + n * size

    try:
        (count,) = u32(buf, 0)
        pos = 4
        markers = []
        for _ in range(count):
            pos += -pos % 4
            pos += 8  # header.stamp: int32 sec, uint32 nanosec
            frame_id, pos = string(pos)
            ns, pos = string(pos)
            pos += -pos % 4
            mid, mtype, action = i32x3(buf, pos)
            pos += 12
            pos += -pos % 8
            px, py, pz, ox, oy, oz, ow = f64x7(buf, pos)
            sx, sy, sz = f64x3(buf, pos + 56)
            pos += 80
            pos += 16  # color: 4 float32
            pos += 8  # lifetime: int32 sec, uint32 nanosec
            pos += 1  # frame_locked
            pos = skip_seq(pos, 24, 8)  # points
            pos = skip_seq(pos, 16, 4)  # colors
            _, pos = string(pos)  # texture_resource
            pos += -pos % 4
            pos += 8  # texture.header.stamp
            _, pos = string(pos)  # texture.header.frame_id
            _, pos = string(pos)  # texture.format
            pos = skip_seq(pos, 1, 1)  # texture.data
            pos = skip_seq(pos, 8, 4)  # uv_coordinates
            _, pos = string(pos)  # text
            _, pos = string(pos)  # mesh_resource
            _, pos = string(pos)  # mesh_file.filename
            pos = skip_seq(pos, 1, 1)  # mesh_file.data
            pos += 1  # mesh_use_embedded_materials
            if pos > n_buf:
                raise _Truncated
            markers.append(
                MarkerView(
                    Header(frame_id),
                    ns,
                    mid,
                    mtype,
                    action,
                    Pose(Vec(px, py, pz), Quat(ox, oy, oz, ow)),
                    Vec(sx, sy, sz),
                )
            )
    except (_Truncated, struct.error):
        return None
    return MarkerArrayView(markers)
