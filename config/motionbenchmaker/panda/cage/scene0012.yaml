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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.7196378445639664, -0.2149691455440305, 0.3420893926897697]
          orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
    - id: base
      primitive_poses:
        - position: [0.7196378445639664, -0.2149691455440305, 0.2620893926897697]
          orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
          position: [1.064314509887173, -0.2757802989755691, 0.6220893926897698]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitive_poses:
        - position: [0.7688773681815673, -0.2236564531771075, 0.9720893926897697]
          orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
          position: [0.3749611792407597, -0.1541579921124919, 0.4220893926897696]
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
          position: [0.3749611792407597, -0.1541579921124919, 0.7220893926897697]
    - primitive_poses:
        - position: [0.6588266911324279, -0.5596458108672373, 0.6220893926897698]
          orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.08720529699502415, 0.9961903614149303]
          position: [0.7804489979955052, 0.1297075197791762, 0.6220893926897698]
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]