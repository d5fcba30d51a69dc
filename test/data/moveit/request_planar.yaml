# A moveit_msgs/MotionPlanRequest in YAML: start state and a joint goal; joint3 is not
# constrained by the goal, so it is not planned and is held at its start value.
group_name: arm
start_state:
  joint_state:
    name: [joint1, joint2, joint3]
    position: [0.0, 0.3, -0.4]
goal_constraints:
  - joint_constraints:
      - {joint_name: joint1, position: 2.5, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
      - {joint_name: joint2, position: -0.3, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}
