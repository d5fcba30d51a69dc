robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1346168311000961, 0.9516289245702715, -0.26]
          orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [0.01976410585404233, 0.6672636065045152, 0.74]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [-0.0558906068202431, 0.6806168769885518, -0.26]
    - id: Can3
      primitive_poses:
        - position: [0.4276285259746798, 0.8999115327735246, -0.01000000000000001]
          orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6103136070363838, 0.5630299514584495, -0.01000000000000001]
          orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [-0.04531299797226508, 0.9833870476378164, 0.24]
    - primitive_poses:
        - position: [-0.07612136708599912, 0.6841876633199916, 0.24]
          orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [0.3743031411749466, 0.9093236138154793, 0.49]
      id: Can7
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [0.5502543555452708, 0.5736305789921551, 0.49]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982261, 0.7660992496940462]
          position: [-0.07548418954998586, 0.9887123481739181, 0.74]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [0.7893368454650257, 1.039160425015022, 0.12]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1954412798823578, 1.212976545778583, 0.12]
          orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6850471730068892, 0.4482935498065917, 0.12]
          orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [-0.2997309523404943, 0.6221096705701525, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [0.2448029465622657, 0.8306350477925872, -0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [0.2448029465622657, 0.8306350477925872, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [0.2448029465622657, 0.8306350477925872, -0.09999999999999998]
      id: shelf_middle_bottom
    - primitive_poses:
        - position: [0.2448029465622657, 0.8306350477925872, 0.4000000000000001]
          orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.2448029465622657, 0.8306350477925872, 0.6500000000000001]
          orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
    - primitive_poses:
        - position: [0.2448029465622657, 0.8306350477925872, 0.9000000000000001]
          orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.6427222880982263, 0.7660992496940462]
          position: [0.2448029465622657, 0.8306350477925872, 0.2000000000000001]
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]