"""Mesh robots from example-robot-data against a pure-FCL reference on their true
geometry: the compiled broad phase never drops a colliding state, and the checker's
verdict agrees with the reference on every state (2000 random states per robot here,
100 000 in the slow run), obstacles placed near the robot."""

from __future__ import annotations

import numpy as np
import pytest
import yourdfpy
from real_robots import URDFS, ReferenceChecker, near_obstacles, real_robot

from mpv_planner import kernels
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import World

ROBOTS = tuple(URDFS)


def _setup(name: str, seed: int):
    robot = real_robot(name)
    obstacles = near_obstacles(robot, 4, seed)
    world = World.from_obstacles(obstacles, frame=robot.root_link)
    cspace = ConfigurationSpace.from_robot(robot)
    checker = CollisionChecker(robot, world, cspace, CheckerSettings(threads=1))
    return robot, obstacles, checker


def _compare(name: str, n: int, seed: int) -> None:
    robot, obstacles, checker = _setup(name, seed)
    ref = ReferenceChecker(robot, obstacles, checker.allowed)
    rng = np.random.default_rng(seed)
    Q = rng.uniform(robot.lower, robot.upper, size=(n, robot.dof))
    free = checker.are_valid(Q)
    # the broad phase alone, joint cells included: a state it calls free must be free for
    # the reference
    RL, pL = robot.fk_rp(Q)
    Rw, Cw = robot._primitive_poses_from(RL, pL)
    everything = np.ones(len(checker.validity._lp_a), dtype=bool), np.ones(len(checker.validity._glinks), dtype=bool)
    colliding, world, pairs, _ = kernels.broad_phase(
        RL, pL, Rw, Cw, np.ascontiguousarray(Q), *checker.validity._pack(*everything), checker.validity._order
    )
    open_ = colliding.copy()
    open_[world[:, 0]] = True
    open_[pairs[:, 0]] = True
    want = np.array([ref.colliding(q) for q in Q])
    assert 0.05 < want.mean() < 0.95, f"{name}: the sample should mix free and colliding states ({want.mean():.2f})"
    missed = np.flatnonzero(want & ~open_)
    assert missed.size == 0, f"{name}: the broad phase calls colliding states free: {missed[:10].tolist()}"
    wrong = np.flatnonzero(want == free)
    assert wrong.size == 0, f"{name}: verdicts differ from FCL at states {wrong[:10].tolist()}"


@pytest.mark.parametrize("name", ROBOTS)
def test_mesh_robot_verdicts_agree_with_pure_fcl_and_the_broad_phase_never_misses(name):
    _compare(name, 2000, seed=11)


@pytest.mark.slow
@pytest.mark.parametrize("name", ROBOTS)
def test_mesh_robot_verdicts_agree_with_pure_fcl_on_100k_states(name):
    _compare(name, 100_000, seed=12)


@pytest.mark.parametrize("name", ROBOTS)
def test_mesh_robot_fk_matches_yourdfpy_mimic_joints_included(name):
    robot = real_robot(name)
    urdf = yourdfpy.URDF.load(robot.source, build_scene_graph=True, load_meshes=False)
    assert tuple(urdf.actuated_joint_names) == robot.joint_names
    rng = np.random.default_rng(5)
    for q in rng.uniform(robot.lower, robot.upper, size=(3, robot.dof)):
        urdf.update_cfg(q)
        T = robot.fk(q)[0]
        for k, link in enumerate(robot.link_names):
            np.testing.assert_allclose(T[k], urdf.get_transform(link, robot.root_link), atol=1e-9, err_msg=link)


def test_threaded_batches_of_a_mesh_robot_agree_with_serial_checks():
    robot, _, checker = _setup("panda", 3)
    threaded = CollisionChecker(
        robot, checker.world, checker.cspace, CheckerSettings(threads=2), allowed=checker.allowed
    )
    Q = np.random.default_rng(4).uniform(robot.lower, robot.upper, size=(3000, robot.dof))
    serial = np.array([checker.is_valid(q) for q in Q[:300]])
    np.testing.assert_array_equal(threaded.are_valid(Q)[:300], serial)
    np.testing.assert_array_equal(threaded.are_valid(Q), checker.are_valid(Q))


def test_clearance_of_a_mesh_robot_is_the_fcl_distance_to_the_nearest_obstacle():
    import fcl

    robot, obstacles, checker = _setup("ur5", 6)
    Q = np.random.default_rng(8).uniform(robot.lower, robot.upper, size=(10, robot.dof))
    got = checker.clearances(Q)
    ref = ReferenceChecker(robot, obstacles, checker.allowed)
    for q, d in zip(Q, got):
        T = robot.fk(q)[0]
        best = np.inf
        for link, origin, obj, _ in ref.elements:
            P = T[link] @ origin
            obj.setRotation(P[:3, :3])
            obj.setTranslation(P[:3, 3])
            for ob, _, _ in ref.obstacles:
                best = min(best, max(fcl.distance(obj, ob, fcl.DistanceRequest(), fcl.DistanceResult()), 0.0))
        assert d == pytest.approx(best, abs=1e-6)
