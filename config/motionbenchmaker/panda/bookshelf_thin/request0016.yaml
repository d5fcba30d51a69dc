goal_constraints:
  - joint_constraints:
      - position: -0.5898399263209614
        joint_name: panda_joint1
      - position: 1.600729436924531
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.109349263764952
      - position: -1.723502358586906
        joint_name: panda_joint4
      - position: 2.220590342138015
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.544999202308972
      - position: 0.1133783681762554
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood