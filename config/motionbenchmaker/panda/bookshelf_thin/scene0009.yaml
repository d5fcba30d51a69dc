robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
          position: [0.3162775770033632, 0.9311521049694513, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
          position: [0.08116382608015268, 0.7063736905798028, 0.74]
    - primitive_poses:
        - position: [0.05980012466186427, 0.7156857714277073, -0.26]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4858417402631186, 0.8572419165490859, -0.01000000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4985541160311608, 0.5244402302185366, -0.01000000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1901468818359207, 0.9861303696345884, 0.24]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2081603948832843, 0.6510180060499271, 0.24]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7238411507566641, 0.7535019461724042, 0.49]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4446949382583684, 0.5479165467987973, 0.49]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.07325044449038806, 1.037083575452273, 0.74]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9581983771860667, 0.8695232589855207, 0.12]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.04149766863328075, 1.269097796386017, 0.12]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7184536547457692, 0.3195028338538493, 0.12]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1982470538070168, 0.7190773712543451, 0.12]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, -0.35]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, 0.15]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, -0.09999999999999998]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, 0.4000000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, 0.6500000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, 0.9000000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.379975661689525, 0.7943003151199329, 0.2000000000000001]
          orientation: [0, 0, 0.5479167193102908, 0.8365328856059683]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world