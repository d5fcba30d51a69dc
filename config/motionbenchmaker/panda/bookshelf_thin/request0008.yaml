workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.539419938920554
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.762421675376048
      - joint_name: panda_joint3
        position: -1.600759445748075
      - joint_name: panda_joint4
        position: -2.063536890206242
      - position: -0.04552530645289683
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 3.698645949317342
      - joint_name: panda_joint7
        position: -0.551392611233846