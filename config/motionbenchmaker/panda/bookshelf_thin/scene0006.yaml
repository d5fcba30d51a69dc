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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
          position: [0.9587142821125421, 0.2108348687814867, -0.26]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - position: [0.6563614534384772, 0.1252194083768716, 0.74]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6627484989704682, 0.3683292565297451, -0.26]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9427277556170257, -0.3976596236016625, -0.01000000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6443369489124734, -0.3324688067436374, -0.01000000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9544950115646929, 0.05023694959243014, 0.24]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6550695151454587, 0.0760444149209088, 0.24]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9472898437786119, -0.2240130518545015, 0.49]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6426973262662407, -0.394877695259794, 0.49]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9624049868259458, 0.3513140086214345, 0.74]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.138663059218175, -0.5550007663624612, 0.12]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.164926258550472, 0.4446542963270809, 0.12]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5388700216044503, -0.539242846763083, 0.12]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5651332209367473, 0.460412215926459, 0.12]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, -0.35]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, 0.15]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, -0.09999999999999998]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, 0.4000000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, 0.6500000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, 0.9000000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8518981400774615, -0.04729427521800106, 0.2000000000000001]
          orientation: [0, 0, -0.01313273220731421, 0.9999137619538851]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world