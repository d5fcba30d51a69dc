"""ROS 2 message layer of mpv_planner: names, QoS and message <-> core conversions.

Pure functions in read/create pairs, no node needed. ``read_*`` validates a received
message and raises :class:`mpv_planner.errors.MessageError` naming the bad value (and
the valid options) instead of returning anything partial. The core library
(``mpv_planner``) never imports this package or rclpy.

Modules:
    names: topic, service and node names; QoS profiles.
    conversions: joint states, joint trajectories, time helpers.
    markers: obstacle edits and path traces (MarkerArray).
    diagnostics: joint faults and planner status (DiagnosticArray).
    cdr: a fast reader of serialized MarkerArray messages (raw subscriptions).
"""

from __future__ import annotations

from .cdr import MarkerArrayView, read_marker_array_cdr
from .conversions import (
    JointStateParts,
    create_joint_state,
    create_joint_trajectory,
    from_duration,
    read_joint_state,
    read_joint_state_parts,
    read_joint_state_velocities,
    read_joint_trajectory,
    read_joint_trajectory_velocities,
    stamp_or_zero,
    to_duration,
)
from .diagnostics import (
    FAULT_MODES,
    LEVELS,
    JointFault,
    StatusEntry,
    create_diagnostics,
    create_joint_faults,
    create_status,
    level_bytes,
    level_value,
    read_joint_faults,
    read_status,
    status_entry,
)
from .markers import (
    OBSTACLE_COLOR,
    create_delete_all,
    create_obstacle_deletions,
    create_obstacle_markers,
    marker_identity,
    obstacle_name,
    quaternion_to_rpy,
    read_obstacle_markers,
    rpy_to_quaternion,
)
from .names import (
    DIAGNOSTICS_QOS,
    DIAGNOSTICS_TOPIC,
    INPUT_DEPTH,
    INPUT_QOS,
    INPUT_VOLATILE_QOS,
    JOINT_FAULTS_TOPIC,
    JOINT_STATES_QOS,
    JOINT_STATES_TOPIC,
    LATCHED_QOS,
    MARKERS_TOPIC,
    NODE_NAME,
    OBSTACLES_TOPIC,
    QUERY_SERVICE,
    RANK_SERVICE,
    STATUS_TOPIC,
    TRAJECTORY_TOPIC,
)
from .traces import (
    ACTIVE_PATH_COLOR,
    ACTIVE_PATH_NS,
    ACTIVE_PATH_WIDTH,
    RANKED_PATH_WIDTH,
    RANKED_PATHS_NS,
    create_path_markers,
    read_active_path,
    read_path_markers,
    simplify_trace,
)

__all__ = [
    # names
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
    "INPUT_DEPTH",
    "INPUT_QOS",
    "INPUT_VOLATILE_QOS",
    "DIAGNOSTICS_TOPIC",
    "DIAGNOSTICS_QOS",
    "create_diagnostics",
    "JOINT_STATES_QOS",
    # conversions
    "stamp_or_zero",
    "to_duration",
    "from_duration",
    "read_joint_state",
    "read_joint_state_velocities",
    "read_joint_state_parts",
    "JointStateParts",
    "create_joint_state",
    "create_joint_trajectory",
    "read_joint_trajectory",
    "read_joint_trajectory_velocities",
    # markers
    "OBSTACLE_COLOR",
    "RANKED_PATHS_NS",
    "ACTIVE_PATH_NS",
    "RANKED_PATH_WIDTH",
    "ACTIVE_PATH_WIDTH",
    "ACTIVE_PATH_COLOR",
    "obstacle_name",
    "marker_identity",
    "quaternion_to_rpy",
    "rpy_to_quaternion",
    "read_obstacle_markers",
    "create_obstacle_markers",
    "create_obstacle_deletions",
    "create_delete_all",
    "create_path_markers",
    "simplify_trace",
    "read_path_markers",
    "read_active_path",
    "read_marker_array_cdr",
    "MarkerArrayView",
    # diagnostics
    "LEVELS",
    "FAULT_MODES",
    "JointFault",
    "level_value",
    "level_bytes",
    "read_joint_faults",
    "create_joint_faults",
    "StatusEntry",
    "status_entry",
    "create_status",
    "read_status",
]
