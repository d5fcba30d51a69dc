group_name: both_arms
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.8749802860330785
      - position: -1.091761293865381
        joint_name: left_s1
      - joint_name: left_e0
        position: 0.4630452027417576
      - joint_name: left_e1
        position: 1.007029458649686
      - joint_name: left_w0
        position: -1.409679954129664
      - position: 0.3238406671096471
        joint_name: left_w1
      - joint_name: left_w2
        position: 1.179791810420005
      - position: 1.276542482826791
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.614806623202057
      - joint_name: right_e0
        position: -3.054168916659485
      - joint_name: right_e1
        position: 1.140665816486753
      - position: -0.7756145646704355
        joint_name: right_w0
      - position: -0.6449380567411436
        joint_name: right_w1
      - position: -2.563169943440921
        joint_name: right_w2
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0