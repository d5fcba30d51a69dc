max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.44294609001417
        joint_name: panda_joint1
      - position: 1.641572195311368
        joint_name: panda_joint2
      - position: -0.2840616703300522
        joint_name: panda_joint3
      - position: -1.346711233794945
        joint_name: panda_joint4
      - position: -2.37968967286124
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.875639238569584
      - position: 0.886259026223741
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""