"""Reference timing by TOPP-RA (``toppra``): the benchmark's measure of timing quality.

:func:`toppra_duration` times the executed geometry of a trajectory (its lines and
corner arcs, :attr:`~mpv_planner.planning.trajectory.Trajectory.geometry`) with
``toppra``'s time-optimal path parameterisation under the same joint limits, so that
``trajectory.duration / toppra_duration`` says how far the project's own timing is from
optimal on the same curve. ``toppra`` is a benchmark dependency (``setup.py``'s bench
extra): the core never imports it.
"""

from __future__ import annotations

import math

import numpy as np

from mpv_planner.planning.blends import BlendedPath
from mpv_planner.planning.trajectory import TimingLimits, Trajectory

REFERENCE_STEP = 0.005
"""Arc-length spacing of the geometry samples and of toppra's grid [rad]."""


def _stretches(geometry: BlendedPath) -> list[tuple[float, float]]:
    """Arc-length ranges between sharp corners (each timed rest to rest)."""
    cuts = [float(geometry.start[k]) for k in np.flatnonzero(geometry.stop_before)]
    edges = [0.0, *cuts, geometry.total_length]
    return [(a, b) for a, b in zip(edges[:-1], edges[1:]) if b > a]


def _samples(geometry: BlendedPath, a: float, b: float, step: float) -> np.ndarray:
    """Arc lengths in [a, b]: piece boundaries, and every ``step`` on arcs and lines."""
    s = [np.linspace(a, b, max(2, int(math.ceil((b - a) / step)) + 1))]
    s.append(geometry.start[(geometry.start > a) & (geometry.start < b)])
    out = np.unique(np.concatenate(s))
    return out


def toppra_duration(trajectory: Trajectory, limits: TimingLimits, step: float = REFERENCE_STEP) -> float:
    """Duration [s] of toppra's time-optimal parameterisation of ``trajectory``'s geometry.

    The geometry is split at its sharp corners (where any timing must stop); each stretch
    is sampled every ``step`` of arc length and interpolated by a cubic spline in arc
    length (which follows lines and arcs to within about ``step^4`` curvature terms), and
    timed from rest to rest on a grid of the same spacing.

    Returns:
        The sum of the stretches' durations; 0 for a one-sample trajectory.

    Raises:
        RuntimeError: toppra finds no parameterisation (it should always find one here).
    """
    import toppra
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    toppra.setup_logging("WARNING")
    geometry = trajectory.geometry
    if geometry is None or geometry.kind.size == 0:
        return 0.0
    v = limits.max_velocity
    a = limits.max_acceleration
    vel = constraint.JointVelocityConstraint(np.stack([-v, v], axis=1))
    acc = constraint.JointAccelerationConstraint(np.stack([-a, a], axis=1))
    total = 0.0
    for lo, hi in _stretches(geometry):
        ss = _samples(geometry, lo, hi, step)
        qs = geometry.positions(ss)
        path = toppra.SplineInterpolator(ss - lo, qs)
        grid = np.linspace(0.0, hi - lo, max(20, int(math.ceil((hi - lo) / step)) + 1))
        inst = algo.TOPPRA([vel, acc], path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
        traj = inst.compute_trajectory(0.0, 0.0)
        if traj is None:
            raise RuntimeError(f"toppra found no parameterisation of the stretch [{lo}, {hi}] rad")
        total += float(traj.duration)
    return total


__all__ = ["REFERENCE_STEP", "toppra_duration"]
