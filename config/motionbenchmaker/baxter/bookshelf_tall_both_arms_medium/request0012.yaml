goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.070776579384894
      - position: -0.8829172399833962
        joint_name: left_s1
      - joint_name: left_e0
        position: -0.1076927571557218
      - position: 1.657561998835583
        joint_name: left_e1
      - position: -0.5025766048926461
        joint_name: left_w0
      - joint_name: left_w1
        position: -0.8696269747231633
      - joint_name: left_w2
        position: 0.4176340481446831
      - joint_name: right_s0
        position: 0.5768114518977355
      - position: -0.2031716715862033
        joint_name: right_s1
      - position: 0.3561789559430574
        joint_name: right_e0
      - position: 1.427958578355222
        joint_name: right_e1
      - position: -0.1341966856541762
        joint_name: right_w0
      - position: -1.16197640928593
        joint_name: right_w1
      - position: -0.2933801458821117
        joint_name: right_w2
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: both_arms
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: RRTConnectkConfigDefault