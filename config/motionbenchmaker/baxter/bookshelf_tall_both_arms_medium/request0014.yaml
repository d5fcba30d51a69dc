planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
group_name: both_arms
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.358744192449507
        joint_name: left_s0
      - position: 0.5509450420950666
        joint_name: left_s1
      - position: 2.878193873729654
        joint_name: left_e0
      - position: 1.798601910774012
        joint_name: left_e1
      - position: -2.68886233247232
        joint_name: left_w0
      - joint_name: left_w1
        position: 1.165849361669445
      - joint_name: left_w2
        position: 0.06496364943688074
      - joint_name: right_s0
        position: -0.2273358353231424
      - joint_name: right_s1
        position: -1.088470800463442
      - joint_name: right_e0
        position: 1.483845318264982
      - joint_name: right_e1
        position: 0.9271884617484059
      - joint_name: right_w0
        position: -0.8507996123969359
      - joint_name: right_w1
        position: 0.5332613382893896
      - position: 0.2537064267698886
        joint_name: right_w2
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
num_planning_attempts: 2