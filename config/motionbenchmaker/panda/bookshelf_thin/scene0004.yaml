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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
          position: [0.807562830539737, -0.6517968638117467, -0.26]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6895374816670659, -0.3693466863759413, 0.74]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5978830251448249, -0.4315233794047951, -0.26]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3268479473819665, -0.9779049752841997, -0.01000000000000001]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2999615372813191, -0.6336278225541973, -0.01000000000000001]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7053742544097252, -0.7211197093140775, 0.24]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6673995840730955, -0.384364627840364, 0.24]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3290244916683699, -0.9764284477797617, 0.49]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2141674659079096, -0.691828938374306, 0.49]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.829057697239575, -0.6372151426472374, 0.74]
          orientation: [0, 0, -0.4682980748498465, 0.8835705478862046]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2571416952044699, -1.266870009589081, 0.12]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.084690468342737, -0.7054761834052251, 0.12]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.07969460050584333, -0.7703407457061202, 0.12]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7478541726324239, -0.2089469195222648, 0.12]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, -0.35]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, 0.15]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, -0.09999999999999998]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, 0.4000000000000001]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, 0.6500000000000001]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, 0.9000000000000001]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.502497933918447, -0.7379084645556727, 0.2000000000000001]
          orientation: [0, 0, -0.4682980748498464, 0.8835705478862046]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]