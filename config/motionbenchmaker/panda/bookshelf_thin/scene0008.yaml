robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
    - primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.9875369439792006, 0.4855284746775023, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [0.6879419564551675, 0.468199515953823, 0.74]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.6939092272579127, 0.2847527800556873, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [1.008642255491075, -0.1632941839465355, -0.01000000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.7051542234622062, -0.06094258337840117, -0.01000000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.9991256140915145, 0.1292678363089035, 0.24]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.693991088304161, 0.2822361954682134, 0.24]
    - primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [1.004373717393472, -0.03207014418923171, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.7046417658116204, -0.04518853326176098, 0.49]
    - primitive_poses:
        - position: [0.9997138188883049, 0.1111851560388559, 0.74]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.218129360116905, -0.4516961773884667, 0.12]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.185617926990725, 0.5477751862413683, 0.12]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - position: [0.6184465419390038, -0.4712030372641745, 0.12]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.5859351088128241, 0.5282683263656606, 0.12]
    - primitive_poses:
        - position: [0.9020322344648645, 0.0382860744885969, -0.35]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.9020322344648645, 0.0382860744885969, 0.15]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9020322344648645, 0.0382860744885969, -0.09999999999999998]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.9020322344648645, 0.0382860744885969, 0.4000000000000001]
    - primitive_poses:
        - position: [0.9020322344648645, 0.0382860744885969, 0.6500000000000001]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.9020322344648645, 0.0382860744885969, 0.9000000000000001]
          orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.0162578653298174, 0.9998678321732916]
          position: [0.9020322344648645, 0.0382860744885969, 0.2000000000000001]
name: ""