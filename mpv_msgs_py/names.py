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
* ``INPUT_QOS`` (reliable, transient-local, keep last 1000) for ``~/obstacles`` and
  ``~/joint_faults``: every change message counts (a DELETE lost would leave a ghost
  obstacle), so delivery is reliable and a burst of up to 1000 messages is queued
  before the node's callback takes them (it only converts and queues them, so the
  queue empties within milliseconds). Transient-local, so that a node that starts (or
  restarts after a crash) receives the messages its publishers keep: publishers must
  be transient-local too ("latched"; a volatile publisher does NOT match a
  transient-local subscription and its messages never arrive), with a history deep
  enough to rebuild the world (or a last message that states the whole world:
  DELETEALL followed by every obstacle).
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
"""Change inputs (obstacles, joint faults): reliable, transient-local, keep last 1000.

Use it for the publishers too (they must be transient-local to match)."""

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
    "INPUT_DEPTH",
    "JOINT_STATES_QOS",
]
