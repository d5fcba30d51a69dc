"""Joint states, joint trajectories and shared helpers: messages <-> numpy.

Functions come in read/create pairs. ``read_*`` validates a received message and
raises :class:`~mpv_planner.errors.MessageError` (naming the bad value) instead of
returning anything partial; ``create_*`` validates its arguments the same way, so a
message we publish is always one we would accept.

Message fields are filled with plain Python ``int``/``float``/``str`` values: in ROS 2
Jazzy field type checks are off by default (``ROS_PYTHON_CHECK_FIELDS``), and a wrong
type is then serialised silently as garbage instead of raising.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from builtin_interfaces.msg import Duration, Time
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from mpv_planner.errors import MessageError

_NS_PER_S = 1_000_000_000
_INT32_MAX = 2**31 - 1


# --------------------------------------------------------------------------- helpers


def stamp_or_zero(stamp: Time | None) -> Time:
    """The given stamp, or a zero ``Time`` (``"now"`` / ``"unknown"`` in ROS) when None.

    Args:
        stamp: a ``builtin_interfaces/Time`` or None.

    Returns:
        A ``Time`` message (a copy when given).

    Raises:
        MessageError: if ``stamp`` is not a ``Time``.
    """
    if stamp is None:
        return Time()
    if not isinstance(stamp, Time):
        raise MessageError(f"stamp must be a builtin_interfaces/Time or None, got {type(stamp).__name__}")
    return Time(sec=int(stamp.sec), nanosec=int(stamp.nanosec))


def to_duration(seconds: float) -> Duration:
    """Seconds to a ``builtin_interfaces/Duration`` (rounded to the nanosecond).

    Args:
        seconds: non-negative finite time [s].

    Returns:
        The duration with ``sec`` and ``nanosec`` (0 <= nanosec < 1e9).

    Raises:
        MessageError: for a negative, non-finite or too large (> int32 seconds) value.
    """
    s = float(seconds)
    if not math.isfinite(s) or s < 0.0:
        raise MessageError(f"duration must be a non-negative finite number of seconds, got {seconds!r}")
    sec, nanosec = divmod(int(round(s * _NS_PER_S)), _NS_PER_S)
    if sec > _INT32_MAX:
        raise MessageError(f"duration {seconds!r} s does not fit a builtin_interfaces/Duration (int32 seconds)")
    return Duration(sec=int(sec), nanosec=int(nanosec))


def from_duration(duration: Duration) -> float:
    """A ``builtin_interfaces/Duration`` (or ``Time``) in seconds.

    Args:
        duration: the message.

    Returns:
        ``sec + nanosec * 1e-9`` [s].
    """
    return float(duration.sec) + float(duration.nanosec) * 1e-9


def _finite_matrix(value: object, what: str, shape: tuple[int | None, ...]) -> np.ndarray:
    """A float array of ``shape`` (None = any) with only finite values, else MessageError."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as e:
        raise MessageError(f"{what} must be numbers, got {value!r}") from e
    if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
        want = "(" + ", ".join("any" if s is None else str(s) for s in shape) + ")"
        raise MessageError(f"{what} must have shape {want}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0]
        raise MessageError(f"{what} must be finite, got {arr[tuple(bad)]!r} at index {tuple(int(i) for i in bad)}")
    return arr


def _names(joint_names: Sequence[str], what: str = "joint_names") -> tuple[str, ...]:
    if isinstance(joint_names, str):
        raise MessageError(f"{what} must be a sequence of strings, got the string {joint_names!r}")
    names = tuple(joint_names)
    for n in names:
        if not isinstance(n, str) or not n:
            raise MessageError(f"{what} must be non-empty strings, got {n!r}")
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise MessageError(f"{what} must be unique, got duplicates {dup}")
    return names


# ----------------------------------------------------------------------- joint state


def read_joint_state(msg: JointState, joint_names: Sequence[str]) -> np.ndarray:
    """The positions of ``joint_names`` from a ``sensor_msgs/JointState``.

    The message may carry more joints (and in any order) than asked for; velocities
    and efforts are ignored.

    Args:
        msg: the received joint state.
        joint_names: joints whose positions are wanted, in the order wanted.

    Returns:
        Float array (len(joint_names),) of positions [rad or m].

    Raises:
        MessageError: if a wanted joint is missing or has no position, a name appears
            twice in the message, or a wanted position is NaN or infinite.
    """
    wanted = _names(joint_names)
    names = list(msg.name)
    positions = list(msg.position)
    if len(positions) != len(names):
        raise MessageError(f"JointState has {len(names)} names but {len(positions)} positions; they must match")
    index: dict[str, int] = {}
    for i, n in enumerate(names):
        if n in index:
            raise MessageError(f"JointState names joint {n!r} twice")
        index[n] = i
    missing = [n for n in wanted if n not in index]
    if missing:
        raise MessageError(f"JointState lacks joint(s) {missing}; it has: {', '.join(names) or '(none)'}")
    out = np.array([float(positions[index[n]]) for n in wanted], dtype=float)
    for n, v in zip(wanted, out):
        if not math.isfinite(v):
            raise MessageError(f"JointState position of joint {n!r} must be finite, got {v!r}")
    return out


def read_joint_state_velocities(msg: JointState, joint_names: Sequence[str]) -> np.ndarray | None:
    """The velocities of ``joint_names`` from a ``sensor_msgs/JointState``, or None when it carries none.

    Args:
        msg: the received joint state (its positions read by :func:`read_joint_state`).
        joint_names: joints whose velocities are wanted, in the order wanted.

    Returns:
        Float array (len(joint_names),) [rad/s or m/s], or None for an empty ``velocity``.

    Raises:
        MessageError: ``velocity`` is neither empty nor as long as ``name``, a wanted
            joint is missing, or a wanted velocity is NaN or infinite.
    """
    velocities = list(msg.velocity)
    if not velocities:
        return None
    names = list(msg.name)
    if len(velocities) != len(names):
        raise MessageError(
            f"JointState has {len(names)} names but {len(velocities)} velocities; they must match or be empty"
        )
    index = {n: i for i, n in enumerate(names)}
    wanted = _names(joint_names)
    missing = [n for n in wanted if n not in index]
    if missing:
        raise MessageError(f"JointState lacks joint(s) {missing}; it has: {', '.join(names) or '(none)'}")
    out = np.array([float(velocities[index[n]]) for n in wanted], dtype=float)
    for n, v in zip(wanted, out):
        if not math.isfinite(v):
            raise MessageError(f"JointState velocity of joint {n!r} must be finite, got {v!r}")
    return out


@dataclass(frozen=True)
class JointStateParts:
    """A ``sensor_msgs/JointState`` split by what each of its joints is to the planner."""

    position: np.ndarray | None
    """Positions of the planning joints in the order asked for [rad or m] (finite); None
    when the message names none of them (another publisher's joints: a gripper's)."""
    velocity: np.ndarray | None
    """Their velocities [rad/s or m/s] (finite); None when the message carries none, or
    no planning joint."""
    held: Mapping[str, float]
    """Positions of the joints outside the planning group that the message names [rad or
    m], as sent: the caller checks them against the joints' limits (a NaN among them
    does not reject the message)."""
    unknown: tuple[str, ...]
    """The names the message carries that are no joint of the robot, in message order."""


def read_joint_state_parts(
    msg: JointState,
    planning_joints: Sequence[str],
    held_joints: Sequence[str] = (),
    other_joints: Collection[str] = (),
) -> JointStateParts:
    """The planning joints', the held joints' and the unknown joints' part of a ``sensor_msgs/JointState``.

    Many systems publish several robots (or an arm and its gripper, from two drivers) on
    ``/joint_states``: a message may name any subset of the robot's joints and joints of
    other robots. The planning joints are all there or none: a message with only some of
    them is rejected.

    Args:
        msg: the received joint state.
        planning_joints: the joints planned for, in the order wanted.
        held_joints: the robot's movable joints outside the planning group.
        other_joints: further names the robot has that are neither (mimic joints): not
            unknown, not read.

    Returns:
        The parts (:class:`JointStateParts`).

    Raises:
        MessageError: names and positions of different lengths, a name twice, some but
            not all planning joints, or a non-finite planning joint position or velocity
            (:func:`read_joint_state`, :func:`read_joint_state_velocities`).
    """
    wanted, held_names = _names(planning_joints), _names(held_joints, "held_joints")
    names = list(msg.name)
    positions = list(msg.position)
    if len(positions) != len(names):
        raise MessageError(f"JointState has {len(names)} names but {len(positions)} positions; they must match")
    present = set(names)
    if len(present) != len(names):
        dup = next(n for i, n in enumerate(names) if n in names[:i])
        raise MessageError(f"JointState names joint {dup!r} twice")
    position = velocity = None
    if present.intersection(wanted):
        position = read_joint_state(msg, wanted)
        velocity = read_joint_state_velocities(msg, wanted)
    index = {n: i for i, n in enumerate(names)}
    held = {j: float(positions[index[j]]) for j in held_names if j in present}
    known = set(wanted) | set(held_names) | set(other_joints)
    unknown = tuple(n for n in names if n not in known)
    return JointStateParts(position, velocity, held, unknown)


def create_joint_state(
    joint_names: Sequence[str],
    positions: Sequence[float] | np.ndarray,
    stamp: Time | None = None,
    velocities: Sequence[float] | np.ndarray | None = None,
) -> JointState:
    """A ``sensor_msgs/JointState`` with names, positions and optionally velocities (no efforts).

    Args:
        joint_names: joint names.
        positions: positions (len(joint_names),) [rad or m], finite.
        stamp: header stamp; None gives a zero stamp.
        velocities: velocities (len(joint_names),) [rad/s or m/s], finite; None: none.

    Returns:
        The message.

    Raises:
        MessageError: on a length mismatch, duplicate names or non-finite values.
    """
    names = _names(joint_names)
    q = _finite_matrix(positions, "JointState positions", (len(names),))
    msg = JointState()
    msg.header.stamp = stamp_or_zero(stamp)
    msg.name = list(names)
    msg.position = [float(x) for x in q]
    if velocities is not None:
        v = _finite_matrix(velocities, "JointState velocities", (len(names),))
        msg.velocity = [float(x) for x in v]
    return msg


# ------------------------------------------------------------------------ trajectory


def create_joint_trajectory(
    joint_names: Sequence[str],
    positions: np.ndarray,
    times: np.ndarray,
    velocities: np.ndarray | None = None,
    frame_id: str = "",
    stamp: Time | None = None,
    accelerations: np.ndarray | None = None,
) -> JointTrajectory:
    """A ``trajectory_msgs/JointTrajectory`` from sampled positions and times.

    ``joint_trajectory_controller`` interpolates linearly with positions only, with
    cubic splines when velocities are given and quintic ones when accelerations are
    given too. For a :func:`mpv_planner.planning.trajectory.time_parameterize` result, pass
    positions and velocities and leave ``accelerations`` out: cubic interpolation
    between its samples reproduces the planned motion exactly (see that module).

    Args:
        joint_names: the movable joints, in column order.
        positions: (m, n) positions [rad or m].
        times: (m,) time from start [s], non-negative and strictly increasing (also
            after rounding to nanoseconds).
        velocities: optional (m, n) velocities [rad/s or m/s].
        frame_id: header frame (usually empty for joint trajectories).
        stamp: header stamp; None (zero) means "start when received".
        accelerations: optional (m, n) accelerations [rad/s^2 or m/s^2].

    Returns:
        The message.

    Raises:
        MessageError: on shape mismatches, non-finite values, negative or
            non-increasing times.
    """
    names = _names(joint_names)
    n = len(names)
    q = _finite_matrix(positions, "trajectory positions", (None, n))
    m = q.shape[0]
    t = _finite_matrix(times, "trajectory times", (m,))
    qd = None if velocities is None else _finite_matrix(velocities, "trajectory velocities", (m, n))
    qdd = None if accelerations is None else _finite_matrix(accelerations, "trajectory accelerations", (m, n))
    durations = [to_duration(x) for x in t]
    ns = [d.sec * _NS_PER_S + d.nanosec for d in durations]
    for k in range(1, m):
        if ns[k] <= ns[k - 1]:
            raise MessageError(
                f"trajectory times must be strictly increasing (at nanosecond resolution); "
                f"point {k} has time {t[k]!r} s after {t[k - 1]!r} s"
            )
    msg = JointTrajectory()
    msg.header.frame_id = str(frame_id)
    msg.header.stamp = stamp_or_zero(stamp)
    msg.joint_names = list(names)
    points = []
    for k in range(m):
        p = JointTrajectoryPoint()
        p.positions = [float(x) for x in q[k]]
        if qd is not None:
            p.velocities = [float(x) for x in qd[k]]
        if qdd is not None:
            p.accelerations = [float(x) for x in qdd[k]]
        p.time_from_start = durations[k]
        points.append(p)
    msg.points = points
    return msg


def _read_points(msg: JointTrajectory) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    names = _names(list(msg.joint_names), "JointTrajectory joint_names")
    n = len(names)
    rows = []
    times = []
    prev_ns = -1
    for k, p in enumerate(msg.points):
        if len(p.positions) != n:
            raise MessageError(f"JointTrajectory point {k} has {len(p.positions)} positions for {n} joints")
        rows.append([float(x) for x in p.positions])
        d = p.time_from_start
        t_ns = int(d.sec) * _NS_PER_S + int(d.nanosec)
        if t_ns < 0:
            raise MessageError(f"JointTrajectory point {k} has negative time_from_start {from_duration(d)!r} s")
        if t_ns <= prev_ns:
            raise MessageError(
                f"JointTrajectory time_from_start must be strictly increasing; point {k} has "
                f"{from_duration(d)!r} s after {prev_ns / _NS_PER_S!r} s"
            )
        prev_ns = t_ns
        times.append(from_duration(d))
    q = _finite_matrix(np.array(rows, dtype=float).reshape(len(rows), n), "JointTrajectory positions", (None, n))
    return names, q, np.array(times, dtype=float)


def read_joint_trajectory(msg: JointTrajectory) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Joint names, positions and times of a ``trajectory_msgs/JointTrajectory``.

    Args:
        msg: the trajectory.

    Returns:
        ``(joint_names, positions (m, n), times (m,) [s])``.

    Raises:
        MessageError: on duplicate or empty names, a point whose positions do not
            match the names, non-finite positions, or non-increasing times.
    """
    return _read_points(msg)


def read_joint_trajectory_velocities(msg: JointTrajectory) -> np.ndarray | None:
    """The point velocities of a ``trajectory_msgs/JointTrajectory``, if every point has them.

    Args:
        msg: the trajectory.

    Returns:
        (m, n) velocities [rad/s or m/s], or None when no point carries velocities.

    Raises:
        MessageError: if only some points carry velocities, a count does not match the
            joints, or a value is not finite.
    """
    n = len(msg.joint_names)
    have = [len(p.velocities) > 0 for p in msg.points]
    if not any(have):
        return None
    if not all(have):
        raise MessageError("JointTrajectory points must all carry velocities or none")
    rows = []
    for k, p in enumerate(msg.points):
        if len(p.velocities) != n:
            raise MessageError(f"JointTrajectory point {k} has {len(p.velocities)} velocities for {n} joints")
        rows.append([float(x) for x in p.velocities])
    return _finite_matrix(rows, "JointTrajectory velocities", (len(rows), n))


__all__ = [
    "stamp_or_zero",
    "to_duration",
    "from_duration",
    "read_joint_state",
    "create_joint_state",
    "create_joint_trajectory",
    "read_joint_trajectory",
    "read_joint_trajectory_velocities",
]
