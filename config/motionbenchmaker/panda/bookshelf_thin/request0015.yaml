workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 2.308893079362735
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.2747179633193833
      - position: -2.8973
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.550038457135089
      - position: 2.174383826242073
        joint_name: panda_joint5
      - position: 2.76008305669507
        joint_name: panda_joint6
      - position: 1.648539431989144
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
num_planning_attempts: 2