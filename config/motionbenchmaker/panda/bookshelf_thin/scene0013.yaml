world:
  collision_objects:
    - primitive_poses:
        - position: [1.059677224452279, 0.06760362957411226, -0.26]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.7410854654942721, 0.3866289450829866, 0.74]
    - primitive_poses:
        - position: [0.7582285296927437, 0.08461782743015178, -0.26]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - position: [1.077495262667143, -0.2462985744514518, -0.01000000000000001]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7808688714846742, -0.3142393925779716, -0.01000000000000001]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [1.052076445418268, 0.2015073322329788, 0.24]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.7574777111099233, 0.09784507529709228, 0.24]
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.070896641250586, -0.1300499851729944, 0.49]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.770220831120593, -0.1266517749888489, 0.49]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [1.06102302509698, 0.04389452178927375, 0.74]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.292368453279463, -0.5026493592813788, 0.12]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
    - id: leg_br
      primitive_poses:
        - position: [1.235696655679542, 0.4957435029511162, 0.12]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.6933327359399659, -0.5366524378413312, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.636660938340045, 0.4617404243911637, 0.12]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.9645146958097539, -0.02045446744510752, -0.35]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.9645146958097539, -0.02045446744510752, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.9645146958097539, -0.02045446744510752, -0.09999999999999998]
    - primitive_poses:
        - orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
          position: [0.9645146958097539, -0.02045446744510752, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9645146958097539, -0.02045446744510752, 0.6500000000000001]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - position: [0.9645146958097539, -0.02045446744510752, 0.9000000000000001]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - position: [0.9645146958097539, -0.02045446744510752, 0.2000000000000001]
          orientation: [0, 0, 0.02834729058927034, 0.9995981348103083]
robot_model_name: panda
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
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]