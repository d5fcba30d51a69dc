robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
          position: [0.4446888867022778, 0.9135463978840624, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
          position: [0.2220499400245897, 0.6937683982765807, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
          position: [0.1540310207421164, 0.7313115335538082, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7475627863668176, 0.7463747358377173, -0.01000000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5174185915031175, 0.5307392682038243, -0.01000000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1957112268762227, 1.050969956835928, 0.24]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3122855536513229, 0.6439627282519907, 0.24]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8060400258548972, 0.7140981437380614, 0.49]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7515869922338725, 0.4014897000097574, 0.49]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4296387454893025, 0.9218533438552799, 0.74]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.075224100276489, 0.7939642066285639, 0.12]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.199730573403273, 1.277194052978205, 0.12]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7852861924667043, 0.2686680905046344, 0.12]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.09020733440651155, 0.7518979368542753, 0.12]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, -0.35]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, 0.15]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, -0.09999999999999998]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, 0.4000000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, 0.6500000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, 0.9000000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4925083829349887, 0.7729310717414196, 0.2000000000000001]
          orientation: [0, 0, 0.5083159222621101, 0.861170670177997]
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