planner_id: BKPIECEGood
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -1.375958634484552
        joint_name: panda_joint1
      - position: -1.596917761038022
        joint_name: panda_joint2
      - position: 1.597389228094104
        joint_name: panda_joint3
      - position: -1.74769712259012
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.897299965108057
      - joint_name: panda_joint6
        position: 3.04340334075328
      - joint_name: panda_joint7
        position: 2.145237526499508
max_acceleration_scaling_factor: 0