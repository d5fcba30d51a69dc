max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
group_name: both_arms
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.8680415683256691
      - joint_name: left_s1
        position: 0.3507115578904051
      - position: -1.376518354358998
        joint_name: left_e0
      - position: 0.8866903362642413
        joint_name: left_e1
      - position: 0.3693276958349549
        joint_name: left_w0
      - joint_name: left_w1
        position: -1.078448751478163
      - position: 1.160350092919764
        joint_name: left_w2
      - position: 1.028479217931287
        joint_name: right_s0
      - joint_name: right_s1
        position: -0.7540159173629004
      - joint_name: right_e0
        position: -0.9039477736312579
      - joint_name: right_e1
        position: 1.618975089607455
      - position: -0.4718051154098525
        joint_name: right_w0
      - joint_name: right_w1
        position: -0.9651450101498806
      - joint_name: right_w2
        position: 0.9461707107068047
num_planning_attempts: 2