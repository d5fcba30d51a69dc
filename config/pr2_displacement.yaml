name: pr2_displacement
description: >
  The object_displacement scenario on the original PR2 of example-robot-data: its
  URDF, STL collision meshes (base, shoulders, arms, forearms, grippers) and mimic
  gripper joints unmodified, the ACM computed. Torso, head pan, both 7-joint arms and
  both grippers are planned (18 DOF). Initially the left arm, which starts reaching
  across in front of the right arm, moves out to the left while the right arm reaches
  over the table. The fault locks the left arm and gripper where they are and holds
  the head; the query is limited to 10 s. The right arm (with torso and right
  gripper, 9 DOF) must find a way past the held left arm. Returned paths are gated by
  sampling (collision.gate: sampled): certifying the long motions of these meshes on
  their triangles takes longer than the query's 10 s (27 s for the 5 motions of the
  kept path, seed 1), so the certified gate would run out of time.
robot: package://example-robot-data/robots/pr2_description/urdf/pr2.urdf
world_frame: base_footprint
planning_joints: [torso_lift_joint, head_pan_joint,
  r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint, r_gripper_l_finger_joint,
  l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint, l_gripper_l_finger_joint]
start: {torso_lift_joint: 0.1, head_pan_joint: 0.0,
        r_shoulder_pan_joint: -1.5, r_shoulder_lift_joint: 0.0, r_upper_arm_roll_joint: -1.5, r_elbow_flex_joint: -1.6, r_forearm_roll_joint: 0.0, r_wrist_flex_joint: -0.5, r_wrist_roll_joint: 0.0,
        l_shoulder_pan_joint: -0.45, l_shoulder_lift_joint: 0.35, l_upper_arm_roll_joint: 0.0, l_elbow_flex_joint: -0.4, l_forearm_roll_joint: 0.0, l_wrist_flex_joint: -0.3, l_wrist_roll_joint: 0.0}
goal: {torso_lift_joint: 0.15, head_pan_joint: 0.0,
        r_shoulder_pan_joint: 0.0, r_shoulder_lift_joint: -0.3, r_upper_arm_roll_joint: 0.0, r_elbow_flex_joint: -0.9, r_forearm_roll_joint: 0.0, r_wrist_flex_joint: -0.6, r_wrist_roll_joint: 0.0,
        l_shoulder_pan_joint: 1.4, l_shoulder_lift_joint: 0.3, l_upper_arm_roll_joint: 0.0, l_elbow_flex_joint: -1.0, l_forearm_roll_joint: 0.0, l_wrist_flex_joint: -0.6, l_wrist_roll_joint: 0.0}
obstacles:
  - {name: table, type: box, size: [0.7, 1.6, 0.05], xyz: [1.05, 0.0, 0.5]}
  - {name: stick_1, type: cylinder, radius: 0.02, length: 0.3, xyz: [0.95, -0.25, 0.675]}
  - {name: stick_2, type: cylinder, radius: 0.02, length: 0.3, xyz: [0.95, 0.45, 0.675]}
  - {name: lamp_post, type: cylinder, radius: 0.04, length: 1.4, xyz: [0.45, 0.72, 0.7]}
  - {name: shelf, type: box, size: [0.3, 0.32, 0.03], xyz: [0.55, -0.44, 1.2]}
planner:
  seed: 1
  roadmap: {samples: 400, neighbours: 5}
  ranking: {max_paths: 10}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.1, gate: sampled}
changes:
  - {lock_joint: {joint: head_pan_joint}}
  - {lock_joint: {joint: l_shoulder_pan_joint}}
  - {lock_joint: {joint: l_shoulder_lift_joint}}
  - {lock_joint: {joint: l_upper_arm_roll_joint}}
  - {lock_joint: {joint: l_elbow_flex_joint}}
  - {lock_joint: {joint: l_forearm_roll_joint}}
  - {lock_joint: {joint: l_wrist_flex_joint}}
  - {lock_joint: {joint: l_wrist_roll_joint}}
  - {lock_joint: {joint: l_gripper_l_finger_joint}}
  - {query_time_limit: 10.0}
