group_name: both_arms
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.1906776432604369
      - position: -0.6672753019293377
        joint_name: left_s1
      - position: -1.036665876900642
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.645534134476004
      - position: -0.2148451322175179
        joint_name: left_w0
      - position: -0.7976944374858896
        joint_name: left_w1
      - position: 0.8948585766988838
        joint_name: left_w2
      - joint_name: right_s0
        position: 1.204382537498017
      - joint_name: right_s1
        position: -0.1648606839827186
      - position: 0.2378311145091853
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.9498090677109547
      - position: 0.5446432747740774
        joint_name: right_w0
      - position: -0.9714993768357746
        joint_name: right_w1
      - joint_name: right_w2
        position: -0.5826038801334295
planner_id: RRTConnectkConfigDefault
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0