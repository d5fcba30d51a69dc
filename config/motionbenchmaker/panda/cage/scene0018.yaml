robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.7651890451281863, 0.0871778824287588, 0.3360096171571534]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - position: [0.7651890451281863, 0.0871778824287588, 0.2560096171571534]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitive_poses:
        - position: [1.115160991387904, 0.08274653599848078, 0.6160096171571535]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.815185037451003, 0.08654483293871909, 0.9660096171571534]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
    - primitive_poses:
        - position: [0.4152170988684684, 0.09160922885903684, 0.4160096171571534]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4152170988684684, 0.09160922885903684, 0.7160096171571534]
          orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
    - primitive_poses:
        - orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
          position: [0.7607576986979083, -0.262794063830959, 0.6160096171571535]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.006330621757110065, 0.9999799614133117]
          position: [0.7696203915584643, 0.4371498286884766, 0.6160096171571535]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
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
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []