max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8413612760844117
      - position: 1.668417071948605
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.05136216887232267
      - joint_name: panda_joint4
        position: -1.189429320091854
      - joint_name: panda_joint5
        position: -2.654944408436261
      - joint_name: panda_joint6
        position: 1.845245209717751
      - position: 0.6980698541148446
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood