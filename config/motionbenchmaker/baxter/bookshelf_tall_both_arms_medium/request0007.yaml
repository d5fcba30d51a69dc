num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.3963847278435748
      - joint_name: left_s1
        position: -0.4436336906179227
      - joint_name: left_e0
        position: -0.8981586047106415
      - position: 1.636234664986111
        joint_name: left_e1
      - joint_name: left_w0
        position: 3.059
      - joint_name: left_w1
        position: 1.051714402973429
      - position: -2.310209636293071
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.8954485853349406
      - position: -0.4686314895230435
        joint_name: right_s1
      - position: 2.746640836718875
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.4488261976673142
      - position: -3.059
        joint_name: right_w0
      - position: 0.934934603501311
        joint_name: right_w1
      - position: 0.2946352868679329
        joint_name: right_w2
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
planner_id: RRTConnectkConfigDefault
group_name: both_arms
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60