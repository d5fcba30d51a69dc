goal_constraints:
  - joint_constraints:
      - position: -0.614708371241338
        joint_name: left_s0
      - position: 0.675963343988653
        joint_name: left_s1
      - position: -1.973687903214789
        joint_name: left_e0
      - position: 1.473142948985046
        joint_name: left_e1
      - joint_name: left_w0
        position: -2.530954564717206
      - position: 1.083105826844763
        joint_name: left_w1
      - position: -1.286777640307291
        joint_name: left_w2
      - position: 1.637198562875106
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.6082390669729161
      - position: -0.2870940209483674
        joint_name: right_e0
      - position: 0.5293101902104257
        joint_name: right_e1
      - position: 1.922351997975785
        joint_name: right_w0
      - position: -0.7152722879540867
        joint_name: right_w1
      - position: -1.722079593006917
        joint_name: right_w2
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
group_name: both_arms