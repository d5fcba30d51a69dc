planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.5126677809024921
        joint_name: panda_joint1
      - position: 0.4151222236029281
        joint_name: panda_joint2
      - position: -0.1037055114595674
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.919180324488148
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.364723676442254
      - position: -2.140828649660589
        joint_name: panda_joint7
max_velocity_scaling_factor: 0