max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.5463553102255329
        joint_name: left_s0
      - position: 0.918804230530876
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.920314011600537
      - joint_name: left_e1
        position: 1.239363253409966
      - position: 2.931721329420032
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.313881675870385
      - joint_name: left_w2
        position: 0.07408732456683924
      - joint_name: right_s0
        position: 0.9525310421108322
      - joint_name: right_s1
        position: -0.9268356141061439
      - joint_name: right_e0
        position: -0.3894476061106784
      - position: 1.220457818228455
        joint_name: right_e1
      - position: -0.4770088020942423
        joint_name: right_w0
      - position: -0.3212622641905339
        joint_name: right_w1
      - position: 0.6934801556977775
        joint_name: right_w2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: RRTConnectkConfigDefault
group_name: both_arms