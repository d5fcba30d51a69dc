num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.8121147725923421
      - joint_name: left_s1
        position: 0.4836786166742402
      - joint_name: left_e0
        position: -1.557252071582532
      - joint_name: left_e1
        position: 0.9947874797713734
      - joint_name: left_w0
        position: -2.597442700150698
      - joint_name: left_w1
        position: 1.108289889541146
      - position: -1.864101220097585
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.939711882168101
      - position: 0.9507372903259071
        joint_name: right_s1
      - joint_name: right_e0
        position: 3.05417993878
      - joint_name: right_e1
        position: 1.776020243828521
      - joint_name: right_w0
        position: -0.3076160061950461
      - joint_name: right_w1
        position: -0.8543547621553128
      - joint_name: right_w2
        position: -2.876198929341
max_velocity_scaling_factor: 0
group_name: both_arms
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60