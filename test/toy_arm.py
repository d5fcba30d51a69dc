"""A 3-link planar toy arm with a continuous base joint, shared by the OMPL bridge and
baseline tests."""

from __future__ import annotations

import numpy as np
import pytest

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World


def _link(name: str, length: float) -> str:
    return (
        f'<link name="{name}"><collision><origin xyz="{length / 2} 0 0"/>'
        f'<geometry><box size="{length} 0.04 0.04"/></geometry></collision></link>'
    )


def _joint(name: str, parent: str, child: str, x: float, kind: str = "revolute") -> str:
    lim = (
        '<limit effort="1" velocity="1"/>'
        if kind == "continuous"
        else '<limit lower="-2.6" upper="2.6" effort="1" velocity="1"/>'
    )
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{x} 0 0"/><axis xyz="0 0 1"/>{lim}</joint>'
    )


TOY_XML = (
    '<robot name="toy3"><link name="base"/>'
    + _link("l1", 0.4)
    + _link("l2", 0.3)
    + _link("l3", 0.2)
    + _joint("j1", "base", "l1", 0.0, "continuous")
    + _joint("j2", "l1", "l2", 0.4)
    + _joint("j3", "l2", "l3", 0.3)
    + "</robot>"
)
"""Planar arm: j1 continuous (base), j2, j3 revolute; links 0.4 + 0.3 + 0.2 along x."""

BLOCK = Obstacle("block", "box", (0.2, 0.2, 1.0), (0.7, 0.0, 0.0))
"""In front of the arm at angle 0: j1 = 0 with the arm stretched collides."""

START = np.array([-1.0, 0.0, 0.0])
GOAL = np.array([1.0, 0.0, 0.0])


def toy_robot() -> RobotModel:
    """The toy arm."""
    return RobotModel.from_xml(TOY_XML)


def make_checker(robot: RobotModel, obstacles=(BLOCK,), edit=None) -> CollisionChecker:
    """A checker for the toy arm; ``edit(cspace)`` may lock or limit joints first."""
    cs = ConfigurationSpace.from_robot(robot)
    if edit is not None:
        edit(cs)
    return CollisionChecker(
        robot, World.from_obstacles(list(obstacles)), cs, CheckerSettings(resolution=0.02, allowed_samples=200)
    )


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    """The toy arm (module-scoped fixture)."""
    return toy_robot()


@pytest.fixture(scope="module")
def checker(robot) -> CollisionChecker:
    """A checker for the toy arm with the block (module-scoped fixture)."""
    return make_checker(robot)
