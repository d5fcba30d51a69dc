max_acceleration_scaling_factor: 0
group_name: both_arms
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.53107730625503
        joint_name: left_s0
      - position: -0.5159584486310432
        joint_name: left_s1
      - position: 1.404648084565244
        joint_name: left_e0
      - position: 1.232587990300075
        joint_name: left_e1
      - position: -2.546861662756907
        joint_name: left_w0
      - position: 0.4448423398640729
        joint_name: left_w1
      - position: 1.506986983914698
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.9276911120872565
      - joint_name: right_s1
        position: 0.9461974499288992
      - position: -2.956062263386344
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.32958577933652
      - joint_name: right_w0
        position: 0.02110419598361259
      - joint_name: right_w1
        position: -0.3854794191055753
      - joint_name: right_w2
        position: 3.022931807306619
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
num_planning_attempts: 2
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]