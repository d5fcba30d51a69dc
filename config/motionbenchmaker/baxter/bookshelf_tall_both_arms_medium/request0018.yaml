start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
group_name: both_arms
planner_id: RRTConnectkConfigDefault
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.7424456911065862
        joint_name: left_s0
      - position: 0.1166943756769898
        joint_name: left_s1
      - joint_name: left_e0
        position: -0.4207750366574393
      - joint_name: left_e1
        position: 1.024317864783187
      - joint_name: left_w0
        position: 0.09256300061620609
      - position: -1.127182041424776
        joint_name: left_w1
      - joint_name: left_w2
        position: 0.3865215243701196
      - position: 0.3134298574294216
        joint_name: right_s0
      - position: 1.046958336759033
        joint_name: right_s1
      - position: 2.361572226223996
        joint_name: right_e0
      - position: 1.687238644965134
        joint_name: right_e1
      - joint_name: right_w0
        position: -0.3844785016732116
      - joint_name: right_w1
        position: -0.6221577644528379
      - joint_name: right_w2
        position: -2.459435911948203