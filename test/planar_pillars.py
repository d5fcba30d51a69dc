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


def ranked_planner(robot, obstacles=PILLARS, **groups):
    """The arm's planner ranked from START to GOAL among ``obstacles``: seed 2, 500
    roadmap samples, resolution 0.02, 12 paths, and a shortening budget no test machine
    exhausts (so it is deterministic); ``groups`` update the settings' groups by key."""
    from mpv_planner.model.cspace import ConfigurationSpace
    from mpv_planner.model.settings import PlannerSettings
    from mpv_planner.model.world import World
    from mpv_planner.planning.planner import MPVPlanner

    d = {
        "seed": 2,
        "roadmap": {"samples": 500},
        "collision": {"resolution": 0.02},
        "ranking": {"max_paths": 12, "shorten_time": 60.0},
    }
    for key, value in groups.items():
        d[key] = {**d.get(key, {}), **value}
    p = MPVPlanner(
        robot,
        World.from_obstacles(obstacles, frame=robot.root_link),
        ConfigurationSpace.from_robot(robot),
        PlannerSettings.from_dict(d),
    )
    p.rank(START, GOAL)
    return p
