"""ROS 2 recordings as MCAP files (Foxglove, RViz via rosbag2, ``ros2 bag``).

:class:`McapRecorder` writes rclpy message instances to an MCAP file with the
``mcap-ros2-support`` package: CDR-encoded messages, one channel per topic, one ``ros2msg``
schema per message type. A schema is the type's ``.msg`` definition followed by those of
every type it nests (each after a line of 80 ``=`` and ``MSG: pkg/Type``), the layout
rosbag2 writes. The ``.msg`` files are the ones rosidl installs as
``<prefix>/share/<pkg>/msg/<Type>.msg``, found through the ament resource index of the
prefixes in ``AMENT_PREFIX_PATH`` and of this Python environment (where the PyPI ROS 2
wheels install them).

Example::

    with McapRecorder("demo.mcap") as rec:
        rec.write("/robot_description", String(data=urdf), time.time_ns())
"""

from __future__ import annotations

import os
import re
import sys
import threading
from pathlib import Path
from typing import Any

__all__ = ["McapRecorder", "message_definition", "find_msg_file"]

_PRIMITIVES = frozenset(
    "bool byte char float32 float64 int8 uint8 int16 uint16 int32 uint32 int64 uint64 string wstring".split()
)
_SEPARATOR = "=" * 80


def _prefixes() -> list[Path]:
    """Install prefixes to search: ``AMENT_PREFIX_PATH``, then this environment's prefixes."""
    env = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    return list(dict.fromkeys(Path(p) for p in [*env, sys.prefix, sys.base_prefix]))


def find_msg_file(package: str, name: str) -> Path:
    """The installed ``.msg`` file of ``package/msg/name``.

    Raises:
        FileNotFoundError: no prefix registers ``package`` in its ament index with that file
            (the message lists the prefixes searched).
    """
    searched = []
    for prefix in _prefixes():
        marker = prefix / "share" / "ament_index" / "resource_index" / "packages" / package
        path = prefix / "share" / package / "msg" / f"{name}.msg"
        searched.append(str(prefix))
        if marker.exists() and path.is_file():
            return path
    raise FileNotFoundError(f"no {package}/msg/{name}.msg in the ament index of {', '.join(searched)}")


def _dependencies(package: str, text: str) -> list[tuple[str, str]]:
    """(package, type) of every non-primitive field type of a ``.msg`` text, in order."""
    out = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        typ = line.split()[0]
        base = re.sub(r"\[.*\]$", "", typ)  # arrays: T[], T[N], T[<=N]
        base = base.split("<=", 1)[0]  # bounded strings: string<=N
        if base in _PRIMITIVES:
            continue
        parts = base.split("/")
        out.append((parts[0], parts[-1]) if len(parts) > 1 else (package, base))
    return out


def message_definition(package: str, name: str) -> str:
    """The ``ros2msg`` schema text of ``package/msg/name``: its definition, then every nested type's.

    Notes:
        Depth-first over the field types, each nested type once: O(total definition size).
    """
    top = find_msg_file(package, name).read_text()
    seen = {(package, name)}
    order: list[tuple[str, str, str]] = []
    stack = list(reversed(_dependencies(package, top)))
    while stack:
        dep = stack.pop()
        if dep in seen:
            continue
        seen.add(dep)
        text = find_msg_file(*dep).read_text()
        order.append((dep[0], dep[1], text))
        stack.extend(reversed(_dependencies(dep[0], text)))
    parts = [top.rstrip("\n")]
    for pkg, typ, text in order:
        parts += [_SEPARATOR, f"MSG: {pkg}/{typ}", text.rstrip("\n")]
    return "\n".join(parts) + "\n"


def _type_of(msg: Any) -> tuple[str, str]:
    """(package, name) of an rclpy message instance (its class is ``<pkg>.msg._<name>.<Name>``)."""
    cls = type(msg)
    package = cls.__module__.split(".", 1)[0]
    if not hasattr(cls, "get_fields_and_field_types") or ".msg" not in cls.__module__:
        raise TypeError(f"not a ROS 2 message instance: {cls.__module__}.{cls.__qualname__}")
    return package, cls.__name__


def _encodable(value: Any) -> Any:
    """An rclpy message as nested dicts for mcap_ros2's encoder: ``byte`` fields (``bytes`` in
    rclpy) as ints, which is what the encoder writes for them."""
    if hasattr(type(value), "get_fields_and_field_types"):
        return {f: _encodable(getattr(value, f)) for f in type(value).get_fields_and_field_types()}
    if isinstance(value, (bytes, bytearray)):
        return value[0] if len(value) == 1 else list(value)
    if isinstance(value, (list, tuple)):
        return [_encodable(v) for v in value]
    return value


class McapRecorder:
    """Writes ROS 2 messages to an MCAP file; safe to call from several threads.

    Args:
        path: the ``.mcap`` file to write (replaced; its directory is created).

    Raises:
        ImportError: ``mcap-ros2-support`` is not installed (``pip install ".[ros]"``).
    """

    def __init__(self, path: str) -> None:
        from mcap_ros2.writer import Writer

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("wb")
        self._writer = Writer(self._file)
        self._schemas: dict[tuple[str, str], Any] = {}
        self._sequence: dict[str, int] = {}
        self._lock = threading.Lock()
        self._closed = False

    def write(self, topic: str, msg: Any, stamp_ns: int) -> None:
        """Record ``msg`` (an rclpy message instance) on ``topic`` at ``stamp_ns`` [ns since the epoch].

        Raises:
            TypeError: ``msg`` is not a ROS 2 message.
            FileNotFoundError: its ``.msg`` definition (or a nested one) is not installed.
            ValueError: the recorder is closed.
        """
        key = _type_of(msg)
        with self._lock:
            if self._closed:
                raise ValueError(f"McapRecorder({str(self.path)!r}) is closed")
            schema = self._schemas.get(key)
            if schema is None:
                schema = self._writer.register_msgdef(f"{key[0]}/msg/{key[1]}", message_definition(*key))
                self._schemas[key] = schema
            seq = self._sequence.get(topic, 0)
            self._sequence[topic] = seq + 1
            self._writer.write_message(
                topic, schema, _encodable(msg), log_time=int(stamp_ns), publish_time=int(stamp_ns), sequence=seq
            )

    def close(self) -> None:
        """Finish the file (summary, index); later calls do nothing."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            try:
                self._writer.finish()
            finally:
                self._file.close()

    def __enter__(self) -> McapRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
