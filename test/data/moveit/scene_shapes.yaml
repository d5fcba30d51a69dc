# A moveit_msgs/PlanningScene in YAML: boxes, a cylinder and a sphere; the object
# "rack" has its own pose composed with its primitives' poses (ROS 2 mapping form).
name: shapes
robot_model_name: planar_3dof
fixed_frame_transforms:
  - child_frame_id: world
    transform: {translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - id: post
      header: {frame_id: world}
      primitives:
        - type: cylinder
          dimensions: [0.6, 0.05]
      primitive_poses:
        - position: [0.6, 0.6, 0.3]
          orientation: [0, 0, 0, 1]
    - id: rack
      pose:
        position: {x: -0.6, y: 0.2, z: 0.1}
        orientation: {x: 0.0, y: 0.0, z: 0.7071067811865476, w: 0.7071067811865476}
      primitives:
        - type: BOX
          dimensions: [0.2, 0.1, 0.05]
        - type: 2
          dimensions: [0.04]
      primitive_poses:
        - position: {x: 0.3, y: 0.0, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 0.0, z: 0.2}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    - id: ball
      primitives:
        - type: sphere
          dimensions: [0.08]
      primitive_poses:
        - position: [-0.1, -0.7, 0.1]
          orientation: [0, 0, 0, 1]
    - id: wall
      primitives:
        - type: box
          dimensions: [0.05, 0.4, 0.3]
      primitive_poses:
        - position: [0.0, -1.0, 0.15]
          orientation: [0, 0, 0.3826834323650898, 0.9238795325112867]
