goal_constraints:
  - joint_constraints:
      - position: -0.1532424489172267
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - position: -0.2468474243643256
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.9747311690302464
      - joint_name: panda_joint5
        position: -2.442694676870423
      - position: 2.03674409085611
        joint_name: panda_joint6
      - position: 0.720155982673543
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
max_acceleration_scaling_factor: 0