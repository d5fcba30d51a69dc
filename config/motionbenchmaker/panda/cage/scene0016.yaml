robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.7402313152779068, 0.1439664199741661, 0.3327990234071114]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.7402313152779068, 0.1439664199741661, 0.2527990234071114]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.089322016064747, 0.1691791672293275, 0.6127990234071115]
          orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
      id: side_back
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.7901014153903124, 0.1475682410106178, 0.9627990234071113]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.3911406144910663, 0.1187536727190047, 0.4127990234071113]
    - primitive_poses:
        - position: [0.3911406144910663, 0.1187536727190047, 0.7127990234071113]
          orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.7654440625330682, -0.2051242808126743, 0.6127990234071115]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.03604162698800165, 0.9993502895001621]
          position: [0.7150185680227453, 0.4930571207610066, 0.6127990234071115]