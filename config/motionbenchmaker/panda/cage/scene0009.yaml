world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.6909260882340712, -0.2900227003751106, 0.2919403675098812]
          orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
    - primitive_poses:
        - position: [0.6909260882340712, -0.2900227003751106, 0.2119403675098811]
          orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitive_poses:
        - orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
          position: [1.029129207249156, -0.3801262535151981, 0.5719403675098812]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.7392408195219403, -0.3028946365379802, 0.9219403675098811]
          orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
    - primitive_poses:
        - orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
          position: [0.3527229692189866, -0.1999191472350232, 0.3719403675098811]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3527229692189866, -0.1999191472350232, 0.6719403675098811]
          orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
          position: [0.6008225350939838, -0.6282258193901951, 0.5719403675098812]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.129817899849396, 0.9915378524689272]
          position: [0.7810296413741586, 0.04818041863997385, 0.5719403675098812]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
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