name: object_displacement
robot: pr2
world_frame: base_footprint
start: {torso_lift_joint: 0.1}
goal: {torso_lift_joint: 0.2, r_shoulder_pan_joint: -1.0}
obstacles:
  - {name: table, type: box, size: [0.6, 1.2, 0.7], xyz: [1.0, 0.0, 0.35]}
planner: {seed: 1, samples: 1500, k: 5, resolution: 0.05, max_paths: 20}
changes: []
