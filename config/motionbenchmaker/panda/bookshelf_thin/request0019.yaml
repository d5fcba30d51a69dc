max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.681240329859519
      - joint_name: panda_joint2
        position: -0.8944971398932867
      - position: 1.624219667103097
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.638992564770854
      - joint_name: panda_joint5
        position: 2.527619324423625
      - position: 2.092833534157512
        joint_name: panda_joint6
      - position: 2.262323736479488
        joint_name: panda_joint7