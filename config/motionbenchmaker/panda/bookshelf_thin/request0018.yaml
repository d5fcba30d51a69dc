start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.772057256885004
      - position: 1.509322040348068
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.025801208763229
      - joint_name: panda_joint4
        position: -1.909812845847208
      - joint_name: panda_joint5
        position: 2.284402524446363
      - joint_name: panda_joint6
        position: 2.413771252847919
      - position: 0.08247476404587013
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0