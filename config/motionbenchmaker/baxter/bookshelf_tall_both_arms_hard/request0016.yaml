num_planning_attempts: 2
group_name: both_arms
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4163557048237873
        joint_name: left_s0
      - position: -0.8897926667463708
        joint_name: left_s1
      - position: -0.22166552840458
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.469650509075958
      - joint_name: left_w0
        position: 0.3841429864036272
      - joint_name: left_w1
        position: -0.5634032674018555
      - position: -0.1947487157363049
        joint_name: left_w2
      - position: 1.522211408426398
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.0008527950238280306
      - position: -0.7125338554202317
        joint_name: right_e0
      - position: 0.8613924917736143
        joint_name: right_e1
      - position: 1.069816098265237
        joint_name: right_w0
      - position: -0.6266948687568206
        joint_name: right_w1
      - joint_name: right_w2
        position: -0.1221268673284182
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0