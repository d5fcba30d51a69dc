"""``mpv demo --ros``: drive the planner node over real ROS 2 topics and services.

One process, two nodes, each on its own executor and thread: the planner node
(:mod:`mpv_planner.ros.node`, on a :class:`~mpv_planner.ros.node.HandOffExecutor`) and a
scripted fault injector (single-threaded), so the injector's receiving side never
queues behind the planner's callbacks, as in a deployment where they are separate
processes. For each scenario the injector sets the node's ``scenario`` parameter,
calls ``~/rank`` and ``~/query`` (the first trajectory), then sends the scenario's
changes as real messages — each obstacle edit as a ``MarkerArray`` on
``~/obstacles``, consecutive joint locks and limits together as one ``DiagnosticArray``
on ``~/joint_faults`` (a whole arm failing is one report),
a query time limit as a ``query.time_limit`` parameter set — and measures, for each,
the time from publishing the message to receiving the republished
``JointTrajectory`` (the benchmark figure: median per scenario).

With ``record`` (``mpv demo --record FILE.mcap``) the injector writes an MCAP recording
(:class:`~mpv_planner.ros.recording.McapRecorder`): ``/robot_description`` (the scenario's
URDF, ``std_msgs/String``), every change message as sent on ``~/obstacles`` and
``~/joint_faults``, every ``~/trajectory``, ``~/status`` and ``~/markers`` message the node
published, each stamped when it was sent or received, and a ``/joint_states`` stream at
:data:`~mpv_planner.ros_tools.execution.JOINT_STATES_HZ` of the executed motion
(:func:`~mpv_planner.ros_tools.execution.sample_execution`): the robot follows
each trajectory from its arrival, stops where it is when a change message is sent, and
follows the next trajectory from its first point (the query start) when that arrives. The
demo sends the changes right after the first trajectory arrives, so the robot stops a few
milliseconds into it, close to the start.

Discovery defaults to ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` when unset, so the
demo never talks to other machines.
"""

from __future__ import annotations

import json
import os
import statistics
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from mpv_planner.ros_tools.execution import ExecutedTrajectory, sample_execution

_INSTALL_HINT = 'install the ROS 2 Python packages with  pip install ".[ros]"  (or source a ROS 2 Jazzy installation)'


@dataclass
class ScenarioReport:
    """What the demo measured for one scenario."""

    scenario: str
    ok: bool = False
    error: str = ""
    rank_time_s: float = float("nan")
    roadmap_nodes: int = 0
    ranked_paths: int = 0
    changes: int = 0
    trajectories: int = 0
    latencies_ms: list[float] = field(default_factory=list)
    method: str = "-"
    nodes: int = 0
    joints: str = ""
    duration_s: float = float("nan")
    """Execution time of the last trajectory received: its duration [s]."""
    vertices: int = -1
    """Waypoints the last trajectory received was timed through (-1: not known)."""

    @property
    def median_ms(self) -> float:
        return statistics.median(self.latencies_ms) if self.latencies_ms else float("nan")


def _fmt(x: float, spec: str = ".1f") -> str:
    return "-" if x != x else format(x, spec)


def _table(reports: Sequence[ScenarioReport]) -> str:
    header = [
        "scenario",
        "changes",
        "trajectories",
        "median [ms]",
        "max [ms]",
        "method",
        "nodes",
        "execution [s]",
        "vertices",
        "joints",
        "rank [s]",
        "result",
    ]
    rows = [
        [
            r.scenario,
            str(r.changes),
            str(r.trajectories),
            _fmt(r.median_ms),
            _fmt(max(r.latencies_ms) if r.latencies_ms else float("nan")),
            r.method,
            str(r.nodes),
            _fmt(r.duration_s, ".2f"),
            str(r.vertices) if r.vertices >= 0 else "-",
            r.joints,
            _fmt(r.rank_time_s, ".2f"),
            "ok" if r.ok else f"FAILED: {r.error}",
        ]
        for r in reports
    ]
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(header)]

    def line(cells: list[str]) -> str:
        return "  ".join(
            c.ljust(w) if i in (0, 5, 9, 11) else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths))
        )

    return "\n".join([line(header), line(["-" * w for w in widths]), *map(line, rows)])


def run_ros_demo(scenarios: list[str], seed: int | None = None, record: str | None = None) -> int:
    """Run the planner node and a fault injector in one process over real topics.

    Args:
        scenarios: scenario names or YAML files, run in order.
        seed: overrides the scenarios' planner seed (node parameter ``seed``).
        record: MCAP file to record the demo's messages and the executed motion into
            (needs ``mcap-ros2-support``); None records nothing.

    Returns:
        0 when every scenario ranked, answered its query and republished a valid
        trajectory after each change; 1 when something failed; 2 without rclpy.
    """
    try:
        import rclpy  # noqa: F401
        from rclpy.executors import SingleThreadedExecutor

        from mpv_planner.ros.executor import HandOffExecutor
        from mpv_planner.ros.node import MPVPlannerNode
    except ImportError as e:
        print(
            f"mpv demo --ros: error: rclpy or the ROS 2 message packages are missing ({e}); {_INSTALL_HINT}",
            file=sys.stderr,
        )
        return 2
    import rclpy
    from rclpy.logging import LoggingSeverity
    from rclpy.parameter import Parameter

    from mpv_planner.errors import MpvError
    from mpv_planner.model.scenario import load_scenario

    try:  # fail early, before any ROS set-up, on a bad scenario name
        loaded = [load_scenario(s) for s in scenarios]
    except MpvError as e:
        print(f"mpv demo --ros: error: {e}", file=sys.stderr)
        return 2

    recorder = None
    if record:
        try:
            from mpv_planner.ros.recording import McapRecorder

            recorder = McapRecorder(record)
        except (ImportError, OSError) as e:
            print(f"mpv demo --record: error: cannot record to {record!r}: {e}; {_INSTALL_HINT}", file=sys.stderr)
            return 2

    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    context = rclpy.Context()
    rclpy.init(context=context, args=["mpv"])
    planner = injector = None
    spinning: list[tuple[Any, threading.Thread]] = []
    reports: list[ScenarioReport] = []
    try:
        overrides = [] if seed is None else [Parameter("seed", value=int(seed))]
        planner = MPVPlannerNode(context=context, parameter_overrides=overrides)
        planner.get_logger().set_level(LoggingSeverity.WARN)
        injector = _make_injector(context, planner.get_fully_qualified_name(), recorder)
        for node, executor, name in (
            (planner, HandOffExecutor(num_threads=4, context=context), "planner"),
            (injector, SingleThreadedExecutor(context=context), "injector"),
        ):
            executor.add_node(node)
            thread = threading.Thread(target=executor.spin, name=f"mpv_demo_{name}_executor", daemon=True)
            thread.start()
            spinning.append((executor, thread))
        for sc in loaded:
            reports.append(injector.run_scenario(sc))
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    finally:
        for executor, thread in spinning:
            executor.shutdown(timeout_sec=5.0)
            thread.join(timeout=5.0)
        for node in (injector, planner):
            if node is not None:
                node.destroy_node()
        rclpy.try_shutdown(context=context)
        if recorder is not None:
            recorder.close()

    print()
    print(_table(reports))
    figures = ", ".join(f"{r.scenario} {_fmt(r.median_ms)} ms" for r in reports)
    print(f"\nmedian fault-message-to-trajectory latency: {figures}")
    if recorder is not None:
        print(f"recorded to {recorder.path}")
    return 0 if reports and all(r.ok for r in reports) else 1


def _timing(msg: Any, status: dict | None) -> tuple[float, int]:
    """Duration [s] of a received ``JointTrajectory`` (its last point's time) and its vertices.

    The vertices come from the ``trajectory`` entry of ``status`` when it describes this
    message (the same ``stamp_ns``), else -1 (not known): a message carries samples, not
    the waypoints it was timed through.
    """
    last = msg.points[-1].time_from_start if msg.points else None
    duration = float("nan") if last is None else last.sec + 1e-9 * last.nanosec
    entry = None if status is None else status.get("trajectory")
    stamp = int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)
    if entry is None or entry.values.get("stamp_ns") != str(stamp):
        return duration, -1
    return duration, int(entry.values.get("vertices", "-1"))


def _make_injector(context: Any, target: str, recorder: Any = None):
    """The scripted fault-injector node (built here so this module imports without rclpy).

    Args:
        context: the rclpy context.
        target: fully qualified name of the planner node.
        recorder: a :class:`~mpv_planner.ros.recording.McapRecorder`, or None.
    """
    from diagnostic_msgs.msg import DiagnosticArray
    from rcl_interfaces.srv import SetParameters
    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String
    from std_srvs.srv import Trigger
    from trajectory_msgs.msg import JointTrajectory
    from visualization_msgs.msg import MarkerArray

    import mpv_msgs_py as mm
    from mpv_planner.errors import MpvError
    from mpv_planner.model.changes import (
        AddObstacle,
        ClearJoint,
        ClearObstacles,
        LimitJoint,
        LockJoint,
        MoveObstacle,
        PutObstacle,
        QueryTimeLimit,
        RemoveObstacle,
        apply_changes,
    )
    from mpv_planner.ros.worker import describe_changes

    class FaultInjector(Node):
        """Publishes a scenario's changes as real messages and times the replies."""

        def __init__(self) -> None:
            super().__init__("mpv_fault_injector", context=context)
            self._cv = threading.Condition()
            self._trajectories: list[tuple[float, Any]] = []
            self._statuses: list[tuple[float, dict[str, mm.StatusEntry]]] = []
            self._executed: list[ExecutedTrajectory] = []
            self._stops_ns: list[int] = []
            self.create_subscription(JointTrajectory, f"{target}/trajectory", self._on_trajectory, mm.LATCHED_QOS)
            self.create_subscription(DiagnosticArray, f"{target}/status", self._on_status, mm.LATCHED_QOS)
            if recorder is not None:
                self.create_subscription(MarkerArray, f"{target}/markers", self._on_markers, mm.LATCHED_QOS)
            self._obstacles = self.create_publisher(MarkerArray, f"{target}/obstacles", mm.INPUT_QOS)
            self._faults = self.create_publisher(DiagnosticArray, f"{target}/joint_faults", mm.INPUT_QOS)
            self._rank = self.create_client(Trigger, f"{target}/rank")
            self._query = self.create_client(Trigger, f"{target}/query")
            self._params = self.create_client(SetParameters, f"{target}/set_parameters")

        # -------------------------------------------------------------- callbacks
        def _record(self, topic: str, msg: Any, stamp_ns: int | None = None) -> None:
            if recorder is not None:
                recorder.write(topic, msg, time.time_ns() if stamp_ns is None else stamp_ns)

        def _on_trajectory(self, msg: JointTrajectory) -> None:
            t, ns = time.perf_counter(), time.time_ns()
            self._record(f"{target}/trajectory", msg, ns)
            executed = ExecutedTrajectory(
                ns,
                tuple(msg.joint_names),
                tuple(p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in msg.points),
                tuple(tuple(float(x) for x in p.positions) for p in msg.points),
            )
            with self._cv:
                self._trajectories.append((t, msg))
                self._executed.append(executed)
                self._cv.notify_all()

        def _on_markers(self, msg: MarkerArray) -> None:
            self._record(f"{target}/markers", msg)

        def _on_status(self, msg: DiagnosticArray) -> None:
            t = time.perf_counter()
            self._record(f"{target}/status", msg)
            try:
                entries = {e.name: e for e in mm.read_status(msg)}
            except Exception:  # noqa: BLE001 - a malformed status is just skipped
                return
            with self._cv:
                self._statuses.append((t, entries))
                self._cv.notify_all()

        # -------------------------------------------------------------- helpers
        def _wait(self, predicate: Callable[[], Any], timeout: float) -> Any:
            """``predicate()`` once true (None after ``timeout``); woken by every received message."""
            deadline = time.monotonic() + timeout
            with self._cv:
                while True:
                    value = predicate()
                    if value:
                        return value
                    left = deadline - time.monotonic()
                    if left <= 0:
                        return None
                    self._cv.wait(left)

        def _call(self, client: Any, request: Any, timeout: float) -> Any:
            if not client.wait_for_service(timeout_sec=10.0):
                raise RuntimeError(f"service {client.srv_name} is not available")
            future = client.call_async(request)
            done = threading.Event()
            future.add_done_callback(lambda _f: done.set())
            if not done.wait(timeout):
                raise RuntimeError(f"service {client.srv_name} did not answer within {timeout:.0f} s")
            return future.result()

        def _set(self, values: dict[str, Any]) -> None:
            req = SetParameters.Request()
            req.parameters = [Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]
            res = self._call(self._params, req, 60.0)
            bad = [r.reason for r in res.results if not r.successful]
            if bad:
                raise RuntimeError(f"parameters {sorted(values)} rejected: {'; '.join(bad)}")

        def _recoveries(self) -> int:
            with self._cv:
                if not self._statuses:
                    return 0
                e = self._statuses[-1][1].get("recovery")
            return int(e.values.get("recoveries", "0")) if e is not None else 0

        def _status_after(self, recoveries: int) -> dict[str, mm.StatusEntry] | None:
            """The first status whose recovery counter exceeds ``recoveries``, or None."""
            for _, entries in self._statuses:
                e = entries.get("recovery")
                if e is not None and int(e.values.get("recoveries", "0")) > recoveries:
                    return entries
            return None

        # -------------------------------------------------------------- the script
        def run_scenario(self, sc: Any) -> ScenarioReport:
            rep = ScenarioReport(sc.name, changes=len(sc.changes))
            tag = f"[{sc.name}]"
            with self._cv:
                self._executed.clear()
                self._stops_ns.clear()
            self._record("/robot_description", String(data=sc.urdf_path.read_text()))
            try:
                self._run(sc, rep, tag)
                rep.ok = not rep.error
            except (RuntimeError, MpvError, ValueError, KeyError) as e:
                rep.error = str(e)
                print(f"{tag} FAILED: {e}", flush=True)
            self._record_motion()
            return rep

        def _record_motion(self) -> None:
            """The executed motion of the scenario so far as a ``/joint_states`` stream."""
            if recorder is None:
                return
            with self._cv:
                executed, stops = list(self._executed), list(self._stops_ns)
            for stamp, names, positions in sample_execution(executed, stops):
                msg = JointState(name=names, position=positions)
                msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 1_000_000_000)
                self._record("/joint_states", msg, stamp)

        def _run(self, sc: Any, rep: ScenarioReport, tag: str) -> None:
            print(f"{tag} configuring the node (scenario parameter) ...", flush=True)
            # "" first, so that running a scenario twice reloads it (a parameter set to its value is no change)
            self._set({"scenario": ""})
            self._set({"scenario": sc.name if sc.path.stem == sc.name else str(sc.path), "query.time_limit": 0.0})
            print(f"{tag} ~/rank ...", flush=True)
            res = self._call(self._rank, Trigger.Request(), 600.0)
            data = json.loads(res.message)
            if not res.success:
                raise RuntimeError(f"~/rank failed: {data.get('reason')}")
            rep.rank_time_s = data["time_s"]
            rep.roadmap_nodes, rep.ranked_paths = data["roadmap_nodes"], data["ranked_paths"]
            print(
                f"{tag} ranked: {rep.roadmap_nodes} roadmap nodes, {rep.ranked_paths} ranked paths "
                f"in {rep.rank_time_s:.2f} s",
                flush=True,
            )
            with self._cv:
                n0 = len(self._trajectories)
            res = self._call(self._query, Trigger.Request(), 120.0)
            data = json.loads(res.message)
            if not res.success:
                raise RuntimeError(f"~/query failed: {data.get('reason')}")
            got = self._wait(lambda: len(self._trajectories) > n0, 10.0)
            if not got:
                raise RuntimeError("~/query succeeded but no trajectory arrived on ~/trajectory")
            msg = self._trajectories[-1][1]
            rep.duration_s = float(data["trajectory"]["duration_s"])
            rep.vertices = int(data["trajectory"]["vertices"])
            print(
                f"{tag} first trajectory: {data['method']}, {data['nodes']} nodes, cost {data['cost']:.3f}, "
                f"{len(msg.points)} points over {list(msg.joint_names)}, execution time {rep.duration_s:.2f} s "
                f"through {rep.vertices} vertices",
                flush=True,
            )
            rep.method, rep.nodes, rep.joints = data["method"], int(data["nodes"]), ",".join(msg.joint_names)

            setup = sc.setup()
            world, cspace = setup.world, setup.cspace
            frame = setup.robot.root_link
            # consecutive joint faults travel in one DiagnosticArray, as a controller
            # reports a whole arm failing at once; every other change is its own message
            groups: list[list] = []
            for ch in sc.changes:
                fault = isinstance(ch, (LockJoint, LimitJoint, ClearJoint))
                if fault and groups and isinstance(groups[-1][0], (LockJoint, LimitJoint, ClearJoint)):
                    groups[-1].append(ch)
                else:
                    groups.append([ch])
            for k, group in enumerate(groups, 1):
                ch = group[0]
                label = f"{tag} message {k}/{len(groups)}"
                with self._cv:
                    n0 = len(self._trajectories)
                r0 = self._recoveries()
                world, cspace, _ = apply_changes(world, cspace, group, setup.start)
                if isinstance(ch, (AddObstacle, PutObstacle)):
                    send = (self._obstacles, mm.create_obstacle_markers([ch.obstacle], frame), "~/obstacles")
                elif isinstance(ch, MoveObstacle):
                    send = (self._obstacles, mm.create_obstacle_markers([world.get(ch.name)], frame), "~/obstacles")
                elif isinstance(ch, RemoveObstacle):
                    send = (self._obstacles, mm.create_obstacle_deletions([ch.name], frame), "~/obstacles")
                elif isinstance(ch, ClearObstacles):
                    send = (self._obstacles, mm.create_delete_all(frame), "~/obstacles")
                elif isinstance(ch, (LockJoint, LimitJoint, ClearJoint)):
                    send = (self._faults, mm.create_joint_faults(group), "~/joint_faults")
                elif isinstance(ch, QueryTimeLimit):
                    send = None
                else:
                    raise RuntimeError(f"cannot send change {ch!r}")
                t0 = time.perf_counter()
                if send is None:
                    self._set({"query.time_limit": float(ch.seconds)})
                    print(f"{label} sent: query.time_limit = {ch.seconds} s (parameter)", flush=True)
                else:
                    pub, message, topic = send
                    sent_ns = time.time_ns()
                    pub.publish(message)
                    self._record(topic.replace("~", target, 1), message, sent_ns)
                    with self._cv:
                        self._stops_ns.append(sent_ns)
                    print(f"{label} sent: {describe_changes(group)} on {topic}", flush=True)

                def answered() -> str | None:
                    if len(self._trajectories) > n0:
                        return "trajectory"
                    s = self._status_after(r0)
                    return "failed" if s is not None and s["recovery"].level == "ERROR" else None

                outcome = self._wait(answered, 60.0)
                if outcome is None:
                    raise RuntimeError(f"message {k}: no trajectory and no recovery status within 60 s")
                status = self._wait(lambda: self._status_after(r0), 10.0)
                rec = status.get("recovery") if status else None
                if outcome != "trajectory":
                    rep.error = f"message {k}: recovery failed: {rec.values.get('reason') if rec else '?'}"
                    print(f"{label}: recovery FAILED: {rep.error}", flush=True)
                    continue
                t1, msg = self._trajectories[n0]
                ms = 1e3 * (t1 - t0)
                rep.latencies_ms.append(ms)
                rep.trajectories += 1
                if rec is not None:
                    rep.method, rep.nodes = rec.values.get("method", "-"), int(rec.values.get("nodes", "0"))
                rep.joints = ",".join(msg.joint_names)
                rep.duration_s, rep.vertices = _timing(msg, status)
                print(
                    f"{label}: trajectory received {ms:.1f} ms after the message: {rep.method}, {rep.nodes} "
                    f"nodes, {len(msg.points)} points over {list(msg.joint_names)}, execution time "
                    f"{rep.duration_s:.2f} s through {rep.vertices if rep.vertices >= 0 else '?'} vertices",
                    flush=True,
                )
                if status is not None and status["trajectory"].level != "OK":
                    rep.error = f"message {k}: {status['trajectory'].message}"

    return FaultInjector()
