name: pr2_thin_rod
description: >
  The object_displacement world and motion of the PR2, nothing locked; a rod 4 mm thick (100 mm long)
  appears where the left gripper's finger tip crosses it on the first motion of the
  path the robot follows, between two states the sampled check visits (at 0.1 rad and
  the midpoints): sampling at the resolution misses it, certification does not.
robot: pr2
world_frame: base_footprint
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
  collision: {resolution: 0.1}
changes:
  - {add_obstacle: {name: rod, type: cylinder, radius: 0.002, length: 0.1, xyz: [0.857276, -0.197391, 0.837068], rpy: [-2.623720, -0.655733, 1.202802]}}
