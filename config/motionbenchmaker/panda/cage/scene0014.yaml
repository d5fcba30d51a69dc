name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.8677879172710924, 0.1063838459200699, 0.252773334509515]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.8677879172710924, 0.1063838459200699, 0.172773334509515]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.217712789482681, 0.1136353152679668, 0.5327733345095151]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
      id: side_back
    - id: side_cap
      primitive_poses:
        - position: [0.9177771847298907, 0.1074197701126266, 0.882773334509515]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
          position: [0.5178630450595039, 0.09913237657217291, 0.332773334509515]
      id: side_frontA
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.5178630450595039, 0.09913237657217291, 0.632773334509515]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
    - primitive_poses:
        - position: [0.8750393866189893, -0.2435410262915186, 0.5327733345095151]
          orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.01035979787527202, 0.9999463358540714]
          position: [0.8605364479231955, 0.4563087181316583, 0.5327733345095151]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]