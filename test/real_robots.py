"""Real robots from the ``example-robot-data`` wheel (the ``robots`` extra), loaded from
its files unmodified, and a pure-FCL reference checker on their true geometry."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from mpv_planner.bench.fcl_reference import ReferenceChecker  # noqa: F401 (the tests' reference, here too)
from mpv_planner.errors import RobotModelError
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.uris import find_package
from mpv_planner.model.world import Obstacle

ERD = "package://example-robot-data/robots/"
URDFS = {
    "panda": ERD + "panda_description/urdf/panda.urdf",
    "ur5": ERD + "ur_description/urdf/ur5_robot.urdf",
    "pr2": ERD + "pr2_description/urdf/pr2.urdf",
    "baxter": ERD + "baxter_description/urdf/baxter.urdf",
}
"""The mesh robots of the tests and benchmarks, by short name."""
SRDFS = {"baxter": ERD + "baxter_description/srdf/baxter_manipulation.srdf"}
"""SRDFs used with them: Baxter's collision meshes overlap in most configurations
(its SRDF disables those pairs as "User"); the others get a computed ACM."""


def require_example_robot_data() -> None:
    """Skip the calling test when the ``example-robot-data`` wheel is not installed."""
    try:
        find_package("example-robot-data")
    except RobotModelError:
        pytest.skip("example-robot-data is not installed (pip install -e '.[robots]')")


@cache
def real_robot(name: str) -> RobotModel:
    """One of :data:`URDFS`, loaded once per test session."""
    require_example_robot_data()
    return load_robot(URDFS[name], srdf=SRDFS.get(name))


def near_obstacles(robot: RobotModel, n: int, seed: int, mesh_model: str = "triangles") -> list[Obstacle]:
    """``n`` boxes, spheres and cylinders placed 0.1-0.3 m from the origins of moving
    links in random configurations, so that random states often touch them; one that
    touches the robot (its meshes as ``mesh_model``) in more than a third of 60 random
    states (a link that never moves) is drawn again."""
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.cspace import ConfigurationSpace
    from mpv_planner.model.world import World

    rng = np.random.default_rng(seed)
    moving = sorted({p.link for p in robot.primitives if robot.link_joints[p.link]})
    cspace = ConfigurationSpace.from_robot(robot)
    probe = rng.uniform(robot.lower, robot.upper, size=(60, robot.dof))
    out: list[Obstacle] = []
    for _attempt in range(50 * n):
        if len(out) == n:
            break
        q = rng.uniform(robot.lower, robot.upper)
        _, p = robot.fk_rp(q)
        direction = rng.normal(size=3)
        offset = direction / np.linalg.norm(direction) * rng.uniform(0.1, 0.3)
        centre = p[0, moving[rng.integers(len(moving))]] + offset
        kind = ("box", "sphere", "cylinder")[len(out) % 3]
        size: tuple[float, ...]
        if kind == "box":
            size = tuple(rng.uniform(0.02, 0.12, 3))
        elif kind == "sphere":
            size = (float(rng.uniform(0.02, 0.06)),)
        else:
            size = (float(rng.uniform(0.01, 0.05)), float(rng.uniform(0.05, 0.2)))
        rpy = tuple(rng.uniform(-np.pi, np.pi, 3))
        ob = Obstacle(f"o{len(out)}", kind, size, tuple(centre), rpy)
        world = World.from_obstacles([ob], frame=robot.root_link)
        checker = CollisionChecker(
            robot, world, cspace, CheckerSettings(self_collision=False, threads=1, mesh_model=mesh_model)
        )
        if checker.are_valid(probe).mean() >= 2 / 3:
            out.append(ob)
    return out
