"""Tests of mpv_planner.ros_tools.execution: the executed motion sampled for recordings."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.ros_tools.execution import ExecutedTrajectory, sample_execution


def test_sample_execution_halts_at_a_stop_and_follows_the_next_trajectory():
    a = ExecutedTrajectory(0, ("j1", "j2"), (0.0, 1.0), ((0.0, 0.0), (1.0, 2.0)))
    b = ExecutedTrajectory(int(0.6e9), ("j1",), (0.0, 1.0), ((0.0,), (-1.0,)))
    samples = sample_execution([a, b], stops_ns=[int(0.25e9)], rate_hz=20.0, hold_s=0.1)
    at = {round(s / 1e9, 2): pos for s, _, pos in samples}
    assert samples[0][1] == ["j1", "j2"]
    assert at[0.1] == pytest.approx([0.1, 0.2])  # moving along a
    assert at[0.25] == at[0.5] == pytest.approx([0.25, 0.5])  # halted at the stop
    assert at[0.6] == pytest.approx([0.0, 0.5])  # b starts at its first point; j2 (not in b) holds
    assert at[1.1] == pytest.approx([-0.5, 0.5])
    assert at[1.7] == pytest.approx([-1.0, 0.5])  # b's end, held
    assert max(at) == pytest.approx(1.7)


def test_sample_execution_without_trajectories_is_empty():
    assert sample_execution([], stops_ns=[1]) == []


@given(
    st.lists(
        st.tuples(
            st.integers(0, 3_000_000_000),  # arrival [ns]
            st.lists(st.floats(-3, 3), min_size=2, max_size=5),  # positions of one joint
            st.floats(0.05, 2.0),  # duration [s]
        ),
        min_size=1,
        max_size=4,
    ),
    st.lists(st.integers(0, 5_000_000_000), max_size=4),
)
@settings(max_examples=60, deadline=None)
def test_sampled_states_stay_within_the_trajectories_and_stamps_increase(trajs, stops):
    trajs = sorted(trajs, key=lambda t: t[0])
    executed = [
        ExecutedTrajectory(t0, ("j",), tuple(d * k / (len(q) - 1) for k in range(len(q))), tuple((x,) for x in q))
        for t0, q, d in trajs
    ]
    samples = sample_execution(executed, sorted(stops), rate_hz=40.0, hold_s=0.1)
    lo = min(min(q) for _, q, _ in trajs)
    hi = max(max(q) for _, q, _ in trajs)
    stamps = [s for s, _, _ in samples]
    assert stamps == sorted(set(stamps)) and stamps[0] == executed[0].received_ns
    assert all(lo - 1e-9 <= pos[0] <= hi + 1e-9 for _, _, pos in samples)
    if not any(s > executed[-1].received_ns for s in stops):  # no stop halts the last trajectory
        assert samples[-1][2][0] == pytest.approx(executed[-1].positions[-1][0])  # it ends where that ends
