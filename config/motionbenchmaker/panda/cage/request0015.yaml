max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -0.6242518577986584
        joint_name: panda_joint1
      - position: 0.5275750666896034
        joint_name: panda_joint2
      - position: 0.3029817127573371
        joint_name: panda_joint3
      - position: -1.845596196959335
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.897212021607227
      - joint_name: panda_joint6
        position: 2.368026615103819
      - joint_name: panda_joint7
        position: -2.337538964398553
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood