"""Compiled passes of time-optimal path following on one circular arc.

The arc is cut into intervals by knots ``0..N``; at knot ``k`` the path has unit tangent
``f1[k]`` and curvature vector ``f2[k]`` (both (n,)). On interval ``k`` the path
acceleration ``u`` is constant and the squared path speed ``x`` is linear in arc length,
``x_{k+1} = x_k + 2 ds_k u``. The constraints of the interval are linear in ``(x_k, u)``:
every joint's acceleration ``|f1_j u + f2_j x|`` within ``amax_j`` at both knots, and
``0 <= x_{k+1} <= X_{k+1}`` (the controllable bound of the next knot). See
:mod:`mpv_planner.planning.path_following` for the method.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mpv_planner.kernels.codes import OPTS as _OPTS

PIVOT = 1e-12
"""Rows whose ``u`` coefficient is below this in magnitude bound ``x`` only."""


@njit(**_OPTS)
def _rows(f1a, f2a, f1b, f2b, ds, amax, X_next, P, Q, C):  # pragma: no cover - compiled
    """Fill the rows ``P u + Q x <= C`` of one interval; returns their count."""
    n = f1a.size
    r = 0
    for j in range(n):
        pb = f1b[j] + 2.0 * ds * f2b[j]
        P[r], Q[r], C[r] = f1a[j], f2a[j], amax[j]
        P[r + 1], Q[r + 1], C[r + 1] = -f1a[j], -f2a[j], amax[j]
        P[r + 2], Q[r + 2], C[r + 2] = pb, f2b[j], amax[j]
        P[r + 3], Q[r + 3], C[r + 3] = -pb, -f2b[j], amax[j]
        r += 4
    P[r], Q[r], C[r] = 2.0 * ds, 1.0, X_next
    P[r + 1], Q[r + 1], C[r + 1] = -2.0 * ds, -1.0, 0.0
    return r + 2


@njit(**_OPTS)
def _max_x(P, Q, C, count, cap):  # pragma: no cover - compiled
    """Largest ``x`` in [0, cap] with some ``u`` meeting every row (x = u = 0 always does)."""
    best = cap
    for i in range(count):
        if abs(P[i]) <= PIVOT and Q[i] > 0.0:
            best = min(best, C[i] / Q[i])
    # u <= C_l / P_l - (Q_l / P_l) x for P_l > 0; u >= C_i / P_i - (Q_i / P_i) x for P_i < 0
    for i in range(count):
        if P[i] >= -PIVOT:
            continue
        g, d = C[i] / P[i], -Q[i] / P[i]
        for l in range(count):
            if P[l] <= PIVOT:
                continue
            coef = d + Q[l] / P[l]
            if coef > 0.0:
                best = min(best, (C[l] / P[l] - g) / coef)
    return max(0.0, best)


@njit(**_OPTS)
def _max_u(P, Q, C, count, x):  # pragma: no cover - compiled
    """Largest ``u`` meeting every row at ``x``."""
    best = np.inf
    for l in range(count):
        if P[l] > PIVOT:
            best = min(best, (C[l] - Q[l] * x) / P[l])
    return best


@njit(**_OPTS)
def arc_backward(f1, f2, caps, ds, amax, X_end):  # pragma: no cover - compiled
    """Controllable bounds ``X`` (N + 1,) of the knots of an arc ending at bound ``X_end``.

    Args:
        f1, f2: (N + 1, n) tangent and curvature vector at each knot.
        caps: (N + 1,) speed-limit bound on ``x`` at each knot [rad^2/s^2].
        ds: (N,) arc length of each interval [rad].
        amax: (n,) acceleration limits [rad/s^2].
        X_end: controllable bound just after the arc [rad^2/s^2].
    """
    N = ds.size
    n = amax.size
    P = np.empty(4 * n + 2)
    Q = np.empty(4 * n + 2)
    C = np.empty(4 * n + 2)
    X = np.empty(N + 1)
    X[N] = min(X_end, caps[N])
    for k in range(N - 1, -1, -1):
        c = _rows(f1[k], f2[k], f1[k + 1], f2[k + 1], ds[k], amax, X[k + 1], P, Q, C)
        X[k] = _max_x(P, Q, C, c, caps[k])
    return X


@njit(**_OPTS)
def arc_forward(f1, f2, ds, amax, X, x_start):  # pragma: no cover - compiled
    """Squared path speeds (N + 1,) at the knots, from ``x_start``, always accelerating most.

    Every step takes the largest feasible ``u``, capped so the next knot stays within its
    controllable bound ``X`` (:func:`arc_backward`).
    """
    N = ds.size
    n = amax.size
    P = np.empty(4 * n + 2)
    Q = np.empty(4 * n + 2)
    C = np.empty(4 * n + 2)
    x = np.empty(N + 1)
    x[0] = x_start
    for k in range(N):
        c = _rows(f1[k], f2[k], f1[k + 1], f2[k + 1], ds[k], amax, X[k + 1], P, Q, C)
        nxt = x[k] + 2.0 * ds[k] * _max_u(P, Q, C, c, x[k])
        x[k + 1] = min(max(0.0, nxt), X[k + 1])
    return x


__all__ = ["PIVOT", "arc_backward", "arc_forward"]
