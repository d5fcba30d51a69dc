name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.8746661692175153, 0.02632621173331534, 0.2717422716625129]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.8746661692175153, 0.02632621173331534, 0.1917422716625129]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.221291762832362, 0.07481020755827766, 0.551742271662513]
          orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.9241841111624933, 0.03325249685116709, 0.9017422716625129]
          orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.5280405756026684, -0.022157784091647, 0.3517422716625129]
    - primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.5280405756026684, -0.022157784091647, 0.6517422716625129]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.9231501650424776, -0.3202993818815316, 0.551742271662513]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.06943040076377656, 0.9975867979528305]
          position: [0.826182173392553, 0.3729518053481623, 0.551742271662513]
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]