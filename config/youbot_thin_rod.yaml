name: youbot_thin_rod
description: >
  The youBot pick and place with its base free; a rod 4 mm thick (100 mm long) appears where the gripper palm's corner crosses it between two states the sampled check visits (at 0.05 rad and the midpoints): sampling at the resolution misses it, certification does not.
robot: youbot
world_frame: odom
start: {base_x: 0.0, base_y: 0.0, base_yaw: 0.0, arm_joint_1: 2.95, arm_joint_2: 2.0, arm_joint_3: -1.6, arm_joint_4: 2.8, arm_joint_5: 2.95, gripper_finger_joint_l: 0.01, gripper_finger_joint_r: 0.01}
goal: {base_x: 0.0, base_y: 0.0, base_yaw: 0.0, arm_joint_1: 1.38, arm_joint_2: 2.0, arm_joint_3: -1.6, arm_joint_4: 2.8, arm_joint_5: 2.95, gripper_finger_joint_l: 0.002, gripper_finger_joint_r: 0.002}
obstacles:
  - {name: front_table, type: box, size: [0.3, 0.6, 0.08], xyz: [0.68, 0.0, 0.04]}
  - {name: side_table, type: box, size: [0.6, 0.3, 0.08], xyz: [0.15, 0.52, 0.04]}
  - {name: post, type: cylinder, radius: 0.04, length: 0.9, xyz: [0.42, 0.27, 0.45]}
planner:
  seed: 1
  roadmap: {samples: 1000, neighbours: 5}
  ranking: {max_paths: 20}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.05}
changes:
  - {add_obstacle: {name: rod, type: cylinder, radius: 0.002, length: 0.1, xyz: [-0.899653, -0.788303, 0.177652], rpy: [-2.667270, 0.008792, -2.204111]}}
