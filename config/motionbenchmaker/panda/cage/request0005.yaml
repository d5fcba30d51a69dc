goal_constraints:
  - joint_constraints:
      - position: 0.8714260268339903
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.6937402577128607
      - position: -0.9454848831347155
        joint_name: panda_joint3
      - position: -1.891181617518324
        joint_name: panda_joint4
      - position: -2.881300970197405
        joint_name: panda_joint5
      - position: 2.451472209935
        joint_name: panda_joint6
      - position: -2.010154831738037
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
num_planning_attempts: 2