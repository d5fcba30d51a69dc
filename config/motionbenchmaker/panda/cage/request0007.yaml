num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3798831593495924
        joint_name: panda_joint1
      - position: 0.4216991998325578
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8244119424156654
      - joint_name: panda_joint4
        position: -1.938327068404026
      - joint_name: panda_joint5
        position: 2.851880298653096
      - joint_name: panda_joint6
        position: 2.408996632440276
      - position: -1.837968833661942
        joint_name: panda_joint7
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60