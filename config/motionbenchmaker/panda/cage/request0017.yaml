allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.8973
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.382549027865957
      - joint_name: panda_joint3
        position: 2.743261054350742
      - joint_name: panda_joint4
        position: -1.748408022879861
      - joint_name: panda_joint5
        position: 2.837693813872848
      - position: 2.560778297022653
        joint_name: panda_joint6
      - position: -1.958307196868547
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]