robot_model_name: panda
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
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7472216598568535, -0.232502505228331, 0.2409262416122833]
          orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
      id: Cube1
    - primitive_poses:
        - position: [0.7472216598568535, -0.232502505228331, 0.1609262416122833]
          orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
          position: [1.090694668345666, -0.2997802314060474, 0.5209262416122834]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
          position: [0.7962892324981125, -0.2421136089680048, 0.8709262416122833]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
          position: [0.4037486513680406, -0.1652247790506145, 0.3209262416122833]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4037486513680406, -0.1652247790506145, 0.6209262416122833]
          orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
          position: [0.6799439336791371, -0.5759755137171439, 0.5209262416122834]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.09656227828406913, 0.9953269444823596]
          position: [0.8144993860345699, 0.110970503260482, 0.5209262416122834]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]