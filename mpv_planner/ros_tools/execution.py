"""The motion a robot executes from the trajectories it receives, for recordings.

:func:`sample_execution` turns trajectories (each started when it arrives) and stops (a
change message halts the robot where it is) into joint states at a fixed rate: what the
``/joint_states`` stream of a ``mpv demo --record`` file shows. Pure Python; no ROS.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

__all__ = ["JOINT_STATES_HZ", "HOLD_S", "ExecutedTrajectory", "sample_execution"]

JOINT_STATES_HZ = 50.0
"""Rate of the recorded ``/joint_states`` stream [Hz]."""

HOLD_S = 0.5
"""How long the recorded motion holds at the end of the last trajectory [s]."""


@dataclass(frozen=True)
class ExecutedTrajectory:
    """A trajectory as the recorded robot executes it."""

    received_ns: int
    """When it arrived [ns since the epoch]: the robot starts it then."""
    joint_names: tuple[str, ...]
    """Its joints."""
    times_s: tuple[float, ...]
    """Time from start of each point [s], non-decreasing."""
    positions: tuple[tuple[float, ...], ...]
    """Positions of each point [rad or m], one value per joint."""


def _interpolate(tr: ExecutedTrajectory, t: float) -> list[float]:
    times = tr.times_s
    if t <= times[0] or len(times) == 1:
        return list(tr.positions[0])
    if t >= times[-1]:
        return list(tr.positions[-1])
    k = max(i for i in range(len(times) - 1) if times[i] <= t)
    dt = times[k + 1] - times[k]
    w = (t - times[k]) / dt if dt > 0 else 1.0
    return [a + w * (b - a) for a, b in zip(tr.positions[k], tr.positions[k + 1])]


def sample_execution(
    trajectories: Sequence[ExecutedTrajectory],
    stops_ns: Sequence[int],
    rate_hz: float = JOINT_STATES_HZ,
    hold_s: float = HOLD_S,
) -> list[tuple[int, list[str], list[float]]]:
    """Joint states along the executed motion: each trajectory from its arrival, halted at each stop.

    Trajectory k runs from its arrival until the next one arrives; a stop (a change message
    sent) after its arrival freezes it where it is. Joints a trajectory does not move (a
    locked joint left out) keep their last value. The samples run from the first arrival
    to the end of the last trajectory plus ``hold_s``.

    Args:
        trajectories: in arrival order.
        stops_ns: times of the change messages [ns].
        rate_hz: sample rate [Hz].
        hold_s: hold at the end [s].

    Returns:
        ``(stamp [ns], joint names, positions)`` per sample; names in first-seen order.
    """
    trs = [t for t in trajectories if t.times_s]
    if not trs:
        return []
    names: list[str] = list(dict.fromkeys(n for t in trs for n in t.joint_names))
    state = dict(zip(trs[0].joint_names, trs[0].positions[0]))
    end = trs[-1].received_ns + int(1e9 * (trs[-1].times_s[-1] + hold_s))
    step = int(1e9 / rate_hz)
    out = []
    k = 0
    for stamp in range(trs[0].received_ns, end + 1, step):
        while k + 1 < len(trs) and trs[k + 1].received_ns <= stamp:
            k += 1
        tr = trs[k]
        nxt = trs[k + 1].received_ns if k + 1 < len(trs) else None
        halted = [s for s in stops_ns if tr.received_ns < s <= stamp and (nxt is None or s < nxt)]
        t = ((min(halted) if halted else stamp) - tr.received_ns) / 1e9
        state.update(zip(tr.joint_names, _interpolate(tr, t)))
        out.append((stamp, names, [float(state.get(n, 0.0)) for n in names]))
    return out
