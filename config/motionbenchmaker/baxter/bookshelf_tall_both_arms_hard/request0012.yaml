num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0
group_name: both_arms
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -1.033254856304132
        joint_name: left_s0
      - position: -0.3418473203605724
        joint_name: left_s1
      - joint_name: left_e0
        position: 0.04577396330361432
      - position: 1.427721905270036
        joint_name: left_e1
      - joint_name: left_w0
        position: 2.877078182521936
      - joint_name: left_w1
        position: 1.09054573205666
      - position: -3.058999816574473
        joint_name: left_w2
      - position: 1.694043342084487
        joint_name: right_s0
      - position: -0.3835625384872213
        joint_name: right_s1
      - joint_name: right_e0
        position: -1.350091920566022
      - joint_name: right_e1
        position: 1.658105549066654
      - joint_name: right_w0
        position: 3.054458050220963
      - position: 0.6847358829536395
        joint_name: right_w1
      - joint_name: right_w2
        position: -1.937560589521228