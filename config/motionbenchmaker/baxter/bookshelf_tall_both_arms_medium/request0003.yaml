num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.8564016321633258
      - joint_name: left_s1
        position: 0.2002446941471989
      - position: -0.03831535341586097
        joint_name: left_e0
      - position: 0.5677428356772387
        joint_name: left_e1
      - joint_name: left_w0
        position: 3.058557546465051
      - position: 0.7642293109606767
        joint_name: left_w1
      - position: -3.036730852588087
        joint_name: left_w2
      - joint_name: right_s0
        position: 1.014251912242051
      - joint_name: right_s1
        position: 0.295100018039747
      - joint_name: right_e0
        position: 3.05417993878
      - position: 1.017020506705391
        joint_name: right_e1
      - joint_name: right_w0
        position: -0.3557687533355312
      - joint_name: right_w1
        position: -0.7843040571033835
      - position: -2.786576780072069
        joint_name: right_w2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
planner_id: RRTConnectkConfigDefault
max_acceleration_scaling_factor: 0
group_name: both_arms
allowed_planning_time: 60