start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: 0.2501679000389564
      - position: 1.019371893527776
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.088040394590086
      - position: 1.392048512057121
        joint_name: left_e1
      - position: 2.70775231408059
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.1117003065634344
      - position: -0.05111719688354138
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.4171773736939995
      - joint_name: right_s1
        position: -0.9936132386591401
      - joint_name: right_e0
        position: 0.5049973999078146
      - position: 1.773127091272375
        joint_name: right_e1
      - joint_name: right_w0
        position: 0.08316911562440828
      - joint_name: right_w1
        position: -0.7323826905550355
      - position: -0.3257051933590051
        joint_name: right_w2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault