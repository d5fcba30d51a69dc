workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1382081625751301
      - joint_name: panda_joint2
        position: 0.7164277313584575
      - joint_name: panda_joint3
        position: 0.2031486731142612
      - joint_name: panda_joint4
        position: -1.410013943092103
      - joint_name: panda_joint5
        position: 2.897297186206645
      - position: 2.606550684922802
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.275035682871313
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: panda_arm