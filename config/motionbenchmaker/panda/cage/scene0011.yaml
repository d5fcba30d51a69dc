name: ""
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
          position: [0.7647528424165588, -0.01584274013405383, 0.3078974320452185]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
          position: [0.7647528424165588, -0.01584274013405383, 0.2278974320452185]
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [1.113605655090875, 0.01247183366140803, 0.5878974320452186]
          orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
    - id: side_cap
      primitive_poses:
        - position: [0.8145889585128897, -0.01179780102041643, 0.9378974320452185]
          orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
          position: [0.4159000297422429, -0.04415731392951571, 0.3878974320452184]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
          position: [0.4159000297422429, -0.04415731392951571, 0.6878974320452185]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.7930674162120207, -0.3646955528083697, 0.5878974320452186]
          orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
    - primitive_poses:
        - position: [0.736438268621097, 0.333010072540262, 0.5878974320452186]
          orientation: [0, 0, 0.0404825769522095, 0.9991802444820997]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world