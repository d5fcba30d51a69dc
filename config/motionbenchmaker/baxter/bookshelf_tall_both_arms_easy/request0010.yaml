max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
group_name: both_arms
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
      - position: -0.3872943768725488
        joint_name: left_s0
      - position: -0.06146943421885992
        joint_name: left_s1
      - joint_name: left_e0
        position: -1.604420030039561
      - joint_name: left_e1
        position: 1.562434661966438
      - joint_name: left_w0
        position: 3.059
      - joint_name: left_w1
        position: 1.161973903430747
      - joint_name: left_w2
        position: -1.537031943676654
      - position: 1.489209404374631
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.1614289214072751
      - position: -0.1602594809556007
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.9642981263489188
      - joint_name: right_w0
        position: -2.244213574439174
      - joint_name: right_w1
        position: 0.9196160279032898
      - position: 2.679854071768091
        joint_name: right_w2