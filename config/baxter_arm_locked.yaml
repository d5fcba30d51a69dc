name: baxter_arm_locked
description: >
  Rethink Baxter from example-robot-data (URDF, DAE collision meshes, mimic gripper
  fingers and its SRDF's disabled pairs unmodified): head pan, two 7-joint arms and
  two grippers, 17 DOF, at a table with a post on it. Initially both arms move from
  the untucked pose to reach over the table, the right arm across the middle. The
  fault locks the left arm (7 joints) where it starts; the right arm, head and
  grippers (10 DOF) must reach their goal past the held left arm and the post.
robot: package://example-robot-data/robots/baxter_description/urdf/baxter.urdf
srdf: package://example-robot-data/robots/baxter_description/srdf/baxter_manipulation.srdf
world_frame: base
start: {head_pan: 0.0,
        right_s0: 0.08, right_s1: -1.0, right_e0: 1.19, right_e1: 1.94, right_w0: -0.67, right_w1: 1.03, right_w2: 0.5,
        left_s0: -0.08, left_s1: -1.0, left_e0: -1.19, left_e1: 1.94, left_w0: 0.67, left_w1: 1.03, left_w2: -0.5}
goal: {head_pan: 0.3,
       right_s0: 0.9, right_s1: -0.3, right_e0: 0.0, right_e1: 1.0, right_w0: 0.0, right_w1: 0.9, right_w2: 0.0,
       left_s0: -0.6, left_s1: -0.2, left_e0: -0.3, left_e1: 1.2, left_w0: 0.3, left_w1: 0.8, left_w2: 0.0}
obstacles:
  - {name: table, type: box, size: [0.6, 1.4, 0.05], xyz: [0.95, 0.0, -0.5]}
  - {name: post, type: cylinder, radius: 0.04, length: 0.8, xyz: [0.75, -0.3, -0.08]}
planner:
  seed: 1
  roadmap: {samples: 600, neighbours: 6}
  ranking: {max_paths: 10}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.05}
changes:
  - {lock_joint: {joint: left_s0}}
  - {lock_joint: {joint: left_s1}}
  - {lock_joint: {joint: left_e0}}
  - {lock_joint: {joint: left_e1}}
  - {lock_joint: {joint: left_w0}}
  - {lock_joint: {joint: left_w1}}
  - {lock_joint: {joint: left_w2}}
