group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.336231316464652
        joint_name: panda_joint1
      - position: 1.757480187780321
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1642878761382565
      - joint_name: panda_joint4
        position: -0.9859002767760655
      - position: -2.897299998611106
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.913214939966648
      - joint_name: panda_joint7
        position: 0.5331687892274277
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]