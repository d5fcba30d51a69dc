max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -1.058057597964062
        joint_name: left_s0
      - position: 0.616676544726906
        joint_name: left_s1
      - position: 2.566305439314317
        joint_name: left_e0
      - position: 1.962458465514895
        joint_name: left_e1
      - joint_name: left_w0
        position: 3.058999942440892
      - joint_name: left_w1
        position: 1.310383063130372
      - position: 0.4807352068914187
        joint_name: left_w2
      - position: 1.306545848784188
        joint_name: right_s0
      - position: 0.8666568760430104
        joint_name: right_s1
      - position: 2.403667414761264
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.3513261652700047
      - position: 1.630083582235025
        joint_name: right_w0
      - position: 0.9423355577345551
        joint_name: right_w1
      - joint_name: right_w2
        position: 2.305884990772888
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
group_name: both_arms
max_acceleration_scaling_factor: 0