world:
  collision_objects:
    - primitive_poses:
        - position: [1.131772140058332, 0.1108562205326571, -0.26]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.8081239616434599, 0.0780282044974092, 0.74]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.855225664388385, 0.2324931554423978, -0.26]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
    - primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [1.012134246043245, -0.2814833415905668, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [0.730593405807602, -0.176224886283132, -0.01000000000000001]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [1.088556956465154, -0.03086331028659828, 0.24]
    - primitive_poses:
        - position: [0.8680989780630478, 0.2747097983528392, 0.24]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.94206618275675, -0.5112639934062778, 0.49]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.6440162084299731, -0.46014546168804, 0.49]
      id: Can8
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [1.111565947767531, 0.04459219356348845, 0.74]
    - primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [1.081202060545287, -0.7406770690669041, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [1.372877283051859, 0.2158403456076756, 0.12]
    - primitive_poses:
        - position: [0.5072916117405397, -0.565671935562961, 0.12]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.7989668342471115, 0.3908454791116187, 0.12]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9400844473961996, -0.1749157949776428, -0.35]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.9400844473961996, -0.1749157949776428, 0.15]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9400844473961996, -0.1749157949776428, -0.09999999999999998]
          orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
    - primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.9400844473961996, -0.1749157949776428, 0.4000000000000001]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.9400844473961996, -0.1749157949776428, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.9400844473961996, -0.1749157949776428, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1474492884442314, 0.9890696170327394]
          position: [0.9400844473961996, -0.1749157949776428, 0.2000000000000001]
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]