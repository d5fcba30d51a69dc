name: cluttered_bulkhead
description: >
  The planar arm with a sparse roadmap (200 samples); a thin wall appears across the middle of the sweep, from
  0.52 m out to beyond the arm's reach, and the wrist (joint3) is held straight. The arm can now pass the wall
  only folded at the elbow (|joint2| >= 2.37 rad), a narrow channel of the C-space that the roadmap has no route
  through: every ranked path crosses the wall stretched out, the roadmap disconnects, and the fallback planner
  (range 0.6 rad: the reduced space is 2-D and its states are cheap) solves it.
robot: planar_3dof
world_frame: base_link
start: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
goal: {joint1: 2.9, joint2: 0.0, joint3: 0.0}
obstacles:
  - {name: pillar_a, type: cylinder, radius: 0.10, length: 0.6, xyz: [0.35, 1.05, 0.3]}
  - {name: pillar_e, type: cylinder, radius: 0.08, length: 0.6, xyz: [0.85, -0.70, 0.3]}
planner:
  seed: 1
  roadmap: {samples: 200, neighbours: 5}
  ranking: {max_paths: 40}
  fallback: {planner: RRTConnect, time_limit: 10.0, range: 0.6}
  collision: {resolution: 0.02}
changes:
  - {add_obstacle: {name: wall, type: box, size: [0.78, 0.04, 0.6], xyz: [0.1097, 0.9034, 0.3], rpy: [0, 0, 1.45]}}
  - {lock_joint: {joint: joint3, value: 0.0}}
  - {query_time_limit: 15.0}
