start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -1.453073767345553
        joint_name: left_s0
      - joint_name: left_s1
        position: -0.6233331659660251
      - joint_name: left_e0
        position: -0.2927312211601971
      - joint_name: left_e1
        position: 0.9936035605408524
      - joint_name: left_w0
        position: -1.077700296979432
      - joint_name: left_w1
        position: -0.9765125196487413
      - position: 1.148537390820477
        joint_name: left_w2
      - position: 1.312548924638512
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.9382470283635171
      - joint_name: right_e0
        position: -2.114626108312661
      - joint_name: right_e1
        position: 0.09309526711457482
      - position: 2.709511235742262
        joint_name: right_w0
      - position: -0.9405208745015879
        joint_name: right_w1
      - position: -0.2965081589642808
        joint_name: right_w2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
group_name: both_arms
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0