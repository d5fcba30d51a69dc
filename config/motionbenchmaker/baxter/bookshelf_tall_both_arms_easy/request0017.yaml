num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.363712851699556
      - position: -0.1313028229082201
        joint_name: left_s1
      - joint_name: left_e0
        position: 0.7677104107539006
      - position: 1.577100300109573
        joint_name: left_e1
      - position: -0.3768247192434395
        joint_name: left_w0
      - joint_name: left_w1
        position: -1.103779887281108
      - position: -0.6296609133805695
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.6290998964122675
      - joint_name: right_s1
        position: 0.6773695400571886
      - joint_name: right_e0
        position: 0.4984976110687885
      - joint_name: right_e1
        position: 0.1924132069473702
      - joint_name: right_w0
        position: -0.6133721982796342
      - joint_name: right_w1
        position: -0.8327830857117207
      - position: 0.01422483655828826
        joint_name: right_w2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
planner_id: RRTConnectkConfigDefault
group_name: both_arms
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]