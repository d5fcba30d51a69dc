start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
planner_id: RRTConnectkConfigDefault
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -1.375816788585079
        joint_name: left_s0
      - joint_name: left_s1
        position: 1.0188211085787
      - position: 1.782089270897641
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.534286576291175
      - position: -0.9613023254606735
        joint_name: left_w0
      - position: -0.7751761704123742
        joint_name: left_w1
      - position: -1.666675186303508
        joint_name: left_w2
      - position: 1.583514087242959
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.4089025420999886
      - position: 3.053884482084673
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.7130062823978897
      - joint_name: right_w0
        position: -1.243373687611383
      - joint_name: right_w1
        position: -0.8939567797721049
      - joint_name: right_w2
        position: -1.94873813740141
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0