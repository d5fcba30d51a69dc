num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
max_acceleration_scaling_factor: 0
group_name: both_arms
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -0.4496302465737731
        joint_name: left_s0
      - position: -0.09317005588095421
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.555234604097615
      - position: 1.181192904295409
        joint_name: left_e1
      - position: -0.362335049676994
        joint_name: left_w0
      - position: -1.095582718436917
        joint_name: left_w1
      - position: 2.691580528231572
        joint_name: left_w2
      - position: 0.9684342145630513
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.8100550051514699
      - joint_name: right_e0
        position: 0.6230465878782904
      - joint_name: right_e1
        position: 1.311564988958642
      - position: 0.8148474682768795
        joint_name: right_w0
      - position: -0.8973778132626289
        joint_name: right_w1
      - joint_name: right_w2
        position: -1.10174595751049
allowed_planning_time: 60