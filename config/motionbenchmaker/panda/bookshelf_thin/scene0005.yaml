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
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.9563113607901348, 0.2036051460242994, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.6530105785067585, 0.2137134552536011, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.628173969276004, 0.4231512828759013, -0.26]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - primitive_poses:
        - position: [0.979692145072276, 0.006443745180029242, -0.01000000000000001]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7147603306334344, -0.3069990873269828, -0.01000000000000001]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.921435980926937, 0.4976961681999864, 0.24]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - primitive_poses:
        - position: [0.6366604174023323, 0.3515882428774043, 0.24]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.9785428225920045, 0.01613555138711201, 0.49]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.7016984595858781, -0.196853218723657, 0.49]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.9579984754519235, 0.189378339682425, 0.74]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [1.22876735029089, -0.3955717868902426, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [1.111005468635688, 0.5974700748804616, 0.12]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.6329422332284671, -0.4662289158833636, 0.12]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.5151803515732656, 0.5268129458873407, 0.12]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.8719738509320777, 0.06562057949854902, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8719738509320777, 0.06562057949854902, 0.15]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.8719738509320777, 0.06562057949854902, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.8719738509320777, 0.06562057949854902, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8719738509320777, 0.06562057949854902, 0.6500000000000001]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
    - primitive_poses:
        - position: [0.8719738509320777, 0.06562057949854902, 0.9000000000000001]
          orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0589836342950137, 0.9982589498148023]
          position: [0.8719738509320777, 0.06562057949854902, 0.2000000000000001]
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]