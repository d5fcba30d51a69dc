robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8467984053251669, -0.5691052332791473, -0.26]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6510335134383582, -0.3385358818250548, 0.74]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
      id: Can10
    - primitive_poses:
        - position: [0.6776792479850273, -0.3092984170974193, -0.26]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6410011602673796, -0.7949196007863774, -0.01000000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2461925412186712, -0.7827542097095243, -0.01000000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - primitive_poses:
        - orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
          position: [0.8094985164940303, -0.6100331417267458, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
          position: [0.6327846451416063, -0.3585597487674752, 0.24]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - position: [0.4510697074142945, -1.003324970273736, 0.49]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3919643466819655, -0.6228037300914048, 0.49]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.843560600838076, -0.572657966806553, 0.74]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5446648007028491, -1.197543272725149, 0.12]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.218253630512661, -0.4584369959587771, 0.12]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1012010346430261, -0.7933899748392615, 0.12]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7747898644528379, -0.05428369807288995, 0.12]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, -0.35]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, 0.15]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, -0.09999999999999998]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, 0.4000000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, 0.6500000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, 0.9000000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6597273325778436, -0.6259134853990194, 0.2000000000000001]
          orientation: [0, 0, -0.3611742814996857, 0.9324983315712612]
name: ""
robot_model_name: panda