start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
group_name: both_arms
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.146234708588799
      - position: -0.1517996617508311
        joint_name: left_s1
      - position: 0.4729413062510074
        joint_name: left_e0
      - position: 1.434489554496758
        joint_name: left_e1
      - position: -0.2793779651382228
        joint_name: left_w0
      - joint_name: left_w1
        position: -1.141010923329542
      - position: -0.3623736696946568
        joint_name: left_w2
      - joint_name: right_s0
        position: -0.06484530916331693
      - position: 0.3071623206121128
        joint_name: right_s1
      - position: 1.731621000011186
        joint_name: right_e0
      - position: 1.728772228798943
        joint_name: right_e1
      - position: -0.09118671871759383
        joint_name: right_w0
      - joint_name: right_w1
        position: -0.8404691165945286
      - position: -1.848988774007059
        joint_name: right_w2
max_velocity_scaling_factor: 0
allowed_planning_time: 60