planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 2.183114304294016
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.371873484660182
      - position: -2.422396371172197
        joint_name: panda_joint3
      - position: -1.217818626904948
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.015228943477033
      - joint_name: panda_joint6
        position: 2.46724085464789
      - joint_name: panda_joint7
        position: 0.8969472391607753
allowed_planning_time: 60