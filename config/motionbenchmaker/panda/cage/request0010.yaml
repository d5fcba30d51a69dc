allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.202308071540057
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.7091557874915619
      - position: -0.9149506236589235
        joint_name: panda_joint3
      - position: -1.863819812353573
        joint_name: panda_joint4
      - position: -2.884613787606606
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.453158207982993
      - joint_name: panda_joint7
        position: -2.000116501077823
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]