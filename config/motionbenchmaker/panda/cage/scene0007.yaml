name: ""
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
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7173210484489911, -0.2518361964607312, 0.3336961407742091]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
      id: Cube1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
          position: [0.7173210484489911, -0.2518361964607312, 0.2536961407742091]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.060180178937125, -0.322175493023324, 0.6136961407742092]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.7663009242330102, -0.2618846673982445, 0.9636961407742091]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
    - id: side_frontA
      primitive_poses:
        - position: [0.3744619179608566, -0.1814968998981385, 0.413696140774209]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
          position: [0.3744619179608566, -0.1814968998981385, 0.7136961407742091]
    - primitive_poses:
        - position: [0.6469817518863984, -0.5946953269488657, 0.6136961407742092]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7876603450115839, 0.09102293402740318, 0.6136961407742092]
          orientation: [0, 0, -0.1010011988038156, 0.9948863039765861]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda