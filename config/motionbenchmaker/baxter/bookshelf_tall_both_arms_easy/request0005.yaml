max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
group_name: both_arms
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.001518121361543
        joint_name: left_s0
      - joint_name: left_s1
        position: -0.07359046749815577
      - joint_name: left_e0
        position: -0.6206136618613859
      - joint_name: left_e1
        position: 1.005907056634133
      - position: -0.2475449625373128
        joint_name: left_w0
      - joint_name: left_w1
        position: -1.091395667160128
      - joint_name: left_w2
        position: 0.7457033818068738
      - position: 0.1781727103456832
        joint_name: right_s0
      - position: -0.08408995710773948
        joint_name: right_s1
      - joint_name: right_e0
        position: 1.574579266789913
      - joint_name: right_e1
        position: 1.656275208550793
      - position: -3.059
        joint_name: right_w0
      - joint_name: right_w1
        position: 1.048036684636246
      - joint_name: right_w2
        position: 1.574608144479688