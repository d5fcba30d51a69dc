allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.5213467350494813
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.4166421746152941
      - joint_name: panda_joint3
        position: 0.4857128307971855
      - position: -1.892611257737184
        joint_name: panda_joint4
      - position: 2.893015976517115
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.460609149750091
      - position: -2.354486481404717
        joint_name: panda_joint7
num_planning_attempts: 2