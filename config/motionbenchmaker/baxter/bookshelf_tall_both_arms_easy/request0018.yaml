allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.1149600407046076
      - position: 0.5766727708676209
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.340797575585438
      - position: 1.404304849387217
        joint_name: left_e1
      - position: -0.2400965626068585
        joint_name: left_w0
      - joint_name: left_w1
        position: -0.5608697738193248
      - position: 2.68789725728354
        joint_name: left_w2
      - position: 1.181042507676542
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.0895800877829107
      - position: 0.4325461688503974
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.4046596284962364
      - position: 0.5070171872118422
        joint_name: right_w0
      - position: -0.7216787788284891
        joint_name: right_w1
      - joint_name: right_w2
        position: -0.8546928806139152
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []