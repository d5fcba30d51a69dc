max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.404030519206292
      - position: -0.6990277248392148
        joint_name: left_s1
      - position: 0.6598109731052436
        joint_name: left_e0
      - position: 1.313389449436115
        joint_name: left_e1
      - joint_name: left_w0
        position: -0.3236685402599778
      - joint_name: left_w1
        position: -0.4356264566542753
      - joint_name: left_w2
        position: -0.2015900622613539
      - joint_name: right_s0
        position: 0.7884428792319758
      - position: -0.1518654220782276
        joint_name: right_s1
      - joint_name: right_e0
        position: 0.3810759436536424
      - joint_name: right_e1
        position: 1.06419848849941
      - joint_name: right_w0
        position: -3.058999945814805
      - position: 0.9202026269900696
        joint_name: right_w1
      - position: 2.723578980258524
        joint_name: right_w2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: RRTConnectkConfigDefault
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: both_arms
num_planning_attempts: 2