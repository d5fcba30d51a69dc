allowed_planning_time: 60
group_name: both_arms
num_planning_attempts: 2
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.8793679792790866
      - joint_name: left_s1
        position: 0.7632949354379788
      - position: -2.026727177505579
        joint_name: left_e0
      - position: 0.9898040744246842
        joint_name: left_e1
      - position: 0.950941891315807
        joint_name: left_w0
      - position: -0.9465702337232429
        joint_name: left_w1
      - position: 1.415201686739314
        joint_name: left_w2
      - joint_name: right_s0
        position: 1.229215590492639
      - position: 0.8401796138985721
        joint_name: right_s1
      - position: 2.998099662532907
        joint_name: right_e0
      - position: 1.611509725071055
        joint_name: right_e1
      - position: 2.446657236500128
        joint_name: right_w0
      - position: 0.9535383914311946
        joint_name: right_w1
      - joint_name: right_w2
        position: 0.5550125877710309
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0