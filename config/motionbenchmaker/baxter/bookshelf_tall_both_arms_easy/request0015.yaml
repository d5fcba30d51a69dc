workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: RRTConnectkConfigDefault
group_name: both_arms
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.7639437779538765
      - position: 0.7207495579360285
        joint_name: left_s1
      - position: -2.578453759331496
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.502654207733466
      - position: 0.4402146888732771
        joint_name: left_w0
      - position: -0.890053057754474
        joint_name: left_w1
      - joint_name: left_w2
        position: 2.414342042833139
      - position: 1.071742283248869
        joint_name: right_s0
      - position: -0.2297312345507527
        joint_name: right_s1
      - joint_name: right_e0
        position: 0.2382410699164262
      - joint_name: right_e1
        position: 1.202662018656124
      - position: -2.759572905792684
        joint_name: right_w0
      - joint_name: right_w1
        position: 1.09103576010833
      - joint_name: right_w2
        position: 2.706314705102968
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0