name: ""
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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
          position: [0.1313057490825907, 1.043941634084049, -0.26]
    - primitive_poses:
        - position: [-0.1900579525929312, 0.8040246750460306, 0.74]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - position: [0.1299574131782247, 0.7378788880595482, -0.26]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.4763754418474552, 0.9726172264634542, -0.01000000000000001]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4641428833107636, 0.6688042020109671, -0.01000000000000001]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.05769844917717365, 1.059155943460916, 0.24]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0527553136738698, 0.7538362269092583, 0.24]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5433160776535615, 0.9587808876173477, 0.49]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4059387202592036, 0.6808347498618729, 0.49]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2445707179582817, 1.020530256676504, 0.74]
          orientation: [0, 0, 0.6314994291007749, 0.7753763415564056]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8283044832826649, 1.104102648716398, 0.12]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1509949507795698, 1.306519590807189, 0.12]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7068543180281903, 0.5165229882790566, 0.12]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2724451160340445, 0.7189399303698478, 0.12]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, -0.35]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, 0.15]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, -0.09999999999999998]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, 0.4000000000000001]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, 0.6500000000000001]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, 0.9000000000000001]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2779296836243103, 0.9115212895431226, 0.2000000000000001]
          orientation: [0, 0, 0.6314994291007748, 0.7753763415564054]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]