world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
          position: [0.7678578461889891, 0.1013535023354024, 0.3291577443336934]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
          position: [0.7678578461889891, 0.1013535023354024, 0.2491577443336934]
    - primitive_poses:
        - position: [1.106904627076011, 0.188228587199522, 0.6091577443336935]
          orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
          position: [0.8162931006014207, 0.1137642287445623, 0.9591577443336934]
    - primitive_poses:
        - position: [0.4288110653019676, 0.01447841747128263, 0.4091577443336933]
          orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
          position: [0.4288110653019676, 0.01447841747128263, 0.7091577443336934]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.8547329310531088, -0.2376932785516191, 0.6091577443336935]
          orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.6809827613248695, 0.4404002832224239, 0.6091577443336935]
          orientation: [0, 0, 0.1250897912528577, 0.9921454248870558]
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""