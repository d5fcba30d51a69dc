planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.02706940335285119
      - joint_name: left_s1
        position: 0.4292902409726523
      - position: -1.401313373531306
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.16058749120178
      - position: -2.285948570395252
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.5700955984634601
      - joint_name: left_w2
        position: -2.157848358874423
      - position: 1.629809711516971
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.1374934625880781
      - joint_name: right_e0
        position: -1.171582155336177
      - joint_name: right_e1
        position: 0.283287506711156
      - joint_name: right_w0
        position: -0.3767113765800528
      - position: 0.5930625960197577
        joint_name: right_w1
      - joint_name: right_w2
        position: 1.522490519854069
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
group_name: both_arms
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2