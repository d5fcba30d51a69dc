name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.533857738040768, 0.9040836079970892, -0.26]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
          position: [0.3769537916819116, 0.6347085709873121, 0.74]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2205021231294121, 0.7966841268492093, -0.26]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
    - primitive_poses:
        - position: [0.8751496446988523, 0.5507416027403049, -0.01000000000000001]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6382876671239673, 0.3641476998127968, -0.01000000000000001]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6019100352569976, 0.8336285673365353, 0.24]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2530634669985372, 0.76297312957057, 0.24]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
          position: [0.9062709821397924, 0.5185214546408909, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5629168838628174, 0.4421796225619921, 0.49]
          orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692252, 0.9271636950244165]
          position: [0.4719453013904645, 0.9681820061412565, 0.74]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
          position: [1.166856174222, 0.5366149270805064, 0.12]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4721203900589539, 1.255879961823165, 0.12]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
          position: [0.7352971533764048, 0.1197734565826788, 0.12]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.0405613692133588, 0.8390384913253375, 0.12]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
    - primitive_poses:
        - position: [0.6037087717176793, 0.687826709202922, -0.35]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.6037087717176793, 0.687826709202922, 0.15]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
          position: [0.6037087717176793, 0.687826709202922, -0.09999999999999998]
    - primitive_poses:
        - position: [0.6037087717176793, 0.687826709202922, 0.4000000000000001]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
          position: [0.6037087717176793, 0.687826709202922, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]
          position: [0.6037087717176793, 0.687826709202922, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.6037087717176793, 0.687826709202922, 0.2000000000000001]
          orientation: [0, 0, 0.3746564861692251, 0.9271636950244165]