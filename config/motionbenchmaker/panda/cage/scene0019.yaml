fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
          position: [0.7609071102953329, -0.03150066037095756, 0.2977799782501859]
      id: Cube1
    - primitive_poses:
        - position: [0.7609071102953329, -0.03150066037095756, 0.2177799782501859]
          orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - position: [1.109722511921155, -0.002728875778823345, 0.577779978250186]
          orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
          position: [0.8107378819561646, -0.02739040542922411, 0.9277799782501859]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - position: [0.4120917086695104, -0.06027244496309179, 0.3777799782501858]
          orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
    - primitive_poses:
        - position: [0.4120917086695104, -0.06027244496309179, 0.6777799782501859]
          orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
          position: [0.7896788948874671, -0.38031606199678, 0.577779978250186]
    - primitive_poses:
        - orientation: [0, 0, 0.0411373722019552, 0.9991535000230535]
          position: [0.7321353257031986, 0.3173147412548648, 0.577779978250186]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
robot_model_name: panda