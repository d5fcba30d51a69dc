workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
group_name: both_arms
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.3954101172440205
        joint_name: left_s0
      - position: 1.039167856407753
        joint_name: left_s1
      - joint_name: left_e0
        position: -2.083680999944373
      - joint_name: left_e1
        position: 1.355183241275837
      - joint_name: left_w0
        position: 1.032849166223831
      - joint_name: left_w1
        position: -0.6382488395771569
      - joint_name: left_w2
        position: 1.661830121719047
      - joint_name: right_s0
        position: 1.012708303735647
      - joint_name: right_s1
        position: 0.5186661696439747
      - position: 2.407930178295682
        joint_name: right_e0
      - position: 1.234866066046776
        joint_name: right_e1
      - joint_name: right_w0
        position: 2.547080345334673
      - position: 1.070571425237003
        joint_name: right_w1
      - joint_name: right_w2
        position: 1.046255849222256
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault