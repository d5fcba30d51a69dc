max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
group_name: both_arms
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.7948963070600988
        joint_name: left_s0
      - position: 1.008406998591904
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.87900549627326
      - joint_name: left_e1
        position: 1.019082133601744
      - position: 1.479341078817264
        joint_name: left_w0
      - joint_name: left_w1
        position: -0.2292280531516901
      - joint_name: left_w2
        position: 1.526969177013808
      - joint_name: right_s0
        position: 0.4393119623900832
      - joint_name: right_s1
        position: -0.7941000342886894
      - position: 0.3423994301241599
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.329528910880553
      - position: -0.216265731142064
        joint_name: right_w0
      - joint_name: right_w1
        position: -0.496406971095899
      - position: -0.05660053500306505
        joint_name: right_w2