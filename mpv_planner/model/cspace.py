"""Configuration space over a robot's planning joints, with joint faults.

Terminology used across the library:

* **full** configuration: a vector over the planning joints (``joint_names``), the
  dimension ``dim(S)`` the roadmap is built in;
* **reduced** configuration: a vector over the joints that can still move
  (``free_joints``), the dimension ``dim(X)`` of the changed C-space;
* **robot** configuration: a vector over every movable joint of the robot, with
  joints that are not planned held at their reference value (:meth:`ConfigurationSpace.hold`
  moves them: a gripper's fingers that opened).

``project`` and ``lift`` implement Eq. 1 of the paper, generalised to any set of
locked joints: projection selects the free coordinates, lifting re-inserts the lock
values. A joint whose range is restricted stays free; configurations outside the
restricted range are simply invalid (nothing is clamped).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from mpv_planner import kernels
from mpv_planner.errors import ConfigurationError, CSpaceError, UnknownJointError, unknown_name

TWO_PI = 2.0 * math.pi
_BOUNDS_TOL = 1e-9
"""Slack of :meth:`ConfigurationSpace.within_bounds` [rad or m]."""


def wrap_angle(x: np.ndarray | float) -> np.ndarray:
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(x) + math.pi) % TWO_PI - math.pi


def _finite(value: float, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError) as e:
        raise CSpaceError(f"{what} must be a number, got {value!r}") from e
    if not math.isfinite(v):
        raise CSpaceError(f"{what} must be finite, got {value!r}")
    return v


@dataclass
class ConfigurationSpace:
    """Planning joints, their bounds, locked joints and restricted ranges.

    Args:
        joint_names: planning joints, in order.
        lower: lower position limit per planning joint [rad or m].
        upper: upper position limit per planning joint [rad or m].
        continuous: True for joints without limits (revolute, wrapped to [-pi, pi)).
        robot_joint_names: every movable joint of the robot, in robot order.
        reference: robot configuration that holds the joints that are not planned.
        held_limits: the robot's limits of the joints that are not planned (see the field).

    Raises:
        CSpaceError: on inconsistent sizes, NaN bounds or lower > upper.
    """

    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    continuous: np.ndarray
    robot_joint_names: tuple[str, ...] = ()
    reference: np.ndarray | None = None
    locked: dict[str, float] = field(default_factory=dict)
    """Locked joints and their values."""
    limited: dict[str, tuple[float, float]] = field(default_factory=dict)
    """Joints whose range is restricted, and the restricted range."""
    version: int = 0
    """Increases on every accepted edit."""
    held_limits: dict[str, tuple[float, float] | None] = field(default_factory=dict)
    """The robot's limits of each joint that is not planned [rad or m] (None: continuous),
    which :meth:`hold` checks values against; :meth:`from_robot` fills it."""

    def __post_init__(self) -> None:
        self.joint_names = tuple(self.joint_names)
        n = len(self.joint_names)
        if n == 0:
            raise CSpaceError("a configuration space needs at least one planning joint")
        if len(set(self.joint_names)) != n:
            raise CSpaceError(f"duplicate planning joints in {self.joint_names}")
        self.lower = np.asarray(self.lower, dtype=float).reshape(-1).copy()
        self.upper = np.asarray(self.upper, dtype=float).reshape(-1).copy()
        self.continuous = np.asarray(self.continuous, dtype=bool).reshape(-1).copy()
        self._any_continuous = bool(self.continuous.any())  # read per difference: a flag, not a reduction
        if not (self.lower.size == self.upper.size == self.continuous.size == n):
            raise CSpaceError("lower, upper and continuous must have one entry per planning joint")
        self.lower[self.continuous] = -math.pi
        self.upper[self.continuous] = math.pi
        if not (np.all(np.isfinite(self.lower)) and np.all(np.isfinite(self.upper))):
            raise CSpaceError("joint limits must be finite")
        if np.any(self.lower > self.upper):
            bad = [self.joint_names[i] for i in np.flatnonzero(self.lower > self.upper)]
            raise CSpaceError(f"lower > upper for joints {bad}")
        if not self.robot_joint_names:
            self.robot_joint_names = self.joint_names
        self.robot_joint_names = tuple(self.robot_joint_names)
        missing = [j for j in self.joint_names if j not in self.robot_joint_names]
        if missing:
            raise UnknownJointError(unknown_name("joint", missing[0], self.robot_joint_names))
        self._index = {j: i for i, j in enumerate(self.joint_names)}
        self._robot_index = np.array([self.robot_joint_names.index(j) for j in self.joint_names])
        if self.reference is None:
            self.reference = np.zeros(len(self.robot_joint_names))
        self.reference = np.asarray(self.reference, dtype=float).reshape(-1).copy()
        if self.reference.size != len(self.robot_joint_names):
            raise CSpaceError("reference must have one value per robot joint")
        self.nominal_lower = self.lower.copy()
        """The robot's own limits per planning joint, before any restriction."""
        self.nominal_upper = self.upper.copy()
        self._refresh()

    # ------------------------------------------------------------------ factories
    @classmethod
    def from_robot(
        cls,
        robot,
        planning_joints: Sequence[str] | None = None,
        reference: Sequence[float] | Mapping[str, float] | None = None,
    ) -> ConfigurationSpace:
        """A C-space over ``planning_joints`` (default: every movable joint) of ``robot``.

        Args:
            robot: a :class:`~mpv_planner.model.robot.RobotModel`.
            planning_joints: subset of ``robot.joint_names`` to plan for.
            reference: values of the robot's joints (vector in robot order or a mapping)
                for joints that are not planned; zeros (clipped to limits) by default.

        Raises:
            UnknownJointError: a planning joint the robot does not have.
        """
        names = tuple(robot.joint_names if planning_joints is None else planning_joints)
        for j in names:
            if j not in robot.joint_names:
                raise UnknownJointError(unknown_name("joint", j, robot.joint_names))
        idx = [robot.joint_names.index(j) for j in names]
        ref = np.clip(np.zeros(robot.dof), robot.lower, robot.upper)
        ref[robot.continuous] = 0.0
        if isinstance(reference, Mapping):
            for j, v in reference.items():
                if j not in robot.joint_names:
                    raise UnknownJointError(unknown_name("joint", j, robot.joint_names))
                ref[robot.joint_names.index(j)] = float(v)
        elif reference is not None:
            ref = np.asarray(reference, dtype=float).reshape(-1)
        held_limits: dict[str, tuple[float, float] | None] = {
            j: None if robot.continuous[i] else (float(robot.lower[i]), float(robot.upper[i]))
            for i, j in enumerate(robot.joint_names)
            if j not in names
        }
        return cls(
            joint_names=names,
            lower=robot.lower[idx],
            upper=robot.upper[idx],
            continuous=robot.continuous[idx],
            robot_joint_names=robot.joint_names,
            reference=ref,
            held_limits=held_limits,
        )

    def copy(self) -> ConfigurationSpace:
        """An independent copy with the same faults."""
        c = ConfigurationSpace(
            joint_names=self.joint_names,
            lower=self.nominal_lower,
            upper=self.nominal_upper,
            continuous=self.continuous,
            robot_joint_names=self.robot_joint_names,
            reference=self.reference,
            held_limits=dict(self.held_limits),
        )
        c.locked = dict(self.locked)
        c.limited = dict(self.limited)
        c.version = self.version
        c._refresh()
        return c

    # ------------------------------------------------------------------ properties
    @property
    def dim(self) -> int:
        """Number of planning joints (dimension of the full C-space)."""
        return len(self.joint_names)

    @property
    def free_joints(self) -> tuple[str, ...]:
        """Planning joints that are not locked, in planning order."""
        return tuple(self.joint_names[i] for i in self.free_index)

    @property
    def reduced_dim(self) -> int:
        """Dimension of the reduced (changed) C-space."""
        return int(self.free_index.size)

    def index(self, joint: str) -> int:
        """Position of ``joint`` in the full configuration.

        Raises:
            UnknownJointError: when ``joint`` is not a planning joint.
        """
        try:
            return self._index[joint]
        except KeyError:
            raise UnknownJointError(unknown_name("joint", joint, self.joint_names)) from None

    def held_joints(self) -> dict[str, float]:
        """The robot's movable joints that are not planned, at the values they are held at."""
        planned = set(self.joint_names)
        ref = np.asarray(self.reference)
        return {j: float(ref[i]) for i, j in enumerate(self.robot_joint_names) if j not in planned}

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Current (lower, upper) over the full configuration, faults applied."""
        return self._lo.copy(), self._hi.copy()

    def reduced_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Current (lower, upper) over the reduced configuration."""
        return self._lo[self.free_index].copy(), self._hi[self.free_index].copy()

    def limits_dict(self) -> dict[str, list[float]]:
        """Current limits of the free joints, ``{joint: [lower, upper]}``."""
        return {self.joint_names[i]: [float(self._lo[i]), float(self._hi[i])] for i in self.free_index}

    def key(self) -> dict:
        """What identifies this C-space for caches: joints, bounds and faults."""
        return {
            "joint_names": list(self.joint_names),
            "lower": [round(float(x), 9) for x in self.nominal_lower],
            "upper": [round(float(x), 9) for x in self.nominal_upper],
            "reference": [round(float(x), 9) for x in np.asarray(self.reference)],
        }

    # ------------------------------------------------------------------ edits
    def lock(self, joint: str, value: float) -> None:
        """Lock ``joint`` at ``value``; it leaves the reduced C-space.

        Raises:
            UnknownJointError: ``joint`` is not a planning joint.
            CSpaceError: ``value`` is not finite or outside the joint's current range.
        """
        i = self.index(joint)
        v = _finite(value, f"lock value of {joint!r}")
        if self.continuous[i] and joint not in self.limited:
            v = float(wrap_angle(v))
        lo, hi = self.limited.get(joint, (self.nominal_lower[i], self.nominal_upper[i]))
        if not (lo - 1e-9 <= v <= hi + 1e-9):
            raise CSpaceError(f"lock value {v} of joint {joint!r} is outside its range [{lo}, {hi}]")
        self.locked[joint] = min(max(v, lo), hi)
        self.version += 1
        self._refresh()

    def limit(self, joint: str, lower: float, upper: float) -> None:
        """Restrict ``joint`` to [lower, upper] (within its own limits).

        Raises:
            UnknownJointError: ``joint`` is not a planning joint.
            CSpaceError: non-finite bounds, lower > upper, or a range outside the joint's limits.
        """
        i = self.index(joint)
        lo = _finite(lower, f"lower limit of {joint!r}")
        hi = _finite(upper, f"upper limit of {joint!r}")
        if lo > hi:
            raise CSpaceError(f"lower {lo} > upper {hi} for joint {joint!r}")
        nlo, nhi = self.nominal_lower[i], self.nominal_upper[i]
        if lo < nlo - 1e-9 or hi > nhi + 1e-9:
            raise CSpaceError(f"range [{lo}, {hi}] of joint {joint!r} exceeds its limits [{nlo}, {nhi}]")
        if joint in self.locked and not (lo - 1e-9 <= self.locked[joint] <= hi + 1e-9):
            raise CSpaceError(f"joint {joint!r} is locked at {self.locked[joint]}, outside the new range [{lo}, {hi}]")
        self.limited[joint] = (max(lo, nlo), min(hi, nhi))
        self.version += 1
        self._refresh()

    def clear(self, joint: str) -> None:
        """Remove any lock or restriction of ``joint``.

        Raises:
            UnknownJointError: ``joint`` is not a planning joint.
        """
        self.index(joint)
        changed = self.locked.pop(joint, None) is not None
        changed |= self.limited.pop(joint, None) is not None
        if changed:
            self.version += 1
            self._refresh()

    def clear_all(self) -> None:
        """Remove every lock and restriction."""
        if self.locked or self.limited:
            self.locked.clear()
            self.limited.clear()
            self.version += 1
            self._refresh()

    def hold(self, values: Mapping[str, float]) -> None:
        """Hold joints outside the planning group at new values (all or none).

        The joints that are not planned are posed at :attr:`reference` in every state;
        this moves them (a gripper's fingers that opened, read from ``/joint_states``).

        Raises:
            UnknownJointError: a name that is no robot joint, or a planning joint (lock
                it instead).
            ConfigurationError: a value that is not finite or outside the joint's limits
                (:attr:`held_limits`; the message names the joint, the value and the
                limits), or a joint whose limits are unknown.
        """
        ref = np.array(self.reference, dtype=float)
        for j, v in values.items():
            if j in self._index:
                raise UnknownJointError(f"joint {j!r} is a planning joint: lock it instead of holding it")
            if j not in self.robot_joint_names:
                raise UnknownJointError(unknown_name("joint", j, self.robot_joint_names))
            if j not in self.held_limits:
                raise ConfigurationError(f"held joint {j!r}: its limits are unknown (build the C-space from_robot)")
            ref[self.robot_joint_names.index(j)] = held_value(j, v, self.held_limits[j])
        if values:
            self.reference = ref
            self.version += 1

    def _refresh(self) -> None:
        lo, hi = self.nominal_lower.copy(), self.nominal_upper.copy()
        for j, (a, b) in self.limited.items():
            i = self._index[j]
            lo[i], hi[i] = a, b
        self._wrap_mask = self.continuous.copy()
        for j in self.limited:
            self._wrap_mask[self._index[j]] = False
        for j, v in self.locked.items():
            i = self._index[j]
            lo[i] = hi[i] = v
        self._lo, self._hi = lo, hi
        locked_mask = np.zeros(self.dim, dtype=bool)
        for j in self.locked:
            locked_mask[self._index[j]] = True
        self.locked_mask = locked_mask
        self.free_index = np.flatnonzero(~locked_mask)
        self._lock_values = np.array([self.locked.get(j, 0.0) for j in self.joint_names])

    # ------------------------------------------------------------------ maps
    def check_full(self, q: np.ndarray, what: str = "configuration") -> np.ndarray:
        """``q`` as a float array of shape (n,) or (B, n), finite.

        Raises:
            ConfigurationError: wrong size or non-finite values.
        """
        arr = np.asarray(q, dtype=float)
        if arr.shape[-1:] != (self.dim,) or arr.ndim > 2:
            raise ConfigurationError(
                f"{what} must have {self.dim} values (joints {list(self.joint_names)}), got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise ConfigurationError(f"{what} must be finite, got {q!r}")
        return arr

    def project(self, q_full: np.ndarray) -> np.ndarray:
        """Full -> reduced configuration(s) (Eq. 1): keep the free coordinates."""
        return np.asarray(q_full, dtype=float)[..., self.free_index]

    def lift(self, q_reduced: np.ndarray) -> np.ndarray:
        """Reduced -> full configuration(s): insert the lock values."""
        qr = np.asarray(q_reduced, dtype=float)
        if qr.shape[-1] != self.reduced_dim:
            raise ConfigurationError(
                f"reduced configuration must have {self.reduced_dim} values "
                f"(joints {list(self.free_joints)}), got shape {qr.shape}"
            )
        out = np.broadcast_to(self._lock_values, qr.shape[:-1] + (self.dim,)).copy()
        out[..., self.free_index] = qr
        return out

    def constrain(self, q_full: np.ndarray) -> np.ndarray:
        """``lift(project(q_full))``: full configuration(s) with locked joints at their values."""
        out = np.array(q_full, dtype=float, copy=True)
        out[..., self.locked_mask] = self._lock_values[self.locked_mask]
        return out

    def to_robot(self, q_full: np.ndarray) -> np.ndarray:
        """Full configuration(s) -> robot configuration(s) (non-planned joints at reference)."""
        q = np.asarray(q_full, dtype=float)
        ref = np.asarray(self.reference)  # set in __post_init__, never None after it
        out = np.broadcast_to(ref, q.shape[:-1] + (ref.size,)).copy()
        out[..., self._robot_index] = q
        return out

    def from_robot_configuration(self, q_robot: np.ndarray) -> np.ndarray:
        """Robot configuration(s) -> full configuration(s)."""
        return np.asarray(q_robot, dtype=float)[..., self._robot_index]

    def from_mapping(self, values: Mapping[str, float], default: np.ndarray | None = None) -> np.ndarray:
        """A full configuration from ``{joint: value}``; missing joints from ``default``.

        Raises:
            UnknownJointError: a name that is not a planning joint.
            ConfigurationError: a missing joint with no default, or a non-finite value.
        """
        q = None if default is None else np.array(default, dtype=float)
        if q is None:
            missing = [j for j in self.joint_names if j not in values]
            if missing:
                raise ConfigurationError(f"configuration lacks joints {missing}")
            q = np.zeros(self.dim)
        for j, v in values.items():
            q[self.index(j)] = float(v)
        return self.check_full(q)

    # ------------------------------------------------------------------ geometry
    def within_bounds(self, q_full: np.ndarray, tol: float = _BOUNDS_TOL) -> np.ndarray:
        """Whether each configuration lies inside the current bounds (locks included).

        Continuous joints (unless range-limited) count modulo 2 pi. Compiled
        (:func:`kernels.within_bounds`): one OMPL callback checks one state, and a dozen
        small numpy operations cost more than the check.
        """
        q = np.asarray(q_full, dtype=float)
        Q = np.ascontiguousarray(q.reshape(-1, self.dim))
        return kernels.within_bounds(Q, self._lo, self._hi, self._wrap_mask, float(tol)).reshape(q.shape[:-1])[()]

    def out_of_bounds_joints(self, q_full: np.ndarray) -> list[str]:
        """Names of the joints of a single configuration outside the current bounds."""
        q = np.asarray(q_full, dtype=float).copy()
        q[self._wrap_mask] = wrap_angle(q[self._wrap_mask])
        bad = (q < self._lo - 1e-9) | (q > self._hi + 1e-9)
        return [self.joint_names[i] for i in np.flatnonzero(bad)]

    def difference(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """``b - a`` per joint, continuous joints along the shorter arc."""
        d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
        if self._any_continuous:
            d[..., self.continuous] = wrap_angle(d[..., self.continuous])
        return d

    def distance(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Euclidean C-space distance, continuous joints wrapped (batched over leading axes)."""
        return np.linalg.norm(self.difference(a, b), axis=-1)

    def interpolate(self, a: np.ndarray, b: np.ndarray, t: np.ndarray | float) -> np.ndarray:
        """``a + t (b - a)`` along the wrapped difference; ``t`` broadcasts as (..., 1)."""
        a = np.asarray(a, dtype=float)
        t = np.asarray(t, dtype=float)
        out = a + t[..., None] * self.difference(a, b) if t.ndim else a + float(t) * self.difference(a, b)
        if self._any_continuous:
            out[..., self.continuous] = wrap_angle(out[..., self.continuous])
        return out

    def discretize(self, a: np.ndarray, b: np.ndarray, resolution: float) -> np.ndarray:
        """States from ``a`` to ``b`` (both included) no farther apart than ``resolution``."""
        n = max(1, int(math.ceil(float(self.distance(a, b)) / resolution)))
        return self.interpolate(a, b, np.linspace(0.0, 1.0, n + 1))

    def sample(self, rng: np.random.Generator, count: int) -> np.ndarray:
        """``count`` uniform samples inside the current bounds, shape (count, n)."""
        return rng.uniform(self._lo, self._hi, size=(count, self.dim))

    def path_length(self, path: np.ndarray) -> float:
        """Sum of C-space distances between consecutive configurations."""
        p = np.asarray(path, dtype=float)
        if len(p) < 2:
            return 0.0
        return float(np.sum(self.distance(p[:-1], p[1:])))


def split_held(
    robot, planning_joints: Sequence[str], values: Mapping[str, float]
) -> tuple[dict[str, float], dict[str, float]]:
    """Split joint values into planning joints and joints held outside the planning group.

    A start state (a scenario's ``start``, a ``/joint_states`` message) may give values
    for robot joints that are not planned (a gripper's fingers): they are held at those
    values while the planning joints move.

    Args:
        robot: a :class:`~mpv_planner.model.robot.RobotModel`.
        planning_joints: the planning joints.
        values: ``{joint: value}`` [rad or m].

    Returns:
        ``(planned, held)``: the values of planning joints, and of the other movable
        joints (each within the robot's limits; continuous ones wrapped to [-pi, pi)).

    Raises:
        UnknownJointError: a name that is no movable joint of the robot (a mimic joint
            names the joint it follows).
        ConfigurationError: a held value that is not finite or outside the joint's
            limits (the message names the joint, the value and the limits).
    """
    planned_names = set(planning_joints)
    planned: dict[str, float] = {}
    held: dict[str, float] = {}
    for j, v in values.items():
        if j in planned_names:
            planned[j] = v
            continue
        if j not in robot.joint_names:
            mimic = getattr(robot, "mimic_joints", {}).get(j)
            if mimic is not None:
                raise UnknownJointError(
                    f"joint {j!r} mimics {mimic[0]!r} (position = {mimic[1]} * {mimic[0]} + {mimic[2]}); "
                    f"give a value for {mimic[0]!r} instead"
                )
            raise UnknownJointError(unknown_name("joint", j, robot.joint_names))
        i = robot.joint_names.index(j)
        held[j] = held_value(j, v, None if robot.continuous[i] else (float(robot.lower[i]), float(robot.upper[i])))
    return planned, held


def held_value(joint: str, value: float, limits: tuple[float, float] | None) -> float:
    """A held joint's value checked against its limits (None: continuous, wrapped to [-pi, pi)).

    Raises:
        ConfigurationError: not finite, or outside ``limits`` by more than 1e-9 (the
            message names the joint, the value and the limits).
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ConfigurationError(f"held joint {joint!r} must have a number as its value, got {value!r}") from None
    if not math.isfinite(x):
        raise ConfigurationError(f"held joint {joint!r} must have a finite value, got {value!r}")
    if limits is None:
        return float(wrap_angle(x))
    lo, hi = limits
    if not lo - _BOUNDS_TOL <= x <= hi + _BOUNDS_TOL:
        raise ConfigurationError(f"held joint {joint!r} value {x} is outside its limits [{lo}, {hi}]")
    return min(max(x, lo), hi)
