workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.9643712202638831
      - position: -1.052198060440656
        joint_name: left_s1
      - position: 0.07202419261701373
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.806322776780867
      - position: 2.967734962090166
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.7534265826739615
      - position: -3.058999881281815
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.8266900441364653
      - joint_name: right_s1
        position: 0.1349200621847302
      - position: 1.056972566077117
        joint_name: right_e0
      - position: 0.9789474349745049
        joint_name: right_e1
      - position: -0.1022196076831166
        joint_name: right_w0
      - joint_name: right_w1
        position: -1.087889830478691
      - position: -1.010185374690574
        joint_name: right_w2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
group_name: both_arms
num_planning_attempts: 2