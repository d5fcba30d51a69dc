max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.35218923830616
      - joint_name: left_s1
        position: -0.8224836723515755
      - joint_name: left_e0
        position: 0.9530300144457801
      - position: 1.792975319031924
        joint_name: left_e1
      - joint_name: left_w0
        position: 0.2563386289310423
      - position: -0.8758220135578363
        joint_name: left_w1
      - position: -0.7720937141007872
        joint_name: left_w2
      - position: 0.231374710221496
        joint_name: right_s0
      - position: -0.0658009817918779
        joint_name: right_s1
      - position: 0.8563248064797432
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.58157556810232
      - joint_name: right_w0
        position: 2.800914417244117
      - joint_name: right_w1
        position: 1.123335112089235
      - position: 2.379515786452781
        joint_name: right_w2
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
group_name: both_arms