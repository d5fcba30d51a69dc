<?xml version="1.0"?>
<!--
  youbot: robot description written for mpv_planner.

  Kinematic facts (joint origins xyz/rpy, axes, position limits, velocity limits) are taken
  from the reference description shared/reference/youbot.urdf (youbot_description, MIT licence).
  Collision geometry is our own primitive approximation (box / cylinder / sphere only, no
  meshes), sized to cover the real links; each visual repeats its collision primitives.
  Every movable joint is independent (no mimic tags).

  Not from the reference:
  - base_x, base_y, base_yaw: virtual planar base joints in place of the reference's
    virtual_joint_x/y/z, with this project's limits (+/-2 m at 0.8 m/s, +/-3.14159 rad at
    1 rad/s); base_yaw keeps the reference's 0.1 m height of base_footprint.
  - the gripper (the reference carries a pen on arm_link_5 instead): palm and finger frames as
    in youbot_description's gripper.urdf.xacro (palm mounted on the wrist flange, fingers at
    (0.004, +/-0.008, 0.046) in the palm frame, each travelling 0 .. 0.0115 m); the palm offset
    (-0.003, 0, 0.015) re-expresses that mounting in the reference's arm_link_5 frame, which
    sits 0.015 m lower on the wrist. Finger velocity 1.0 m/s is this project's value.
  - tool_link: end-effector frame between the fingers, 0.07 m above the palm frame.
-->
<robot name="youbot">

  <material name="orange"><color rgba="1 0.55 0 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.25 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>

  <!-- virtual planar base: odom -> x -> y -> yaw -->
  <link name="odom"/>
  <joint name="base_x" type="prismatic">
    <parent link="odom"/>
    <child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="0.8"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/>
    <child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="0.8"/>
  </joint>
  <link name="base_y_link"/>
  <joint name="base_yaw" type="revolute">
    <parent link="base_y_link"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/>
  </joint>
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- chassis 0.572 x 0.360 x 0.124 m with its domed top cover, 4 wheels, front laser -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 -0.03525" rpy="0 0 0"/>
      <geometry><box size="0.573 0.36 0.0705"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.561 0.344 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.00025 -0.0005 0.025" rpy="0 0 0"/>
      <geometry><box size="0.5565 0.263 0.01"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.0005 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.445 0.247 0.01"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.047" rpy="0 0 0"/>
      <geometry><box size="0.32 0.245 0.014"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.228 0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.228 -0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.228 0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.228 -0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.3 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.054 0.054 0.074"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03525" rpy="0 0 0"/>
      <geometry><box size="0.573 0.36 0.0705"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.561 0.344 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00025 -0.0005 0.025" rpy="0 0 0"/>
      <geometry><box size="0.5565 0.263 0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0005 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.445 0.247 0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.047" rpy="0 0 0"/>
      <geometry><box size="0.32 0.245 0.014"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.228 0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.228 -0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.228 0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.228 -0.158 -0.034" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.051" length="0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.054 0.054 0.074"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.03525" rpy="0 0 0"/>
      <mass value="22"/>
      <inertia ixx="2.467e-01" ixy="0" ixz="0" iyy="6.110e-01" iyz="0" izz="8.395e-01"/>
    </inertial>
  </link>
  <joint name="plate_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_link"/>
    <origin xyz="-0.159 0 0.055" rpy="0 0 0"/>
  </joint>
  <!-- rear plate -->
  <link name="plate_link">
    <visual>
      <origin xyz="0 0 -0.02525" rpy="0 0 0"/>
      <geometry><box size="0.256 0.325 0.0505"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02525" rpy="0 0 0"/>
      <geometry><box size="0.256 0.325 0.0505"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.02525" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="9.015e-03" ixy="0" ixz="0" iyy="5.674e-03" iyz="0" izz="1.426e-02"/>
    </inertial>
  </link>
  <!-- arm mount (fixed in the reference) -->
  <joint name="arm_joint_0" type="fixed">
    <parent link="base_link"/>
    <child link="arm_link_0"/>
    <origin xyz="0.143 0 0.046" rpy="0 0 0"/>
  </joint>
  <link name="arm_link_0">
    <visual>
      <origin xyz="0.01 0 -0.0165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.109" length="0.033"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.105" length="0.025"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.01 0 0.036" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1025" length="0.022"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.0165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.109" length="0.033"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.105" length="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 0.036" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1025" length="0.022"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01 0 -0.0165" rpy="0 0 0"/>
      <mass value="0.845"/>
      <inertia ixx="3.423e-03" ixy="0" ixz="0" iyy="3.423e-03" iyz="0" izz="6.693e-03"/>
    </inertial>
  </link>
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_link_0"/>
    <child link="arm_link_1"/>
    <origin xyz="0.024 0 0.095" rpy="0 0 2.96705722222"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="5.89920788889" effort="10000" velocity="1.570795"/>
  </joint>
  <link name="arm_link_1">
    <visual>
      <origin xyz="0 0 -0.03885" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0865" length="0.0223"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.0035 0.00375 -0.0171" rpy="0 0 0"/>
      <geometry><box size="0.158 0.1505 0.0212"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.01275 0.008 0.0041" rpy="0 0 0"/>
      <geometry><box size="0.1305 0.124 0.0212"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.022 0.0125 0.0253" rpy="0 0 0"/>
      <geometry><box size="0.103 0.098 0.0212"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.03075 0.017 0.047" rpy="0 0 0"/>
      <geometry><box size="0.0745 0.072 0.0222"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03885" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0865" length="0.0223"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0035 0.00375 -0.0171" rpy="0 0 0"/>
      <geometry><box size="0.158 0.1505 0.0212"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01275 0.008 0.0041" rpy="0 0 0"/>
      <geometry><box size="0.1305 0.124 0.0212"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.022 0.0125 0.0253" rpy="0 0 0"/>
      <geometry><box size="0.103 0.098 0.0212"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03075 0.017 0.047" rpy="0 0 0"/>
      <geometry><box size="0.0745 0.072 0.0222"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.03885" rpy="0 0 0"/>
      <mass value="2.412"/>
      <inertia ixx="6.116e-03" ixy="0" ixz="0" iyy="6.116e-03" iyz="0" izz="1.203e-02"/>
    </inertial>
  </link>
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1"/>
    <child link="arm_link_2"/>
    <origin xyz="0.033 0 0.02" rpy="0 -1.13446305556 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.70525805556" effort="10000" velocity="1.570795"/>
  </joint>
  <link name="arm_link_2">
    <visual>
      <origin xyz="0 -0.028 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0385" length="0.058"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.001 -0.04125 0.0155" rpy="0 0 0"/>
      <geometry><box size="0.077 0.0845 0.031"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.0015 -0.04125 0.0465" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0845 0.031"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.001 -0.03975 0.0775" rpy="0 0 0"/>
      <geometry><box size="0.071 0.0815 0.031"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00075 -0.03825 0.1085" rpy="0 0 0"/>
      <geometry><box size="0.0675 0.0785 0.031"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00025 -0.03675 0.1395" rpy="0 0 0"/>
      <geometry><box size="0.0635 0.0755 0.031"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0235 0.155" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.049"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.028 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0385" length="0.058"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.001 -0.04125 0.0155" rpy="0 0 0"/>
      <geometry><box size="0.077 0.0845 0.031"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0015 -0.04125 0.0465" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0845 0.031"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.001 -0.03975 0.0775" rpy="0 0 0"/>
      <geometry><box size="0.071 0.0815 0.031"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00075 -0.03825 0.1085" rpy="0 0 0"/>
      <geometry><box size="0.0675 0.0785 0.031"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00025 -0.03675 0.1395" rpy="0 0 0"/>
      <geometry><box size="0.0635 0.0755 0.031"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0235 0.155" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.049"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.028 0" rpy="1.570796 0 0"/>
      <mass value="1.155"/>
      <inertia ixx="8.945e-04" ixy="0" ixz="0" iyy="8.945e-04" iyz="0" izz="1.141e-03"/>
    </inertial>
  </link>
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2"/>
    <child link="arm_link_3"/>
    <origin xyz="0 0 0.155" rpy="0 2.54817855556 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-5.1836235" upper="0" effort="10000" velocity="1.570795"/>
  </joint>
  <link name="arm_link_3">
    <visual>
      <origin xyz="0 0.0215 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.031" length="0.046"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.02575 0.0135" rpy="0 0 0"/>
      <geometry><box size="0.062 0.0545 0.027"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00025 0.03025 0.0405" rpy="0 0 0"/>
      <geometry><box size="0.0615 0.0635 0.027"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.0345 0.0675" rpy="0 0 0"/>
      <geometry><box size="0.061 0.072 0.027"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.037 0.0945" rpy="0 0 0"/>
      <geometry><box size="0.06 0.077 0.027"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.03725 0.1215" rpy="0 0 0"/>
      <geometry><box size="0.06 0.0775 0.027"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.02975 0.135" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0295" length="0.0625"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.0215 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.031" length="0.046"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02575 0.0135" rpy="0 0 0"/>
      <geometry><box size="0.062 0.0545 0.027"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00025 0.03025 0.0405" rpy="0 0 0"/>
      <geometry><box size="0.0615 0.0635 0.027"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0345 0.0675" rpy="0 0 0"/>
      <geometry><box size="0.061 0.072 0.027"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.037 0.0945" rpy="0 0 0"/>
      <geometry><box size="0.06 0.077 0.027"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03725 0.1215" rpy="0 0 0"/>
      <geometry><box size="0.06 0.0775 0.027"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02975 0.135" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0295" length="0.0625"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.0215 0" rpy="1.570796 0 0"/>
      <mass value="0.934"/>
      <inertia ixx="4.639e-04" ixy="0" ixz="0" iyy="4.639e-04" iyz="0" izz="5.984e-04"/>
    </inertial>
  </link>
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3"/>
    <child link="arm_link_4"/>
    <origin xyz="0 0 0.135" rpy="0 -1.78896097222 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="3.57792194444" effort="10000" velocity="1.570795"/>
  </joint>
  <link name="arm_link_4">
    <visual>
      <origin xyz="0 -0.0135 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.035" length="0.073"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0065 0.01045" rpy="0 0 0"/>
      <geometry><box size="0.06 0.088 0.0209"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.03135" rpy="0 0 0"/>
      <geometry><box size="0.06 0.101 0.0209"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00025 0 0.0523" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.101 0.021"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00025 0 0.07375" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.1 0.0219"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0135 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.035" length="0.073"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0065 0.01045" rpy="0 0 0"/>
      <geometry><box size="0.06 0.088 0.0209"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.03135" rpy="0 0 0"/>
      <geometry><box size="0.06 0.101 0.0209"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00025 0 0.0523" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.101 0.021"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00025 0 0.07375" rpy="0 0 0"/>
      <geometry><box size="0.0605 0.1 0.0219"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.0135 0" rpy="1.570796 0 0"/>
      <mass value="0.877"/>
      <inertia ixx="7.476e-04" ixy="0" ixz="0" iyy="7.476e-04" iyz="0" izz="7.162e-04"/>
    </inertial>
  </link>
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4"/>
    <child link="arm_link_5"/>
    <origin xyz="0 0 0.114" rpy="0 0 2.92342402778"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="5.84684805556" effort="10000" velocity="1.570795"/>
  </joint>
  <link name="arm_link_5">
    <visual>
      <origin xyz="0 0 -0.02775" rpy="0 0 0"/>
      <geometry><box size="0.055 0.098 0.0425"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02775" rpy="0 0 0"/>
      <geometry><box size="0.055 0.098 0.0425"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.02775" rpy="0 0 0"/>
      <mass value="0.251"/>
      <inertia ixx="2.387e-04" ixy="0" ixz="0" iyy="1.011e-04" iyz="0" izz="2.642e-04"/>
    </inertial>
  </link>

  <!-- gripper (see header: palm and finger frames from youbot_description gripper.urdf.xacro) -->
  <joint name="gripper_palm_joint" type="fixed">
    <parent link="arm_link_5"/>
    <child link="gripper_palm_link"/>
    <origin xyz="-0.003 0 0.015" rpy="0 0 0"/>
  </joint>
  <link name="gripper_palm_link">
    <visual>
      <origin xyz="0.00275 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.0525 0.095 0.056"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.00275 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.0525 0.095 0.056"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.00275 0 0.0055" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.013e-04" ixy="0" ixz="0" iyy="4.910e-05" iyz="0" izz="9.818e-05"/>
    </inertial>
  </link>
  <joint name="gripper_finger_joint_l" type="prismatic">
    <parent link="gripper_palm_link"/>
    <child link="gripper_finger_link_l"/>
    <origin xyz="0.004 0.008 0.046" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0115" effort="1" velocity="1"/>
  </joint>
  <link name="gripper_finger_link_l">
    <visual>
      <origin xyz="0 0.002 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.015 0.019 0.046"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0.002 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.015 0.019 0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.002 0.0105" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.064e-06" ixy="0" ixz="0" iyy="1.951e-06" iyz="0" izz="4.883e-07"/>
    </inertial>
  </link>
  <joint name="gripper_finger_joint_r" type="prismatic">
    <parent link="gripper_palm_link"/>
    <child link="gripper_finger_link_r"/>
    <origin xyz="0.004 -0.008 0.046" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0115" effort="1" velocity="1"/>
  </joint>
  <link name="gripper_finger_link_r">
    <visual>
      <origin xyz="0 -0.002 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.015 0.019 0.046"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 -0.002 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.015 0.019 0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.002 0.0105" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.064e-06" ixy="0" ixz="0" iyy="1.951e-06" iyz="0" izz="4.883e-07"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="gripper_palm_link"/>
    <child link="tool_link"/>
    <origin xyz="0.004 0 0.07" rpy="0 0 0"/>
  </joint>
  <!-- end-effector frame between the fingertips (no body) -->
  <link name="tool_link"/>

</robot>
