group_name: panda_arm
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4116464904297006
        joint_name: panda_joint1
      - position: 0.7065398774707109
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.3236494621792843
      - joint_name: panda_joint4
        position: -1.563564232674615
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.485539369816681
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.374801386147575
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0