num_planning_attempts: 2
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: both_arms
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.242800319604027
      - position: -0.2015382839511009
        joint_name: left_s1
      - position: 0.5015877985528997
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.296966318698022
      - joint_name: left_w0
        position: 2.757758854863236
      - joint_name: left_w1
        position: 0.9331426427392729
      - joint_name: left_w2
        position: 2.851867386270773
      - position: 1.20113655593384
        joint_name: right_s0
      - position: -0.7412957249317313
        joint_name: right_s1
      - position: -0.7691957255327813
        joint_name: right_e0
      - joint_name: right_e1
        position: 1.541443647668999
      - joint_name: right_w0
        position: 2.938383754626163
      - position: 0.7316985623990616
        joint_name: right_w1
      - position: -2.454470512489408
        joint_name: right_w2