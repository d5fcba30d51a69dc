planner_id: RRTConnectkConfigDefault
group_name: both_arms
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.306609022829637
      - position: -0.8629092364283439
        joint_name: left_s1
      - joint_name: left_e0
        position: 0.9923333132633926
      - joint_name: left_e1
        position: 1.926993451128059
      - joint_name: left_w0
        position: 0.3362573777802104
      - joint_name: left_w1
        position: -1.023019517081374
      - joint_name: left_w2
        position: -0.7830639076294726
      - position: 0.07607211279598478
        joint_name: right_s0
      - position: -0.09385490244973993
        joint_name: right_s1
      - joint_name: right_e0
        position: 0.7999105436583223
      - joint_name: right_e1
        position: 1.774859305427994
      - position: 2.706472218070946
        joint_name: right_w0
      - position: 1.213912793491779
        joint_name: right_w1
      - position: 2.406733578801312
        joint_name: right_w2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0