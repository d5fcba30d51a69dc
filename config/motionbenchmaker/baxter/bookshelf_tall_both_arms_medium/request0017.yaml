workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: both_arms
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
num_planning_attempts: 2
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
goal_constraints:
  - joint_constraints:
      - position: -0.5759726582947053
        joint_name: left_s0
      - joint_name: left_s1
        position: -0.5402200992837533
      - joint_name: left_e0
        position: -0.007478051717498956
      - position: 1.712695154135362
        joint_name: left_e1
      - position: -2.91030964139109
        joint_name: left_w0
      - joint_name: left_w1
        position: 1.175978321023323
      - position: 3.058996662125634
        joint_name: left_w2
      - joint_name: right_s0
        position: 1.252407930515216
      - joint_name: right_s1
        position: 0.8872009354400596
      - joint_name: right_e0
        position: -2.951221823737808
      - joint_name: right_e1
        position: 0.07767498962410554
      - position: 0.414631175486577
        joint_name: right_w0
      - joint_name: right_w1
        position: 0.8938631196952547
      - joint_name: right_w2
        position: 2.753500867379195
allowed_planning_time: 60