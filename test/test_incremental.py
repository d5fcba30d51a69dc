"""Change-proportional checking (collision/records.py, collision/scope.py): after a change,
what was valid before and is checked only against what changed gets the full check's
verdict; recovery returns the same paths with it as without."""

from __future__ import annotations

from dataclasses import replace
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.collision.obstacles import changed_obstacles
from mpv_planner.collision.records import ValidityLedger, record_of
from mpv_planner.collision.scope import SubsetValidity
from mpv_planner.collision.settings import CheckerSettings
from mpv_planner.errors import MpvError
from mpv_planner.model.changes import AddObstacle, LimitJoint, LockJoint, MoveObstacle, RemoveObstacle, apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World

_ROBOTS: dict[str, tuple[RobotModel, ConfigurationSpace, float]] = {}
"""Per bundled robot: model, C-space over every movable joint, reach of the workspace [m]."""
_SHAPES = (("box", 3), ("sphere", 1), ("cylinder", 2))


def _robot(name: str) -> tuple[RobotModel, ConfigurationSpace, float]:
    if name not in _ROBOTS:
        robot = RobotModel.from_name(name)
        _ROBOTS[name] = (robot, ConfigurationSpace.from_robot(robot), {"planar_3dof": 1.2}.get(name, 1.0))
    return _ROBOTS[name]


def _obstacle(rng: np.random.Generator, name: str, reach: float) -> Obstacle:
    shape, n = _SHAPES[int(rng.integers(len(_SHAPES)))]
    size = tuple(float(x) for x in rng.uniform(0.04, 0.3, n))
    # about the robot, not on its base: an obstacle there would invalidate every state
    angle, dist = rng.uniform(-np.pi, np.pi), rng.uniform(0.6, 1.2) * reach
    xyz = (float(dist * np.cos(angle)), float(dist * np.sin(angle)), float(rng.uniform(0.0, 1.2 * reach)))
    rpy = tuple(float(x) for x in rng.uniform(-np.pi, np.pi, 3))
    return Obstacle(name, shape, size, xyz, rpy)


def _change(rng: np.random.Generator, kind: str, world: World, cs: ConfigurationSpace, reach: float, near):
    """A random change of ``kind``; ``near`` (3,) a point the robot's links reach, where an
    added or moved obstacle goes (so that it invalidates something)."""
    names = world.names
    spot = tuple(float(x) for x in np.asarray(near) + rng.uniform(-0.05, 0.05, 3))
    if kind == "add":
        return AddObstacle(Obstacle("added", "sphere", (float(rng.uniform(0.03, 0.12)),), spot))
    if kind == "move":
        return MoveObstacle(names[int(rng.integers(len(names)))], spot)
    if kind == "remove":
        return RemoveObstacle(names[int(rng.integers(len(names)))])
    i = int(rng.integers(cs.dim))
    lo, hi = float(cs.nominal_lower[i]), float(cs.nominal_upper[i])
    if kind == "lock":
        return LockJoint(cs.joint_names[i], float(rng.uniform(max(lo, -2.0), min(hi, 2.0))))
    a, b = np.sort(rng.uniform(lo, hi, 2))
    return LimitJoint(cs.joint_names[i], float(a), float(b))


def _verdicts(checker, Q, A, B, scopes=None):
    """States, motions at the resolution and midpoints: full, or as ``scopes`` say."""
    if scopes is None:
        return checker.are_valid(Q), checker.motions_valid(A, B), checker.midpoints_valid(A, B)
    sq, sm = scopes
    return (
        checker.are_valid_scoped(Q, sq),
        checker.motions_status_scoped(A, B, sm)[0],
        checker.midpoints_valid_scoped(A, B, sm),
    )


@pytest.mark.parametrize("robot_name", ["planar_3dof", "youbot", "pr2"])
@settings(max_examples=25, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31 - 1), kind=st.sampled_from(["add", "move", "remove", "lock", "limit"]))
def test_change_proportional_verdicts_equal_a_full_check_in_the_changed_world(robot_name, seed, kind):
    robot, cs0, reach = _robot(robot_name)
    rng = np.random.default_rng(seed)
    world0 = World.from_obstacles([_obstacle(rng, f"o{k}", reach) for k in range(int(rng.integers(1, 6)))])
    cs0 = cs0.copy()
    settings_ = CheckerSettings(resolution=0.1, allowed_samples=200)
    checker = CollisionChecker(robot, world0, cs0, settings_)
    # states and short motions about the home configuration (random PR2 states collide
    # with themselves), kept where valid in the world before the change
    home = np.clip(np.zeros(cs0.dim), cs0.lower, cs0.upper)
    Q = np.clip(home + rng.normal(0.0, 0.5, (80, cs0.dim)), cs0.lower, cs0.upper)
    A = np.clip(home + rng.normal(0.0, 0.5, (50, cs0.dim)), cs0.lower, cs0.upper)
    B = np.clip(A + rng.normal(0.0, 0.25, A.shape), cs0.lower, cs0.upper)
    _, Cw = robot.primitive_poses(cs0.to_robot(Q[:1]))
    change = _change(rng, kind, world0, cs0, reach, Cw[0, int(rng.integers(Cw.shape[1]))])
    if isinstance(change, LockJoint):  # half the items already hold the lock: it leaves them where they are
        i = cs0.index(change.joint)
        Q[::2, i] = A[::2, i] = B[::2, i] = change.value
    Q = Q[checker.are_valid(Q)]
    good = checker.motions_valid(A, B) & checker.midpoints_valid(A, B)
    A, B = A[good], B[good]
    ledger = ValidityLedger()
    record = record_of(checker)
    assert record is not None
    ledger.add_path(np.zeros((1, cs0.dim)), record, midpoints=True)  # the ledger's record 0
    world1, cs1, _ = apply_changes(world0, cs0, [change])
    checker.set_world(world1, changed_obstacles([change]))
    checker.cspace = cs1
    Q1, A1, B1 = cs1.constrain(Q), cs1.constrain(A), cs1.constrain(B)
    rec_q, rec_m = np.zeros(len(Q), dtype=np.int64), np.zeros(len(A), dtype=np.int64)
    scopes = (ledger.scope(checker, cs1, rec_q, Q), ledger.scope(checker, cs1, rec_m, A, B))
    if kind in ("add", "move", "remove"):  # nothing moves: every item is covered
        for n, s in zip((len(Q), len(A)), scopes):
            assert n == 0 or (s is not None and np.all(s.group >= 0))
    reference = CollisionChecker(robot, world1, cs1, settings_, allowed=checker.allowed)
    full = _verdicts(reference, Q1, A1, B1)
    # every scoped item through the subset check and the sweep, however small the batch
    with (
        mock.patch("mpv_planner.collision.scope.SCOPE_MIN_WORK", 0),
        mock.patch("mpv_planner.collision.motion.SCOPE_MIN_WORK", 0),
        mock.patch.object(
            SubsetValidity, "valid_against", autospec=True, side_effect=SubsetValidity.valid_against
        ) as sub,
    ):
        part = _verdicts(checker, Q1, A1, B1, scopes)
    if kind in ("add", "move") and len(Q):
        assert sub.called  # the covered items went through the subset check
    for what, f, p in zip(("states", "motions", "midpoints"), full, part):
        assert np.array_equal(f, p), f"{what} differ after {change}"


def test_a_motion_whose_swept_links_miss_the_obstacle_is_culled_and_one_through_it_is_not():
    robot, cs, _ = _robot("planar_3dof")
    checker = CollisionChecker(robot, World(), cs.copy(), CheckerSettings(resolution=0.05, allowed_samples=200))
    far = Obstacle("far", "box", (0.1, 0.1, 0.1), (5.0, 5.0, 0.0))
    checker.set_world(World.from_obstacles([far]))
    A = np.zeros((2, cs.dim))
    B = np.full((2, cs.dim), 0.3)
    slots = np.array([0], dtype=np.int64)
    assert checker.motion.subset.sweep_misses(A, cs.difference(A, B), slots).all()
    q = np.zeros(cs.dim)
    Rw, Cw = robot.primitive_poses(cs.to_robot(q[None]))
    near = Obstacle("near", "sphere", (0.05,), tuple(float(x) for x in Cw[0, -1]))
    checker.set_world(World.from_obstacles([near]))
    assert not checker.motion.subset.sweep_misses(A, cs.difference(A, B), slots).any()


def test_a_record_does_not_cover_a_checker_with_other_settings_or_held_joints():
    robot, cs, _ = _robot("youbot")
    checker = CollisionChecker(robot, World(), cs.copy(), CheckerSettings(resolution=0.1, allowed_samples=200))
    record = record_of(checker)
    from mpv_planner.collision.records import changed_slots

    assert changed_slots(record, checker) is not None
    other = CollisionChecker(robot, World(), cs.copy(), CheckerSettings(resolution=0.05), allowed=checker.allowed)
    assert changed_slots(record, other) is None
    padded = CollisionChecker(robot, World(), cs.copy(), CheckerSettings(resolution=0.1, padding=0.01))
    assert changed_slots(record, padded) is None


def test_incremental_must_be_a_bool_and_its_message_names_it():
    with pytest.raises(MpvError, match="incremental"):
        PlannerSettings.from_dict({"recovery": {"incremental": "yes"}})
    assert PlannerSettings.from_dict({"recovery": {"incremental": False}}).recovery.incremental is False


def _run(name: str, seed: int, incremental: bool):
    from mpv_planner.bench.scenario_run import run_scenario
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(name)
    s = sc.settings.replace(seed=seed)
    s = replace(s, recovery=replace(s.recovery, incremental=incremental))
    run = run_scenario(sc, seed=seed, settings=s, census=False)
    p = run.planner
    paths = [run.result.path]
    # again from unknown marks and the path followed before the change (as mpv bench --ab)
    p.roadmap.reset_marks(valid=False)
    p.reference = run.initial_path.copy()
    paths.append(p.recover(census=False).path)
    return paths


@pytest.mark.slow
@pytest.mark.parametrize("name", ["cluttered", "pick_and_place", "object_displacement", "pr2_stick_moved"])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_recovery_returns_the_same_path_with_the_change_proportional_pass_as_with_the_full_pass(name, seed):
    on, off = _run(name, seed, True), _run(name, seed, False)
    for a, b in zip(on, off):
        assert a.shape == b.shape and np.array_equal(a, b)
