workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -1.264148913344799
        joint_name: left_s0
      - position: -0.8848062202748865
        joint_name: left_s1
      - position: 0.3542375640486494
        joint_name: left_e0
      - position: 1.499908475688003
        joint_name: left_e1
      - position: -0.3792391386373579
        joint_name: left_w0
      - position: -0.5771917860992672
        joint_name: left_w1
      - position: 0.1006481349111381
        joint_name: left_w2
      - position: 0.3124565575997765
        joint_name: right_s0
      - joint_name: right_s1
        position: 1.028284111666378
      - position: 2.196135121008164
        joint_name: right_e0
      - position: 1.312304102188244
        joint_name: right_e1
      - joint_name: right_w0
        position: 2.181359694459855
      - joint_name: right_w1
        position: 0.4340590677772995
      - position: 1.379487873675253
        joint_name: right_w2
planner_id: RRTConnectkConfigDefault
group_name: both_arms
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0