planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 1.567375103670256
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.006802049993954729
      - joint_name: panda_joint3
        position: -0.6965912581832767
      - joint_name: panda_joint4
        position: -1.891504558259116
      - joint_name: panda_joint5
        position: 2.394730619438738
      - position: 2.709694140939487
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.490109044007701
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
group_name: panda_arm