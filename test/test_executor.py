"""HandOffExecutor keeps spinning while other threads destroy and create entities."""

from __future__ import annotations

import sys
import threading
import time

import pytest

rclpy = pytest.importorskip("rclpy")
from std_msgs.msg import String  # noqa: E402

from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402

pytestmark = pytest.mark.ros


def test_the_spin_survives_subscriptions_destroyed_by_another_thread_and_still_delivers():
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node("executor_churn", context=context)
    executor = HandOffExecutor(num_threads=2, context=context)
    executor.add_node(node)
    errors: list[BaseException] = []

    def spin() -> None:
        try:
            executor.spin()
        except BaseException as e:  # what would end a node's spin
            errors.append(e)

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads often, so the destroy lands inside a wait-set build
    try:
        # each subscription brings a QoS event handler; destroying it while the spinning
        # thread builds its wait set is the race the executor must survive
        for _ in range(3000):
            sub = node.create_subscription(String, "churn", lambda _m: None, 10)
            node.destroy_subscription(sub)
        sys.setswitchinterval(interval)
        got: list[str] = []
        node.create_subscription(String, "after", lambda m: got.append(m.data), 10)
        pub = node.create_publisher(String, "after", 10)
        deadline = time.monotonic() + 10.0
        while not got and time.monotonic() < deadline:
            pub.publish(String(data="still spinning"))
            time.sleep(0.05)
        assert thread.is_alive() and not errors, errors
        assert got and got[0] == "still spinning"
    finally:
        sys.setswitchinterval(interval)
        executor.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=context)
        thread.join(timeout=5.0)
