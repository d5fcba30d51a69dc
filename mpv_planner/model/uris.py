"""Resolve the resource URIs of a URDF (``package://``, ``file://``, relative paths) to files.

A ``package://PKG/rest`` URI names a file inside the ROS package ``PKG``. The package
directory is looked up, first match wins, in:

1. the search paths given by the caller (``package_paths``): each entry is a package
   directory itself (its name is ``PKG`` or its ``package.xml`` says so), a directory
   holding package directories, or an install prefix with ``share/PKG``;
2. ``AMENT_PREFIX_PATH`` (ROS 2): ``<prefix>/share/PKG`` for each prefix;
3. ``ROS_PACKAGE_PATH`` (ROS 1 style): entries as in 1;
4. this Python's own prefixes: ``sys.prefix/share/PKG`` and the ``cmeel.prefix`` of
   each ``site-packages`` directory, where PyPI wheels of ROS packages (such as
   ``example-robot-data``) install their ``share`` tree.

``file:///abs`` is an absolute path; ``file://rel`` and a plain relative path are
relative to the directory of the URDF file (or the working directory for a URDF given
as text).
"""

from __future__ import annotations

import os
import site
import sys
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from functools import lru_cache
from pathlib import Path
from urllib.parse import unquote

from mpv_planner.errors import RobotModelError


def _package_name(directory: Path) -> str | None:
    """The ``<name>`` of a package directory's ``package.xml``, or None."""
    manifest = directory / "package.xml"
    if not manifest.is_file():
        return None
    try:
        node = ET.parse(manifest).getroot().find("name")
    except (ET.ParseError, OSError):
        return None
    return None if node is None or not node.text else node.text.strip()


@lru_cache(maxsize=64)
def python_prefixes() -> tuple[Path, ...]:
    """Install prefixes of this Python that may hold a ``share`` tree: ``sys.prefix``,
    ``sys.base_prefix`` and the ``cmeel.prefix`` directory of each site-packages."""
    out: list[Path] = []
    out += [Path(sys.prefix), Path(sys.base_prefix)]
    sites = list(site.getsitepackages()) if hasattr(site, "getsitepackages") else []
    sites += [p for p in sys.path if p.endswith("site-packages")]
    for s in sites:
        c = Path(s) / "cmeel.prefix"
        if c.is_dir():
            out.append(c)
    return tuple(dict.fromkeys(out))


def search_locations(package_paths: Sequence[str | os.PathLike] = ()) -> list[tuple[str, Path]]:
    """Every place a package is looked for, in order, as ``(kind, path)``.

    ``kind`` is ``"path"`` (a package, a directory of packages, or a prefix: the
    ``package_paths`` entries and ``ROS_PACKAGE_PATH``) or ``"prefix"`` (an install
    prefix: ``AMENT_PREFIX_PATH`` and this Python's prefixes).
    """
    locs: list[tuple[str, Path]] = [("path", Path(p)) for p in package_paths]
    for env, kind in (("AMENT_PREFIX_PATH", "prefix"), ("ROS_PACKAGE_PATH", "path")):
        for entry in os.environ.get(env, "").split(os.pathsep):
            if entry:
                locs.append((kind, Path(entry)))
    locs += [("prefix", p) for p in python_prefixes()]
    return locs


def find_package(name: str, package_paths: Sequence[str | os.PathLike] = ()) -> Path:
    """The directory of ROS package ``name`` (see the module docstring for the order).

    Raises:
        RobotModelError: not found; the message lists where it was looked for.
    """
    looked: list[str] = []
    for kind, loc in search_locations(package_paths):
        candidates = [loc / "share" / name] if kind == "prefix" else [loc, loc / name, loc / "share" / name]
        for c in candidates:
            looked.append(str(c))
            if not c.is_dir():
                continue
            if c == loc and c.name != name and _package_name(c) != name:
                continue  # a search path that is some other package
            return c
    raise RobotModelError(
        f"cannot find ROS package {name!r}; looked in: {', '.join(dict.fromkeys(looked)) or '(nowhere)'}. "
        "Add its directory (or the directory holding it) to package_paths, AMENT_PREFIX_PATH or ROS_PACKAGE_PATH"
    )


def resolve_uri(
    uri: str, base_dir: str | os.PathLike | None = None, package_paths: Sequence[str | os.PathLike] = ()
) -> Path:
    """The file a URDF resource URI names (the file need not exist).

    Args:
        uri: ``package://PKG/rest``, ``file://path`` or a plain path.
        base_dir: directory relative paths are resolved against (the URDF's); the
            working directory when None.
        package_paths: extra package search paths, searched first.

    Raises:
        RobotModelError: an unknown package, a ``package://`` URI without a path, or an
            unsupported scheme (``http://`` ...).
    """
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    if uri.startswith("package://"):
        rest = uri[len("package://") :]
        name, _, sub = rest.partition("/")
        if not name or not sub:
            raise RobotModelError(f"malformed URI {uri!r}: expected package://PACKAGE/PATH")
        return find_package(name, package_paths) / unquote(sub)
    if uri.startswith("file://"):
        p = Path(unquote(uri[len("file://") :]))
        return p if p.is_absolute() else base / p
    if "://" in uri:
        raise RobotModelError(f"unsupported URI {uri!r}: use package://, file:// or a file path")
    p = Path(uri).expanduser()
    return p if p.is_absolute() else base / p


def package_paths_from(value: str | Iterable[str | os.PathLike] | None) -> tuple[str, ...]:
    """Search paths from a setting: an ``os.pathsep``-separated string or a list."""
    if value is None:
        return ()
    if isinstance(value, str):
        return tuple(p for p in value.split(os.pathsep) if p)
    return tuple(str(p) for p in value)
