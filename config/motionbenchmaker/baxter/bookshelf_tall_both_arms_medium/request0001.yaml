max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.1227000458023203
      - joint_name: left_s1
        position: -0.7239216661235699
      - joint_name: left_e0
        position: -0.7603024305371154
      - joint_name: left_e1
        position: 1.926141709135891
      - joint_name: left_w0
        position: 0.1062603741520274
      - joint_name: left_w1
        position: -0.9839286021092966
      - joint_name: left_w2
        position: 0.4953601683579917
      - joint_name: right_s0
        position: 1.391732569901251
      - joint_name: right_s1
        position: -0.4684896097724225
      - position: 0.9414429966258107
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.3685759891043065
      - joint_name: right_w0
        position: 0.9121492065277421
      - joint_name: right_w1
        position: -0.9292432815690209
      - joint_name: right_w2
        position: -1.861518303665061
planner_id: RRTConnectkConfigDefault