start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.023692690115044
      - position: -0.2085072240782799
        joint_name: left_s1
      - position: -1.347320220702481
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.020483743984467
      - position: 2.881362465805972
        joint_name: left_w0
      - joint_name: left_w1
        position: 1.231108583362319
      - position: -1.658436659018602
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.1306452746765157
      - position: 1.046335709601595
        joint_name: right_s1
      - joint_name: right_e0
        position: 1.817819156783506
      - position: 1.517254382793304
        joint_name: right_e1
      - position: -0.9830554835629521
        joint_name: right_w0
      - position: -0.682145083567839
        joint_name: right_w1
      - joint_name: right_w2
        position: -1.682766147765821
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
group_name: both_arms