"""Test-wide settings: isolated ROS 2 discovery and logs, quiet message imports."""

from __future__ import annotations

import os
import tempfile
import warnings

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF")
os.environ.setdefault("ROS_LOG_DIR", tempfile.mkdtemp(prefix="mpv_ros_log_"))
os.environ.setdefault("MPLBACKEND", "Agg")
warnings.filterwarnings("ignore", category=DeprecationWarning, module="lark")
