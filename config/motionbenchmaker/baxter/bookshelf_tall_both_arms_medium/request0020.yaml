workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.422509658694843
        joint_name: left_s0
      - position: -1.127677009195341
        joint_name: left_s1
      - position: -0.09456584845229295
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.734452682469107
      - position: 0.4681101578687194
        joint_name: left_w0
      - position: -0.6426882052001065
        joint_name: left_w1
      - joint_name: left_w2
        position: -0.3331418112303708
      - joint_name: right_s0
        position: 0.7643414601564187
      - joint_name: right_s1
        position: 0.8278894766966212
      - joint_name: right_e0
        position: 2.087308643045986
      - position: 1.22556123911097
        joint_name: right_e1
      - position: 2.258182328953712
        joint_name: right_w0
      - joint_name: right_w1
        position: 0.9492662084431809
      - position: 1.493242377711044
        joint_name: right_w2
allowed_planning_time: 60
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
planner_id: RRTConnectkConfigDefault
group_name: both_arms