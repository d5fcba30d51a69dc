world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
          position: [0.7699842371108422, -0.02066776810665627, 0.2533795094924058]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.7699842371108422, -0.02066776810665627, 0.1733795094924059]
          orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
          position: [1.116968194627055, -0.06651679455637385, 0.533379509492406]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8195533738988725, -0.02721762902804449, 0.8833795094924058]
          orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
          position: [0.423000279594629, 0.02518125834306135, 0.3333795094924058]
    - primitive_poses:
        - position: [0.423000279594629, 0.02518125834306135, 0.6333795094924058]
          orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
          position: [0.7241352106611246, -0.3676517256228692, 0.533379509492406]
    - id: side_right
      primitive_poses:
        - position: [0.8158332635605597, 0.3263161894095567, 0.533379509492406]
          orientation: [0, 0, -0.06564017153920106, 0.9978433583886323]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]