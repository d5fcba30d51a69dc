name: ""
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8278844811985597, -0.09781850639084146, 0.2405641326474933]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - position: [0.8278844811985597, -0.09781850639084146, 0.1605641326474933]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
    - primitive_poses:
        - orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
          position: [1.177883854120661, -0.0971559702517662, 0.5205641326474933]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
          position: [0.8778843916160026, -0.09772385837097357, 0.8705641326474932]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitive_poses:
        - position: [0.4778851082764579, -0.09848104252991671, 0.3205641326474932]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - position: [0.4778851082764579, -0.09848104252991671, 0.6205641326474932]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.828547017337635, -0.4478178793129431, 0.5205641326474933]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - position: [0.8272219450594844, 0.2521808665312603, 0.5205641326474933]
          orientation: [0, 0, 0.0009464806226197966, 0.9999995520871151]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]