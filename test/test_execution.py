"""Tests of mpv_planner.ros.execution: the executed motion sampled for recordings."""

from __future__ import annotations

import pytest

from mpv_planner.ros.execution import ExecutedTrajectory, sample_execution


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
