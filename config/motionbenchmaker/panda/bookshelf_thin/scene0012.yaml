world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8249623936513155, 0.6634836473016111, -0.26]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.6107646993603987, 0.3986227169555509, 0.74]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.5057889299129421, 0.6487787090037218, -0.26]
    - primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [1.027553677099047, 0.1807110631335478, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.8286126903330171, -0.120506417170331, -0.01000000000000001]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.818932113381223, 0.6778537324291943, 0.24]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.5963631495158779, 0.4329414364786358, 0.24]
    - primitive_poses:
        - position: [1.051585318239252, 0.1234439522410423, 0.49]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8141488119855167, -0.08603916957664634, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.7708685713284873, 0.792388573248524, 0.74]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.318783200186468, 0.003575591015459512, 0.12]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
    - id: leg_br
      primitive_poses:
        - position: [0.9318319453885989, 0.9256757625859644, 0.12]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.7655230972441648, -0.2285951618632618, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.3785718424462958, 0.693505009707243, 0.12]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8486775213163819, 0.3485403003613514, -0.35]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - position: [0.8486775213163819, 0.3485403003613514, 0.15]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8486775213163819, 0.3485403003613514, -0.09999999999999998]
    - primitive_poses:
        - position: [0.8486775213163819, 0.3485403003613514, 0.4000000000000001]
          orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8486775213163819, 0.3485403003613514, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8486775213163819, 0.3485403003613514, 0.9000000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1973573262251684, 0.9803316203128676]
          position: [0.8486775213163819, 0.3485403003613514, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world