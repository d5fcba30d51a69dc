name: panda_locked
description: >
  Franka Emika Panda from example-robot-data (URDF, STL collision meshes and SRDF
  unmodified; the finger joints mimic each other). The 7 arm joints of the SRDF group
  "arm" are planned; the arm swings over a low wall from its left to its right side.
  The fault locks the forearm joint panda_joint5 where it is, and a box appears
  behind the robot, where the first-ranked path swings the hand over. The remaining 6 DOF must reach the goal past it.
robot: package://example-robot-data/robots/panda_description/urdf/panda.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
world_frame: panda_link0
planning_joints: [arm]
start: {panda_joint1: 1.3, panda_joint2: 0.4, panda_joint3: 0.0, panda_joint4: -2.0, panda_joint5: 0.0, panda_joint6: 2.4, panda_joint7: 0.8}
goal: {panda_joint1: -1.3, panda_joint2: 0.4, panda_joint3: 0.0, panda_joint4: -2.0, panda_joint5: 0.0, panda_joint6: 2.4, panda_joint7: 0.8}
obstacles:
  - {name: wall, type: box, size: [0.1, 0.8, 0.3], xyz: [0.55, 0.0, 0.15]}
  - {name: post, type: cylinder, radius: 0.03, length: 0.9, xyz: [0.35, 0.45, 0.45]}
planner:
  seed: 1
  roadmap: {samples: 600, neighbours: 6}
  ranking: {max_paths: 10}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.05}
changes:
  - {lock_joint: {joint: panda_joint5}}
  - {add_obstacle: {name: box, type: box, size: [0.25, 0.25, 0.25], xyz: [-0.42, -0.45, 0.8]}}
