group_name: both_arms
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: RRTConnectkConfigDefault
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
goal_constraints:
  - joint_constraints:
      - position: -0.8785013664916481
        joint_name: left_s0
      - position: -0.01164776436317338
        joint_name: left_s1
      - position: -0.8507844727515949
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.233543359914971
      - position: 3.059
        joint_name: left_w0
      - position: 1.300929504576394
        joint_name: left_w1
      - position: -2.270166150951953
        joint_name: left_w2
      - position: 1.252692241056641
        joint_name: right_s0
      - position: -0.9222629774472398
        joint_name: right_s1
      - position: 0.147775360680792
        joint_name: right_e0
      - position: 1.535555146563843
        joint_name: right_e1
      - position: 0.8112836623751736
        joint_name: right_w0
      - position: -0.8554047981793093
        joint_name: right_w1
      - joint_name: right_w2
        position: -0.7061916394149566
num_planning_attempts: 2