"""``python -m mpv_planner.ros_tools.cold_start``: time from starting the node process to its services.

Starts ``mpv_planner_node`` (scenario ``cluttered``) in a process of its own on a ROS
domain of its own and prints the time until ``~/rank`` is discovered. Run it after
emptying numba's cache for a cold start::

    find mpv_planner -name '*.nbi' -delete -o -name '*.nbc' -delete
    python -m mpv_planner.ros_tools.cold_start
"""

from __future__ import annotations

import os
import random
import sys
import tempfile
import time
from pathlib import Path

import rclpy
from std_srvs.srv import Trigger

from mpv_planner.ros_tools.soak_client import NodeProcess


def main() -> int:
    """Start the node, wait for ``~/rank``, print the time [s], stop the node."""
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = random.randint(101, 215)
    with tempfile.TemporaryDirectory(prefix="mpv_cold_") as tmp:
        log = Path(tmp) / "node.log"
        node = NodeProcess("mpv_cold", {"scenario": "cluttered"}, log, {"ROS_DOMAIN_ID": str(domain)})
        context = rclpy.Context()
        rclpy.init(context=context, args=[], domain_id=domain)
        probe = rclpy.create_node("mpv_cold_probe", context=context)
        rank = probe.create_client(Trigger, "/mpv_cold/rank")
        t0 = time.perf_counter()
        node.start()
        try:
            while not rank.wait_for_service(timeout_sec=0.5):
                if node.proc is not None and node.proc.poll() is not None:
                    print(f"the node exited:\n{node.output()[-3000:]}", file=sys.stderr)
                    return 1
            print(f"start to ~/rank available: {time.perf_counter() - t0:.1f} s")
        finally:
            node.stop()
            probe.destroy_node()
            rclpy.try_shutdown(context=context)
        print(node.output()[-1500:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
