goal_constraints:
  - joint_constraints:
      - position: -1.558500159218048
        joint_name: left_s0
      - joint_name: left_s1
        position: 0.3971315176349481
      - joint_name: left_e0
        position: -3.025505677075447
      - position: 0.6934114438903644
        joint_name: left_e1
      - position: -1.922773833057799
        joint_name: left_w0
      - joint_name: left_w1
        position: 0.8915571665898295
      - joint_name: left_w2
        position: -1.188086392219639
      - joint_name: right_s0
        position: 0.1471023091113952
      - position: 0.7518551268338063
        joint_name: right_s1
      - position: 1.560044311891135
        joint_name: right_e0
      - position: 1.476699011758938
        joint_name: right_e1
      - position: -0.8238793513783892
        joint_name: right_w0
      - position: -0.866269804106218
        joint_name: right_w1
      - position: -1.463237700979274
        joint_name: right_w2
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: RRTConnectkConfigDefault
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: both_arms