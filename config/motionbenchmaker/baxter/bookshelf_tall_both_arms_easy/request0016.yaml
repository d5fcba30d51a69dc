num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: 0.04849719793780544
      - position: 0.6365420119158431
        joint_name: left_s1
      - joint_name: left_e0
        position: -1.445647252699948
      - position: 1.536013192694615
        joint_name: left_e1
      - joint_name: left_w0
        position: -2.393833164045977
      - position: 0.7892494903073336
        joint_name: left_w1
      - position: -1.737563544834951
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.6178811754973835
      - joint_name: right_s1
        position: -0.1923984667583971
      - joint_name: right_e0
        position: 1.443707700745519
      - joint_name: right_e1
        position: 1.361329561120151
      - joint_name: right_w0
        position: 0.1793671513317197
      - position: -1.168023906135701
        joint_name: right_w1
      - position: -1.479604507002114
        joint_name: right_w2
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault
group_name: both_arms
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0