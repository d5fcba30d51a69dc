workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.704066722943104
      - position: -1.575123501330509
        joint_name: panda_joint2
      - position: 2.124043234078173
        joint_name: panda_joint3
      - position: -1.876025849208697
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.672693146168068
      - position: 1.822655325282128
        joint_name: panda_joint7