goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.047143615416686
      - joint_name: left_s1
        position: 0.6614545879135281
      - position: -0.3280404246408961
        joint_name: left_e0
      - joint_name: left_e1
        position: 0.198436750672797
      - joint_name: left_w0
        position: -0.08027671728526647
      - joint_name: left_w1
        position: -0.8955379189862569
      - position: 0.3095359213718543
        joint_name: left_w2
      - joint_name: right_s0
        position: 1.208886408681568
      - position: 0.1847524896630482
        joint_name: right_s1
      - position: 1.028426867821116
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.6634275748569455
      - joint_name: right_w0
        position: -3.058389480747733
      - joint_name: right_w1
        position: 1.115752720214574
      - position: 2.095919123598815
        joint_name: right_w2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault