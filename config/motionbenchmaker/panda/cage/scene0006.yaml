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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
          position: [0.7501224543963602, 0.2579710457297122, 0.2788157996882616]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
          position: [0.7501224543963602, 0.2579710457297122, 0.1988157996882615]
    - id: side_back
      primitive_poses:
        - position: [1.064193070702903, 0.4124367311515182, 0.5588157996882617]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - id: side_cap
      primitive_poses:
        - position: [0.7949896852972947, 0.2800375722185416, 0.9088157996882615]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4360518380898172, 0.1035053603079061, 0.3588157996882615]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.4360518380898172, 0.1035053603079061, 0.6588157996882615]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.9045881398181662, -0.05609957057683063, 0.5588157996882617]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.5956567689745541, 0.5720416620362549, 0.5588157996882617]
          orientation: [0, 0, 0.2265561541663636, 0.9739981052390949]
      id: side_right
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]