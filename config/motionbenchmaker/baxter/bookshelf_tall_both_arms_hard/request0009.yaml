start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
group_name: both_arms
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.8517827865205708
        joint_name: left_s0
      - position: 0.5935003644869704
        joint_name: left_s1
      - position: 0.1603060664134914
        joint_name: left_e0
      - joint_name: left_e1
        position: 0.3512482109780318
      - position: -0.1888281163959958
        joint_name: left_w0
      - joint_name: left_w1
        position: -0.9316718007637427
      - position: -0.01334788048197413
        joint_name: left_w2
      - position: 1.315298899447087
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.6940565587534696
      - position: 0.3561570579239347
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.182499316648769
      - joint_name: right_w0
        position: -2.204341129962247
      - joint_name: right_w1
        position: 0.9679759020590021
      - position: 2.105292371369967
        joint_name: right_w2