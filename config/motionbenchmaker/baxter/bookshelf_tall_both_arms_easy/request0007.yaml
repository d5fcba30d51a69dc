start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.542624804913429
      - joint_name: left_s1
        position: 0.7385428656034287
      - joint_name: left_e0
        position: 2.951550045966518
      - position: 1.388619386886007
        joint_name: left_e1
      - position: 0.956526214634978
        joint_name: left_w0
      - position: -0.8016208236296535
        joint_name: left_w1
      - joint_name: left_w2
        position: 2.533694708257316
      - position: 0.8850152125275321
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.6764317658403135
      - joint_name: right_e0
        position: 0.5977249942510318
      - position: 0.2502278245623462
        joint_name: right_e1
      - joint_name: right_w0
        position: -0.3339418031842875
      - position: -0.9110338906466711
        joint_name: right_w1
      - joint_name: right_w2
        position: -0.2643299000866455
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
group_name: both_arms
allowed_planning_time: 60
max_velocity_scaling_factor: 0