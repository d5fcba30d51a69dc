group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.3936331997608896
        joint_name: panda_joint1
      - position: 0.5307248464949377
        joint_name: panda_joint2
      - position: -1.002326011785903
        joint_name: panda_joint3
      - position: -2.114361639856925
        joint_name: panda_joint4
      - position: -2.850158628142131
        joint_name: panda_joint5
      - position: 2.376488318686647
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.016736879299732
num_planning_attempts: 2