workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.02339081157225811
        joint_name: left_s0
      - joint_name: left_s1
        position: 0.8981122802265674
      - position: -2.338604142358959
        joint_name: left_e0
      - position: 1.947331216656782
        joint_name: left_e1
      - position: 3.059
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.8457270001770043
      - position: -0.4147086548252257
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.5925233111903241
      - joint_name: right_s1
        position: 0.6692441001166592
      - joint_name: right_e0
        position: 1.581968692738593
      - position: 1.250032632230999
        joint_name: right_e1
      - joint_name: right_w0
        position: 2.404945748246647
      - position: 1.120310212681994
        joint_name: right_w1
      - joint_name: right_w2
        position: 1.774141336237063
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2