max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
group_name: both_arms
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: 0.3201854169933796
        joint_name: left_s0
      - position: 0.1925734430063981
        joint_name: left_s1
      - joint_name: left_e0
        position: -1.745089410555961
      - position: 1.971467416543458
        joint_name: left_e1
      - joint_name: left_w0
        position: 3.058997163632075
      - position: 0.8589669793655548
        joint_name: left_w1
      - position: -1.2600543398799
        joint_name: left_w2
      - position: 0.5736601935634779
        joint_name: right_s0
      - position: 0.9359432330998765
        joint_name: right_s1
      - position: 1.456989126268032
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.4305393846767707
      - position: 1.720374723334837
        joint_name: right_w0
      - position: 0.961987850956798
        joint_name: right_w1
      - joint_name: right_w2
        position: 2.776731890443552
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0