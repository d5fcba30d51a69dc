robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [1.06688037488446, 0.06831782219684036, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.707767871968852, -0.026490545004224, 0.74]
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7388562169550653, 0.05309357447703222, -0.26]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
    - primitive_poses:
        - position: [0.8543067365470804, -0.4758567177958708, -0.01000000000000001]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.5689193397977881, -0.3819336597470445, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [1.044168972577767, 0.0101781252922835, 0.24]
    - primitive_poses:
        - position: [0.6625320410253055, -0.1422912985098104, 0.24]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.7891726803204008, -0.6425956199581352, 0.49]
    - primitive_poses:
        - position: [0.5780283604900454, -0.3586151655830315, 0.49]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.045062469230823, 0.01246541798748725, 0.74]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
    - primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.9120728926800271, -0.8776431774899118, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [1.275931526331079, 0.0538110053433553, 0.12]
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.3532003829800668, -0.6593279972992805, 0.12]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.7170590166311192, 0.2721261855339867, 0.12]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.8145659546555731, -0.3027584959779626, -0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.8145659546555731, -0.3027584959779626, 0.15]
    - primitive_poses:
        - position: [0.8145659546555731, -0.3027584959779626, -0.09999999999999998]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8145659546555731, -0.3027584959779626, 0.4000000000000001]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
          position: [0.8145659546555731, -0.3027584959779626, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8145659546555731, -0.3027584959779626, 0.9000000000000001]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
    - primitive_poses:
        - position: [0.8145659546555731, -0.3027584959779626, 0.2000000000000001]
          orientation: [0, 0, -0.185129437376573, 0.9827141453223484]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]