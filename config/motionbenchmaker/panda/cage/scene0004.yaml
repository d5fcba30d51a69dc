robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
          position: [0.6963939555269848, 0.4059387558855572, 0.3138354726313957]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
          position: [0.6963939555269848, 0.4059387558855572, 0.2338354726313956]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitive_poses:
        - position: [1.015636787488792, 0.5494100569914069, 0.5938354726313958]
          orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.7420000743786714, 0.4264346560435357, 0.9438354726313957]
          orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
          position: [0.3771511235651777, 0.2624674547797075, 0.3938354726313956]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
          position: [0.3771511235651777, 0.2624674547797075, 0.6938354726313957]
    - primitive_poses:
        - position: [0.8398652566328345, 0.08669592392375011, 0.5938354726313958]
          orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.209615866487088, 0.9777838148163771]
          position: [0.5529226544211351, 0.7251815878473642, 0.5938354726313958]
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
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world