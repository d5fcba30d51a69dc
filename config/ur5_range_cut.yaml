name: ur5_range_cut
description: >
  Universal Robots UR5 from example-robot-data (URDF and STL collision meshes
  unmodified, ACM computed), 6 DOF, reaching across a bench past a column. The fault
  cuts the range of the shoulder lift joint to [-1.6, -0.5] (a damaged harmonic
  drive): the arm may no longer rise as steeply as the first-ranked path does.
robot: package://example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
world_frame: world
start: {shoulder_pan_joint: 1.2, shoulder_lift_joint: -1.2, elbow_joint: 1.6, wrist_1_joint: -1.9, wrist_2_joint: -1.57, wrist_3_joint: 0.0}
goal: {shoulder_pan_joint: -1.2, shoulder_lift_joint: -1.2, elbow_joint: 1.6, wrist_1_joint: -1.9, wrist_2_joint: -1.57, wrist_3_joint: 0.0}
obstacles:
  - {name: bench, type: box, size: [1.2, 1.6, 0.05], xyz: [0.0, 0.0, -0.05]}
  - {name: column, type: cylinder, radius: 0.05, length: 1.2, xyz: [0.6, 0.0, 0.6]}
planner:
  seed: 1
  roadmap: {samples: 600, neighbours: 6}
  ranking: {max_paths: 10}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.05}
changes:
  - {limit_joint: {joint: shoulder_lift_joint, lower: -1.6, upper: -0.5}}
