name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.2990475005360476, 1.070701779763086, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3140975881466205, 0.6819496569919299, 0.74]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [0.1128696266911277, 0.8354007947086532, -0.26]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.7538466124629446, 0.7238839684959688, -0.01000000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.6502824282225416, 0.4255839619879834, -0.01000000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.314273377054255, 1.059090927784296, 0.24]
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.390984062181156, 0.6233180591250682, 0.24]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - position: [0.9393408449582296, 0.5824309576399822, 0.49]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7096046517228018, 0.3803463984696843, 0.49]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.4654673003797372, 0.9437944283200217, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [1.158738373699091, 0.6666410688326859, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.3635631213377613, 1.273020750246976, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.7949105648505173, 0.189535917415888, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [-0.0002646875108125168, 0.7959155988301777, 0.12]
    - primitive_poses:
        - position: [0.5792368430941393, 0.7312783338314318, -0.35]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5792368430941393, 0.7312783338314318, 0.15]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
    - primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.5792368430941393, 0.7312783338314318, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5792368430941393, 0.7312783338314318, 0.4000000000000001]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
          position: [0.5792368430941393, 0.7312783338314318, 0.6500000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.5792368430941393, 0.7312783338314318, 0.9000000000000001]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
    - id: shelf_vert
      primitive_poses:
        - position: [0.5792368430941393, 0.7312783338314318, 0.2000000000000001]
          orientation: [0, 0, 0.4436329105159525, 0.8962085921855162]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]