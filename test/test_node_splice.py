"""Splicing into a moving arm (``trajectory.replace: splice``), with a simulated arm that
follows each trajectory as ``joint_trajectory_controller`` does and publishes its
``/joint_states`` with velocities."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

from test_node import FRAME, Ros, checker_for, sphere, trajectory_arrays  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.changes import AddObstacle  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.ros import splice  # noqa: E402

pytestmark = pytest.mark.ros

JOINTS = ["joint1", "joint2", "joint3"]
ACCELERATION = 2.0  # the node's default trajectory.acceleration_limit [rad/s^2]


def _stamp_ns(msg) -> int:
    return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)


class SimulatedArm:
    """Follows trajectories as joint_trajectory_controller does (positions and velocities given).

    A new trajectory replaces the running one when it arrives. Until its ``header.stamp``
    the arm moves from its state at arrival to the first point by a cubic (the
    controller's interpolation from the current state); from the stamp on it follows
    the new trajectory's cubic Hermite interpolation.
    """

    def __init__(self) -> None:
        self.segments: list[tuple[int, int, np.ndarray, np.ndarray, np.ndarray]] = []
        """(arrival ns, start ns, times, positions, velocities) per trajectory."""
        self.lock = threading.Lock()

    def follow(self, msg, arrival_ns: int) -> None:
        _, q, t, v = trajectory_arrays(msg)
        with self.lock:
            self.segments.append((arrival_ns, _stamp_ns(msg), t, q, v))

    def state(self, now_ns: int) -> tuple[np.ndarray, np.ndarray] | None:
        with self.lock:
            live = [s for s in self.segments if s[0] <= now_ns]
            if not live:
                return None
            arrival, start, t, q, v = live[-1]
            if now_ns >= start or len(live) == 1:
                return splice.trajectory_state(t, q, v, (now_ns - start) / 1e9)
            a_prev = live[-2]
        q0, v0 = splice.trajectory_state(a_prev[2], a_prev[3], a_prev[4], (arrival - a_prev[1]) / 1e9)
        # cubic from the state at arrival to the first point at the stamp
        times = np.array([0.0, (start - arrival) / 1e9])
        return splice.trajectory_state(times, np.vstack([q0, q[0]]), np.vstack([v0, v[0]]), (now_ns - arrival) / 1e9)


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


def test_splice_starts_at_the_predicted_state_with_its_velocity_and_accelerations_within_limits(ros):
    scenario = load_scenario("cluttered")
    # a lead far above the recovery's time, so the splice is not refused as late on a loaded machine
    with ros.session(trajectory__replace="splice", trajectory__splice_lead=0.5) as (node, client):
        arm = SimulatedArm()
        clock = node.get_clock()
        received: list[tuple[int, object]] = []
        seen = threading.Event()

        def on_trajectory(msg) -> None:
            now = clock.now().nanoseconds
            arm.follow(msg, now)
            received.append((now, msg))
            seen.set()

        from trajectory_msgs.msg import JointTrajectory

        sub = client.create_subscription(JointTrajectory, f"{client.target}/trajectory", on_trajectory, mm.LATCHED_QOS)
        stop = threading.Event()

        def publish_states() -> None:
            while not stop.is_set():
                state = arm.state(clock.now().nanoseconds)
                if state is not None:
                    client.joint_states.publish(mm.create_joint_state(JOINTS, state[0], velocities=state[1]))
                time.sleep(0.01)

        states = threading.Thread(target=publish_states, daemon=True)
        states.start()
        try:
            assert client.rank()[0] and client.query()[0]
            assert client.wait(lambda: received, 10.0)
            time.sleep(1.0)  # the arm is under way
            moving = arm.state(clock.now().nanoseconds)
            assert moving is not None and np.linalg.norm(moving[1]) > 0.05, "the arm moves"
            n = len(received)
            far = sphere("splice/far", (2.5, 2.5, 0.1))
            client.obstacles.publish(mm.create_obstacle_markers([far], FRAME))
            assert client.wait(lambda: len(received) > n, 30.0), "a new trajectory"
            arrival, new = received[n]
            _, old = received[n - 1]
            start = _stamp_ns(new)
            assert start > arrival, "it arrives before it starts (the lead covers the planning)"
            names, q, t, v = trajectory_arrays(new)
            assert names == JOINTS
            _, q_old, t_old, v_old = trajectory_arrays(old)
            q_pred, v_pred = splice.trajectory_state(t_old, q_old, v_old, (start - _stamp_ns(old)) / 1e9)
            np.testing.assert_allclose(q[0], q_pred, atol=1e-9, err_msg="first point = predicted state")
            np.testing.assert_allclose(v[0], v_pred, atol=1e-6, err_msg="velocity continuity at the splice")
            assert np.linalg.norm(v[0]) > 0.05, "it starts moving, not at rest"
            # the arm itself: no velocity jump where the new trajectory takes over
            before = arm.state(start - 100)
            after = arm.state(start + 100)
            assert before is not None and after is not None
            np.testing.assert_allclose(before[1], after[1], atol=1e-5)
            mean_acc = np.abs(np.diff(v, axis=0)) / np.diff(t)[:, None]
            assert np.all(mean_acc <= ACCELERATION * (1 + 1e-6) + 1e-9), mean_acc.max()
            checker, setup = checker_for(scenario, [AddObstacle(far)])
            assert checker.path_valid(setup.cspace.lift(q)), "what the arm executes is collision-free"
        finally:
            stop.set()
            states.join(timeout=5.0)
            client.destroy_subscription(sub)


def test_trajectory_state_interpolates_as_a_cubic_hermite_through_the_samples():
    times = np.array([0.0, 1.0, 3.0])
    q = np.array([[0.0], [1.0], [2.0]])
    v = np.array([[0.0], [1.0], [0.0]])
    for k in range(3):
        pos, vel = splice.trajectory_state(times, q, v, float(times[k]))
        np.testing.assert_allclose(pos, q[k])
        np.testing.assert_allclose(vel, v[k])
    eps = 1e-6
    p1, _ = splice.trajectory_state(times, q, v, 0.5 - eps)
    p2, v_mid = splice.trajectory_state(times, q, v, 0.5 + eps)
    np.testing.assert_allclose((p2 - p1) / (2 * eps), v_mid, rtol=1e-6)
    pos, vel = splice.trajectory_state(times, q, v, 5.0)
    np.testing.assert_allclose(pos, q[-1])
    np.testing.assert_allclose(vel, 0.0)


def test_predict_refuses_without_velocities_and_after_the_end():
    from mpv_planner.ros.published import Active

    times = np.array([0.0, 1.0])
    q = np.array([[0.0], [1.0]])
    v = np.array([[0.0], [0.0]])
    active = Active(np.zeros((2, 1)), ("j",), 2, 1.0, "ranked", 0, 0, {}, (times, q, v))
    start, why = splice.predict(active, False, 0, 0.1)
    assert start is None and why
    start, why = splice.predict(active, True, 2_000_000_000, 0.1)
    assert start is None and why


def test_lead_estimate_is_twice_the_measured_time_and_never_below_the_shortest_lead():
    lead = splice.LeadEstimate(initial_s=0.2, min_lead_s=0.5)
    assert lead.lead_s() == 0.5
    lead.measured(1.0)  # a slow publication counts at once
    assert lead.lead_s() == 2.0
    lead.min_lead_s = 0.0
    for _ in range(200):  # fast ones bring it down slowly
        lead.measured(0.01)
    assert lead.lead_s() == pytest.approx(0.02, rel=1e-3)
