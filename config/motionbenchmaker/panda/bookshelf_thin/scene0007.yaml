name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.8132929525621012, 0.5977158217070433, -0.26]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.6007224420011252, 0.3178499726260474, 0.74]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.5504369578155515, 0.4462285618537851, -0.26]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [1.02522512977206, 0.05665403493433414, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.6710958743431713, 0.1381869523825759, -0.01000000000000001]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.8559893606411021, 0.4887121057629811, 0.24]
    - primitive_poses:
        - position: [0.4698487244957262, 0.6519699178239238, 0.24]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.9938196570157212, 0.1368320495599854, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.7663857183871916, -0.10508754212079, 0.49]
    - primitive_poses:
        - position: [0.8861707784096191, 0.4116590973895077, 0.74]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.280044644983147, -0.04552737911638435, 0.12]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
    - primitive_poses:
        - position: [0.915328410821216, 0.8855913397045508, 0.12]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.7213734136905854, -0.2643571196135427, 0.12]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3566571795286548, 0.6667615992073925, 0.12]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
    - primitive_poses:
        - position: [0.8183509122559007, 0.3106171100455041, -0.35]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.8183509122559007, 0.3106171100455041, 0.15]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
          position: [0.8183509122559007, 0.3106171100455041, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8183509122559007, 0.3106171100455041, 0.4000000000000001]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8183509122559007, 0.3106171100455041, 0.6500000000000001]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8183509122559007, 0.3106171100455041, 0.9000000000000001]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8183509122559007, 0.3106171100455041, 0.2000000000000001]
          orientation: [0, 0, 0.1855818972570665, 0.982628800417771]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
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
robot_model_name: panda