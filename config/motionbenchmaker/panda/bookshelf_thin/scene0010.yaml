robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7489605123145989, -0.6542520634360042, -0.26]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5269924138091718, -0.4522284440198763, 0.74]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.5311949266124979, -0.4478842387763783, -0.26]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.5688800122641777, -0.840404179843987, -0.01000000000000001]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2997025386944243, -0.6871816526064232, -0.01000000000000001]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.7874551860815783, -0.6144594984989251, 0.24]
    - primitive_poses:
        - position: [0.5728091173629917, -0.4048669788362908, 0.24]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3668545782874935, -1.049241128277999, 0.49]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.4099038106837998, -0.573264820934309, 0.49]
    - primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.814410145043308, -0.5865957228152093, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4592139516556416, -1.241418169360051, 0.12]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
    - primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [1.154502364026339, -0.5226873270949962, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.02797544629660877, -0.8242451219376324, 0.12]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7232638586673062, -0.1055142796725777, 0.12]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
    - primitive_poses:
        - position: [0.591238905161474, -0.6734662245163143, -0.35]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.591238905161474, -0.6734662245163143, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.591238905161474, -0.6734662245163143, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.591238905161474, -0.6734662245163143, 0.4000000000000001]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
    - primitive_poses:
        - position: [0.591238905161474, -0.6734662245163143, 0.6500000000000001]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
          position: [0.591238905161474, -0.6734662245163143, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitive_poses:
        - position: [0.591238905161474, -0.6734662245163143, 0.2000000000000001]
          orientation: [0, 0, -0.3750127716058116, 0.927019644415655]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
name: ""