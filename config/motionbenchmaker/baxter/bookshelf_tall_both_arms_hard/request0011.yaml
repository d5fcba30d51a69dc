workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
group_name: both_arms
goal_constraints:
  - joint_constraints:
      - position: -0.5663014207717232
        joint_name: left_s0
      - joint_name: left_s1
        position: -0.41420661416604
      - position: -0.1439113476153103
        joint_name: left_e0
      - position: 1.721568788802579
        joint_name: left_e1
      - position: -2.973409370804964
        joint_name: left_w0
      - position: 1.285756353709412
        joint_name: left_w1
      - joint_name: left_w2
        position: -3.058999809118644
      - joint_name: right_s0
        position: 1.252745879982777
      - position: -0.6298844305404689
        joint_name: right_s1
      - joint_name: right_e0
        position: 0.5181917167634784
      - joint_name: right_e1
        position: 1.112331016136432
      - joint_name: right_w0
        position: 0.8726212825632899
      - position: -1.008763236372103
        joint_name: right_w1
      - joint_name: right_w2
        position: -1.119381926305385
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
num_planning_attempts: 2
max_acceleration_scaling_factor: 0