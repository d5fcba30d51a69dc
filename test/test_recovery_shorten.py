"""The chosen path shortened before it is returned: valid at the guarantee, no longer,
at most one resolution step farther from the reference; roadmap paths get the whole rank-time chain; the
shortening metric weighs slow joints."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from planar_pillars import GOAL, PILLARS, START, ranked_planner

from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import MpvError
from mpv_planner.model.changes import AddObstacle
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import Obstacle, World
from mpv_planner.planning.distances import path_deviation
from mpv_planner.planning.path_metric import PathMetric, path_metric, time_weights
from mpv_planner.planning.recovery import Stages, recover
from mpv_planner.planning.recovery.kept import KeptStage
from mpv_planner.planning.recovery.repaired import RepairedStage
from mpv_planner.planning.recovery.shortcut import ShortcutStage
from mpv_planner.planning.recovery.shorten import ShortenStage
from mpv_planner.planning.shortcuts import partial_shortcuts, smooth, straighten_joints


@pytest.fixture(scope="module")
def robot():
    return RobotModel.from_name("planar_3dof")


def _planner(robot, shorten=True):
    p = ranked_planner(robot, recovery={"shorten": shorten})
    cs = p.cspace
    top = p.initial_path()
    tip = robot.fk_rp(cs.to_robot(top[len(top) // 2][None]))[1][0, robot.link_index("tool_link")]
    p.apply(AddObstacle(Obstacle("new", "cylinder", (0.06, 0.6), (tip[0], tip[1], 0.3))))
    return p


def _half(p):
    """A checker built anew at half the planner's resolution (nothing shared but the robot)."""
    return CollisionChecker(
        p.robot, p.world.copy(), p.cspace.copy(), CheckerSettings(resolution=p.checker.resolution / 2)
    )


def test_a_shortened_recovery_is_valid_no_longer_within_r_of_the_deviation_and_has_no_more_vertices(robot):
    off = _planner(robot, shorten=False).recover(census=False)
    p = _planner(robot)
    on = p.recover(census=False)
    assert off.success and on.success and off.method == on.method != "kept"
    assert off.shorten_time_s == 0.0
    assert _half(p).path_valid(on.path)
    np.testing.assert_array_equal(on.path[[0, -1]], off.path[[0, -1]])
    assert on.cost <= off.cost + 1e-9
    assert on.deviation <= off.deviation + p.checker.resolution
    assert on.deviation == pytest.approx(path_deviation(p.cspace, on.path, on.reference, p.checker.resolution))
    assert len(on.path) <= len(off.path)
    assert on.nodes == len(on.path)  # reconfigurations are counted on the returned polyline


def test_a_repaired_roadmap_path_is_shortened_by_the_rank_time_chain(robot):
    p = _planner(robot)
    s = p.settings.recovery
    args = (p.roadmap, p.ranked_set, p.checker, START, GOAL)
    only = (KeptStage(), (RepairedStage(),), None)
    raw = recover(*args, replace(s, shorten=False), None, seed=1, stages=Stages(*only, ShortenStage(), ShortcutStage()))
    p.roadmap.reset_marks()
    short = recover(*args, s, None, seed=1, stages=Stages(*only, ShortenStage(), ShortcutStage()))
    assert raw.method == short.method == "repaired"
    assert short.cost < raw.cost
    assert short.deviation <= raw.deviation + p.checker.resolution
    assert _half(p).path_valid(short.path)


def test_shorten_settings_are_validated_by_name():
    assert PlannerSettings().recovery.shorten is True
    assert PlannerSettings().ranking.shorten_metric == "length"
    with pytest.raises(MpvError, match="shorten"):
        PlannerSettings.from_dict({"recovery": {"shorten": "yes"}})
    with pytest.raises(MpvError, match=r"shorten_metric must be one of time, length, got 'fast'"):
        PlannerSettings.from_dict({"ranking": {"shorten_metric": "fast"}})


def test_the_time_metric_weighs_each_joint_by_its_inverse_velocity_limit():
    w = time_weights(np.array([2.0, 0.5, 0.0, np.inf]))
    np.testing.assert_allclose(w, [0.5, 2.0, 1.25, 1.25])  # unset limits weigh as the median
    pr2 = RobotModel.from_name("pr2")
    cs = ConfigurationSpace.from_robot(pr2)
    m = path_metric("time", pr2, cs)
    torso = list(cs.joint_names).index("torso_lift_joint")
    a, b = np.zeros(cs.dim), np.zeros(cs.dim)
    b[torso] = 0.013  # one second of the torso at its URDF limit
    assert float(m.segments(a, b)) == pytest.approx(1.0)
    with pytest.raises(MpvError, match="shortening metric must be one of time, length, got 'fast'"):
        path_metric("fast", pr2, cs)
    with pytest.raises(MpvError, match="metric weights must be"):
        PathMetric(cs, np.ones(cs.dim + 1))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_the_time_metric_is_a_norm_of_the_joint_differences(seed):
    rng = np.random.default_rng(seed)
    cs = ConfigurationSpace.from_robot(RobotModel.from_name("planar_3dof"))
    m = PathMetric(cs, rng.uniform(0.0, 5.0, cs.dim), "time")
    a, b, c = rng.uniform(-2, 2, (3, cs.dim))
    assert m.segments(a, c) <= m.segments(a, b) + m.segments(b, c) + 1e-9
    assert m.segments(a, b) == pytest.approx(m.segments(b, a))
    assert m.segments(a, a) == 0.0


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_passes_in_the_time_metric_never_lengthen_the_path_in_it(robot, seed):
    p = _planner(robot, shorten=False)
    path = p.roadmap_paths()[0]  # the raw roadmap path, valid before the change
    cs = ConfigurationSpace.from_robot(robot)
    chk = CollisionChecker(robot, World.from_obstacles(PILLARS, frame=robot.root_link), cs, CheckerSettings(0.02))
    m = PathMetric(cs, np.array([1.0, 4.0, 0.25]), "time")
    P = partial_shortcuts(path, chk, np.random.default_rng(seed), metric=m)
    Q = smooth(P, chk, metric=m)
    assert m.length(P) < m.length(path) and m.length(Q) <= m.length(P) + 1e-9
    np.testing.assert_array_equal(Q[[0, -1]], path[[0, -1]])
    assert chk.are_valid(Q).all()


@pytest.fixture(scope="module")
def pr2_free():
    pr2 = RobotModel.from_name("pr2")
    cs = ConfigurationSpace.from_robot(pr2)
    return CollisionChecker(pr2, World.from_obstacles([], frame=pr2.root_link), cs, CheckerSettings(0.1))


def _valid_walk(chk, rng, torso, k=6):
    """A path of valid states whose torso goes up and down through ``torso``, each motion valid."""
    cs = chk.cspace
    lo, hi = cs.bounds()
    t = list(cs.joint_names).index("torso_lift_joint")
    base = np.clip(np.zeros(cs.dim), lo, hi)
    while True:
        P = np.array([np.clip(base + rng.normal(0.0, 0.15, cs.dim), lo, hi) for _ in range(k)])
        P[:, t] = torso
        if chk.are_valid(P).all() and chk.path_valid(P) and chk.midpoints_valid(P[:-1], P[1:]).all():
            return P, t


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_straightened_slow_joints_keep_the_path_valid_no_longer_and_take_out_the_torso_back_and_forth(pr2_free, seed):
    rng = np.random.default_rng(seed)
    chk = pr2_free
    P, t = _valid_walk(chk, rng, np.array([0.05, 0.2, 0.08, 0.25, 0.1, 0.12]))
    S = straighten_joints(P, chk)
    cs = chk.cspace
    assert S.shape == P.shape
    np.testing.assert_array_equal(S[[0, -1]], P[[0, -1]])
    assert chk.are_valid(S).all() and chk.path_valid(S) and chk.midpoints_valid(S[:-1], S[1:]).all()
    assert cs.path_length(S) <= cs.path_length(P) + 1e-9
    slow = path_metric("time", chk.robot, cs)
    assert slow.length(S) <= slow.length(P) + 1e-9
    travel = lambda X: float(np.abs(np.diff(X[:, t])).sum())  # noqa: E731
    assert travel(S) < travel(P)
    others = [i for i in range(cs.dim) if i != t]
    np.testing.assert_array_equal(S[:, others], P[:, others])  # only the torso moved


def _shorten_runs(p, refuse_first: bool):
    """Recover ``p`` recording each shortening run's checker (certified or not) and,
    with ``refuse_first``, the gate refusing every version of the first run."""
    from unittest import mock

    from mpv_planner.planning.recovery.gate import Gate

    runs: list[tuple[bool, tuple]] = []
    real_run, real_first = ShortenStage.run, Gate.first

    def run(self, ctx, found):
        out = real_run(self, ctx, found)
        runs.append((ctx.checker.motion.certified, out.candidates))
        return out

    def first(self, ctx, candidates):
        if refuse_first and len(runs) == 1 and candidates and candidates is runs[0][1]:
            self.rejected.extend(c.name for c in candidates)
            return (), list(candidates)
        return real_first(self, ctx, candidates)

    with mock.patch.object(ShortenStage, "run", run), mock.patch.object(Gate, "first", first):
        return p.recover(census=False), runs


def test_the_shortening_samples_and_the_gate_certifies_its_path(robot):
    result, runs = _shorten_runs(_planner(robot), refuse_first=False)
    assert result.success and result.proof == "certified"
    assert [certified for certified, _ in runs] == [False]
    assert runs[0][1] and np.array_equal(result.path, runs[0][1][0].path)


def test_a_shortened_path_the_gate_refuses_is_shortened_again_with_every_motion_certified(robot):
    result, runs = _shorten_runs(_planner(robot), refuse_first=True)
    assert [certified for certified, _ in runs] == [False, True]
    assert result.success and result.proof == "certified"
    again = runs[1][1]
    if again:
        assert np.array_equal(result.path, again[0].path)
    assert "local" in result.gate_rejected
