max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - position: -1.305187834307935
        joint_name: left_s0
      - position: 0.7171262468991648
        joint_name: left_s1
      - joint_name: left_e0
        position: 2.234452296671991
      - joint_name: left_e1
        position: 1.90575165946713
      - position: 2.974257927636196
        joint_name: left_w0
      - joint_name: left_w1
        position: 1.06572737273171
      - position: 0.7238351250174043
        joint_name: left_w2
      - position: 0.6595799905671869
        joint_name: right_s0
      - joint_name: right_s1
        position: 0.9251210154018458
      - joint_name: right_e0
        position: 2.00925243037647
      - joint_name: right_e1
        position: 1.246468113512891
      - joint_name: right_w0
        position: -1.015148977056753
      - position: -0.9139264586926075
        joint_name: right_w1
      - joint_name: right_w2
        position: -1.54265892929685
group_name: both_arms
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [head_pan, left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, l_gripper_l_finger_joint, l_gripper_r_finger_joint, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2, r_gripper_l_finger_joint, r_gripper_r_finger_joint]
    position: [0, -0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.0007669899999999999, 0.05, -0.05, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868, 0.05, -0.05]