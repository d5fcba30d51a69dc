"""How a node is wired to the planning state: publishers, subscriptions, services, timer.

:class:`PlannerWiring` is shared by the plain node (:class:`~mpv_planner.ros.node.MPVPlannerNode`,
configured and activated in its constructor) and the managed one
(:class:`~mpv_planner.ros.managed.ManagedPlannerNode`, driven by lifecycle transitions). It
follows the lifecycle split:

* :meth:`~PlannerWiring.configure_planner`: the kernels (compiled now if the cache is
  cold, saying so), the recording, the output publishers and the
  :class:`~mpv_planner.ros.session.PlannerSession` (robot, world, C-space, and the
  ranking from ``roadmap.cache`` when its key matches);
* :meth:`~PlannerWiring.activate_io`: the change worker, the input subscriptions (each
  input twice: :mod:`mpv_planner.ros.inputs`), ``/joint_states``, the services, the
  ``/diagnostics`` timer, and the outputs made live (status and markers published);
* :meth:`~PlannerWiring.deactivate_io` and :meth:`~PlannerWiring.cleanup_planner` undo them.
"""

from __future__ import annotations

import threading
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

import mpv_msgs_py as mm
from mpv_planner.errors import MpvError
from mpv_planner.kernels.warmth import explained_warm_up
from mpv_planner.model.jsonable import dumps
from mpv_planner.ros import reconfigure, services
from mpv_planner.ros.inputs import SampleFilter, subscribe_input
from mpv_planner.ros.params import check_parameter
from mpv_planner.ros.session import Outputs, PlannerSession
from mpv_planner.ros.worker import ChangeWorker, Edit

DIAGNOSTICS_PERIOD_S = 1.0
"""Period of ``/diagnostics`` [s] (aggregators mark a status stale after a few silent seconds)."""


class PlannerWiring:
    """The ROS side of the planner, for a class that is also an rclpy :class:`~rclpy.node.Node`.

    Call :meth:`init_wiring` first in the node's constructor.
    """

    session: PlannerSession | None
    """The planning state (None before configure and after cleanup)."""
    worker: ChangeWorker | None
    """The change worker (None while inactive)."""

    def init_wiring(self) -> None:
        """Nothing configured, nothing live."""
        self.session = None
        self.worker = None
        self._rank_lock = threading.Lock()
        self._recorder: Any = None
        self._record_lock = threading.Lock()
        self._live = False
        self._destroying = False
        self._outputs: list[Any] = []
        self._io: list[Any] = []
        self._timer: Any = None
        self._diagnostics: list[mm.StatusEntry] = []
        self._serve_from_cache = False
        self._seen = {"obstacles": SampleFilter(), "joint_faults": SampleFilter()}
        self._service_group = ReentrantCallbackGroup()
        self._input_group = MutuallyExclusiveCallbackGroup()
        self._state_group = MutuallyExclusiveCallbackGroup()

    @property
    def _node(self) -> Node:
        assert isinstance(self, Node)
        return self

    # ------------------------------------------------------------------ configure / cleanup
    def configure_planner(self, values: dict[str, Any]) -> PlannerSession:
        """Load kernels, robot, world and ranking; create the output publishers.

        Raises:
            MpvError: the parameters do not describe a usable robot, scenario or C-space.
        """
        node = self._node
        # compile (a cold cache, said so on stderr) or load the kernels now: a first call
        # costs up to a few hundred ms even when cached, which the first fault must not pay
        explained_warm_up(prefix=node.get_name())
        self._open_recording(str(values.get("record.path", "") or ""))
        latched = mm.LATCHED_QOS
        traj = node.create_publisher(JointTrajectory, mm.TRAJECTORY_TOPIC, latched)
        status = node.create_publisher(DiagnosticArray, mm.STATUS_TOPIC, latched)
        markers = node.create_publisher(MarkerArray, mm.MARKERS_TOPIC, latched)
        diagnostics = node.create_publisher(DiagnosticArray, mm.DIAGNOSTICS_TOPIC, mm.DIAGNOSTICS_QOS)
        self._outputs = [traj, status, markers, diagnostics]
        self._traj_pub, self._status_pub, self._markers_pub = traj, status, markers
        self._diagnostics_pub = diagnostics
        outputs = Outputs(
            trajectory=lambda msg: self._publish(traj, msg),
            status=lambda msg: self._publish(status, msg),
            markers=lambda msg: self._publish(markers, msg),
            diagnostics=self._send_diagnostics,
            stamp=lambda: node.get_clock().now().to_msg(),
            clock_ns=lambda: node.get_clock().now().nanoseconds,
            logger=node.get_logger(),
        )
        try:
            s = PlannerSession(values, outputs)
        except Exception:
            self._destroy_outputs()
            raise
        with s.lock:
            self._serve_from_cache = reconfigure.try_load_cache(s)
        self.session = s
        return s

    def cleanup_planner(self) -> None:
        """Drop the planning state and the output publishers; close the recording."""
        self.deactivate_io()
        self.session = None
        self._seen = {name: SampleFilter() for name in self._seen}  # a new world: the history applies anew
        self._destroy_outputs()
        if self._recorder is not None:
            with self._record_lock:
                self._close_recording()

    def _destroy_outputs(self) -> None:
        for pub in self._outputs:
            self._node.destroy_publisher(pub)
        self._outputs = []

    # ------------------------------------------------------------------ activate / deactivate
    def activate_io(self) -> None:
        """Start the change worker; create subscriptions, services and the diagnostics timer; go live."""
        node, s = self._node, self.session
        assert s is not None, "configure first"
        self.worker = ChangeWorker(s)
        s.joint_states.clear_pending()  # a held-joint change queued before a deactivation was dropped with its queue
        obstacles, _ = subscribe_input(
            node,
            MarkerArray,
            mm.OBSTACLES_TOPIC,
            self._on_obstacles,
            self._input_group,
            self._on_incompatible,
            # raw: the serialized bytes are read by mpv_msgs_py.read_marker_array_cdr, ten
            # times faster than rclpy's deserialization on large arrays (10,000 markers: 2.4 s)
            raw=True,
            seen=self._seen["obstacles"],
        )
        faults, _ = subscribe_input(
            node,
            DiagnosticArray,
            mm.JOINT_FAULTS_TOPIC,
            self._on_joint_faults,
            self._input_group,
            self._on_incompatible,
            seen=self._seen["joint_faults"],
        )
        self._obstacles_topic = obstacles[0].topic_name
        self._faults_topic = faults[0].topic_name
        joint_states = node.create_subscription(
            JointState,
            mm.JOINT_STATES_TOPIC,
            self._on_joint_state,
            mm.JOINT_STATES_QOS,
            callback_group=self._state_group,
        )
        rank = node.create_service(Trigger, mm.RANK_SERVICE, self._on_rank, callback_group=self._service_group)
        query = node.create_service(Trigger, mm.QUERY_SERVICE, self._on_query, callback_group=self._service_group)
        self._io = [*obstacles, *faults, joint_states, rank, query]
        self._timer = node.create_timer(DIAGNOSTICS_PERIOD_S, self._republish_diagnostics)
        self._live = True
        with s.lock:
            if self._serve_from_cache or s.serving:
                # a ranking from the cache (or one served before a deactivation): serve at
                # once, re-planning for the world the latched inputs bring back
                s.serving = True
                self.worker.enqueue(Edit("restart", [], received=time.perf_counter()))
            self._serve_from_cache = False
            s.publish_status()
            s.publish_markers()
        self.worker.start()

    def deactivate_io(self) -> None:
        """Stop the change worker (queued input is dropped); destroy subscriptions, services and the timer."""
        node = self._node
        self._live = False
        if self._timer is not None:
            node.destroy_timer(self._timer)
            self._timer = None
        for entity in self._io:
            if hasattr(entity, "srv_name"):
                node.destroy_service(entity)
            else:
                node.destroy_subscription(entity)
        self._io = []
        if self.worker is not None:
            self.worker.stop()
            self.worker = None

    # ------------------------------------------------------------------ outputs
    def _publish(self, publisher: Any, msg: Any) -> None:
        if not self._live:  # configured but not active: the outputs go out at activation
            return
        try:
            publisher.publish(msg)
        except Exception:
            if self._node.context.ok() and not self._destroying:
                raise
            # shutting down (SIGINT, or destroy_node while an executor thread still runs a
            # callback): display work still owed has nobody to go to
            return
        self._record(publisher.topic_name, msg)

    def _send_diagnostics(self, entries: list[mm.StatusEntry]) -> None:
        self._diagnostics = entries
        self._republish_diagnostics()

    def _republish_diagnostics(self) -> None:
        s, entries = self.session, self._diagnostics
        if s is None or not entries:
            return
        node = self._node
        msg = mm.create_diagnostics(entries, node.get_name(), s.cfg.robot.name, node.get_clock().now().to_msg())
        self._publish(self._diagnostics_pub, msg)

    # ------------------------------------------------------------------ recording
    def _open_recording(self, path: str) -> None:
        """Start recording to ``path`` (``record.path``; empty: none)."""
        if not path or self._recorder is not None:
            return
        log = self._node.get_logger()
        try:  # imported only when asked for: the recorder needs the MCAP writer
            from mpv_planner.ros.recording import McapRecorder

            self._recorder = McapRecorder(path)
        except Exception as e:  # ImportError, OSError, a bad path: the node runs on, unrecorded
            log.error(f"record.path {path!r}: cannot record ({type(e).__name__}: {e}); not recording")
            return
        log.info(f"recording inputs and outputs to {path}")

    def _record(self, topic: str, msg: Any) -> None:
        """Write one message to the recording, if any (a failure stops the recording, logged)."""
        if self._recorder is None:
            return
        with self._record_lock:
            if self._recorder is None:
                return
            try:
                self._recorder.write(topic, msg, self._node.get_clock().now().nanoseconds)
            except Exception as e:  # a full disk must not stop the planner
                self._node.get_logger().error(f"recording stopped: {type(e).__name__}: {e}")
                self._close_recording()

    def _close_recording(self) -> None:
        recorder, self._recorder = self._recorder, None
        if recorder is not None:
            try:
                recorder.close()
            except Exception as e:  # closing is best effort at shutdown
                self._node.get_logger().error(f"cannot close the recording: {type(e).__name__}: {e}")

    # ------------------------------------------------------------------ parameters
    def on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        """Validate and apply a parameter change (unconfigured: each value checked on its own)."""
        s = self.session
        proposed = {p.name: p.value for p in params}
        log = self._node.get_logger()
        try:
            if s is None:
                for name, value in proposed.items():
                    check_parameter(name, value)
                return SetParametersResult(successful=True, reason="")
            with s.lock:
                edits = reconfigure.commit_parameters(s, proposed)
        except Exception as e:  # MpvError: bad value; anything else: a bug, still reject cleanly
            reason = str(e) if isinstance(e, MpvError) else f"internal error: {type(e).__name__}: {e}"
            log.warn(f"rejected parameter change {sorted(proposed)}: {reason}")
            if s is not None:
                with s.lock:
                    s.set_input("parameters", False, reason)
                    s.publish_status()
            return SetParametersResult(successful=False, reason=reason)
        worker = self.worker
        for edit in edits:
            if worker is not None:
                worker.enqueue(edit)
        return SetParametersResult(successful=True, reason="")

    # ------------------------------------------------------------------ inputs
    def _on_incompatible(self, topic: str, sentence: str) -> None:
        s = self.session
        self._node.get_logger().warn(sentence)
        if s is not None:
            with s.lock:
                s.qos_problems[topic] = sentence
                s.publish_status()

    def _on_joint_state(self, msg: JointState) -> None:
        t = time.perf_counter()
        s, worker = self.session, self.worker
        if s is None:
            return
        cfg = s.cfg
        cs = cfg.cspace
        try:
            parts = mm.read_joint_state_parts(msg, cs.joint_names, list(cs.held_limits), cfg.robot.mimic_joints)
        except MpvError as e:
            self._node.get_logger().warn(f"ignoring /joint_states: {e}", throttle_duration_sec=5.0)
            changed = s.joint_states.received(None, cs, str(e))
        else:
            changed = s.joint_states.received(parts, cs)
            tolerance = float(s.values.get("joint_states.held_tolerance", 0.0))
            if parts.held and worker is not None and s.joint_states.drifted(tolerance):
                # a held joint moved: the worker holds it at its latest value (a change of the C-space)
                if not worker.enqueue(Edit("joint_states", [], received=t, hold_latest=True)):
                    s.joint_states.clear_pending()
        if changed:  # only when the verdict changes: joint states come at 100+ Hz
            with s.lock:
                s.publish_status()

    def _on_obstacles(self, data: bytes) -> None:
        t = time.perf_counter()
        s, worker = self.session, self.worker
        if s is None or worker is None:
            return
        msg: Any = mm.read_marker_array_cdr(data)
        if msg is None or self._recorder is not None:  # another encoding; or the recorder wants the message
            msg = deserialize_message(data, MarkerArray)
            self._record(self._obstacles_topic, msg)
        try:
            changes = mm.read_obstacle_markers(msg, s.cfg.world_frame)
        except MpvError as e:
            worker.enqueue(Edit("obstacles", [], error=str(e), received=t))
            return
        worker.enqueue(Edit("obstacles", list(changes), received=t, recover=bool(changes)))

    def _on_joint_faults(self, msg: DiagnosticArray) -> None:
        t = time.perf_counter()
        s, worker = self.session, self.worker
        if s is None or worker is None:
            return
        self._record(self._faults_topic, msg)
        try:
            changes = mm.read_joint_faults(msg, s.cfg.cspace.joint_names)
        except MpvError as e:
            worker.enqueue(Edit("joint_faults", [], error=str(e), received=t))
            return
        worker.enqueue(Edit("joint_faults", list(changes), received=t, recover=bool(changes)))

    # ------------------------------------------------------------------ services
    def _on_query(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        s, worker = self.session, self.worker
        if s is None or worker is None:
            response.success, response.message = False, dumps({"success": False, "reason": "node not active"})
            return response
        response.success, data = services.query(s, worker.input_waiting)
        response.message = dumps(data)
        worker.wake()  # the markers of the new trajectory
        return response

    def _on_rank(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        s = self.session
        if s is None:
            response.success, response.message = False, dumps({"success": False, "reason": "node not active"})
            return response
        response.success, data = services.rank(s, self._rank_lock)
        response.message = dumps(data)
        return response
