start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.789513982612429
        joint_name: panda_joint1
      - position: -0.3786161532926901
        joint_name: panda_joint2
      - position: 2.68630593875351
        joint_name: panda_joint3
      - position: -1.926919215374833
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.89677071019236
      - joint_name: panda_joint6
        position: 2.400135888929799
      - position: -2.003085265773335
        joint_name: panda_joint7