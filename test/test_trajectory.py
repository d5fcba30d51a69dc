"""Time parameterisation: limits respected, geometry unchanged, monotonic times."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st

from mpv_planner.errors import MpvError
from mpv_planner.planning.trajectory import (
    TimingLimits,
    Trajectory,
    TrajectoryError,
    time_parameterize,
    unwrap_path,
)

EPS = np.finfo(float).eps


@st.composite
def timing_problems(draw):
    """A random path on a 0.01 grid (so steps are exact duplicates or >= 0.01) with limits."""
    n = draw(st.integers(1, 6))
    m = draw(st.integers(1, 8))
    rows = [draw(st.lists(st.integers(-300, 300), min_size=n, max_size=n)) for _ in range(m)]
    # repeat some waypoints to create zero-length segments
    dup = draw(st.lists(st.integers(0, m - 1), max_size=3))
    for k in sorted(dup, reverse=True):
        rows.insert(k, list(rows[k]))
    path = np.array(rows, dtype=float) * 0.01
    vel = np.array(draw(st.lists(st.floats(0.1, 5.0), min_size=n, max_size=n)))
    acc = np.array(draw(st.lists(st.floats(0.1, 20.0), min_size=n, max_size=n)))
    vs = draw(st.floats(0.05, 1.0))
    as_ = draw(st.floats(0.05, 1.0))
    samples = draw(st.integers(0, 6))
    return path, TimingLimits(vel, acc, vs, as_), samples


def _distinct(path: np.ndarray) -> np.ndarray:
    keep = [0]
    for k in range(1, len(path)):
        if not np.array_equal(path[k], path[keep[-1]]):
            keep.append(k)
    return path[keep]


def _waypoint_rows(tr: Trajectory) -> np.ndarray:
    """Indices of samples at rest: the waypoints (interior samples always move)."""
    return np.flatnonzero(np.all(tr.velocities == 0.0, axis=1))


def _fd_tolerance(tr: Trajectory, dt: np.ndarray) -> np.ndarray:
    """Allowance for rounding of differences of positions of magnitude |q| over dt."""
    scale = float(np.max(np.abs(tr.positions))) + float(np.max(np.abs(tr.velocities))) + 1.0
    return 1e-9 + 8 * EPS * scale / dt


@seed(20240611)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_times_start_at_zero_and_strictly_increase(problem):
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    assert tr.times[0] == 0.0
    assert np.all(np.diff(tr.times) > 0.0)
    assert tr.duration == tr.times[-1]
    assert tr.positions.shape == tr.velocities.shape == tr.accelerations.shape == (len(tr.times), path.shape[1])


@seed(20240612)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_sampled_velocities_and_accelerations_stay_within_scaled_limits(problem):
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    assert np.all(np.abs(tr.velocities) <= limits.velocity * limits.velocity_scaling + 1e-9)
    assert np.all(np.abs(tr.accelerations) <= limits.acceleration * limits.acceleration_scaling + 1e-9)


@seed(20240613)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_finite_difference_velocities_and_accelerations_stay_within_limits(problem):
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    if len(tr) < 2:
        return
    dt = np.diff(tr.times)[:, None]
    tol = _fd_tolerance(tr, dt)
    assert np.all(np.abs(np.diff(tr.positions, axis=0)) / dt <= limits.max_velocity + tol)
    assert np.all(np.abs(np.diff(tr.velocities, axis=0)) / dt <= limits.max_acceleration + tol)


@seed(20240614)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_consecutive_samples_are_joined_by_constant_acceleration(problem):
    # Between samples the profile has constant acceleration, so the position change is
    # the mean of the end velocities times dt: cubic interpolation is exact.
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    if len(tr) < 2:
        return
    dt = np.diff(tr.times)[:, None]
    predicted = 0.5 * (tr.velocities[1:] + tr.velocities[:-1]) * dt
    assert np.allclose(np.diff(tr.positions, axis=0), predicted, rtol=0.0, atol=1e-9)


@seed(20240615)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_every_sample_lies_on_the_segment_between_its_waypoints(problem):
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    wp = _waypoint_rows(tr)
    assert wp[0] == 0 and wp[-1] == len(tr) - 1
    for i0, i1 in zip(wp[:-1], wp[1:]):
        a, b = tr.positions[i0], tr.positions[i1]
        d = b - a
        for j in range(i0 + 1, i1):
            p = tr.positions[j]
            s = float(np.dot(p - a, d) / np.dot(d, d))
            assert -1e-12 <= s <= 1 + 1e-12
            assert np.linalg.norm(p - (a + s * d)) < 1e-9


@seed(20240616)
@settings(max_examples=50, deadline=None)
@given(timing_problems())
def test_every_waypoint_is_hit_exactly_at_rest_in_order(problem):
    path, limits, samples = problem
    tr = time_parameterize(path, limits, samples)
    wp = _waypoint_rows(tr)
    np.testing.assert_array_equal(tr.positions[wp], _distinct(path))
    assert np.all(tr.velocities[wp] == 0.0)


def test_duplicate_waypoints_keep_times_strictly_increasing():
    path = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 1.0], [1.0, 1.0], [2.0, 0.0], [2.0, 0.0]])
    tr = time_parameterize(path, TimingLimits([1.0, 1.0], [2.0, 2.0]))
    assert np.all(np.diff(tr.times) > 0.0)
    np.testing.assert_array_equal(tr.positions[_waypoint_rows(tr)], [[0, 0], [1, 1], [2, 0]])


def test_single_waypoint_gives_one_sample_at_time_zero():
    tr = time_parameterize(np.array([[0.3, -0.2, 1.0]]), TimingLimits([1, 1, 1], [1, 1, 1]))
    assert len(tr) == 1
    assert tr.times.tolist() == [0.0] and tr.duration == 0.0
    np.testing.assert_array_equal(tr.positions, [[0.3, -0.2, 1.0]])
    np.testing.assert_array_equal(tr.velocities, np.zeros((1, 3)))


def test_all_duplicate_waypoints_give_one_sample():
    tr = time_parameterize(np.zeros((4, 2)), TimingLimits([1, 1], [1, 1]))
    assert len(tr) == 1 and tr.duration == 0.0


def test_long_single_joint_move_takes_trapezoid_time():
    # d = 4, v = 2 * 0.5 = 1, a = 1: accelerate 1 s (0.5), cruise 3 s, decelerate 1 s.
    tr = time_parameterize(np.array([[0.0], [4.0]]), TimingLimits([2.0], [1.0], velocity_scaling=0.5))
    assert tr.duration == pytest.approx(5.0, abs=1e-12)
    assert np.max(np.abs(tr.velocities)) == pytest.approx(1.0, abs=1e-12)


def test_short_single_joint_move_takes_triangle_time():
    # d = 1, v = 10, a = 4: triangle, 2 sqrt(d / a) = 1 s, peak speed 2.
    tr = time_parameterize(np.array([[0.0], [1.0]]), TimingLimits([10.0], [4.0]), samples_per_segment=1)
    assert tr.duration == pytest.approx(1.0, abs=1e-12)
    assert np.max(np.abs(tr.velocities)) == pytest.approx(2.0, abs=1e-12)


def test_acceleration_scaling_slows_the_motion():
    path = np.array([[0.0], [1.0]])
    fast = time_parameterize(path, TimingLimits([10.0], [4.0]))
    slow = time_parameterize(path, TimingLimits([10.0], [4.0], acceleration_scaling=0.25))
    assert slow.duration == pytest.approx(2.0 * fast.duration)


def test_slowest_joint_sets_the_segment_duration_and_others_follow_the_same_profile():
    tr = time_parameterize(np.array([[0.0, 0.0], [2.0, 0.5]]), TimingLimits([1.0, 1.0], [10.0, 10.0]))
    ratio = tr.velocities[1:-1, 1] / tr.velocities[1:-1, 0]
    np.testing.assert_allclose(ratio, 0.25, rtol=1e-12)
    assert tr.duration == pytest.approx(2.0 / 1.0 + 1.0 / 10.0)


def test_tiny_segment_is_timed_with_increasing_times():
    tr = time_parameterize(np.array([[0.0, 0.0], [1e-9, 0.0], [1.0, 1.0]]), TimingLimits([1.0, 1.0], [1.0, 1.0]))
    assert np.all(np.diff(tr.times) > 0.0)
    assert len(_waypoint_rows(tr)) == 3


def test_trajectory_arrays_are_read_only():
    tr = time_parameterize(np.array([[0.0], [1.0]]), TimingLimits([1.0], [1.0]))
    with pytest.raises(ValueError):
        tr.positions[0, 0] = 5.0


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(velocity=[1.0, 0.0], acceleration=[1.0, 1.0]),
        dict(velocity=[1.0, -1.0], acceleration=[1.0, 1.0]),
        dict(velocity=[1.0, 1.0], acceleration=[1.0, math.nan]),
        dict(velocity=[1.0, math.inf], acceleration=[1.0, 1.0]),
        dict(velocity=[1.0, 1.0], acceleration=[1.0]),
        dict(velocity=[], acceleration=[]),
        dict(velocity=[1.0], acceleration=[1.0], velocity_scaling=0.0),
        dict(velocity=[1.0], acceleration=[1.0], velocity_scaling=1.5),
        dict(velocity=[1.0], acceleration=[1.0], velocity_scaling=math.nan),
        dict(velocity=[1.0], acceleration=[1.0], acceleration_scaling=0.0),
        dict(velocity=[1.0], acceleration=[1.0], acceleration_scaling=2.0),
    ],
    ids=[
        "zero-velocity",
        "negative-velocity",
        "nan-acceleration",
        "infinite-velocity",
        "length-mismatch",
        "empty",
        "velocity-scaling-0",
        "velocity-scaling-above-1",
        "velocity-scaling-nan",
        "acceleration-scaling-0",
        "acceleration-scaling-above-1",
    ],
)
def test_bad_limits_raise_trajectory_error(kwargs):
    with pytest.raises(TrajectoryError):
        TimingLimits(**kwargs)


@pytest.mark.parametrize(
    "path",
    [
        np.array([[0.0, 0.0], [math.nan, 1.0]]),
        np.array([[0.0, 0.0], [math.inf, 1.0]]),
        np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]),
        np.array([0.0, 1.0]),
        np.zeros((0, 2)),
        [["a", "b"]],
    ],
    ids=["nan", "inf", "wrong-width", "one-dimensional", "empty", "not-numbers"],
)
def test_bad_paths_raise_trajectory_error(path):
    with pytest.raises(TrajectoryError):
        time_parameterize(path, TimingLimits([1.0, 1.0], [1.0, 1.0]))


@pytest.mark.parametrize("samples", [-1, 1.5, True])
def test_bad_samples_per_segment_raise(samples):
    with pytest.raises(TrajectoryError):
        time_parameterize(np.zeros((2, 1)), TimingLimits([1.0], [1.0]), samples_per_segment=samples)


def test_trajectory_error_is_an_mpv_error():
    assert issubclass(TrajectoryError, MpvError)


def test_unwrap_path_takes_the_short_way_for_continuous_joints_only():
    path = np.array([[3.0, 3.0], [-3.0, -3.0], [3.0, 3.0]])
    out = unwrap_path(path, np.array([True, False]))
    np.testing.assert_allclose(out[:, 0], [3.0, 2 * math.pi - 3.0, 3.0])
    np.testing.assert_array_equal(out[:, 1], path[:, 1])
    assert np.all(np.abs(np.diff(out[:, 0])) <= math.pi)
    np.testing.assert_array_equal(path[1], [-3.0, -3.0])  # input untouched


@seed(20240617)
@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-20.0, 20.0), min_size=1, max_size=10))
def test_unwrapped_steps_are_shortest_arcs_of_the_same_angles(angles):
    path = np.array(angles)[:, None]
    out = unwrap_path(path, [True])
    assert np.all(np.abs(np.diff(out[:, 0])) <= math.pi + 1e-12)
    np.testing.assert_allclose(np.cos(out[:, 0]), np.cos(path[:, 0]), atol=1e-9)
    np.testing.assert_allclose(np.sin(out[:, 0]), np.sin(path[:, 0]), atol=1e-9)


def test_unwrap_path_rejects_a_mask_of_the_wrong_length():
    with pytest.raises(TrajectoryError):
        unwrap_path(np.zeros((2, 2)), [True])


def test_trajectory_module_imports_neither_rclpy_nor_messages():
    import subprocess
    import sys

    code = (
        "import sys, mpv_planner.planning.trajectory; "
        "bad = [m for m in sys.modules if m.split('.')[0] in ('rclpy', 'rosidl_runtime_py') or '_msgs' in m]; "
        "assert not bad, bad"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
