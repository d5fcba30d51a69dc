name: cluttered
description: >
  Planar 3-DOF articulated linkage among tall boxes and cylinders (paper Section VI-A,
  "Cluttered"). The arm swings from pointing along +x to pointing along -x; the
  straight C-space motion sweeps the extended arm through the pillars. The change adds
  two pillars on the route the initial shortest path takes and locks the wrist
  (joint3) at its start value, leaving a 2-DOF robot.
robot: planar_3dof
world_frame: base_link
start: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
goal: {joint1: 2.9, joint2: 0.0, joint3: 0.0}
obstacles:
  - {name: pillar_a, type: cylinder, radius: 0.10, length: 0.6, xyz: [0.35, 1.05, 0.3]}
  - {name: pillar_b, type: box, size: [0.18, 0.18, 0.6], xyz: [0.95, 0.55, 0.3], rpy: [0, 0, 0.4]}
  - {name: pillar_c, type: cylinder, radius: 0.09, length: 0.6, xyz: [-0.55, 0.95, 0.3]}
  - {name: pillar_d, type: box, size: [0.22, 0.14, 0.6], xyz: [0.10, -0.95, 0.3]}
  - {name: pillar_e, type: cylinder, radius: 0.08, length: 0.6, xyz: [0.85, -0.70, 0.3]}
  - {name: pillar_f, type: box, size: [0.16, 0.16, 0.6], xyz: [-0.80, -0.75, 0.3], rpy: [0, 0, 0.8]}
  - {name: pillar_g, type: cylinder, radius: 0.07, length: 0.6, xyz: [-1.05, 0.45, 0.3]}
planner:
  seed: 1
  roadmap: {samples: 1500, neighbours: 5}
  ranking: {max_paths: 40}
  fallback: {planner: RRTConnect, time_limit: 5.0}
  collision: {resolution: 0.02}
changes:
  - {add_obstacle: {name: new_pillar_1, type: cylinder, radius: 0.09, length: 0.6, xyz: [0.0, 0.85, 0.3]}}
  - {add_obstacle: {name: new_pillar_2, type: box, size: [0.16, 0.16, 0.6], xyz: [0.55, 0.65, 0.3]}}
  - {lock_joint: {joint: joint3, value: 0.0}}
