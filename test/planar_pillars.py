"""The planar 3-DOF arm's problem shared by the planner, recovery, minimal-violation and
shortcut tests: a sweep of the base joint from START to GOAL past two pillars."""

from __future__ import annotations

import numpy as np

from mpv_planner.model.world import Obstacle

START = np.array([0.0, 0.0, 0.0])
GOAL = np.array([2.9, 0.0, 0.0])
PILLARS = [
    Obstacle("a", "cylinder", (0.1, 0.6), (0.35, 1.05, 0.3)),
    Obstacle("b", "cylinder", (0.09, 0.6), (-0.55, 0.95, 0.3)),
]
