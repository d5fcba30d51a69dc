num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.7779153817159975
      - position: 0.3683854297671689
        joint_name: panda_joint2
      - position: -0.5966792171044579
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.894715061278281
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.532915152364734
      - joint_name: panda_joint7
        position: -2.356756179091832
max_acceleration_scaling_factor: 0
group_name: panda_arm