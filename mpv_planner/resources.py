"""Locate the bundled robots/ and config/ directories.

In a source checkout (or ``pip install -e``) they sit beside the package; after a
regular install they are package data under ``mpv_planner/_data``; inside a colcon
workspace they are installed to ``share/mpv_planner``. One lookup serves all three.
"""

from __future__ import annotations

import os
import sys
from functools import lru_cache
from pathlib import Path

from .errors import MpvError, ScenarioError, unknown_name

ROBOT_NAMES = ("planar_3dof", "youbot", "pr2")
"""Robots bundled in ``robots/``."""
SCENARIO_NAMES = ("cluttered", "pick_and_place", "object_displacement")
"""Scenarios bundled in ``config/``."""


@lru_cache(maxsize=None)
def data_dir(kind: str) -> Path:
    """The directory holding bundled ``robots`` or ``config`` files.

    Raises:
        MpvError: when the installation has no such directory.
    """
    here = Path(__file__).resolve().parent
    candidates = [here.parent / kind, here / "_data" / kind]
    env = os.environ.get("MPV_PLANNER_SHARE")
    if env:
        candidates.insert(0, Path(env) / kind)
    for prefix in {sys.prefix, sys.base_prefix, *os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)}:
        if prefix:
            candidates.append(Path(prefix) / "share" / "mpv_planner" / kind)
    for c in candidates:
        if c.is_dir() and any(c.iterdir()):
            return c
    raise MpvError(f"cannot find the bundled {kind}/ directory; looked in {[str(c) for c in candidates]}")


def robot_path(name: str) -> Path:
    """Path of a bundled URDF.

    Raises:
        MpvError: unknown robot name.
    """
    from .errors import RobotModelError

    if name not in ROBOT_NAMES:
        raise RobotModelError(unknown_name("robot", name, ROBOT_NAMES))
    return data_dir("robots") / f"{name}.urdf"


def scenario_path(name_or_file: str) -> Path:
    """Path of a bundled scenario by name, or the given file.

    Raises:
        ScenarioError: neither a bundled scenario nor an existing file.
    """
    p = Path(name_or_file)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return p
    if name_or_file in SCENARIO_NAMES:
        return data_dir("config") / f"{name_or_file}.yaml"
    raise ScenarioError(
        f"unknown scenario {name_or_file!r}: not a .yaml file and not a bundled scenario "
        f"({', '.join(SCENARIO_NAMES)})"
    )
