allowed_planning_time: 60
group_name: both_arms
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -1.513497535858955
        joint_name: left_s0
      - position: -0.07469340752456333
        joint_name: left_s1
      - position: 0.8592369375884565
        joint_name: left_e0
      - position: 1.715407319209292
        joint_name: left_e1
      - joint_name: left_w0
        position: -0.4544555853891621
      - position: -1.120436465837285
        joint_name: left_w1
      - position: -0.7641625297998638
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.5270738232566263
      - joint_name: right_s1
        position: -0.2894233531231455
      - position: 1.398689816102697
        joint_name: right_e0
      - position: 1.631401203921697
        joint_name: right_e1
      - position: 0.2299291939012251
        joint_name: right_w0
      - position: -1.327561670942971
        joint_name: right_w1
      - position: -1.389739413908354
        joint_name: right_w2
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0