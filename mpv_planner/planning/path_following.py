"""Time-optimal path following along a blended path, within per-joint limits.

The motion along a :class:`~mpv_planner.planning.blends.BlendedPath` ``f(s)`` is its
progress ``s(t)``; with ``x = ds/dt^2`` (squared path speed) and ``u = d2s/dt2``,
``q' = f'(s) sqrt(x)`` and ``q'' = f'(s) u + f''(s) x``. The joint limits become, at
every ``s``, linear constraints in ``(x, u)``:

    f'_j(s)^2 x <= v_j^2            (velocity limit curve)
    |f'_j(s) u + f''_j(s) x| <= a_j  (acceleration limit, for every joint j)

and the fastest motion is the largest ``x(s)`` that some feasible ``u`` can follow from
rest (or a given start speed) to rest (Kunz & Stilman's phase plane).

How it is solved here:

* Lines (``f'' = 0``, constant ``f'``) have constant bounds: speed cap
  ``min_j v_j^2 / f'_j^2``, acceleration ``U = min_j a_j / |f'_j|``; the optimal profile on
  a line is bang-bang (accelerate, cruise, decelerate) with analytic switching points,
  so a line is one interval of the backward pass and at most three of the forward pass.
* Arcs are cut into intervals turning by at most ``arc_step`` each; on each interval
  ``u`` is constant and ``x`` linear in ``s``. A backward pass computes the controllable
  set ``[0, X_k]`` at every knot (the largest ``x`` from which the end, or the next stop,
  is still reachable within the limits: a two-variable linear program, solved exactly
  by enumerating its bound pairs), and a forward pass takes the largest feasible ``u``
  at every knot, capped by the controllable set. This is the reachability form of the
  phase-plane integration (Pham & Pham's TOPP-RA): the switching points of the
  acceleration limit curve are where the forward pass meets the controllable bound,
  found without a search. The acceleration constraints hold at both ends of every
  interval (first-order interpolation); between them the error is second order in
  ``arc_step`` and is absorbed by :data:`ARC_MARGIN`.

References:
    T. Kunz and M. Stilman, "Time-optimal trajectory generation for path following
    with bounded acceleration and velocity", RSS 2012.
    H. Pham and Q.-C. Pham, "A new approach to time-optimal path parameterization
    based on reachability analysis", IEEE T-RO 34(3), 2018.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpv_planner.errors import TrajectoryError
from mpv_planner.kernels.phase_plane import arc_backward, arc_forward
from mpv_planner.planning.blends import ARC, BlendedPath

ARC_STEP = 0.04
"""Largest turning angle of one interval of an arc [rad]."""
ARC_MARGIN = 2e-3
"""Fraction of each limit held back on arcs, for the constraint error between knots
(of order ``ARC_STEP^2 / 2``) [-]."""
_START_TOLERANCE = 1e-9
"""Relative excess of the start speed over its controllable bound treated as rounding."""


@dataclass(frozen=True, eq=False)
class PhaseProfile:
    """Piecewise-constant path acceleration: the timed progress along a blended path.

    Interval ``i`` starts at arc length ``s0[i]`` and time ``t0[i]`` with squared speed
    ``x0[i]`` and keeps ``d2s/dt2 = u[i]`` for ``dt[i]`` seconds, over ``ds[i]`` of arc
    length, ending at squared speed ``x1[i]``. Intervals are contiguous in ``s`` and in
    ``t`` and lie inside piece ``piece[i]``.
    """

    s0: np.ndarray
    """(I,) arc length at the start of each interval [rad]."""
    ds: np.ndarray
    """(I,) arc length of each interval [rad], positive."""
    x0: np.ndarray
    """(I,) squared path speed at the start [rad^2/s^2]."""
    x1: np.ndarray
    """(I,) squared path speed at the end [rad^2/s^2]."""
    u: np.ndarray
    """(I,) path acceleration on the interval [rad/s^2]."""
    piece: np.ndarray
    """(I,) piece of the blended path holding the interval."""
    t0: np.ndarray
    """(I,) time at the start of each interval [s]."""
    dt: np.ndarray
    """(I,) duration of each interval [s]."""

    @property
    def duration(self) -> float:
        """Total time [s]."""
        return float(self.t0[-1] + self.dt[-1]) if self.t0.size else 0.0


def _speed_cap(f1: np.ndarray, vmax: np.ndarray) -> np.ndarray:
    """Largest squared path speed with ``|f'_j| sqrt(x) <= v_j`` per row of ``f1`` (B, n)."""
    with np.errstate(divide="ignore"):
        return np.min(np.where(f1 != 0.0, (vmax / np.abs(f1)) ** 2, np.inf), axis=-1)


def _line_phases(L: float, xa: float, xe: float, xv: float, U: float) -> list[tuple[float, float, float]]:
    """Bang-bang phases ``(length, x_start, u)`` on a line of length L from ``xa`` to at most ``xe``."""
    xe = min(xe, xv)
    s1 = max(0.0, (xv - xa) / (2.0 * U))  # end of acceleration if the cap is reached
    s2 = L - max(0.0, (xv - xe) / (2.0 * U))  # start of deceleration from the cap
    if s1 <= s2:
        raw = [(s1, xa, U), (s2 - s1, xv, 0.0), (L - s2, xv, -U)]
    else:  # the acceleration and deceleration curves meet below the cap
        sm = min(L, max(0.0, (xe - xa + 2.0 * U * L) / (4.0 * U)))
        xm = min(xa + 2.0 * U * sm, xe + 2.0 * U * (L - sm))
        raw = [(sm, xa, U), (L - sm, xm, -U)]
    out = [(length, x, u) for length, x, u in raw if length > 1e-15 * max(1.0, L)]
    if not out:
        out = [(L, xa, (xe - xa) / (2.0 * L))]
    return out


def follow_path(
    path: BlendedPath,
    vmax: np.ndarray,
    amax: np.ndarray,
    start_speed: float = 0.0,
    arc_step: float = ARC_STEP,
) -> PhaseProfile:
    """The time-optimal progress along ``path`` from ``start_speed`` to rest.

    Args:
        path: the blended path (at least one piece).
        vmax: (n,) velocity limits [rad/s or m/s], positive.
        amax: (n,) acceleration limits [rad/s^2 or m/s^2], positive.
        start_speed: path speed ds/dt at the start [rad/s]; 0 starts at rest.
        arc_step: largest turning angle of an arc interval [rad].

    Returns:
        The piecewise-constant path acceleration and its timing.

    Raises:
        TrajectoryError: a start speed from which the path cannot be followed within
            the limits (too fast for the first segment's speed cap, or to slow down in
            time), or a path with no pieces.

    Notes:
        O(I n^2) time for I intervals (one per line plus ``angle / arc_step`` per arc),
        O(I n) memory.
    """
    K = int(path.kind.size)
    if K == 0:
        raise TrajectoryError("a path of one waypoint has nothing to follow")
    vmax = np.asarray(vmax, dtype=float)
    amax = np.asarray(amax, dtype=float)
    arc_a = amax * (1.0 - ARC_MARGIN)
    arc_v = vmax * (1.0 - ARC_MARGIN)
    # knots of every piece (arc length into the piece) and the path data there
    knots: list[np.ndarray] = []
    data: list[tuple[np.ndarray, np.ndarray]] = []
    for k in range(K):
        L = float(path.length[k])
        if path.kind[k] == ARC:
            turn = L / float(path.radius[k])
            sig = np.linspace(0.0, L, max(2, int(math.ceil(turn / arc_step))) + 1)
            _, f1, f2 = path.evaluate(np.full(sig.size, k), sig)
        else:
            sig = np.array([0.0, L])
            f1 = np.repeat(path.ey[k : k + 1], 2, axis=0)
            f2 = np.zeros_like(f1)
        knots.append(sig)
        data.append((f1, f2))

    # backward pass: controllable bound X at every knot of every piece
    Xs: list[np.ndarray] = [np.zeros(0)] * K
    X_end = 0.0  # the motion ends at rest
    for k in range(K - 1, -1, -1):
        sig = knots[k]
        f1, f2 = data[k]
        X = np.empty(sig.size)
        if path.kind[k] == ARC:
            X = arc_backward(f1, f2, _speed_cap(f1, arc_v), np.diff(sig), arc_a, X_end)
        else:
            y = np.abs(f1[0])
            xv = float(_speed_cap(f1[:1], vmax)[0])
            U = float(np.min(amax[y > 0.0] / y[y > 0.0]))
            X[-1] = min(X_end, xv)
            X[0] = min(xv, X[-1] + 2.0 * U * float(sig[-1]))
        if path.stop_before[k]:
            X[0] = 0.0
        Xs[k] = X
        X_end = float(X[0])

    x = float(start_speed) ** 2
    if x > Xs[0][0] * (1.0 + _START_TOLERANCE) + 1e-18:
        raise TrajectoryError(
            f"start speed {float(start_speed)!r} rad/s along the path exceeds the fastest the path can be "
            f"followed from within the limits ({math.sqrt(Xs[0][0])!r} rad/s)"
        )
    x = min(x, float(Xs[0][0]))
    s0s: list[float] = []
    dss: list[float] = []
    x0s: list[float] = []
    x1s: list[float] = []
    us: list[float] = []
    pieces: list[int] = []
    for k in range(K):
        sig = knots[k]
        X = Xs[k]
        base = float(path.start[k])
        f1, f2 = data[k]
        if path.kind[k] == ARC:
            d = np.diff(sig)
            xs = arc_forward(f1, f2, d, arc_a, X, x)
            s0s.extend((base + sig[:-1]).tolist())
            dss.extend(d.tolist())
            x0s.extend(xs[:-1].tolist())
            x1s.extend(xs[1:].tolist())
            us.extend(((xs[1:] - xs[:-1]) / (2.0 * d)).tolist())
            pieces.extend([k] * d.size)
            x = float(xs[-1])
        else:
            y = np.abs(f1[0])
            xv = float(_speed_cap(f1[:1], vmax)[0])
            U = float(np.min(amax[y > 0.0] / y[y > 0.0]))
            L = float(sig[-1])
            s = 0.0
            phases = _line_phases(L, min(x, xv), float(X[-1]), xv, U)
            for n_ph, (length, _, u) in enumerate(phases):
                # chain from the running speed, so x is continuous to the last bit
                xb = max(0.0, x + 2.0 * u * length)
                if n_ph == len(phases) - 1:
                    length = L - s  # the last phase ends exactly at the piece end
                    xb = min(xb, float(X[-1]))
                s0s.append(base + s)
                dss.append(length)
                x0s.append(x)
                x1s.append(xb)
                us.append((xb - x) / (2.0 * length))
                pieces.append(k)
                s += length
                x = xb
    ds = np.array(dss)
    x0 = np.array(x0s)
    x1 = np.array(x1s)
    den = np.sqrt(x0) + np.sqrt(x1)
    if np.any(den <= 0.0):
        i = int(np.argmax(den <= 0.0))
        raise TrajectoryError(f"the path cannot be followed: the speed stays zero at arc length {s0s[i]!r} rad")
    dt = 2.0 * ds / den  # exact for constant u: ds = (v0 + v1) / 2 * dt
    t0 = np.concatenate([[0.0], np.cumsum(dt)[:-1]])
    return PhaseProfile(
        s0=np.array(s0s), ds=ds, x0=x0, x1=x1, u=np.array(us), piece=np.array(pieces, dtype=np.int64), t0=t0, dt=dt
    )


__all__ = ["ARC_MARGIN", "ARC_STEP", "PhaseProfile", "follow_path"]
