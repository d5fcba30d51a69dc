start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
planner_id: RRTConnectkConfigDefault
group_name: both_arms
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.1362761340255129
        joint_name: left_s0
      - joint_name: left_s1
        position: 1.046999965118497
      - position: -1.630090144637648
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.658128908591465
      - joint_name: left_w0
        position: 0.9121363214632898
      - position: -0.6447943067034436
        joint_name: left_w1
      - joint_name: left_w2
        position: 1.734687263655611
      - joint_name: right_s0
        position: 0.9090752618976841
      - joint_name: right_s1
        position: 0.4422591595974857
      - position: -0.1199950313107999
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.7381199453603521
      - joint_name: right_w0
        position: 0.1807438884449061
      - joint_name: right_w1
        position: -1.16246332990472
      - joint_name: right_w2
        position: 0.03312725094022776