world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
          position: [0.7878923463968024, -0.0628300409252928, 0.3635548193771789]
    - primitive_poses:
        - orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
          position: [0.7878923463968024, -0.0628300409252928, 0.2835548193771789]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [1.137725953536947, -0.05203896519973859, 0.643554819377179]
          orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8378685759882516, -0.06128845867878506, 0.9935548193771788]
          orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
    - primitive_poses:
        - orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
          position: [0.4380587392566574, -0.07362111665084703, 0.4435548193771788]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
          position: [0.4380587392566574, -0.07362111665084703, 0.7435548193771788]
    - id: side_left
      primitive_poses:
        - position: [0.7986834221223567, -0.4126636480654379, 0.643554819377179]
          orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.7771012706712481, 0.2870035662148522, 0.643554819377179]
          orientation: [0, 0, 0.01541765499377431, 0.9998811408935029]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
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