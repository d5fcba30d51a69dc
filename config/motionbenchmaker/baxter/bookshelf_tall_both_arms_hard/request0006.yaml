group_name: both_arms
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.3961281318831236
        joint_name: left_s0
      - joint_name: left_s1
        position: 0.5908386139136346
      - position: -2.13179401077062
        joint_name: left_e0
      - position: 1.741010838000685
        joint_name: left_e1
      - joint_name: left_w0
        position: 0.2660897257448104
      - position: -1.098470145986028
        joint_name: left_w1
      - position: 2.209738514457895
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.8811142388226904
      - joint_name: right_s1
        position: 0.6610399050981295
      - position: 0.01494830614768314
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.254260824068915
      - position: -3.035781662961471
        joint_name: right_w0
      - joint_name: right_w1
        position: 0.9102033169663627
      - position: 3.056280856260237
        joint_name: right_w2