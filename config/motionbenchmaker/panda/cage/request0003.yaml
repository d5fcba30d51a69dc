num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - position: -0.186922219112021
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.3323838915889494
      - position: 0.3177987197061557
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.885298843600949
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.510830433848332
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.263517483453267
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm