"""Locate the bundled robots/ and config/ directories.

In a source checkout (or ``pip install -e``) they sit beside the package; a regular
pip install and a colcon install put them under ``<prefix>/share/mpv_planner``
(``setup.py``'s ``data_files``), found through ``sys.prefix`` and ``AMENT_PREFIX_PATH``.
``MPV_PLANNER_SHARE`` names another directory to look in first. One lookup serves all.
"""

from __future__ import annotations

import os
import sys
from functools import cache
from pathlib import Path

from mpv_planner.errors import MpvError, ScenarioError, unknown_name

ROBOT_NAMES = ("planar_3dof", "youbot", "pr2")
"""Robots bundled in ``robots/``."""
SCENARIO_NAMES = ("cluttered", "pick_and_place", "object_displacement")
"""The paper's scenarios bundled in ``config/`` (the benchmark's default set)."""
EXTRA_SCENARIO_NAMES = (
    "cluttered_elbow_lock",
    "cluttered_pillar_moved",
    "cluttered_pillar_removed",
    "cluttered_crossing",
    "cluttered_bulkhead",
    "youbot_range_cut",
    "youbot_crate_crossing",
    "youbot_post_moved",
    "pr2_right_goal",
    "pr2_elbow_lock",
    "pr2_stick_moved",
    "pr2_thin_plate",
    "pr2_thin_rod",
)
"""More bundled scenarios in ``config/``: one change each of the kinds users meet (a joint
locked mid-arm, a range cut, an obstacle across the middle of the path, moved or
removed, a new goal for the free arm), one where the ranked set dies and the roadmap
disconnects (``cluttered_bulkhead``: only the fallback planner solves it), and two
thin obstacles across the path the robot follows that sampling at the resolution
misses (``pr2_thin_plate``, ``pr2_thin_rod``: only the certified gate sees them)."""
REAL_ROBOT_SCENARIO_NAMES = ("panda_locked", "ur5_range_cut", "pr2_displacement", "baxter_arm_locked")
"""Scenarios on the unmodified robots of the ``example-robot-data`` wheel (extra ``robots``)."""
ALL_SCENARIO_NAMES = SCENARIO_NAMES + EXTRA_SCENARIO_NAMES + REAL_ROBOT_SCENARIO_NAMES
"""Every bundled scenario."""


@cache
def data_dir(kind: str) -> Path:
    """The directory holding bundled ``robots`` or ``config`` files.

    Raises:
        MpvError: when the installation has no such directory.
    """
    checkout = Path(__file__).resolve().parents[2]
    candidates = [checkout / kind]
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
    from mpv_planner.errors import RobotModelError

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
    if name_or_file in ALL_SCENARIO_NAMES:
        return data_dir("config") / f"{name_or_file}.yaml"
    raise ScenarioError(
        f"unknown scenario {name_or_file!r}: not a .yaml file and not a bundled scenario "
        f"({', '.join(ALL_SCENARIO_NAMES)})"
    )
