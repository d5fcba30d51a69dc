max_velocity_scaling_factor: 0
group_name: both_arms
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.7209406641312875
        joint_name: left_s0
      - position: 0.3618485523028588
        joint_name: left_s1
      - position: -1.326973968216528
        joint_name: left_e0
      - joint_name: left_e1
        position: 1.165272952128853
      - position: -2.742386814324473
        joint_name: left_w0
      - joint_name: left_w1
        position: 1.216370167129895
      - position: -1.954642958801027
        joint_name: left_w2
      - joint_name: right_s0
        position: 0.8872592360170104
      - joint_name: right_s1
        position: 0.7048888282516766
      - position: 0.0492485359086078
        joint_name: right_e0
      - joint_name: right_e1
        position: 0.1514851030820822
      - joint_name: right_w0
        position: -3.058779888132297
      - position: 0.856907557386018
        joint_name: right_w1
      - joint_name: right_w2
        position: 3.057478587971524