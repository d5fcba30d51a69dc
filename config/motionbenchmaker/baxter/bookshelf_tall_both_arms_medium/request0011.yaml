max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: both_arms
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -1.122380317577218
        joint_name: left_s0
      - position: 1.045538074510149
        joint_name: left_s1
      - joint_name: left_e0
        position: 2.743442163090824
      - position: 1.883025482561623
        joint_name: left_e1
      - position: -0.02926795765392344
        joint_name: left_w0
      - joint_name: left_w1
        position: -0.8072412196744156
      - joint_name: left_w2
        position: -2.934491740886926
      - position: 1.44344468315724
        joint_name: right_s0
      - position: 0.1595169944982832
        joint_name: right_s1
      - joint_name: right_e0
        position: -0.9645966914473275
      - joint_name: right_e1
        position: 1.484507513024228
      - joint_name: right_w0
        position: 0.547316854451024
      - joint_name: right_w1
        position: -1.060765456425294
      - joint_name: right_w2
        position: 0.8468336425410524