name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.626231071949773, 0.7243429722839958, -0.26]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4130878184694252, 0.5121796217691936, 0.74]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3567747069965533, 0.577296491116369, -0.26]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8292632415945547, 0.4895695968081662, -0.01000000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7090809652731929, 0.1699121362056349, -0.01000000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5306385032371249, 0.8348800860149794, 0.24]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2614863282942559, 0.6874818590346522, 0.24]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7632523215994251, 0.5659003897688859, 0.49]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6545666068691084, 0.2329490429028245, 0.49]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3956938325470272, 0.9909214458439033, 0.74]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.156192852109978, 0.4172815257750058, 0.12]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5020687029867037, 1.173668726574803, 0.12]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7023605316300991, 0.02480703630104154, 0.12]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.04823638250682533, 0.7811942371008389, 0.12]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, -0.35]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, 0.15]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, -0.09999999999999998]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, 0.4000000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, 0.6500000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, 0.9000000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6022146173084015, 0.5992378814379224, 0.2000000000000001]
          orientation: [0, 0, 0.3490077357310312, 0.9371198431363508]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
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