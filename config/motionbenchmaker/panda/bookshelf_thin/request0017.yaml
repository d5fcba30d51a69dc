workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.674010329356868
        joint_name: panda_joint1
      - position: 0.7575955496723372
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -1.40117149386471
      - joint_name: panda_joint4
        position: -1.629553566207658
      - joint_name: panda_joint5
        position: 2.376363355474995
      - joint_name: panda_joint6
        position: 1.926526836065493
      - joint_name: panda_joint7
        position: 2.194803384890259
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2