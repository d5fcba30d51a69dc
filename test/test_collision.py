from dataclasses import replace

import fcl
import numpy as np
import pytest

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.geometry import shape_geometry
from mpv_planner.collision.motion import _coarse_to_fine
from mpv_planner.errors import ConfigurationError, MpvError
from mpv_planner.model.changes import apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import Obstacle, World


def _brute_force_valid(checker: CollisionChecker, q: np.ndarray) -> bool:
    """One FCL query per primitive pair, fresh objects, no broad phase."""
    cs, robot = checker.cspace, checker.robot
    if not cs.within_bounds(q):
        return False
    R, C = robot.primitive_poses(cs.to_robot(q[None]))
    objs = [
        fcl.CollisionObject(shape_geometry(p.shape, p.size), fcl.Transform(R[0, i], C[0, i]))
        for i, p in enumerate(robot.primitives)
    ]
    for o in checker.world:
        ob = fcl.CollisionObject(shape_geometry(o.shape, o.size), fcl.Transform(o.rotation, np.asarray(o.xyz)))
        for po in objs:
            if fcl.collide(po, ob, fcl.CollisionRequest(), fcl.CollisionResult()) > 0:
                return False
    for a, b in checker.self_pairs:
        if fcl.collide(objs[a], objs[b], fcl.CollisionRequest(), fcl.CollisionResult()) > 0:
            return False
    return True


@pytest.fixture(scope="module", params=["cluttered", "pick_and_place", "object_displacement"])
def scenario_checker(request):
    sc = load_scenario(request.param)
    st = sc.setup()
    # two threads whatever the machine, so that the brute-force comparisons cover the
    # threaded batches (test_threaded_batches_give_the_single_threaded_verdicts covers one)
    settings = replace(sc.settings.collision, threads=2)
    return CollisionChecker(st.robot, st.world, st.cspace, settings), st


def test_are_valid_agrees_with_brute_force_fcl_on_random_configurations(scenario_checker):
    checker, st = scenario_checker
    rng = np.random.default_rng(11)
    cs = checker.cspace
    # half uniform, half near the start/goal segment so both verdicts are well represented
    Q = np.vstack(
        [
            cs.sample(rng, 150),
            cs.interpolate(st.start, st.goal, rng.uniform(0, 1, 150)) + rng.normal(0, 0.05, (150, cs.dim)),
        ]
    )
    Q = np.clip(Q, *cs.bounds())
    fast = checker.are_valid(Q)
    slow = np.array([_brute_force_valid(checker, q) for q in Q])
    np.testing.assert_array_equal(fast, slow)
    assert 0 < fast.sum() < len(Q), "the sample should contain valid and invalid states"


@pytest.mark.parametrize("name", ["cluttered", "pick_and_place", "object_displacement"])
def test_checks_skipped_after_a_lock_leave_every_verdict_as_brute_force_fcl(name):
    # the scenario's changes lock joints: pairs and links held rigid are checked once
    # and skipped from then on, which must not change a single verdict
    sc = load_scenario(name)
    st = sc.setup()
    applied = apply_changes(st.world, st.cspace, list(sc.changes), st.start, None)
    changed = CollisionChecker(st.robot, applied.world, applied.cspace, sc.settings.collision)
    rng = np.random.default_rng(12)
    cs = changed.cspace
    Q = cs.constrain(
        np.vstack(
            [
                cs.sample(rng, 100),
                cs.interpolate(st.start, st.goal, rng.uniform(0, 1, 100)) + rng.normal(0, 0.05, (100, cs.dim)),
            ]
        )
    )
    Q = np.clip(Q, *cs.bounds())
    fast = changed.are_valid(Q)
    slow = np.array([_brute_force_valid(changed, q) for q in Q])
    np.testing.assert_array_equal(fast, slow)
    assert 0 < fast.sum() < len(Q)
    if name == "object_displacement":
        assert not changed.validity._lp_active.all(), "the held left arm's internal pairs should be skipped"


def test_threaded_batches_give_the_single_threaded_verdicts(scenario_checker):
    checker, st = scenario_checker
    cs = checker.cspace
    one = CollisionChecker(
        st.robot, checker.world, cs, CheckerSettings(resolution=checker.resolution, threads=1), allowed=checker.allowed
    )
    three = CollisionChecker(
        st.robot, checker.world, cs, CheckerSettings(resolution=checker.resolution, threads=3), allowed=checker.allowed
    )
    rng = np.random.default_rng(21)
    Q = np.clip(
        np.vstack(
            [
                cs.sample(rng, 850),
                cs.interpolate(st.start, st.goal, rng.uniform(0, 1, 850)) + rng.normal(0, 0.05, (850, cs.dim)),
            ]
        ),
        *cs.bounds(),
    )
    Q = Q[rng.permutation(len(Q))]
    start = 0
    # below, at and above the threaded batch size of each robot (16 states and 4096
    # primitive-states: the PR2 from 16 states, the youBot from 98, the planar arm from 1024)
    for size in (1, 15, 16, 17, 33, 118, 400, 1100):
        part = Q[start : start + size]
        start += size
        np.testing.assert_array_equal(three.are_valid(part), one.are_valid(part))
    assert three.stats.states == one.stats.states == len(Q)
    # the states only FCL decides reach FCL either way, pair for pair
    assert three.stats.narrow == one.stats.narrow


def test_threaded_checks_launched_from_two_python_threads_at_once_agree_with_serial_ones():
    # two checkers (a checker is used by one thread at a time: the node serialises its
    # planner) whose threaded batches run at the same time, as a ranking worker's and
    # an embedding program's would
    from concurrent.futures import ThreadPoolExecutor

    st = load_scenario("object_displacement").setup()
    cs = st.cspace
    serial = CollisionChecker(st.robot, st.world, cs, CheckerSettings(threads=1))
    threaded = [
        CollisionChecker(st.robot, st.world, cs, CheckerSettings(threads=2), allowed=serial.allowed) for _ in range(2)
    ]
    rng = np.random.default_rng(31)
    batches = [
        np.clip(
            cs.interpolate(st.start, st.goal, rng.uniform(0, 1, 200)) + rng.normal(0, 0.1, (200, cs.dim)), *cs.bounds()
        )
        for _ in range(8)
    ]
    expected = [serial.are_valid(Q) for Q in batches]

    def check(i: int) -> list[np.ndarray]:
        return [threaded[i].are_valid(Q) for Q in batches[i::2]]

    with ThreadPoolExecutor(2) as pool:
        got = list(pool.map(check, range(2)))
    for i in range(2):
        for a, b in zip(got[i], expected[i::2]):
            np.testing.assert_array_equal(a, b)


def test_parallel_launches_are_serialised_only_under_numba_workqueue_layer(monkeypatch):
    from mpv_planner.collision import validity as collision

    seen = []

    def kernel(x):
        seen.append(collision._LAUNCH_LOCK.locked())
        return x + 1

    for layer, serialise in (("workqueue", True), ("omp", False)):
        monkeypatch.setattr(collision, "_SERIALIZE_LAUNCHES", None)
        monkeypatch.setattr(collision.numba, "threading_layer", lambda layer=layer: layer)
        seen.clear()
        assert collision._parallel(kernel, 1) == 2 and collision._parallel(kernel, 2) == 3
        assert collision._SERIALIZE_LAUNCHES is serialise
        # the first launch always holds the lock (the layer is unknown before it)
        assert seen == [True, serialise]


def test_negative_or_non_integer_thread_counts_are_refused():
    for bad in (-1, 1.5, True, "2"):
        with pytest.raises(MpvError, match="threads"):
            CheckerSettings(threads=bad)


def test_lane_counts_outside_one_to_the_maximum_are_refused_naming_the_value():
    for bad in (0, -3, 65, 2.0, True, "8"):
        with pytest.raises(MpvError, match=f"lanes must be an integer from 1 to 64.*got {bad!r}"):
            CheckerSettings(lanes=bad)
    assert CheckerSettings(lanes=1).lanes == 1 and CheckerSettings(lanes=64).lanes == 64


def test_is_valid_matches_batched_verdicts(scenario_checker):
    checker, _ = scenario_checker
    Q = checker.cspace.sample(np.random.default_rng(3), 20)
    assert [checker.is_valid(q) for q in Q] == checker.are_valid(Q).tolist()


def _planar_checker(obstacles, resolution=0.01):
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot)
    return CollisionChecker(
        robot, World.from_obstacles(obstacles, frame=robot.root_link), cs, CheckerSettings(resolution=resolution)
    )


def test_motion_valid_catches_a_thin_obstacle_between_two_valid_states():
    # a 1 cm wall on the +y side; the arm swings from +x to -x through it
    wall = Obstacle("wall", "box", (0.01, 0.2, 1.0), (0.0, 0.9, 0.3))
    checker = _planar_checker([wall], resolution=0.005)
    a = np.array([0.0, 0.0, 0.0])
    b = np.array([3.1, 0.0, 0.0])
    assert checker.is_valid(a) and checker.is_valid(b)
    assert not checker.motion_valid(a, b)
    assert not checker.motions_valid(a[None], b[None])[0]
    # going the other way round (through -y) is free
    assert checker.motion_valid(a, np.array([-1.0, 0.0, 0.0]))


def test_motions_valid_matches_single_motion_checks():
    checker = _planar_checker([Obstacle("p", "cylinder", (0.1, 1.0), (0.6, 0.3, 0.3))])
    rng = np.random.default_rng(5)
    A = checker.cspace.sample(rng, 30)
    B = checker.cspace.sample(rng, 30)
    assert checker.motions_valid(A, B).tolist() == [checker.motion_valid(a, b) for a, b in zip(A, B)]


def test_batched_coarse_to_fine_motions_agree_with_checking_every_state():
    # long and short motions mixed, so several rounds run and some motions stop early
    checker = _planar_checker(
        [
            Obstacle("p", "cylinder", (0.1, 1.0), (0.6, 0.3, 0.3)),
            Obstacle("q", "box", (0.05, 0.5, 1.0), (-0.5, 0.5, 0.3)),
        ],
        resolution=0.01,
    )
    rng = np.random.default_rng(11)
    A = checker.cspace.sample(rng, 80)
    B = np.where(rng.random((80, 1)) < 0.5, A + rng.normal(0, 0.05, A.shape), checker.cspace.sample(rng, 80))
    B = np.clip(B, checker.cspace.lower, checker.cspace.upper)
    brute = [bool(checker.are_valid(checker.motion_states(a, b)).all()) for a, b in zip(A, B)]
    assert checker.motions_valid(A, B).tolist() == brute


def _random_motions_past_a_post(seed: int, n: int):
    """A planar checker with one post, n random motions and their full-check verdicts
    (some valid, some not)."""
    checker = _planar_checker([Obstacle("p", "cylinder", (0.1, 1.0), (0.6, 0.3, 0.3))], resolution=0.01)
    rng = np.random.default_rng(seed)
    A = checker.cspace.sample(rng, n)
    B = checker.cspace.sample(rng, n)
    truth = checker.motions_valid(A, B)
    assert not truth.all() and truth.any()
    return checker, A, B, truth


def test_stopping_at_the_first_invalid_motion_leaves_the_rest_undecided_never_wrong():
    checker, A, B, truth = _random_motions_past_a_post(13, 40)
    n0 = checker.stats.states
    valid, decided = checker.motions_status(A, B, stop_at_first_invalid=True)
    n1 = checker.stats.states
    full = checker.motions_status(A, B)
    assert (n1 - n0) < checker.stats.states - n1, "stopping early checks fewer states"
    assert not decided.all() and (decided & ~valid).any()
    np.testing.assert_array_equal(valid[decided], truth[decided])
    assert not valid[~decided].any()
    assert full[1].all() and full[0].tolist() == truth.tolist()


def test_resumed_motion_checks_agree_with_full_checks_and_skip_verified_states():
    checker, A, B, truth = _random_motions_past_a_post(14, 60)

    def decide_all(resume: bool) -> tuple[np.ndarray, int]:
        verdict = np.zeros(len(A), dtype=bool)
        open_ = np.ones(len(A), dtype=bool)
        verified = np.zeros(len(A), dtype=np.int64)
        n0 = checker.stats.states
        while open_.any():  # a lazy search asks again about what it left unfinished
            idx = np.flatnonzero(open_)
            progress = verified[idx]
            ok, decided = checker.motions_status(
                A[idx], B[idx], stop_at_first_invalid=True, verified=progress if resume else None
            )
            verified[idx] = progress
            verdict[idx[decided]] = ok[decided]
            open_[idx[decided]] = False
        return verdict, checker.stats.states - n0

    resumed, n_resumed = decide_all(resume=True)
    restarted, n_restarted = decide_all(resume=False)
    assert resumed.tolist() == truth.tolist() == restarted.tolist()
    assert n_resumed < n_restarted


def test_fully_verified_motions_are_valid_without_a_check():
    checker = _planar_checker([Obstacle("p", "cylinder", (0.1, 1.0), (0.6, 0.3, 0.3))], resolution=0.01)
    A, B = np.zeros((1, 3)), np.full((1, 3), 0.5)
    n0 = checker.stats.states
    ok, decided = checker.motions_status(A, B, ends_known_valid=True, verified=np.array([10**6]))
    assert ok.all() and decided.all() and checker.stats.states == n0


def test_progress_of_the_wrong_shape_is_refused():
    checker = _planar_checker([])
    with pytest.raises(ConfigurationError, match="verified"):
        checker.motions_status(np.zeros((2, 3)), np.ones((2, 3)), verified=np.zeros(3, dtype=np.int64))


def test_motions_with_known_valid_ends_skip_the_end_checks_only():
    checker = _planar_checker([Obstacle("p", "cylinder", (0.1, 1.0), (0.6, 0.3, 0.3))], resolution=0.01)
    rng = np.random.default_rng(12)
    Q = checker.cspace.sample(rng, 200)
    Q = Q[checker.are_valid(Q)][:40]
    A, B = Q[:20], Q[20:40]
    n0 = checker.stats.states
    full = checker.motions_valid(A, B)
    n1 = checker.stats.states
    skipped = checker.motions_valid(A, B, ends_known_valid=True)
    n2 = checker.stats.states
    assert skipped.tolist() == full.tolist()
    assert n2 - n1 < n1 - n0


def test_locked_joint_out_of_its_lock_value_is_invalid():
    checker = _planar_checker([])
    checker.cspace.lock("joint2", 0.5)
    assert checker.is_valid(np.array([0.0, 0.5, 0.0]))
    assert not checker.is_valid(np.array([0.0, 0.4, 0.0]))


def test_restricted_range_makes_outside_configurations_invalid():
    checker = _planar_checker([])
    checker.cspace.limit("joint3", -0.5, 0.5)
    assert not checker.is_valid(np.array([0.0, 0.0, 1.0]))
    assert checker.is_valid(np.array([0.0, 0.0, 0.4]))


def test_clearance_is_the_exact_distance_and_zero_in_collision():
    box = Obstacle("b", "box", (0.2, 0.2, 1.0), (1.6, 0.0, 0.1))
    checker = _planar_checker([box])
    q = np.zeros(3)  # links along +x up to x = 1.2, width 0.06
    d = checker.clearance(q)
    assert d == pytest.approx(1.5 - 1.2, abs=1e-6)
    assert checker.clearance(np.zeros(3)) > 0
    hit = _planar_checker([Obstacle("b", "box", (0.2, 0.2, 1.0), (1.0, 0.0, 0.1))])
    assert hit.clearance(q) == 0.0
    assert np.isinf(_planar_checker([]).clearance(q))


def test_clearances_agree_with_brute_force_fcl_distance():
    obs = [
        Obstacle("b", "box", (0.2, 0.3, 1.0), (0.9, 0.5, 0.1), (0, 0, 0.4)),
        Obstacle("c", "cylinder", (0.1, 1.0), (-0.7, 0.4, 0.2)),
        Obstacle("s", "sphere", (0.15,), (0.2, -0.9, 0.1)),
    ]
    checker = _planar_checker(obs)
    rng = np.random.default_rng(2)
    Q = checker.cspace.sample(rng, 40)
    fast = checker.clearances(Q)
    robot = checker.robot
    for q, f in zip(Q, fast):
        R, C = robot.primitive_poses(q[None])
        best = np.inf
        for i, p in enumerate(robot.primitives):
            po = fcl.CollisionObject(shape_geometry(p.shape, p.size), fcl.Transform(R[0, i], C[0, i]))
            for o in obs:
                ob = fcl.CollisionObject(shape_geometry(o.shape, o.size), fcl.Transform(o.rotation, np.asarray(o.xyz)))
                best = min(best, max(fcl.distance(po, ob, fcl.DistanceRequest(), fcl.DistanceResult()), 0.0))
        assert f == pytest.approx(best, abs=1e-6)


def test_checker_counts_the_states_it_checks():
    checker = _planar_checker([])
    checker.are_valid(np.zeros((7, 3)))
    assert checker.stats.states == 7
    checker.stats.reset()
    assert checker.stats.states == 0


def test_wrong_shape_raises_configuration_error():
    checker = _planar_checker([])
    with pytest.raises(ConfigurationError):
        checker.are_valid(np.zeros((2, 4)))


def test_coarse_to_fine_visits_every_state_once_endpoints_first():
    for n in range(1, 40):
        order = _coarse_to_fine(n)
        assert sorted(order.tolist()) == list(range(n))
        if n >= 2:
            assert set(order[:2].tolist()) == {0, n - 1}


def test_checkers_of_one_robot_share_its_tables_and_allowed_pairs_change_them():
    st = load_scenario("pick_and_place").setup()
    a = CollisionChecker(st.robot, st.world, st.cspace)
    b = CollisionChecker(
        st.robot, World.from_obstacles([], frame=st.robot.root_link), st.cspace.copy(), allowed=a.allowed
    )
    va, vb = a.validity, b.validity
    assert vb._lp_a is va._lp_a and vb._glink_prims is va._glink_prims  # built once per robot
    dropped = next(p for p in sorted(a.allowed) if p not in st.robot.adjacent_links)
    c = CollisionChecker(st.robot, st.world, st.cspace, allowed=a.allowed - {dropped})
    pairs = set(zip(c.validity._lp_a.tolist(), c.validity._lp_b.tolist()))
    assert dropped in pairs and pairs - {dropped} == set(zip(a.validity._lp_a.tolist(), a.validity._lp_b.tolist()))


def test_motions_that_pass_at_r_and_their_midpoints_pass_a_recheck_at_half_the_resolution():
    # thin posts and motions whose length is not a whole number of half-steps: the states
    # a checker of half the resolution visits are then not the midpoints
    posts = [Obstacle(f"post{i}", "cylinder", (0.01, 0.6), (x, y, 0.3)) for i, (x, y) in enumerate(_POSTS)]
    resolution = 0.13
    chk = _planar_checker(posts, resolution=resolution)
    half = _planar_checker(posts, resolution=resolution / 2)
    rng = np.random.default_rng(7)
    A = rng.uniform(-3.0, 3.0, (6000, 3))
    B = A + rng.uniform(-0.6, 0.6, (6000, 3))
    passed = chk.motions_valid(A, B) & chk.midpoints_valid(A, B)
    assert passed.sum() > 1000
    assert all(half.motion_valid(a, b) for a, b in zip(A[passed], B[passed]))


_POSTS = ((0.45, 0.3), (-0.3, 0.5), (0.2, -0.55), (0.6, -0.1), (0.0, 0.7), (-0.5, -0.4), (0.75, 0.45))
