max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.973283245194531
      - joint_name: panda_joint2
        position: -0.5684430275190437
      - position: 2.443380297013219
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.699270481461796
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.598695182958722
        joint_name: panda_joint6
      - position: -2.20058258058212
        joint_name: panda_joint7
group_name: panda_arm
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]