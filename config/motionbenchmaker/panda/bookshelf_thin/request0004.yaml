planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.571791157445004
      - position: -1.662173395441872
        joint_name: panda_joint2
      - position: 1.54963076868262
        joint_name: panda_joint3
      - position: -1.477767315414557
        joint_name: panda_joint4
      - position: -2.897299994572708
        joint_name: panda_joint5
      - position: 3.220246798068238
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.210022270293778
max_acceleration_scaling_factor: 0
num_planning_attempts: 2