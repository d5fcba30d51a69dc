start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1443557053948163
        joint_name: panda_joint1
      - position: 0.4823959837561901
        joint_name: panda_joint2
      - position: 0.1733823690573562
        joint_name: panda_joint3
      - position: -1.783384178702035
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.44214701577386
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.243805868942151
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood