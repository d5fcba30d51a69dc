workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
group_name: both_arms
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: 0.002990605220596524
      - position: 0.4439994527171626
        joint_name: left_s1
      - joint_name: left_e0
        position: -1.38951315923077
      - position: 1.301249446817902
        joint_name: left_e1
      - position: -2.377484382546624
        joint_name: left_w0
      - position: 0.6609292177066332
        joint_name: left_w1
      - joint_name: left_w2
        position: -2.028438038347155
      - joint_name: right_s0
        position: 1.515316266947491
      - position: 0.3112150917399113
        joint_name: right_s1
      - position: -1.919561085386728
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.52494267396162
      - position: -0.0362288954371436
        joint_name: right_w0
      - joint_name: right_w1
        position: -0.742156314017943
      - joint_name: right_w2
        position: 2.062502853815472
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0