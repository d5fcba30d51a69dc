goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.287819638958749
      - joint_name: left_s1
        position: -0.04821446308994794
      - joint_name: left_e0
        position: -1.549711902211361
      - joint_name: left_e1
        position: 0.3109884525430568
      - joint_name: left_w0
        position: 3.058877388959008
      - position: 0.8125972160145005
        joint_name: left_w1
      - joint_name: left_w2
        position: -1.50074024154156
      - position: 0.7174516235579299
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.2138584943904967
      - joint_name: right_e0
        position: 1.182885812443803
      - joint_name: right_e1
        position: 0.9783700549555194
      - joint_name: right_w0
        position: -0.2535850058739971
      - joint_name: right_w1
        position: -1.009450222586292
      - position: -1.060589020391189
        joint_name: right_w2
group_name: both_arms
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: RRTConnectkConfigDefault