"""The ``mpv_planner`` ROS 2 node: publishers, subscriptions, services and parameter callbacks.

The node only wires ROS to a :class:`~mpv_planner.ros.session.PlannerSession` (the
planning state and the work behind every callback) and its
:class:`~mpv_planner.ros.worker.ChangeWorker`. Interface (names and QoS from
:mod:`mpv_msgs_py`; see ``docs/design.md``, "ROS interface"):

* ``~/rank`` (std_srvs/Trigger): roadmap, diverse paths and ranking for the current
  start, goal, world and faults; response ``message`` = JSON of
  :meth:`RankResult.as_dict` plus ``success`` (and ``reason`` on failure).
* ``~/query`` (std_srvs/Trigger): Algorithm 2 in the current C-space, publishes
  ``~/trajectory``; response ``message`` = :meth:`RecoveryResult.to_dict` JSON.
* ``~/obstacles`` (MarkerArray), ``~/joint_faults`` (DiagnosticArray): C-space changes,
  subscribed reliable, transient-local, keep last 1000 (:data:`mpv_msgs_py.INPUT_QOS`):
  publishers must be transient-local ("latched") so that a restarted node gets the
  world and the faults back. Each accepted message is applied atomically; when the node
  serves (a query succeeded, or a ranking was loaded from ``roadmap.cache`` at
  start-up) recovery runs at once and ``~/trajectory`` is republished.
* ``/joint_states``: the current configuration (query start when ``start`` is empty,
  lock position of a fault that gives none).
* ``~/trajectory``, ``~/status``, ``~/markers``: latched outputs.
* ``record.path`` (parameter): when set, every published output and every received
  ``~/obstacles`` and ``~/joint_faults`` message is written to that MCAP file
  (:class:`mpv_planner.ros_tools.recording.McapRecorder`, imported only then).

Threading (spin the node with a multi-threaded executor of at least 3 threads; use
:class:`~mpv_planner.ros.executor.HandOffExecutor`, as :func:`main` does):

* ``~/rank`` and ``~/query`` are in one :class:`ReentrantCallbackGroup`
  (:mod:`mpv_planner.ros.services`).
* ``~/obstacles`` and ``~/joint_faults`` share one mutually exclusive group, so
  messages are queued in arrival order; their callbacks only convert and queue.
* The change worker thread applies queued input in batches (:mod:`mpv_planner.ros.worker`).
* ``PlannerSession.lock`` serialises everything that touches the planner.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Sequence
from typing import Any

import rclpy
import rclpy.exceptions
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_planner import kernels
from mpv_planner.blas import limit_blas_threads
from mpv_planner.errors import MpvError
from mpv_planner.model.jsonable import dumps
from mpv_planner.model.robot import RobotModel
from mpv_planner.ros import services
from mpv_planner.ros.executor import HandOffExecutor
from mpv_planner.ros.params import declare_parameters
from mpv_planner.ros.session import Outputs, PlannerSession
from mpv_planner.ros.worker import ChangeWorker, Edit

__all__ = ["MPVPlannerNode", "HandOffExecutor", "main"]


class MPVPlannerNode(Node):
    """ROS 2 node serving Minimal Path Violation planning (see the module docstring).

    Args:
        node_name: node name (default ``mpv_planner``).
        **kwargs: passed to :class:`rclpy.node.Node` (``context``, ``namespace``,
            ``parameter_overrides``, ``cli_args`` ...).

    Attributes:
        session: the planning state (:class:`~mpv_planner.ros.session.PlannerSession`).
        worker: the change worker (:class:`~mpv_planner.ros.worker.ChangeWorker`).

    Raises:
        MpvError: the initial parameters do not describe a usable robot, scenario or
            C-space (the message says which).
    """

    def __init__(self, node_name: str = mm.NODE_NAME, **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        self._rank_lock = threading.Lock()
        # load the compiled checker and search kernels now: a first call costs up to a
        # few hundred ms, which the first fault message must not pay
        kernels.warm_up()
        values = declare_parameters(self)
        self._recorder: Any = None
        self._record_lock = threading.Lock()
        self._open_recording(str(values.get("record.path", "") or ""))
        latched = mm.LATCHED_QOS
        self._traj_pub = self.create_publisher(JointTrajectory, mm.TRAJECTORY_TOPIC, latched)
        self._status_pub = self.create_publisher(DiagnosticArray, mm.STATUS_TOPIC, latched)
        self._markers_pub = self.create_publisher(MarkerArray, mm.MARKERS_TOPIC, latched)
        outputs = Outputs(
            trajectory=lambda msg: self._publish(self._traj_pub, msg),
            status=lambda msg: self._publish(self._status_pub, msg),
            markers=lambda msg: self._publish(self._markers_pub, msg),
            stamp=lambda: self.get_clock().now().to_msg(),
            logger=self.get_logger(),
        )
        self.session = PlannerSession(values, outputs)
        self.worker = ChangeWorker(self.session)
        s = self.session
        cfg = s.cfg

        self._service_group = ReentrantCallbackGroup()
        self._input_group = MutuallyExclusiveCallbackGroup()
        self._state_group = MutuallyExclusiveCallbackGroup()
        # raw: the serialized bytes are read by mpv_msgs_py.read_marker_array_cdr, which is
        # ten times faster than rclpy's deserialization on large arrays (10,000 markers: 2.4 s)
        self._obstacles_sub = self.create_subscription(
            MarkerArray,
            mm.OBSTACLES_TOPIC,
            self._on_obstacles,
            mm.INPUT_QOS,
            callback_group=self._input_group,
            raw=True,
        )
        self._faults_sub = self.create_subscription(
            DiagnosticArray,
            mm.JOINT_FAULTS_TOPIC,
            self._on_joint_faults,
            mm.INPUT_QOS,
            callback_group=self._input_group,
        )
        self.create_subscription(
            JointState,
            mm.JOINT_STATES_TOPIC,
            self._on_joint_state,
            mm.JOINT_STATES_QOS,
            callback_group=self._state_group,
        )
        self.create_service(Trigger, mm.RANK_SERVICE, self._on_rank, callback_group=self._service_group)
        self.create_service(Trigger, mm.QUERY_SERVICE, self._on_query, callback_group=self._service_group)

        with s.lock:
            if s.try_load_cache():
                # a ranking from the cache: serve at once (a restarted node re-plans for the
                # world its latched inputs bring back, and plans now for the world it has)
                s.serving = True
                self.worker.enqueue(Edit("restart", [], received=time.perf_counter()))
            s.publish_status()
            s.publish_markers()
        self.worker.start()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.get_logger().info(
            f"ready: robot {cfg.robot.name} ({cfg.cspace.dim} planning joints), "
            f"scenario {cfg.scenario_name or '(none)'}, world frame {cfg.world_frame}, "
            f"{len(cfg.world)} obstacles; {'ranked (from cache)' if s.planner.is_ranked else 'call ~/rank'}"
        )

    @property
    def robot(self) -> RobotModel:
        """The robot model in use."""
        return self.session.cfg.robot

    @property
    def world_frame(self) -> str:
        """The planning frame (URDF root link): obstacle markers must be given in it."""
        return self.session.cfg.world_frame

    # ------------------------------------------------------------------ recording
    def _open_recording(self, path: str) -> None:
        """Start recording to ``path`` (``record.path``; empty: none)."""
        if not path:
            return
        try:  # imported only when asked for: the recorder needs the MCAP writer
            from mpv_planner.ros_tools.recording import McapRecorder

            self._recorder = McapRecorder(path)
        except Exception as e:  # ImportError, OSError, a bad path: the node runs on, unrecorded
            self.get_logger().error(f"record.path {path!r}: cannot record ({type(e).__name__}: {e}); not recording")
            return
        self.get_logger().info(f"recording inputs and outputs to {path}")

    def _record(self, topic: str, msg: Any) -> None:
        """Write one message to the recording, if any (a failure stops the recording, logged)."""
        if self._recorder is None:
            return
        with self._record_lock:
            if self._recorder is None:
                return
            try:
                self._recorder.write(topic, msg, self.get_clock().now().nanoseconds)
            except Exception as e:  # a full disk must not stop the planner
                self.get_logger().error(f"recording stopped: {type(e).__name__}: {e}")
                self._close_recording()

    def _close_recording(self) -> None:
        recorder, self._recorder = self._recorder, None
        if recorder is not None:
            try:
                recorder.close()
            except Exception as e:  # closing is best effort at shutdown
                self.get_logger().error(f"cannot close the recording: {type(e).__name__}: {e}")

    def _publish(self, publisher: Any, msg: Any) -> None:
        try:
            publisher.publish(msg)
        except Exception:
            if self.context.ok() and not getattr(self, "_destroying", False):
                raise
            # shutting down (SIGINT, or destroy_node while an executor thread still runs a
            # callback): display work still owed has nobody to go to
            return
        self._record(publisher.topic_name, msg)

    # ------------------------------------------------------------------ parameters
    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        s = self.session
        proposed = {p.name: p.value for p in params}
        try:
            with s.lock:
                edits = s.commit_parameters(proposed)
        except Exception as e:  # MpvError: bad value; anything else: a bug, still reject cleanly
            reason = str(e) if isinstance(e, MpvError) else f"internal error: {type(e).__name__}: {e}"
            self.get_logger().warn(f"rejected parameter change {sorted(proposed)}: {reason}")
            with s.lock:
                s.set_input("parameters", False, reason)
                s.publish_status()
            return SetParametersResult(successful=False, reason=reason)
        for edit in edits:
            self.worker.enqueue(edit)
        return SetParametersResult(successful=True, reason="")

    # ------------------------------------------------------------------ inputs
    def _on_joint_state(self, msg: JointState) -> None:
        s = self.session
        try:
            q = mm.read_joint_state(msg, s.cfg.cspace.joint_names)
        except MpvError as e:
            self.get_logger().warn(f"ignoring /joint_states: {e}", throttle_duration_sec=5.0)
            changed = s.joint_state_received(None, str(e))
        else:
            changed = s.joint_state_received(q)
        if changed:  # only when the verdict changes: joint states come at 100+ Hz
            with s.lock:
                s.publish_status()

    def _on_obstacles(self, data: bytes) -> None:
        t = time.perf_counter()
        msg: Any = mm.read_marker_array_cdr(data)
        if msg is None or self._recorder is not None:  # another encoding; or the recorder wants the message
            msg = deserialize_message(data, MarkerArray)
            self._record(self._obstacles_sub.topic_name, msg)
        try:
            changes = mm.read_obstacle_markers(msg, self.session.cfg.world_frame)
        except MpvError as e:
            self.worker.enqueue(Edit("obstacles", [], error=str(e), received=t))
            return
        self.worker.enqueue(Edit("obstacles", list(changes), received=t, recover=bool(changes)))

    def _on_joint_faults(self, msg: DiagnosticArray) -> None:
        t = time.perf_counter()
        self._record(self._faults_sub.topic_name, msg)
        try:
            changes = mm.read_joint_faults(msg, self.session.cfg.cspace.joint_names)
        except MpvError as e:
            self.worker.enqueue(Edit("joint_faults", [], error=str(e), received=t))
            return
        self.worker.enqueue(Edit("joint_faults", list(changes), received=t, recover=bool(changes)))

    # ------------------------------------------------------------------ services
    def _on_query(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        response.success, data = services.query(self.session, self.worker.input_waiting)
        response.message = dumps(data)
        self.worker.wake()  # the markers of the new trajectory
        return response

    def _on_rank(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        response.success, data = services.rank(self.session, self._rank_lock)
        response.message = dumps(data)
        return response

    # ------------------------------------------------------------------ lifecycle
    def destroy_node(self) -> None:
        """Stop the change worker, then destroy the node."""
        self._destroying = True
        worker = getattr(self, "worker", None)
        if worker is not None:
            worker.stop()
        if getattr(self, "_recorder", None) is not None:
            with self._record_lock:
                self._close_recording()
        super().destroy_node()


def main(args: Sequence[str] | None = None) -> int:
    """Entry point of ``mpv_planner_node`` (``--ros-args -p name:=value ...``)."""
    limit_blas_threads()
    rclpy.init(args=None if args is None else list(args))
    node = None
    code = 0
    try:
        node = MPVPlannerNode()
        executor = HandOffExecutor(num_threads=4)
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (MpvError, rclpy.exceptions.ParameterException) as e:
        print(f"mpv_planner_node: error: {e}", file=sys.stderr)
        code = 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    sys.exit(main())
