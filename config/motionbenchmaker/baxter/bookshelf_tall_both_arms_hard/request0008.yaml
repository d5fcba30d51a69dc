max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
group_name: both_arms
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - position: -0.2803716732216228
        joint_name: left_s0
      - position: -0.1826778581104876
        joint_name: left_s1
      - joint_name: left_e0
        position: -0.6720793065391257
      - joint_name: left_e1
        position: 1.448485725553096
      - position: 0.3363179982811897
        joint_name: left_w0
      - position: -1.011595656966313
        joint_name: left_w1
      - position: 0.5030348515373925
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.5889592978120485
      - joint_name: right_s1
        position: 0.3808724139837027
      - position: 2.039536195506765
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.46587840086846
      - joint_name: right_w0
        position: 2.871353141034077
      - joint_name: right_w1
        position: 1.121547287763767
      - position: 1.12991190890616
        joint_name: right_w2