max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.568358043419934
      - joint_name: panda_joint2
        position: -0.8375060451411996
      - joint_name: panda_joint3
        position: 2.559550094565877
      - joint_name: panda_joint4
        position: -1.392102621892643
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.617578058012512
      - position: -2.143192874033373
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
planner_id: BKPIECEGood