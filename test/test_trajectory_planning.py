"""Blended, validated trajectories on the planar arm: executed curve valid, limits kept,
controller interpolation inside the checked tube, splice start, near time-optimal."""

from __future__ import annotations

import argparse

import numpy as np
import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st
from toy_arm import make_checker, toy_robot

from mpv_planner.errors import MpvError, TrajectoryError
from mpv_planner.planning.blends import blend_corners, executed_polyline
from mpv_planner.planning.trajectory import TimingLimits, time_parameterize
from mpv_planner.planning.trajectory_planning import (
    TrajectorySettings,
    plan_trajectory,
    splice_path,
    validated_geometry,
)
from mpv_planner.planning.trajectory_samples import INTERPOLATION_TOLERANCE, interpolate

ROBOT = toy_robot()
CHECKER = make_checker(ROBOT)
CS = CHECKER.cspace
LIMITS = TimingLimits([1.0, 0.8, 1.2], [2.0, 1.5, 2.5])
DT = 1e-3


def random_valid_path(rng: np.random.Generator, m: int) -> np.ndarray:
    """m valid waypoints of the planar arm, every segment valid at r and its midpoints."""
    pts: list[np.ndarray] = []
    while not pts:
        q = CS.sample(rng, 1)[0]
        if CHECKER.is_valid(q):
            pts.append(q)
    while len(pts) < m:
        q = CS.sample(rng, 1)[0]
        a = pts[-1]
        if CHECKER.is_valid(q) and CHECKER.motion_valid(a, q) and CHECKER.midpoints_valid(a[None], q[None])[0]:
            pts.append(q)
    return np.array(pts)


def distance_to_polyline(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    best = np.full(len(points), np.inf)
    for a, b in zip(poly[:-1], poly[1:]):
        d = b - a
        t = np.clip((points - a) @ d / max(float(d @ d), 1e-300), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * d), axis=1))
    return best


def assert_within_limits(q: np.ndarray, limits: TimingLimits, rel: float = 1e-2) -> None:
    """Finite-difference velocities and accelerations at DT within the limits (tolerance ``rel``)."""
    v = np.diff(q, axis=0) / DT
    a = np.diff(q, 2, axis=0) / DT**2
    assert np.all(np.abs(v) <= limits.max_velocity * (1 + 1e-6) + 1e-9), np.abs(v).max(axis=0)
    assert np.all(np.abs(a) <= limits.max_acceleration * (1 + rel) + 1e-6), np.abs(a).max(axis=0)


@seed(20250101)
@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10_000), st.integers(2, 7), st.sampled_from([0.0, 0.05, 0.2, 1.0]))
def test_every_millisecond_of_a_timed_trajectory_is_valid_and_within_limits(path_seed, m, deviation):
    path = random_valid_path(np.random.default_rng(path_seed), m)
    tr = plan_trajectory(path, LIMITS, CHECKER, max_deviation=deviation)
    t = np.arange(0.0, tr.duration + DT, DT)
    q, v, a = tr.states_at(t)
    assert CHECKER.are_valid(CS.lift(q)).all()
    assert np.all(np.abs(v) <= LIMITS.max_velocity * (1 + 1e-9))
    assert np.all(np.abs(a) <= LIMITS.max_acceleration * (1 + 1e-9))
    assert_within_limits(q, LIMITS)
    np.testing.assert_array_equal(tr.positions[0], path[0])
    # the goal, with the continuous base joint unwrapped (equal modulo 2 pi)
    np.testing.assert_allclose(CS.difference(tr.positions[-1], path[-1]), 0.0, atol=1e-9)
    assert np.all(tr.deviations <= deviation + 1e-12)


@pytest.mark.parametrize("path_seed", [3, 11, 29])
@pytest.mark.parametrize("quintic", [False, True], ids=["cubic", "quintic"])
def test_controller_interpolation_stays_within_tolerance_of_the_checked_curve(path_seed, quintic):
    path = random_valid_path(np.random.default_rng(path_seed), 6)
    tr = plan_trajectory(path, LIMITS, CHECKER, max_deviation=0.3)
    t = np.arange(0.0, tr.duration, DT)
    acc = tr.accelerations if quintic else None
    q = interpolate(tr.times, tr.positions, tr.velocities, acc, t)
    curve = executed_polyline(tr.geometry, 2e-4)  # chord error below 1e-8 rad at these radii
    assert distance_to_polyline(q, curve).max() <= INTERPOLATION_TOLERANCE
    assert CHECKER.are_valid(CS.lift(q)).all()


def test_blends_cut_corners_and_beat_stopping_at_every_vertex():
    path = random_valid_path(np.random.default_rng(5), 7)
    stop = plan_trajectory(path, LIMITS, CHECKER, max_deviation=0.0)
    blend = plan_trajectory(path, LIMITS, CHECKER, max_deviation=0.2)
    assert stop.stops == len(stop.deviations) and not np.any(stop.deviations)
    assert blend.duration < stop.duration
    assert blend.stops < len(blend.deviations)


def test_a_blend_that_collides_is_tightened_until_valid():
    # find (deterministically) a path whose blends at 1.5 rad would collide somewhere
    for s in range(200):
        path = random_valid_path(np.random.default_rng(1000 + s), 5)
        loose = blend_corners(path, 1.5)
        curve = executed_polyline(loose, CHECKER.resolution / 2)
        if not CHECKER.are_valid(CS.lift(curve)).all():
            break
    else:
        pytest.fail("no colliding blend found")
    geometry = validated_geometry(path, CHECKER, CS, 1.5)
    assert np.any(geometry.deviations < loose.deviations - 1e-12)
    tight = executed_polyline(geometry, CHECKER.resolution / 2)
    assert CHECKER.are_valid(CS.lift(tight)).all()


def test_continuous_joint_takes_the_short_way_round():
    a = np.array([3.0, 0.3, 0.2])
    b = np.array([-3.0, 0.3, 0.2])  # 0.28 rad apart across pi
    checker = make_checker(ROBOT, obstacles=())
    tr = plan_trajectory(np.array([a, b]), LIMITS, checker)
    assert np.ptp(tr.positions[:, 0]) < 0.3
    assert tr.positions[-1, 0] == pytest.approx(2 * np.pi - 3.0)


@pytest.mark.parametrize("path_seed", [2, 7])
def test_splice_starts_at_the_state_with_the_given_velocity_within_limits(path_seed):
    rng = np.random.default_rng(path_seed)
    checker = make_checker(ROBOT, obstacles=())  # free space, so the turn is always valid
    path = random_valid_path(rng, 4)
    path[:, 1:] *= 0.5  # keep the braking motion inside the joint bounds
    v0 = np.array([0.6, -0.4, 0.5])
    tr = plan_trajectory(path, LIMITS, checker, max_deviation=0.2, start_velocity=v0)
    np.testing.assert_array_equal(tr.positions[0], path[0])
    np.testing.assert_allclose(tr.velocities[0], v0, atol=1e-6)
    t = np.arange(0.0, tr.duration + DT, DT)
    q, v, a = tr.states_at(t)
    np.testing.assert_allclose(v[0], v0, atol=1e-6)
    assert np.all(np.abs(a) <= LIMITS.max_acceleration * (1 + 1e-9))
    assert np.all(np.abs(tr.accelerations) <= LIMITS.max_acceleration * (1 + 1e-9))
    assert_within_limits(q, LIMITS)
    assert checker.are_valid(CS.lift(q)).all()
    np.testing.assert_allclose(CS.difference(q[-1], path[-1]), 0.0, atol=1e-9)


def test_splice_brakes_and_comes_back_when_the_turn_is_blocked():
    path = np.array([[0.0, 0.0, 0.0], [0.0, 0.5, 0.0]])
    v0 = np.array([0.0, -0.8, 0.0])  # moving away from the path's direction
    brake = splice_path(path, v0, LIMITS, brake_only=True)
    np.testing.assert_array_equal(brake[2], path[0])
    tr = time_parameterize(brake, LIMITS, start_velocity=v0)
    assert tr.stops >= 1  # the reversal at the braking point is a stop
    np.testing.assert_allclose(tr.velocities[0], v0, atol=1e-6)


def test_start_velocity_off_the_first_segment_is_rejected():
    with pytest.raises(TrajectoryError, match="does not point along"):
        time_parameterize(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), LIMITS, start_velocity=[0.0, 0.5, 0.0])


def test_start_velocity_above_the_limit_is_rejected():
    with pytest.raises(TrajectoryError, match="exceeds its scaled velocity limit"):
        time_parameterize(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), LIMITS, start_velocity=[1.5, 0.0, 0.0])


def test_an_invalid_segment_is_reported_unless_known_valid():
    path = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])  # through the block in front of the arm
    with pytest.raises(TrajectoryError, match="segment 0"):
        plan_trajectory(path, LIMITS, CHECKER)


@pytest.mark.parametrize(
    "kwargs",
    [dict(max_deviation=-0.1), dict(velocity_scaling=0.0), dict(acceleration_limit=float("nan"))],
    ids=["negative-deviation", "zero-scaling", "nan-acceleration"],
)
def test_bad_trajectory_settings_raise_naming_the_field(kwargs):
    with pytest.raises(MpvError, match=next(iter(kwargs))):
        TrajectorySettings(**kwargs)


def test_trajectory_settings_reject_unknown_keys():
    with pytest.raises(TrajectoryError, match="valid keys"):
        TrajectorySettings.from_mapping({"max_deviaton": 0.1})


def test_duration_is_within_1_15_of_toppra_on_the_same_geometry():
    pytest.importorskip("toppra")
    from mpv_planner.bench.timing_reference import toppra_duration

    for s in (4, 8):
        path = random_valid_path(np.random.default_rng(s), 6)
        tr = plan_trajectory(path, LIMITS, CHECKER, max_deviation=0.2)
        assert tr.duration <= 1.15 * toppra_duration(tr, LIMITS)


@pytest.mark.slow
def test_quality_table_reports_every_planner_on_a_tiny_run(tmp_path):
    pytest.importorskip("toppra")
    from mpv_planner.bench.quality import QUALITY_METRICS, QUALITY_PLANNERS, quality_benchmark

    args = argparse.Namespace(
        scenario="cluttered", runs=1, samples=300, time_limit=2.0, quality_time_limit=1.0, out=str(tmp_path)
    )
    d = quality_benchmark(args)
    sc = d["scenarios"][0]
    assert set(sc["planners"]) == set(QUALITY_PLANNERS)
    mpv = sc["planners"]["mpv"]
    assert mpv["solved"] == 1
    for m in QUALITY_METRICS:
        assert np.isfinite(mpv[m]) and mpv[m] <= mpv[f"{m}_worst"]
    assert mpv["duration_s"] <= mpv["rest_duration_s"]
    assert 0.0 < mpv["toppra_ratio"] <= 1.15
    text = (tmp_path / "quality.md").read_text()
    assert "duration [s]" in text and "cluttered" in text and d["stamp"]["command"] in text


def test_straight_motions_between_consecutive_samples_are_valid_where_an_arc_passes_a_pillar_closely():
    """The samples of an arc are spaced for a spline's error; straight motions between
    them (what a linear controller executes) leave the arc by their sagitta. On this
    path of the cluttered scenario one such chord cut pillar_g by 0.2 mrad; its corner is
    tightened until every chord between samples is valid and certified."""
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.scenario import load_scenario
    from mpv_planner.planning.trajectory_planning import timed_path

    sc = load_scenario("cluttered")
    setup = sc.setup()
    chk = CollisionChecker(setup.robot, setup.world, setup.cspace.copy(), sc.settings.collision)
    P = np.array(
        [
            [0.0, 0.0, 0.0],
            [-0.35337491, 1.15086106, 0.0],
            [-0.26218823, 1.24041556, 0.0],
            [1.3995668, 1.24882702, 0.0],
            [2.18691728, 1.01708268, 0.0],
            [2.33048731, 0.83396308, 0.0],
            [2.9, 0.0, 0.0],
        ]
    )
    assert chk.path_valid(P) and chk.certify(P[:-1], P[1:]).all()
    tr = timed_path(chk, chk.cspace.project(P), sc.trajectory, chk.cspace)
    T = chk.cspace.lift(np.asarray(tr.positions))
    assert chk.motions_valid(T[:-1], T[1:]).all()
    assert chk.midpoints_valid(T[:-1], T[1:]).all()
    assert chk.certify(T[:-1], T[1:]).all()
