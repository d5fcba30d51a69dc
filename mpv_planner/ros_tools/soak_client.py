"""The client side of the node's load test: a node process, a client node, and the world it sent.

* :class:`NodeProcess` runs ``mpv_planner_node`` as a separate process (the
  environment, ``PYTHONPATH`` and ``LD_LIBRARY_PATH`` included, is passed through).
* :class:`SoakClient` publishes ``~/obstacles`` and ``~/joint_faults`` latched
  (transient-local, :data:`mpv_msgs_py.INPUT_QOS`) or with rclpy's default QoS
  (volatile, :data:`PUBLISHER_QOS`), records every ``~/trajectory`` and ``~/status``
  message, and calls the services.
* :class:`SentWorld` keeps every message sent, so that a trajectory can be checked
  against the world and C-space of exactly the messages the node had applied when it
  planned it (the ``applied`` counts of its ``~/status`` trajectory entry).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import IO, Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_msgs_py.diagnostics import JointFault
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.changes import Change, apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.scenario import ScenarioSetup
from mpv_planner.model.world import World

RECORD_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=10_000,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
"""The client's subscriptions to the latched outputs: deep, so that no publication is missed."""

PUBLISHER_QOS = {
    "latched": mm.INPUT_QOS,
    "volatile": QoSProfile(depth=mm.INPUT_DEPTH),
}
"""Input publisher QoS by kind: latched (transient-local) or rclpy's default (reliable, volatile)."""


def node_command() -> list[str]:
    """The ``mpv_planner_node`` entry point (:func:`mpv_planner.ros.node.main`) run by this Python.

    ``python -m mpv_planner.ros.node`` rather than the console script: it runs the code
    on ``PYTHONPATH`` (a source tree) even where an installed script is stale.
    """
    return [sys.executable, "-m", "mpv_planner.ros.node"]


class NodeProcess:
    """``mpv_planner_node`` in its own process.

    Args:
        name: node name (``__node``); the topics are ``/<name>/...``.
        params: node parameters.
        log: file the node's output goes to.
        env: extra environment (the caller's environment is passed through).
        args: arguments before ``--ros-args`` (``--managed``).
    """

    def __init__(
        self,
        name: str,
        params: dict[str, Any],
        log: Path,
        env: dict[str, str] | None = None,
        args: Sequence[str] = (),
    ) -> None:
        self.name, self.params, self.log_path = name, params, log
        self.args = list(args)
        self.env = {**os.environ, **(env or {})}
        repo = str(Path(__file__).resolve().parents[2])
        self.env["PYTHONPATH"] = os.pathsep.join(filter(None, [repo, self.env.get("PYTHONPATH")]))
        self.proc: subprocess.Popen | None = None
        self.started = 0.0
        """``time.perf_counter()`` when the process was started."""
        self._log: IO[str] | None = None

    def start(self) -> None:
        """Start the process (bounded: the caller waits for it with timeouts)."""
        args = [*node_command(), *self.args, "--ros-args", "-r", f"__node:={self.name}"]
        for k, v in self.params.items():
            args += ["-p", f"{k}:={v}"]
        self._log = open(self.log_path, "a")
        self.started = time.perf_counter()
        self.proc = subprocess.Popen(args, env=self.env, stdout=self._log, stderr=subprocess.STDOUT)

    def kill(self) -> None:
        """SIGKILL: no clean-up in the node (a crash)."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGKILL)
            self.proc.wait(timeout=30)
        self._close()

    def stop(self, timeout: float = 30.0) -> int | None:
        """SIGINT, then SIGKILL after ``timeout``; the exit code."""
        if self.proc is None:
            return None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=30)
        self._close()
        return self.proc.returncode

    def _close(self) -> None:
        if self._log is not None:
            self._log.close()
            self._log = None

    def rss_mib(self) -> float:
        """Resident memory of the process [MiB] (``VmRSS``), NaN when it is not running."""
        if self.proc is None or self.proc.poll() is not None:
            return float("nan")
        for line in Path(f"/proc/{self.proc.pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
        return float("nan")

    def output(self) -> str:
        """What the node printed so far."""
        return self.log_path.read_text() if self.log_path.exists() else ""


class SentWorld:
    """The messages sent to a node since it started, and the worlds they make.

    Args:
        setup: the scenario's robot, world, C-space, start and goal (the node's initial state).
        resolution: the node's checker resolution [rad].
    """

    def __init__(self, setup: ScenarioSetup, resolution: float) -> None:
        self.setup = setup
        self.settings = CheckerSettings(resolution=resolution)
        self.obstacles: list[list[Change]] = []
        self.faults: list[list[Change]] = []
        self._worlds: dict[int, World] = {0: setup.world}
        self._cspaces: dict[int, ConfigurationSpace] = {0: setup.cspace}
        self._allowed: Any = None

    def reset(self) -> None:
        """A restarted node: back to the scenario's world, nothing sent."""
        self.obstacles, self.faults = [], []
        self._worlds, self._cspaces = {0: self.setup.world}, {0: self.setup.cspace}

    def world(self, n: int) -> World:
        """The world after the first ``n`` obstacle messages (computed incrementally, memoised)."""
        k = max(i for i in self._worlds if i <= n)
        w = self._worlds[k]
        for i in range(k, n):
            w = apply_changes(w, self.setup.cspace, self.obstacles[i]).world
        self._worlds[n] = w
        return w

    def cspace(self, n: int) -> ConfigurationSpace:
        """The C-space after the first ``n`` joint-fault messages."""
        k = max(i for i in self._cspaces if i <= n)
        c = self._cspaces[k]
        for i in range(k, n):
            c = apply_changes(self.setup.world, c, self.faults[i], self.setup.start).cspace
        self._cspaces[n] = c
        return c

    def check(self, msg: JointTrajectory, applied: dict[str, int]) -> str:
        """Why the trajectory is invalid in the world of the ``applied`` messages, or ``""`` when valid.

        Every waypoint and every motion between them is checked at the checker's
        resolution, and the midpoints as well (what recovery guarantees).
        """
        n_obs, n_faults = int(applied.get("obstacles", 0)), int(applied.get("joint_faults", 0))
        if n_obs > len(self.obstacles) or n_faults > len(self.faults):
            return f"the node applied {applied} messages, more than were sent"
        world, cs = self.world(n_obs), self.cspace(n_faults)
        names, q, _ = mm.read_joint_trajectory(msg)
        if list(names) != list(cs.free_joints):
            return f"joints {list(names)} are not the free joints {list(cs.free_joints)}"
        chk = CollisionChecker(self.setup.robot, world, cs, self.settings, allowed=self._allowed)
        self._allowed = chk.allowed
        path = cs.lift(q)
        if not chk.path_valid(path):
            bad = next(i for i in range(len(path)) if not chk.is_valid(path[i])) if len(path) else 0
            return f"invalid in the world sent (state {bad}: {chk.explain(path[bad])})"
        if len(path) > 1 and not bool(np.all(chk.midpoints_valid(path[:-1], path[1:]))):
            return "a midpoint is invalid in the world sent"
        return ""


class SoakClient(Node):
    """Publishes inputs to one planner node, records its outputs, calls its services.

    Args:
        context: rclpy context.
        target: fully qualified node name (``/mpv_soak``).
        model: where every sent message is recorded.
        qos: kind of the input publishers, a key of :data:`PUBLISHER_QOS`.
    """

    def __init__(self, context: Any, target: str, model: SentWorld, qos: str = "latched") -> None:
        super().__init__("mpv_soak_client", context=context)
        self.target, self.model, self.qos = target, model, PUBLISHER_QOS[qos]
        self.cv = threading.Condition()
        self.trajectories: list[tuple[float, JointTrajectory]] = []
        self.statuses: list[tuple[float, dict[str, mm.StatusEntry]]] = []
        self.create_subscription(JointTrajectory, f"{target}/trajectory", self._on_trajectory, RECORD_QOS)
        self.create_subscription(DiagnosticArray, f"{target}/status", self._on_status, RECORD_QOS)
        self.new_publishers()
        self._rank = self.create_client(Trigger, f"{target}/rank")
        self._query = self.create_client(Trigger, f"{target}/query")

    def new_publishers(self, qos: str | None = None) -> None:
        """Fresh input publishers (of kind ``qos``, a key of :data:`PUBLISHER_QOS`; None: the same kind).

        The history of earlier (latched) ones is gone with them.
        """
        if qos is not None:
            self.qos = PUBLISHER_QOS[qos]
        for pub in (getattr(self, "obstacles_pub", None), getattr(self, "faults_pub", None)):
            if pub is not None:
                self.destroy_publisher(pub)
        # a volatile publisher meets the node's transient-local subscription too: rclpy's
        # default handler would log that incompatibility, which is expected (the node's
        # volatile subscription hears it)
        quiet = PublisherEventCallbacks(incompatible_qos=lambda _info: None)
        self.obstacles_pub = self.create_publisher(
            MarkerArray, f"{self.target}/obstacles", self.qos, event_callbacks=quiet
        )
        self.faults_pub = self.create_publisher(
            DiagnosticArray, f"{self.target}/joint_faults", self.qos, event_callbacks=quiet
        )

    def _on_trajectory(self, msg: JointTrajectory) -> None:
        with self.cv:
            self.trajectories.append((time.perf_counter(), msg))
            self.cv.notify_all()

    def _on_status(self, msg: DiagnosticArray) -> None:
        entries = {e.name: e for e in mm.read_status(msg)}
        with self.cv:
            self.statuses.append((time.perf_counter(), entries))
            self.cv.notify_all()

    # ------------------------------------------------------------------ inputs
    def send_obstacles(self, msg: MarkerArray) -> float:
        """Publish an obstacle message and record it; the send time (``perf_counter``)."""
        self.model.obstacles.append(mm.read_obstacle_markers(msg, self.model.setup.world.frame))
        self.obstacles_pub.publish(msg)
        return time.perf_counter()

    def send_faults(self, changes: Sequence[JointFault]) -> float:
        """Publish a joint-fault message and record it; the send time."""
        self.model.faults.append(list(changes))
        self.faults_pub.publish(mm.create_joint_faults(changes))
        return time.perf_counter()

    # ------------------------------------------------------------------ outputs
    def wait(self, predicate: Callable[[], Any], timeout: float) -> Any:
        """``predicate()`` once true (evaluated under the lock, after each message), else its last value."""
        deadline = time.monotonic() + timeout
        with self.cv:
            while True:
                value = predicate()
                left = deadline - time.monotonic()
                if value or left <= 0:
                    return value
                self.cv.wait(min(left, 0.05))

    def applied(self, entries: dict[str, mm.StatusEntry]) -> dict[str, int]:
        """The ``applied`` counts of a status (world entry)."""
        return json.loads(entries["world"].values.get("applied", "{}"))

    def caught_up(self, since: int = 0) -> tuple[float, dict[str, mm.StatusEntry]] | None:
        """The first status from index ``since`` on whose world holds every message sent."""
        want = {"obstacles": len(self.model.obstacles), "joint_faults": len(self.model.faults)}
        for t, s in self.statuses[since:]:
            got = self.applied(s)
            if all(got.get(k, 0) >= v for k, v in want.items()):
                return t, s
        return None

    def applied_of(self, msg: JointTrajectory) -> dict[str, int] | None:
        """The ``applied`` counts the status reports for a trajectory message (matched by its stamp)."""
        stamp = str(int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec))
        for _, s in reversed(self.statuses):
            e = s.get("trajectory")
            if e is not None and e.values.get("stamp_ns") == stamp:
                return json.loads(e.values["applied"])
        return None

    # ------------------------------------------------------------------ services
    def call(self, which: str, timeout: float = 120.0) -> tuple[bool, dict, float]:
        """Call ``~/rank`` or ``~/query``: ``(success, JSON data, latency [s])``."""
        client = self._rank if which == "rank" else self._query
        if not client.wait_for_service(timeout_sec=timeout):
            return False, {"reason": f"{which} service not available"}, float("nan")
        t0 = time.perf_counter()
        future = client.call_async(Trigger.Request())
        done = threading.Event()
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(timeout):
            return False, {"reason": f"{which} did not answer within {timeout} s"}, float("nan")
        res = future.result()
        return bool(res.success), json.loads(res.message), time.perf_counter() - t0
