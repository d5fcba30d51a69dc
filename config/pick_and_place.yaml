name: pick_and_place
robot: youbot
world_frame: odom
start: {base_x: 0.0, base_y: 0.0, base_yaw: 0.0, arm_joint_1: 2.95, arm_joint_2: 1.1, arm_joint_3: -2.5, arm_joint_4: 1.8, arm_joint_5: 2.9}
goal: {base_x: 0.5, base_y: 0.5, base_yaw: 1.2, arm_joint_1: 1.5, arm_joint_2: 1.1, arm_joint_3: -2.5, arm_joint_4: 1.8, arm_joint_5: 2.9}
obstacles:
  - {name: table, type: box, size: [0.5, 0.8, 0.4], xyz: [0.9, 0.0, 0.2]}
planner: {seed: 1, samples: 1500, k: 5, resolution: 0.05, max_paths: 20}
changes: []
