"""Topic, service and node names and QoS profiles of the mpv_planner ROS interface.

Every name of the ROS interface (docs/design.md) is defined here once; the node, the tests and any tool use
these constants instead of string literals. Names starting with ``~/`` are private to
the node (``/<namespace>/mpv_planner/obstacles`` ...), so namespacing and remapping
work as usual.

QoS choices:

* ``LATCHED_QOS`` (reliable, transient-local, keep last 1) for the outputs
  ``~/trajectory``, ``~/markers`` and ``~/status``: a subscriber that starts late
  (RViz, a controller bridge, ``ros2 topic echo``) still gets the latest value. A
  subscriber must ask for transient-local durability to receive the stored sample;
  a volatile subscriber is compatible but only gets later samples.
* ``~/obstacles`` and ``~/joint_faults`` are each subscribed twice, so that both kinds
  of publisher are heard: with ``INPUT_QOS`` (reliable, transient-local, keep last
  1000), which matches transient-local ("latched") publishers and receives the history
  they keep when the node starts or restarts after a crash, and with
  ``INPUT_VOLATILE_QOS`` (reliable, volatile, keep last 1000), which matches every
  reliable publisher, rclpy's default volatile one included (a volatile publisher does
  not match a transient-local subscription). A latched publisher matches both: the
  node applies each of its messages once (it drops the second copy, recognised by the
  sample's source timestamp and publication sequence number). Every change message
  counts (a DELETE lost would leave a ghost obstacle), so delivery is reliable and a
  burst of up to 1000 messages is queued before the node's callback takes them (it
  only converts and queues them). A best-effort publisher matches neither: the node
  reports it as a WARN on ``~/status`` (entry ``qos``). A publisher that wants a
  restarted node to get the world back is latched, with a history deep enough to
  rebuild the world (or a last message that states the whole world: DELETEALL
  followed by every obstacle).
* ``JOINT_STATES_QOS`` (best effort, volatile, keep last 10) for ``/joint_states``:
  only the latest state matters and a lost sample is replaced by the next one. A
  best-effort subscription matches both reliable publishers
  (``joint_state_publisher``, ``ros2_control``'s broadcaster) and best-effort ones
  (simulators, sensor-data drivers), whereas a reliable subscription would silently
  get nothing from a best-effort publisher.
"""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

NODE_NAME = "mpv_planner"
"""Default node name."""

OBSTACLES_TOPIC = "~/obstacles"
"""Subscription, ``visualization_msgs/MarkerArray``: obstacle edits."""
JOINT_FAULTS_TOPIC = "~/joint_faults"
"""Subscription, ``diagnostic_msgs/DiagnosticArray``: joint locks, limits and recoveries."""
JOINT_STATES_TOPIC = "/joint_states"
"""Subscription, ``sensor_msgs/JointState``: the robot's current configuration."""
TRAJECTORY_TOPIC = "~/trajectory"
"""Publication, ``trajectory_msgs/JointTrajectory``: the latest planned trajectory."""
STATUS_TOPIC = "~/status"
"""Publication, ``diagnostic_msgs/DiagnosticArray``: roadmap, ranking and recovery status."""
DIAGNOSTICS_TOPIC = "/diagnostics"
"""Publication, ``diagnostic_msgs/DiagnosticArray``: the status entries as diagnostic aggregators read them."""
MARKERS_TOPIC = "~/markers"
"""Publication, ``visualization_msgs/MarkerArray``: end-effector traces of ranked paths."""
RANK_SERVICE = "~/rank"
"""Service, ``std_srvs/Trigger``: build roadmap, diverse paths and ranking."""
QUERY_SERVICE = "~/query"
"""Service, ``std_srvs/Trigger``: solve start -> goal in the current C-space."""

LATCHED_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
"""Outputs (trajectory, markers, status): reliable, transient-local, keep last 1."""

INPUT_DEPTH = 1000
"""History depth of the change inputs' QoS [messages]."""

INPUT_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=INPUT_DEPTH,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
"""Change inputs (obstacles, joint faults), latched subscription: reliable, transient-local, keep last 1000.

A latched publisher uses it too (its history then reaches a node that starts later)."""

INPUT_VOLATILE_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=INPUT_DEPTH,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)
"""Change inputs, second subscription: reliable, volatile, keep last 1000 (hears rclpy's default publishers)."""

DIAGNOSTICS_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=10,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)
"""``/diagnostics``: reliable, volatile, keep last 10 (what ``diagnostic_updater`` publishes with)."""

JOINT_STATES_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=10,
    reliability=ReliabilityPolicy.BEST_EFFORT,
    durability=DurabilityPolicy.VOLATILE,
)
"""``/joint_states``: best effort (matches reliable and best-effort publishers), keep last 10."""

__all__ = [
    "NODE_NAME",
    "OBSTACLES_TOPIC",
    "JOINT_FAULTS_TOPIC",
    "JOINT_STATES_TOPIC",
    "TRAJECTORY_TOPIC",
    "STATUS_TOPIC",
    "MARKERS_TOPIC",
    "RANK_SERVICE",
    "QUERY_SERVICE",
    "LATCHED_QOS",
    "INPUT_QOS",
    "INPUT_VOLATILE_QOS",
    "INPUT_DEPTH",
    "DIAGNOSTICS_TOPIC",
    "DIAGNOSTICS_QOS",
    "JOINT_STATES_QOS",
]
