"""Joint faults and planner status as ``diagnostic_msgs/DiagnosticArray``.

``DiagnosticStatus.level`` is an ``octet`` field: in rclpy it is a ``bytes`` of length
one (``DiagnosticStatus.OK == b'\\x00'``, and a received message always holds
``bytes``). A Python ``int`` can be assigned without error while field checks are off
(the Jazzy default) but then serialises as garbage, so we always write ``bytes`` and
read both ``bytes`` and ``int``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from mpv_planner.errors import MessageError, unknown_name
from mpv_planner.model.changes import ClearJoint, LimitJoint, LockJoint

from .conversions import stamp_or_zero

LEVELS = ("OK", "WARN", "ERROR", "STALE")
"""Status level names, index = ``DiagnosticStatus`` level value."""
FAULT_MODES = ("locked", "limited")
"""Values of the ``mode`` key of a joint fault."""

JointFault = LockJoint | LimitJoint | ClearJoint
"""A change :func:`read_joint_faults` produces."""


def level_value(level: object) -> int:
    """The integer value of a ``DiagnosticStatus.level`` as rclpy holds it.

    Args:
        level: ``bytes`` of length 1 (as received), or an ``int``.

    Returns:
        The level as an int (0 OK, 1 WARN, 2 ERROR, 3 STALE, or anything else found).

    Raises:
        MessageError: for a value that is neither.
    """
    if isinstance(level, (bytes, bytearray)) and len(level) == 1:
        return level[0]
    if isinstance(level, (int, np.integer)) and not isinstance(level, bool):
        return int(level)
    raise MessageError(f"DiagnosticStatus level must be one byte or an int, got {level!r}")


def level_bytes(level: str) -> bytes:
    """The ``DiagnosticStatus.level`` bytes of a level name.

    Args:
        level: ``"OK"``, ``"WARN"``, ``"ERROR"`` or ``"STALE"`` (any case).

    Returns:
        One byte, e.g. ``b'\\x01'`` for WARN.

    Raises:
        MessageError: for another name.
    """
    name = level.upper() if isinstance(level, str) else level
    if name not in LEVELS:
        raise MessageError(unknown_name("status level", level, list(LEVELS)))
    return bytes([LEVELS.index(name)])


def _level_name(status: DiagnosticStatus) -> str:
    v = level_value(status.level)
    if not 0 <= v < len(LEVELS):
        raise MessageError(
            f"status {status.name!r}: unknown level {v}; valid levels: "
            + ", ".join(f"{n} ({i})" for i, n in enumerate(LEVELS))
        )
    return LEVELS[v]


def _values(status: DiagnosticStatus) -> dict[str, str]:
    out: dict[str, str] = {}
    for kv in status.values:
        if kv.key in out:
            raise MessageError(f"status {status.name!r}: key {kv.key!r} appears twice")
        out[kv.key] = kv.value
    return out


# ---------------------------------------------------------------------- joint faults


def _number(joint: str, key: str, text: str) -> float:
    try:
        v = float(text)
    except (TypeError, ValueError):
        raise MessageError(f"joint fault {joint!r}: {key} must be a number, got {text!r}") from None
    if not math.isfinite(v):
        raise MessageError(f"joint fault {joint!r}: {key} must be finite, got {text!r}")
    return v


def read_joint_faults(msg: DiagnosticArray, valid_joints: Sequence[str] | None = None) -> list[JointFault]:
    """The joint changes of a ``diagnostic_msgs/DiagnosticArray``, one per status, in order.

    Each status names one joint (``name``):

    * level OK -> :class:`ClearJoint` (the joint recovered; values are ignored);
    * level WARN or ERROR -> by the value of key ``mode`` (case-insensitive):
      ``locked`` -> :class:`LockJoint` at ``position`` (None, i.e. the current
      position, when the key is absent); ``limited`` -> :class:`LimitJoint` with the
      required keys ``lower`` and ``upper`` (lower <= upper).

    Other keys (a reason, a hardware note) are ignored. Joint names are checked only
    when ``valid_joints`` is given; otherwise the C-space does it when the change is
    applied.

    Args:
        msg: the received array.
        valid_joints: if given, the joint names allowed.

    Returns:
        One change per status.

    Raises:
        MessageError: for level STALE or an unknown level, a missing or unknown mode,
            a missing ``lower``/``upper``, a value that is not a finite number,
            lower > upper, a repeated key, an empty or (with ``valid_joints``) unknown
            joint name. Nothing is returned for the other statuses of the array.
    """
    valid = None if valid_joints is None else list(valid_joints)
    changes: list[JointFault] = []
    for status in msg.status:
        joint = status.name
        if not isinstance(joint, str) or not joint:
            raise MessageError(f"joint fault status needs the joint as its name, got {joint!r}")
        if valid is not None and joint not in valid:
            raise MessageError(unknown_name("joint", joint, valid))
        level = _level_name(status)
        if level == "STALE":
            raise MessageError(
                f"joint fault {joint!r}: level STALE is not a fault state; "
                f"valid levels: OK (clear), WARN or ERROR (set)"
            )
        values = _values(status)
        if level == "OK":
            changes.append(ClearJoint(joint))
            continue
        if "mode" not in values:
            raise MessageError(
                f"joint fault {joint!r} (level {level}) needs key 'mode'; valid modes: {', '.join(FAULT_MODES)}"
            )
        mode = values["mode"].strip().lower()
        if mode == "locked":
            position = values.get("position")
            changes.append(LockJoint(joint, None if position is None else _number(joint, "position", position)))
        elif mode == "limited":
            missing = [k for k in ("lower", "upper") if k not in values]
            if missing:
                raise MessageError(
                    f"joint fault {joint!r} (mode limited) needs keys 'lower' and 'upper'; missing {missing}"
                )
            lower = _number(joint, "lower", values["lower"])
            upper = _number(joint, "upper", values["upper"])
            if lower > upper:
                raise MessageError(f"joint fault {joint!r}: lower {lower!r} > upper {upper!r}")
            changes.append(LimitJoint(joint, lower, upper))
        else:
            raise MessageError(
                f"joint fault {joint!r}: unknown mode {values['mode']!r}; valid modes: {', '.join(FAULT_MODES)}"
            )
    return changes


def _kv(key: str, value: str) -> KeyValue:
    return KeyValue(key=str(key), value=str(value))


def create_joint_faults(changes: Sequence[JointFault], stamp: Time | None = None) -> DiagnosticArray:
    """A ``diagnostic_msgs/DiagnosticArray`` of joint faults; inverse of :func:`read_joint_faults`.

    :class:`LockJoint` -> level ERROR, mode locked (+ position when given);
    :class:`LimitJoint` -> level WARN, mode limited, lower, upper; :class:`ClearJoint`
    -> level OK. Numbers are written with ``repr`` so they read back exactly.

    Args:
        changes: the joint changes.
        stamp: header stamp; None gives a zero stamp.

    Returns:
        One status per change.

    Raises:
        MessageError: for another change type or a non-finite number.
    """
    statuses = []
    for ch in changes:
        st = DiagnosticStatus()
        if isinstance(ch, LockJoint):
            st.level = DiagnosticStatus.ERROR
            values = [_kv("mode", "locked")]
            if ch.value is None:
                st.message = "locked at its current position"
            else:
                v = float(ch.value)
                if not math.isfinite(v):
                    raise MessageError(f"lock of joint {ch.joint!r}: position must be finite, got {ch.value!r}")
                values.append(_kv("position", repr(v)))
                st.message = f"locked at {v!r}"
        elif isinstance(ch, LimitJoint):
            lo, up = float(ch.lower), float(ch.upper)
            if not (math.isfinite(lo) and math.isfinite(up)):
                raise MessageError(
                    f"limit of joint {ch.joint!r}: bounds must be finite, got [{ch.lower!r}, {ch.upper!r}]"
                )
            st.level = DiagnosticStatus.WARN
            values = [_kv("mode", "limited"), _kv("lower", repr(lo)), _kv("upper", repr(up))]
            st.message = f"limited to [{lo!r}, {up!r}]"
        elif isinstance(ch, ClearJoint):
            st.level = DiagnosticStatus.OK
            values = []
            st.message = "ok"
        else:
            raise MessageError(
                f"cannot express {type(ch).__name__} as a joint fault; valid changes: LockJoint, LimitJoint, ClearJoint"
            )
        st.name = str(ch.joint)
        st.values = values
        statuses.append(st)
    msg = DiagnosticArray()
    msg.header.stamp = stamp_or_zero(stamp)
    msg.status = statuses
    return msg


# ---------------------------------------------------------------------------- status


class StatusEntry(NamedTuple):
    """One ``DiagnosticStatus`` of the planner's ``~/status``."""

    name: str
    """What the entry is about, e.g. ``"roadmap"``, ``"recovery"``."""
    level: str
    """``"OK"``, ``"WARN"``, ``"ERROR"`` or ``"STALE"``."""
    message: str
    """Human-readable summary."""
    values: dict[str, str]
    """Key/value details, all strings (see :func:`status_entry`)."""


def _stringify(value: object) -> str:
    if isinstance(value, str):
        return value
    if value is None:
        return "null"
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (Mapping, list, tuple)):
        return json.dumps(value, default=_json_default, sort_keys=False)
    return str(value)


def _json_default(o: object) -> object:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def status_entry(name: str, level: str, message: str, **values: object) -> StatusEntry:
    """A :class:`StatusEntry` with values turned into strings.

    Strings stay as they are; floats use ``repr`` (round-trip exact), ints ``str``,
    bools ``"true"``/``"false"``, None ``"null"``, dicts, lists, tuples and numpy
    arrays JSON; anything else ``str``.

    Args:
        name: entry name.
        level: ``"OK"``, ``"WARN"``, ``"ERROR"`` or ``"STALE"`` (any case).
        message: summary.
        **values: details.

    Returns:
        The entry (level upper-case).

    Raises:
        MessageError: for an unknown level.
    """
    level_bytes(level)
    return StatusEntry(str(name), level.upper(), str(message), {k: _stringify(v) for k, v in values.items()})


def create_status(
    entries: Sequence[StatusEntry], stamp: Time | None = None, prefix: str = "", hardware_id: str = ""
) -> DiagnosticArray:
    """A ``diagnostic_msgs/DiagnosticArray`` of status entries, in order.

    Args:
        entries: the entries.
        stamp: header stamp; None gives a zero stamp.
        prefix: put before each entry's name (``"<node>: "`` for ``/diagnostics``).
        hardware_id: ``hardware_id`` of every status.

    Returns:
        One ``DiagnosticStatus`` per entry.

    Raises:
        MessageError: for an unknown level or a value that is not a string.
    """
    statuses = []
    for e in entries:
        st = DiagnosticStatus()
        st.level = level_bytes(e.level)
        st.name = f"{prefix}{e.name}"
        st.hardware_id = str(hardware_id)
        st.message = str(e.message)
        kvs = []
        for k, v in e.values.items():
            if not isinstance(k, str) or not isinstance(v, str):
                raise MessageError(
                    f"status {e.name!r}: keys and values must be strings (use status_entry), got {k!r}: {v!r}"
                )
            kvs.append(_kv(k, v))
        st.values = kvs
        statuses.append(st)
    msg = DiagnosticArray()
    msg.header.stamp = stamp_or_zero(stamp)
    msg.status = statuses
    return msg


def create_diagnostics(
    entries: Sequence[StatusEntry], node_name: str, hardware_id: str, stamp: Time | None = None
) -> DiagnosticArray:
    """The ``/diagnostics`` form of status entries: named ``"<node_name>: <entry>"``, with ``hardware_id``.

    That is how ``diagnostic_updater`` names a node's statuses, so a
    ``diagnostic_aggregator`` analyzer can match them by prefix or by ``hardware_id``.

    Raises:
        MessageError: as :func:`create_status`.
    """
    return create_status(entries, stamp=stamp, prefix=f"{node_name}: ", hardware_id=hardware_id)


def read_status(msg: DiagnosticArray) -> list[StatusEntry]:
    """The status entries of a ``diagnostic_msgs/DiagnosticArray``, in order.

    Args:
        msg: the array.

    Returns:
        One entry per status.

    Raises:
        MessageError: for an unknown level or a key that appears twice in one status.
    """
    return [StatusEntry(s.name, _level_name(s), s.message, _values(s)) for s in msg.status]


__all__ = [
    "LEVELS",
    "FAULT_MODES",
    "JointFault",
    "level_value",
    "level_bytes",
    "read_joint_faults",
    "create_joint_faults",
    "StatusEntry",
    "status_entry",
    "create_status",
    "create_diagnostics",
    "read_status",
]
