max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.9262626277018388
      - joint_name: panda_joint2
        position: 0.3405651326328363
      - position: 0.521255630349054
        joint_name: panda_joint3
      - position: -2.020335374346137
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.397129013266857
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.349077341250799