goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.353015082926918
      - joint_name: left_s1
        position: 0.7885775967910893
      - position: 1.918484683815494
        joint_name: left_e0
      - joint_name: left_e1
        position: 0.9370046383367309
      - joint_name: left_w0
        position: -1.396981226102334
      - position: -0.3981365399008913
        joint_name: left_w1
      - joint_name: left_w2
        position: -0.9528887144013507
      - position: 1.131676227645181
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.8423339697309126
      - joint_name: right_e0
        position: -2.676017456419452
      - position: 1.425611118365049
        joint_name: right_e1
      - joint_name: right_w0
        position: 0.01283746788291343
      - position: -0.5244919515923735
        joint_name: right_w1
      - joint_name: right_w2
        position: 2.818860621350212
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: both_arms
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
planner_id: RRTConnectkConfigDefault