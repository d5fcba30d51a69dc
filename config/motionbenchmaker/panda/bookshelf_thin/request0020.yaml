start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.550074379203109
      - joint_name: panda_joint2
        position: 0.8012657289241198
      - joint_name: panda_joint3
        position: -1.125029117393223
      - position: -1.922416231800905
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.865664387220622
      - position: 2.501494543284157
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.286969229231839
group_name: panda_arm