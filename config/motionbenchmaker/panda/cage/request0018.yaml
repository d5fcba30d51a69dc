goal_constraints:
  - joint_constraints:
      - position: 0.9277682895488893
        joint_name: panda_joint1
      - position: 0.4479507038520359
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.8494040330420088
      - joint_name: panda_joint4
        position: -1.891710609008923
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.540916484512818
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.21682742651064
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]