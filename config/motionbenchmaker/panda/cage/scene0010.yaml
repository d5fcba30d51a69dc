robot_model_name: panda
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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [0.732124463434892, 0.2661144665491855, 0.2482445042759066]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [0.732124463434892, 0.2661144665491855, 0.1682445042759066]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [1.07297964556159, 0.3455987091220085, 0.5282445042759067]
      id: side_back
    - primitive_poses:
        - position: [0.7808180608815631, 0.2774693583453031, 0.8782445042759066]
          orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3912692813081937, 0.1866302239763624, 0.3282445042759066]
          orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
    - primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [0.3912692813081937, 0.1866302239763624, 0.6282445042759066]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [0.8116087060077151, -0.07474071557751277, 0.5282445042759067]
    - primitive_poses:
        - orientation: [0, 0, 0.1142979681940507, 0.9934465131383329]
          position: [0.652640220862069, 0.6069696486758838, 0.5282445042759067]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
name: ""