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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.6464747369809092, -0.4325836908717001, 0.2663248614872253]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
      id: Cube1
    - primitive_poses:
        - position: [0.6464747369809092, -0.4325836908717001, 0.1863248614872253]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.9644414722471568, -0.5788613558247743, 0.5463248614872255]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
    - primitive_poses:
        - orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
          position: [0.6918985563046587, -0.4534805001507106, 0.8963248614872253]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3285080017146612, -0.2863060259186257, 0.3463248614872253]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3285080017146612, -0.2863060259186257, 0.6463248614872253]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.5001970720278348, -0.7505504261379479, 0.5463248614872255]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
    - primitive_poses:
        - position: [0.7927524019339836, -0.1146169556054523, 0.5463248614872255]
          orientation: [0, 0, -0.2139200943401603, 0.9768511622747331]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""