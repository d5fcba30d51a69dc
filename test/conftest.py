"""Test-wide settings: isolated ROS 2 discovery and logs, quiet message imports, and the
compiled kernels loaded before any test (a fresh clone compiles them once, which must
not count against a test's planning time limit)."""

from __future__ import annotations

import os
import tempfile
import warnings

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF")
os.environ.setdefault("ROS_LOG_DIR", tempfile.mkdtemp(prefix="mpv_ros_log_"))
os.environ.setdefault("MPLBACKEND", "Agg")
warnings.filterwarnings("ignore", category=DeprecationWarning, module="lark")


def pytest_sessionstart(session) -> None:
    import sys

    from mpv_planner.kernels.warmth import explained_warm_up

    explained_warm_up(out=sys.__stderr__, prefix="pytest")  # says so when it compiles (a cold cache)
