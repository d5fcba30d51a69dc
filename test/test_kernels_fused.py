"""The fused check (:func:`kernels.check_batch`, :func:`kernels.check_serial`): forward
kinematics, lazy primitive poses and the broad phase in one pass per state, tests in a
learnt order, held links posed once. Its verdicts are compared with an independent
reference, brute-force FCL on every element of the URDF read again by yourdfpy (no
broad phase, no kernels), and with the unfused kernels (every pose computed first,
:func:`kernels.broad_phase`) or the checker's unfolded path."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from real_robots import ReferenceChecker, near_obstacles, real_robot, require_example_robot_data

from mpv_planner import kernels
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.changes import apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.resources import data_dir
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import World

BUNDLED = ("cluttered", "pick_and_place", "object_displacement")
"""Scenarios of the three bundled robots (planar arm, youBot, our PR2)."""
MESH = ("panda", "ur5", "pr2", "baxter")


def _scenario(name: str, changed: bool):
    """Checker and samples of a scenario, its changes applied (locks) when ``changed``."""
    if name.endswith("_locked") or name in ("ur5_range_cut", "pr2_displacement"):
        require_example_robot_data()
        name = str(data_dir("config") / f"{name}.yaml")
    sc = load_scenario(name)
    s = sc.setup()
    world, cs = s.world, s.cspace
    if changed:
        applied = apply_changes(s.world, s.cspace, list(sc.changes), s.start, None)
        world, cs = applied.world, applied.cspace
    return CollisionChecker(s.robot, world, cs, CheckerSettings(threads=1)), s


@pytest.fixture(scope="module", params=BUNDLED)
def bundled(request):
    return _scenario(request.param, changed=False)


@pytest.fixture(scope="module")
def mesh_checkers():
    out = {}
    for name in MESH:
        robot = real_robot(name)
        world = World.from_obstacles(near_obstacles(robot, 4, 5), frame=robot.root_link)
        out[name] = CollisionChecker(robot, world, ConfigurationSpace.from_robot(robot), CheckerSettings(threads=1))
    return out


def _unfused(checker: CollisionChecker, Qr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Broad-phase verdicts with every pose computed first: (colliding, left for FCL)."""
    RL, pL = checker.robot.fk_rp(Qr)
    Rw, Cw = checker.robot._primitive_poses_from(RL, pL)
    tables = checker.validity._tables()
    colliding, world, pairs, _ = kernels.broad_phase(
        RL, pL, Rw, Cw, np.ascontiguousarray(Qr), *tables, checker.validity._order
    )
    for_fcl = np.zeros(len(Qr), dtype=bool)
    for_fcl[np.concatenate([world[:, 0], pairs[:, 0]])] = True
    return colliding, for_fcl & ~colliding


def _assert_consistent(status: np.ndarray, colliding: np.ndarray, for_fcl: np.ndarray) -> None:
    free, hit, open_ = status == kernels.FREE, status == kernels.COLLIDING, status == kernels.UNDECIDED
    assert (free | hit | open_).all()
    assert not (colliding[free] | for_fcl[free]).any(), "fused calls free a state the unfused kernels do not"
    assert colliding[hit].all(), "fused finds a collision the unfused kernels do not"
    assert (colliding[open_] | for_fcl[open_]).all(), "fused leaves open a state the unfused kernels decide free"


def _fused_status(checker: CollisionChecker, Qr: np.ndarray, lanes: int = kernels.LANES) -> np.ndarray:
    status = np.empty(len(Qr), dtype=np.int8)
    hit_by = np.empty(len(Qr), dtype=np.int64)
    v = checker.validity
    kernels.check_serial(np.ascontiguousarray(Qr), *v._tables(), v._order, lanes, status, hit_by)
    assert ((hit_by >= 0) == (status == kernels.COLLIDING)).all(), "a collision names the test that found it"
    return status


def _assert_agrees_with_fcl(checker: CollisionChecker, Qr: np.ndarray, ref: ReferenceChecker) -> np.ndarray:
    """The fused kernel's verdicts against brute-force FCL: a state it calls free is free
    and one it calls colliding collides for FCL (an undecided one goes to FCL in the
    checker). Returns FCL's verdicts (True = colliding)."""
    checker.validity._refresh_static()
    status = _fused_status(checker, Qr)
    want = np.array([ref.colliding(q) for q in Qr])
    assert 0 < want.sum() < len(Qr), "the sample should mix free and colliding states"
    free, hit = status == kernels.FREE, status == kernels.COLLIDING
    assert not want[free].any(), f"fused calls colliding states free: {np.flatnonzero(free & want)[:10].tolist()}"
    assert want[hit].all(), f"fused calls free states colliding: {np.flatnonzero(hit & ~want)[:10].tolist()}"
    return want


@pytest.mark.parametrize("name", BUNDLED)
def test_fused_kernel_verdicts_agree_with_brute_force_fcl_on_the_bundled_robots(name):
    checker, s = _scenario(name, changed=False)
    ref = ReferenceChecker(checker.robot, list(checker.world), checker.allowed)
    rng = np.random.default_rng(7)
    cs = checker.cspace
    Q = np.vstack([cs.sample(rng, 150), np.clip(cs.interpolate(s.start, s.goal, rng.uniform(0, 1, 150)), *cs.bounds())])
    want = _assert_agrees_with_fcl(checker, cs.to_robot(Q), ref)
    # and the checker's final verdicts (FCL on what the kernel leaves open) are FCL's
    np.testing.assert_array_equal(checker.are_valid(Q), ~want)


@pytest.mark.slow
@pytest.mark.ci
@pytest.mark.parametrize("name", MESH)
def test_fused_kernel_verdicts_agree_with_brute_force_fcl_on_real_meshes(mesh_checkers, name):
    checker = mesh_checkers[name]
    robot = checker.robot
    ref = ReferenceChecker(robot, list(checker.world), checker.allowed)
    Qr = np.random.default_rng(23).uniform(robot.lower, robot.upper, size=(300, robot.dof))
    _assert_agrees_with_fcl(checker, Qr, ref)


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_fused_kernel_gives_the_unfused_verdicts_in_any_test_order(bundled, seed):
    checker, s = bundled
    rng = np.random.default_rng(seed)
    cs = checker.cspace
    Q = np.vstack([cs.sample(rng, 60), np.clip(cs.interpolate(s.start, s.goal, rng.uniform(0, 1, 60)), *cs.bounds())])
    Qr = cs.to_robot(Q)
    checker.validity._refresh_static()
    colliding, for_fcl = _unfused(checker, Qr)
    checker.validity._order[:] = rng.permutation(checker.validity._order.size)
    _assert_consistent(_fused_status(checker, Qr), colliding, for_fcl)
    # the final verdicts too (FCL on what the kernel leaves open), against every pose computed first
    tables = checker.validity._tables()
    np.testing.assert_array_equal(checker.are_valid(Q), ~checker.validity._with_fcl(Qr, tables) & cs.within_bounds(Q))


@pytest.mark.parametrize("name", MESH)
def test_fused_kernel_gives_the_unfused_verdicts_on_mesh_robots(mesh_checkers, name):
    checker = mesh_checkers[name]
    rng = np.random.default_rng(21)
    robot = checker.robot
    Qr = rng.uniform(robot.lower, robot.upper, size=(400, robot.dof))
    checker.validity._refresh_static()
    colliding, for_fcl = _unfused(checker, Qr)
    status = _fused_status(checker, Qr)
    _assert_consistent(status, colliding, for_fcl)
    assert len(np.unique(status)) >= 2, "the sample should mix verdicts"


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), lanes=st.integers(1, 40), size=st.integers(1, 90))
def test_block_checks_give_every_state_the_one_at_a_time_verdict_for_any_lane_count(bundled, seed, lanes, size):
    checker, s = bundled
    rng = np.random.default_rng(seed)
    cs = checker.cspace
    along = np.clip(cs.interpolate(s.start, s.goal, rng.uniform(0, 1, size)), *cs.bounds())
    Qr = cs.to_robot(rng.permutation(np.vstack([cs.sample(rng, size), along])))[:size]  # colliding and free mixed
    checker.validity._refresh_static()
    checker.validity._order[:] = rng.permutation(checker.validity._order.size)
    np.testing.assert_array_equal(_fused_status(checker, Qr, lanes), _fused_status(checker, Qr, 1))


def _locked_sample(name: str, seed: int, n: int) -> tuple[CollisionChecker, np.ndarray]:
    """A checker with the scenario's locks applied, and ``n`` uniform plus ``n`` start–goal
    states held to the locks and clipped to the bounds."""
    checker, s = _scenario(name, changed=True)
    cs = checker.cspace
    rng = np.random.default_rng(seed)
    Q = np.vstack([cs.sample(rng, n), cs.interpolate(s.start, s.goal, rng.uniform(0, 1, n))])
    checker.validity._refresh_static()
    assert checker.validity._held_link[1:].any(), "the locks should hold some link besides the root"
    return checker, np.clip(cs.constrain(Q), *cs.bounds())


@pytest.mark.parametrize("name", ["object_displacement", "baxter_arm_locked", "pr2_displacement"])
def test_block_checks_with_held_links_give_the_one_at_a_time_verdicts(name):
    checker, Q = _locked_sample(name, 33, 101)  # 202 states: a ragged last block
    Qr = checker.cspace.to_robot(Q)
    one = _fused_status(checker, Qr, 1)
    assert len(np.unique(one)) >= 2, "the sample should mix verdicts"
    for lanes in (2, 8, 32):
        np.testing.assert_array_equal(_fused_status(checker, Qr, lanes), one)


@pytest.mark.parametrize("name", ["object_displacement", "baxter_arm_locked", "pr2_displacement"])
def test_held_links_folded_into_the_static_world_give_the_unfolded_verdicts(name):
    checker, Q = _locked_sample(name, 31, 150)
    cs = checker.cspace
    folded = checker.are_valid(Q)
    everything = np.ones(len(checker.validity._lp_a), dtype=bool), np.ones(len(checker.validity._glinks), dtype=bool)
    unfolded = checker.validity._collision_free(Q, *everything) & cs.within_bounds(Q)
    np.testing.assert_array_equal(folded, unfolded)
    assert 0 < folded.sum() < len(Q), "the sample should mix valid and invalid states"


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_single_state_checks_give_the_batch_verdicts(bundled, seed):
    checker, s = bundled
    cs = checker.cspace
    rng = np.random.default_rng(seed)
    Q = cs.sample(rng, 40)
    Q[::7] += rng.normal(0, 1.0, Q[::7].shape)  # some outside the bounds
    assert [checker.is_valid(q) for q in Q] == checker.are_valid(Q).tolist()


def test_single_state_checks_give_the_batch_verdicts_with_held_links():
    checker, s = _scenario("object_displacement", changed=True)
    cs = checker.cspace
    Q = cs.constrain(cs.sample(np.random.default_rng(4), 60))
    assert [checker.is_valid(q) for q in Q] == checker.are_valid(Q).tolist()
    assert checker.validity._held_link.any()


def test_tests_that_collide_most_often_are_ordered_first():
    checker, _ = _scenario("object_displacement", changed=False)
    checker.are_valid(checker.cspace.sample(np.random.default_rng(5), 3000))
    hits = checker.validity._hits[checker.validity._order]
    assert hits.sum() > 0
    assert (np.diff(hits) <= 0).all(), "tests should be sorted by their collision counts, most first"


def test_single_state_checks_refuse_non_finite_and_wrongly_sized_configurations():
    from mpv_planner.errors import ConfigurationError

    checker, s = _scenario("pick_and_place", changed=False)
    q = s.start.copy()
    q[1] = np.nan
    with pytest.raises(ConfigurationError, match="finite"):
        checker.is_valid(q)
    with pytest.raises(ConfigurationError, match="values"):
        checker.is_valid(s.start[:-1])
    assert checker.is_valid(s.start) == bool(checker.are_valid(s.start[None])[0])


def test_single_state_checks_follow_changes_of_the_cspace_and_the_world():
    """check_one reads copies of the tables (packed once per change): each change of
    locks, ranges or obstacles, and each re-sorted test order, must reach it."""
    from mpv_planner.model.world import Obstacle

    checker, s = _scenario("pick_and_place", changed=False)
    cs = checker.cspace
    rng = np.random.default_rng(11)
    Q = cs.sample(rng, 300)  # more than one re-sort of the test order
    assert [checker.is_valid(q) for q in Q] == checker.are_valid(Q).tolist()
    joint = cs.joint_names[1]
    cs.lock(joint, float(s.start[1]))
    Ql = cs.constrain(cs.sample(rng, 60))
    assert [checker.is_valid(q) for q in Ql] == checker.are_valid(Ql).tolist()
    assert not checker.is_valid(Q[0] + (cs.upper - cs.lower))  # outside the new bounds
    cs.clear(joint)
    lo, hi = cs.lower[2], cs.upper[2]
    cs.limit(cs.joint_names[2], lo, (lo + hi) / 2)
    assert [checker.is_valid(q) for q in Q] == checker.are_valid(Q).tolist()
    before = [checker.is_valid(q) for q in Q]
    world = checker.world
    world.add(Obstacle(name="slab", shape="box", size=(3.0, 3.0, 0.05), xyz=(0.0, 0.0, 0.4)))
    checker.set_world(world, changed=["slab"])
    after = [checker.is_valid(q) for q in Q]
    assert after == checker.are_valid(Q).tolist()
    assert after != before, "the slab should make some states invalid"


def test_packing_names_a_missing_slot_and_an_argument_of_the_wrong_shape():
    from mpv_planner.errors import MpvError

    names = [slot.split()[1] for slot in kernels.SLOTS]
    values = {n: np.zeros(1) for n in names}
    with pytest.raises(MpvError, match=r"missing \['margin'\]"):
        kernels.pack({n: v for n, v in values.items() if n != "margin"})
    with pytest.raises(MpvError, match="parent has 2 dimensions, 1 expected"):
        kernels.pack({**values, "parent": np.zeros((2, 2))})


def test_unpacked_tables_are_the_packed_values_slot_by_slot(bundled):
    """The compiled unpacking reads each slot from its own place (the slot indices of
    :func:`kernels.layout.unpack` are written out by hand)."""
    from mpv_planner.kernels.layout import MODEL_FIELDS, SCENE_FIELDS, unpack

    checker, _ = bundled
    v = checker.validity
    v._refresh_static()
    packed = v._tables()
    model, scene = unpack(*packed)
    fb, ib, bb, meta = packed
    for k, name in enumerate(MODEL_FIELDS + SCENE_FIELDS):
        got = getattr(model, name) if name in MODEL_FIELDS else getattr(scene, name)
        kind, ndim = kernels.SLOTS[k][0], int(kernels.SLOTS[k][1])
        buf = {"f": fb, "i": ib, "b": bb}[kind]
        shape = tuple(meta[k, 1 : 1 + ndim])
        want = buf[meta[k, 0] : meta[k, 0] + int(np.prod(shape))].reshape(shape)
        np.testing.assert_array_equal(np.asarray(got), want, err_msg=name)
    np.testing.assert_array_equal(model.glink_r, v._glink_r)
    np.testing.assert_array_equal(scene.obs_c, v._obs_c)
    assert scene.margin == 1e-9 and scene.sat_margin == 1e-6
