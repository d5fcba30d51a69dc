goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.6879799474275056
      - position: 0.9991380928223023
        joint_name: left_s1
      - position: -2.302630482872696
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.742891202202168
      - joint_name: left_w0
        position: -2.42395996798222
      - joint_name: left_w1
        position: 1.019909098736167
      - joint_name: left_w2
        position: -0.9420852952343685
      - joint_name: right_s0
        position: 1.293236654042736
      - joint_name: right_s1
        position: -0.5483065324995648
      - position: -2.269781747393145
        joint_name: right_e0
      - position: 1.060296110515042
        joint_name: right_e1
      - position: 2.330143538767763
        joint_name: right_w0
      - joint_name: right_w1
        position: 1.120948667770238
      - joint_name: right_w2
        position: -0.6194413190635744
group_name: both_arms
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]