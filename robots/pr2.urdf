<?xml version="1.0"?>
<!--
  pr2: robot description written for mpv_planner.

  Kinematic facts (joint origins xyz/rpy, axes, position limits, velocity limits) are taken
  from the reference description shared/reference/pr2.urdf (pr2_description as shipped in the
  example-robot-data wheel, BSD licence).
  Collision geometry is our own primitive approximation (box / cylinder / sphere only, no
  meshes), sized to cover the real links; each visual repeats its collision primitives.
  Every movable joint is independent (no mimic tags).

  Fixed here: the base (casters and wheels are part of base_link), head_tilt_joint and
  laser_tilt_mount_joint (held at 0). Left out: sensor and camera frames. The reference's mimic
  gripper joints are independent revolute joints with the limits the reference gives each
  (0 .. 0.548 rad, 0.5 rad/s). forearm_roll_link, wrist_roll_link and the gripper parallel
  links carry no collision of their own: their bodies lie inside the neighbouring links.
-->
<robot name="pr2">

  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>

  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <!-- base body 0.672 x 0.672 x 0.2865 m down to the floor (casters and wheels inside) -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.09225" rpy="0 0 0"/>
      <geometry><box size="0.672 0.672 0.2865"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.26 0 0.28275" rpy="0 0 0"/>
      <geometry><box size="0.13 0.58 0.0945"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.288 0 0.494" rpy="0 0 0"/>
      <geometry><box size="0.096 0.466 0.328"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.2325 0 0.26575" rpy="0 0 0"/>
      <geometry><box size="0.141 0.094 0.0605"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09225" rpy="0 0 0"/>
      <geometry><box size="0.672 0.672 0.2865"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.26 0 0.28275" rpy="0 0 0"/>
      <geometry><box size="0.13 0.58 0.0945"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.288 0 0.494" rpy="0 0 0"/>
      <geometry><box size="0.096 0.466 0.328"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2325 0 0.26575" rpy="0 0 0"/>
      <geometry><box size="0.141 0.094 0.0605"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.09225" rpy="0 0 0"/>
      <mass value="116"/>
      <inertia ixx="5.159e+00" ixy="0" ixz="0" iyy="5.159e+00" iyz="0" izz="8.731e+00"/>
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.31" effort="10000" velocity="0.013"/>
  </joint>
  <link name="torso_lift_link">
    <visual>
      <origin xyz="-0.1965 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.033 0.332 0.665"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.139717 0.042029 -0.1745" rpy="0 0 -0.788438"/>
      <geometry><box size="0.235639 0.117817 0.665"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.139717 -0.042029 -0.1745" rpy="0 0 0.788438"/>
      <geometry><box size="0.235639 0.117817 0.665"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.2445 0 0.056" rpy="0 0 0"/>
      <geometry><box size="0.089 0.418 0.204"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.1035 0 0.236" rpy="0 0 0"/>
      <geometry><box size="0.371 0.42 0.158"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.004 0 0.1935" rpy="0 0 0"/>
      <geometry><box size="0.172 0.53 0.073"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.09675 0 0.236" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.176 0.158"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.082955 0.136976 0.236" rpy="0 0 -1.287002"/>
      <geometry><box size="0.1155 0.03174 0.158"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.082955 -0.136976 0.236" rpy="0 0 1.287002"/>
      <geometry><box size="0.1155 0.03174 0.158"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.1965 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.033 0.332 0.665"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.139717 0.042029 -0.1745" rpy="0 0 -0.788438"/>
      <geometry><box size="0.235639 0.117817 0.665"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.139717 -0.042029 -0.1745" rpy="0 0 0.788438"/>
      <geometry><box size="0.235639 0.117817 0.665"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2445 0 0.056" rpy="0 0 0"/>
      <geometry><box size="0.089 0.418 0.204"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.1035 0 0.236" rpy="0 0 0"/>
      <geometry><box size="0.371 0.42 0.158"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.004 0 0.1935" rpy="0 0 0"/>
      <geometry><box size="0.172 0.53 0.073"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.09675 0 0.236" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.176 0.158"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.082955 0.136976 0.236" rpy="0 0 -1.287002"/>
      <geometry><box size="0.1155 0.03174 0.158"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.082955 -0.136976 0.236" rpy="0 0 1.287002"/>
      <geometry><box size="0.1155 0.03174 0.158"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.1965 0 -0.1745" rpy="0 0 0"/>
      <mass value="36.248046"/>
      <inertia ixx="1.669e+00" ixy="0" ixz="0" iyy="1.339e+00" iyz="0" izz="3.362e-01"/>
    </inertial>
  </link>
  <!-- tilting laser, held at 0 (revolute in the reference) -->
  <joint name="laser_tilt_mount_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="laser_tilt_mount_link"/>
    <origin xyz="0.09893 0 0.227" rpy="0 0 0"/>
  </joint>
  <link name="laser_tilt_mount_link">
    <visual>
      <origin xyz="-0.003 0 0.00375" rpy="0 0 0"/>
      <geometry><box size="0.123 0.165 0.1255"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.003 0 0.00375" rpy="0 0 0"/>
      <geometry><box size="0.123 0.165 0.1255"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.003 0 0.00375" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.791e-04" ixy="0" ixz="0" iyy="1.287e-04" iyz="0" izz="1.765e-04"/>
    </inertial>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" effort="2.645" velocity="6"/>
  </joint>
  <link name="head_pan_link">
    <visual>
      <origin xyz="0.016 0 0.00675" rpy="0 0 0"/>
      <geometry><box size="0.26 0.325 0.1475"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.016 0 0.00675" rpy="0 0 0"/>
      <geometry><box size="0.26 0.325 0.1475"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.016 0 0.00675" rpy="0 0 0"/>
      <mass value="1.611118"/>
      <inertia ixx="1.710e-02" ixy="0" ixz="0" iyy="1.200e-02" iyz="0" izz="2.326e-02"/>
    </inertial>
  </link>
  <!-- head tilt, held at 0 (revolute in the reference) -->
  <joint name="head_tilt_joint" type="fixed">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
  </joint>
  <link name="head_tilt_link">
    <visual>
      <origin xyz="0.0045 0 -0.008" rpy="0 0 0"/>
      <geometry><box size="0.135 0.192 0.11"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.0515 0 0.101" rpy="0 0 0"/>
      <geometry><box size="0.267 0.298 0.11"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.0045 0 -0.008" rpy="0 0 0"/>
      <geometry><box size="0.135 0.192 0.11"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0515 0 0.101" rpy="0 0 0"/>
      <geometry><box size="0.267 0.298 0.11"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.0045 0 -0.008" rpy="0 0 0"/>
      <mass value="1.749727"/>
      <inertia ixx="7.139e-03" ixy="0" ixz="0" iyy="4.422e-03" iyz="0" izz="8.033e-03"/>
    </inertial>
  </link>

  <!-- right arm -->
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2853981634" upper="0.714601836603" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <visual>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0886 0.259 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05175 -0.09425 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0585 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04975 -0.095 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0295 0.06 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04625 -0.095 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.0225 0.06 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05425 -0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05225 0 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.13 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.047 0 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.024 0.13 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04 0 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.01 0.13 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04925 0 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.13 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05225 0.09475 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0595 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05025 0.09525 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0605 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.0465 0.0945 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.023 0.059 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05425 0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.09155 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0759 0.1072 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.072575 0.072575 -0.1745" rpy="0 0 -2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.072575 -0.072575 -0.1745" rpy="0 0 2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.08475 -0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.1 -0.1024 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.08475 0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.1 0.1024 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0886 0.259 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05175 -0.09425 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0585 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04975 -0.095 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0295 0.06 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04625 -0.095 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.0225 0.06 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05425 -0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05225 0 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.13 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.047 0 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.024 0.13 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04 0 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.01 0.13 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04925 0 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.13 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05225 0.09475 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0595 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05025 0.09525 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0605 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0465 0.0945 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.023 0.059 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05425 0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.09155 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0759 0.1072 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.072575 0.072575 -0.1745" rpy="0 0 -2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.072575 -0.072575 -0.1745" rpy="0 0 2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.08475 -0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1 -0.1024 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.08475 0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1 0.1024 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <mass value="25.799322"/>
      <inertia ixx="1.014e+00" ixy="0" ixz="0" iyy="8.865e-01" iyz="0" izz="1.611e-01"/>
    </inertial>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/>
    <child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.155"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.112718 0.00225 -0.072211" rpy="0 0.610865 0"/>
      <geometry><box size="0.017497 0.0665 0.015"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.118388 -0.00125 -0.05802" rpy="0 0.453786 0"/>
      <geometry><box size="0.013318 0.1085 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.118843 0.0005 0.058798" rpy="0 -0.453786 0"/>
      <geometry><box size="0.014818 0.116 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.115116 0.0005 0.076793" rpy="0 -0.584685 0"/>
      <geometry><box size="0.026243 0.105 0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.108206 -0.0005 0.094393" rpy="0 -0.715585 0"/>
      <geometry><box size="0.036818 0.088 0.0235"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.094364 0.00025 0.106282" rpy="0 -0.846485 0"/>
      <geometry><box size="0.033743 0.0685 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.075624 -0.0015 0.11186" rpy="0 -0.994838 0"/>
      <geometry><box size="0.019997 0.047 0.022"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.155"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.112718 0.00225 -0.072211" rpy="0 0.610865 0"/>
      <geometry><box size="0.017497 0.0665 0.015"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.118388 -0.00125 -0.05802" rpy="0 0.453786 0"/>
      <geometry><box size="0.013318 0.1085 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.118843 0.0005 0.058798" rpy="0 -0.453786 0"/>
      <geometry><box size="0.014818 0.116 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.115116 0.0005 0.076793" rpy="0 -0.584685 0"/>
      <geometry><box size="0.026243 0.105 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.108206 -0.0005 0.094393" rpy="0 -0.715585 0"/>
      <geometry><box size="0.036818 0.088 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.094364 0.00025 0.106282" rpy="0 -0.846485 0"/>
      <geometry><box size="0.033743 0.0685 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075624 -0.0015 0.11186" rpy="0 -0.994838 0"/>
      <geometry><box size="0.019997 0.047 0.022"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <mass value="2.74988"/>
      <inertia ixx="2.112e-02" ixy="0" ixz="0" iyy="2.112e-02" iyz="0" izz="3.122e-02"/>
    </inertial>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/>
    <child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <!-- roll ring; also covers the start of the upper arm (x 0.1145 .. 0.151) -->
  <link name="r_upper_arm_roll_link">
    <visual>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0735" length="0.0365"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0735" length="0.0365"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.912e-04" ixy="0" ixz="0" iyy="1.912e-04" iyz="0" izz="3.601e-04"/>
    </inertial>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- the upper arm's short shaft inside the shoulder (x < 0.115) is covered by the shoulder lift link -->
  <link name="r_upper_arm_link">
    <visual>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <geometry><box size="0.059 0.1495 0.162"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2225 0.00025 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1365 0.159"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.245 0.00025 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.02 0.1325 0.149"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2625 0.00025 -0.02325" rpy="0 0 0"/>
      <geometry><box size="0.015 0.1295 0.1275"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2775 0 -0.031" rpy="0 0 0"/>
      <geometry><box size="0.015 0.126 0.111"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2975 0.00025 -0.034" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1235 0.105"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 -0.05225 -0.01975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.1295"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 -0.054 -0.00975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.022 0.1495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 -0.05575 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0255 0.1605"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 -0.05675 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0275 0.1665"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 0 -0.02625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 0 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1475"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 0 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1595"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 0 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1635"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 0.05225 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.127"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 0.05425 -0.01075" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0225 0.1495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 0.056 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.026 0.1625"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 0.0565 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.027 0.1675"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.4 -0.044 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.4 0.044 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <geometry><box size="0.059 0.1495 0.162"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2225 0.00025 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1365 0.159"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.245 0.00025 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.02 0.1325 0.149"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2625 0.00025 -0.02325" rpy="0 0 0"/>
      <geometry><box size="0.015 0.1295 0.1275"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2775 0 -0.031" rpy="0 0 0"/>
      <geometry><box size="0.015 0.126 0.111"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2975 0.00025 -0.034" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1235 0.105"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 -0.05225 -0.01975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.1295"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 -0.054 -0.00975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.022 0.1495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 -0.05575 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0255 0.1605"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 -0.05675 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0275 0.1665"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 0 -0.02625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 0 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1475"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 0 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1595"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 0 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1635"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 0.05225 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 0.05425 -0.01075" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0225 0.1495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 0.056 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.026 0.1625"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 0.0565 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.027 0.1675"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.4 -0.044 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.4 0.044 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <mass value="6.01769"/>
      <inertia ixx="2.437e-02" ixy="0" ixz="0" iyy="1.491e-02" iyz="0" izz="1.295e-02"/>
    </inertial>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/>
    <child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>
  <!-- also covers the forearm roll shaft (x < 0.09) -->
  <link name="r_elbow_flex_link">
    <visual>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <geometry><box size="0.145 0.039 0.162"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.07825 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.095 0.123"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <geometry><box size="0.145 0.039 0.162"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.095 0.123"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <mass value="1.90327"/>
      <inertia ixx="4.404e-03" ixy="0" ixz="0" iyy="7.497e-03" iyz="0" izz="3.576e-03"/>
    </inertial>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/>
    <child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <!-- forearm roll: its flange (x 0.09 .. 0.107, r 0.042) is covered by the elbow flex link and the forearm -->
  <link name="r_forearm_roll_link"/>
  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm_link">
    <visual>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0745" length="0.056"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.165 -0.00025 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.03 0.1205 0.107"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.21 0 -0.00675" rpy="0 0 0"/>
      <geometry><box size="0.06 0.121 0.0845"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.255 -0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.066"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.28 -0.0412 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.071"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.295 -0.0412 -0.00875" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.0755"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 -0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0785"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 -0.0412 -0.0045" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.081"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2525 0 -0.01475" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0438 0.0675"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2725 0 -0.01775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0438 0.0615"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.285 0 -0.0185" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0438 0.061"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2925 0 -0.02375" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.0495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2975 0 -0.0245" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.046"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.042"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 0 -0.0255" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.039"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.255 0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.065"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.28 0.0412 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.0705"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.295 0.0412 -0.0085" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.076"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0795"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 0.0412 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0815"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3155 -0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.321 -0.0412 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3155 0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.321 0.0412 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0745" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.165 -0.00025 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.03 0.1205 0.107"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.21 0 -0.00675" rpy="0 0 0"/>
      <geometry><box size="0.06 0.121 0.0845"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.255 -0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.066"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.28 -0.0412 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.071"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.295 -0.0412 -0.00875" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.0755"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 -0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0785"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 -0.0412 -0.0045" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.081"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2525 0 -0.01475" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0438 0.0675"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2725 0 -0.01775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0438 0.0615"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.285 0 -0.0185" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0438 0.061"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2925 0 -0.02375" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.0495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2975 0 -0.0245" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.046"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 0 -0.0255" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.039"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.255 0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.28 0.0412 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.0705"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.295 0.0412 -0.0085" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.076"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0795"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 0.0412 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0815"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3155 -0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.321 -0.0412 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3155 0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.321 0.0412 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <mass value="2.57968"/>
      <inertia ixx="5.447e-03" ixy="0" ixz="0" iyy="5.447e-03" iyz="0" izz="9.545e-03"/>
    </inertial>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_flex_link">
    <visual>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.0655 0.044 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.0655 0.044 0.08"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <mass value="0.61402"/>
      <inertia ixx="4.265e-04" ixy="0" ixz="0" iyy="5.470e-04" iyz="0" izz="3.186e-04"/>
    </inertial>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>
  <!-- wrist roll: its body is covered by the wrist flex link and the palm -->
  <link name="r_wrist_roll_link"/>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <visual>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0216" length="0.0125"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0835 0 0" rpy="0 0 0"/>
      <geometry><box size="0.086 0.103 0.049"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0216" length="0.0125"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0835 0 0" rpy="0 0 0"/>
      <geometry><box size="0.086 0.103 0.049"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <mass value="0.58007"/>
      <inertia ixx="9.777e-05" ixy="0" ixz="0" iyy="9.777e-05" iyz="0" izz="1.804e-04"/>
    </inertial>
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <!-- tool frame between the fingertips (no body) -->
  <link name="r_gripper_tool_frame"/>
  <joint name="r_gripper_l_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.00475 0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.03 0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.07825 0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00475 0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03 0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="4.991e-05" ixy="0" ixz="0" iyy="4.991e-05" iyz="0" izz="1.030e-05"/>
    </inertial>
  </link>
  <joint name="r_gripper_r_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.00475 -0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.03 -0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.07825 -0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00475 -0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03 -0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 -0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.17389"/>
      <inertia ixx="5.067e-05" ixy="0" ixz="0" iyy="5.067e-05" iyz="0" izz="1.046e-05"/>
    </inertial>
  </link>
  <joint name="r_gripper_l_parallel_root_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_parallel_link"/>
    <origin xyz="0.05891 0.031 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <!-- parallel linkage: no body in the reference -->
  <link name="r_gripper_l_parallel_link"/>
  <joint name="r_gripper_r_parallel_root_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_parallel_link"/>
    <origin xyz="0.05891 -0.031 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <!-- parallel linkage: no body in the reference -->
  <link name="r_gripper_r_parallel_link"/>
  <joint name="r_gripper_l_finger_tip_joint" type="revolute">
    <parent link="r_gripper_l_finger_link"/>
    <child link="r_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="r_gripper_l_finger_tip_link">
    <visual>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0125 0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0125 0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="4.069e-06" ixy="0" ixz="0" iyy="3.421e-06" iyz="0" izz="3.594e-06"/>
    </inertial>
  </link>
  <joint name="r_gripper_r_finger_tip_joint" type="revolute">
    <parent link="r_gripper_r_finger_link"/>
    <child link="r_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="r_gripper_r_finger_tip_link">
    <visual>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0125 -0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0125 -0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="4.069e-06" ixy="0" ixz="0" iyy="3.421e-06" iyz="0" izz="3.594e-06"/>
    </inertial>
  </link>

  <!-- left arm -->
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="l_shoulder_pan_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.714601836603" upper="2.2853981634" effort="30" velocity="2.088"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <visual>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0886 0.259 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05175 -0.09425 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0585 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04975 -0.095 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0295 0.06 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04625 -0.095 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.0225 0.06 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05425 -0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05225 0 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.13 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.047 0 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.024 0.13 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04 0 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.01 0.13 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.04925 0 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.13 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05225 0.09475 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0595 0.1225"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05025 0.09525 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0605 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.0465 0.0945 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.023 0.059 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.05425 0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.09155 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0759 0.1072 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.072575 0.072575 -0.1745" rpy="0 0 -2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.072575 -0.072575 -0.1745" rpy="0 0 2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.08475 0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.1 0.1024 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.08475 -0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.1 -0.1024 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0886 0.259 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05175 -0.09425 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0335 0.0585 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04975 -0.095 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0295 0.06 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04625 -0.095 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.0225 0.06 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05425 -0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05225 0 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.13 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.047 0 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.024 0.13 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04 0 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.01 0.13 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04925 0 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.13 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05225 0.09475 -0.43125" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0595 0.1225"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05025 0.09525 -0.31" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0605 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0465 0.0945 -0.205" rpy="0 0 0"/>
      <geometry><box size="0.023 0.059 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05425 0.0965 -0.00825" rpy="0 0 0"/>
      <geometry><box size="0.0385 0.063 0.3035"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.09155 0 -0.1745" rpy="0 0 0"/>
      <geometry><box size="0.0759 0.1072 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.072575 0.072575 -0.1745" rpy="0 0 -2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.072575 -0.072575 -0.1745" rpy="0 0 2.356194"/>
      <geometry><box size="0.107339 0.053669 0.636"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.08475 0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1 0.1024 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.08475 -0.1024 -0.00275" rpy="0 0 0"/>
      <geometry><box size="0.0305 0.0512 0.2685"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1 -0.1024 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.0512"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0093 0 -0.1745" rpy="0 0 0"/>
      <mass value="25.799322"/>
      <inertia ixx="1.014e+00" ixy="0" ixz="0" iyy="8.865e-01" iyz="0" izz="1.611e-01"/>
    </inertial>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/>
    <child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.155"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.112718 0.00225 -0.072211" rpy="0 0.610865 0"/>
      <geometry><box size="0.017497 0.0665 0.015"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.118388 -0.00125 -0.05802" rpy="0 0.453786 0"/>
      <geometry><box size="0.013318 0.1085 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.118843 0.0005 0.058798" rpy="0 -0.453786 0"/>
      <geometry><box size="0.014818 0.116 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.115116 0.0005 0.076793" rpy="0 -0.584685 0"/>
      <geometry><box size="0.026243 0.105 0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.108206 -0.0005 0.094393" rpy="0 -0.715585 0"/>
      <geometry><box size="0.036818 0.088 0.0235"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.094364 0.00025 0.106282" rpy="0 -0.846485 0"/>
      <geometry><box size="0.033743 0.0685 0.0205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.075624 -0.0015 0.11186" rpy="0 -0.994838 0"/>
      <geometry><box size="0.019997 0.047 0.022"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.1305" length="0.155"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.112718 0.00225 -0.072211" rpy="0 0.610865 0"/>
      <geometry><box size="0.017497 0.0665 0.015"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.118388 -0.00125 -0.05802" rpy="0 0.453786 0"/>
      <geometry><box size="0.013318 0.1085 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.118843 0.0005 0.058798" rpy="0 -0.453786 0"/>
      <geometry><box size="0.014818 0.116 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.115116 0.0005 0.076793" rpy="0 -0.584685 0"/>
      <geometry><box size="0.026243 0.105 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.108206 -0.0005 0.094393" rpy="0 -0.715585 0"/>
      <geometry><box size="0.036818 0.088 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.094364 0.00025 0.106282" rpy="0 -0.846485 0"/>
      <geometry><box size="0.033743 0.0685 0.0205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075624 -0.0015 0.11186" rpy="0 -0.994838 0"/>
      <geometry><box size="0.019997 0.047 0.022"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <mass value="2.74988"/>
      <inertia ixx="2.112e-02" ixy="0" ixz="0" iyy="2.112e-02" iyz="0" izz="3.122e-02"/>
    </inertial>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/>
    <child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>
  <!-- roll ring; also covers the start of the upper arm (x 0.1145 .. 0.151) -->
  <link name="l_upper_arm_roll_link">
    <visual>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0735" length="0.0365"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0735" length="0.0365"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.13275 0 0" rpy="0 1.570796 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.912e-04" ixy="0" ixz="0" iyy="1.912e-04" iyz="0" izz="3.601e-04"/>
    </inertial>
  </link>
  <joint name="l_upper_arm_joint" type="fixed">
    <parent link="l_upper_arm_roll_link"/>
    <child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- the upper arm's short shaft inside the shoulder (x < 0.115) is covered by the shoulder lift link -->
  <link name="l_upper_arm_link">
    <visual>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <geometry><box size="0.059 0.1495 0.162"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2225 0.00025 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1365 0.159"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.245 0.00025 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.02 0.1325 0.149"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2625 0.00025 -0.02325" rpy="0 0 0"/>
      <geometry><box size="0.015 0.1295 0.1275"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2775 0 -0.031" rpy="0 0 0"/>
      <geometry><box size="0.015 0.126 0.111"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2975 0.00025 -0.034" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1235 0.105"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 -0.05225 -0.01975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.1295"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 -0.054 -0.00975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.022 0.1495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 -0.05575 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0255 0.1605"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 -0.05675 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0275 0.1665"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 0 -0.02625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1205"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 0 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1475"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 0 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1595"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 0 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1635"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.32 0.05225 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.127"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.34 0.05425 -0.01075" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0225 0.1495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.36 0.056 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.026 0.1625"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.38 0.0565 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.027 0.1675"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.4 0.044 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.4 -0.044 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <geometry><box size="0.059 0.1495 0.162"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2225 0.00025 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1365 0.159"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.245 0.00025 -0.013" rpy="0 0 0"/>
      <geometry><box size="0.02 0.1325 0.149"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2625 0.00025 -0.02325" rpy="0 0 0"/>
      <geometry><box size="0.015 0.1295 0.1275"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2775 0 -0.031" rpy="0 0 0"/>
      <geometry><box size="0.015 0.126 0.111"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2975 0.00025 -0.034" rpy="0 0 0"/>
      <geometry><box size="0.025 0.1235 0.105"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 -0.05225 -0.01975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.1295"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 -0.054 -0.00975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.022 0.1495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 -0.05575 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0255 0.1605"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 -0.05675 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0275 0.1665"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 0 -0.02625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1205"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 0 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1475"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 0 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1595"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 0 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.086 0.1635"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.32 0.05225 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0185 0.127"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.34 0.05425 -0.01075" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0225 0.1495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.36 0.056 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.02 0.026 0.1625"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.38 0.0565 -0.00125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.027 0.1675"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.4 0.044 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.4 -0.044 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.0858" length="0.053"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.1805 -0.00025 -0.003" rpy="0 0 0"/>
      <mass value="6.01769"/>
      <inertia ixx="2.437e-02" ixy="0" ixz="0" iyy="1.491e-02" iyz="0" izz="1.295e-02"/>
    </inertial>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_link"/>
    <child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>
  <!-- also covers the forearm roll shaft (x < 0.09) -->
  <link name="l_elbow_flex_link">
    <visual>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <geometry><box size="0.145 0.039 0.162"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.07825 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.095 0.123"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <geometry><box size="0.145 0.039 0.162"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.0285 0.095 0.123"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0085 0 0" rpy="0 0 0"/>
      <mass value="1.90327"/>
      <inertia ixx="4.404e-03" ixy="0" ixz="0" iyy="7.497e-03" iyz="0" izz="3.576e-03"/>
    </inertial>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/>
    <child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <!-- forearm roll: its flange (x 0.09 .. 0.107, r 0.042) is covered by the elbow flex link and the forearm -->
  <link name="l_forearm_roll_link"/>
  <joint name="l_forearm_joint" type="fixed">
    <parent link="l_forearm_roll_link"/>
    <child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm_link">
    <visual>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0745" length="0.056"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.165 -0.00025 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.03 0.1205 0.107"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.21 0 -0.00675" rpy="0 0 0"/>
      <geometry><box size="0.06 0.121 0.0845"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.255 -0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.066"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.28 -0.0412 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.071"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.295 -0.0412 -0.00875" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.0755"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 -0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0785"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 -0.0412 -0.0045" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.081"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2525 0 -0.01475" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0438 0.0675"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2725 0 -0.01775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0438 0.0615"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.285 0 -0.0185" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0438 0.061"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2925 0 -0.02375" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.0495"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.2975 0 -0.0245" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.046"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.042"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 0 -0.0255" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.039"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.255 0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.065"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.28 0.0412 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.0705"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.295 0.0412 -0.0085" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.076"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3025 0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0795"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3075 0.0412 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0815"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3155 0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.321 0.0412 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.3155 -0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.321 -0.0412 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0745" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.165 -0.00025 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.03 0.1205 0.107"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.21 0 -0.00675" rpy="0 0 0"/>
      <geometry><box size="0.06 0.121 0.0845"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.255 -0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.066"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.28 -0.0412 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.071"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.295 -0.0412 -0.00875" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.0755"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 -0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0785"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 -0.0412 -0.0045" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.081"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2525 0 -0.01475" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0438 0.0675"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2725 0 -0.01775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0438 0.0615"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.285 0 -0.0185" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0438 0.061"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2925 0 -0.02375" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.0495"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.2975 0 -0.0245" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.046"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 0 -0.0255" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0438 0.039"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.255 0.0412 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.0386 0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.28 0.0412 -0.01225" rpy="0 0 0"/>
      <geometry><box size="0.02 0.0386 0.0705"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.295 0.0412 -0.0085" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0386 0.076"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3025 0.0412 -0.00625" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0795"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3075 0.0412 -0.00425" rpy="0 0 0"/>
      <geometry><box size="0.005 0.0386 0.0815"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3155 0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.321 0.0412 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.3155 -0.0412 -0.00225" rpy="0 0 0"/>
      <geometry><box size="0.011 0.0386 0.0775"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.321 -0.0412 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.039" length="0.0386"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.122 0 0" rpy="0 1.570796 0"/>
      <mass value="2.57968"/>
      <inertia ixx="5.447e-03" ixy="0" ixz="0" iyy="5.447e-03" iyz="0" izz="9.545e-03"/>
    </inertial>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_link"/>
    <child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="0" effort="10" velocity="3.078"/>
  </joint>
  <link name="l_wrist_flex_link">
    <visual>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.0655 0.044 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.0655 0.044 0.08"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00525 0 -0.0015" rpy="0 0 0"/>
      <mass value="0.61402"/>
      <inertia ixx="4.265e-04" ixy="0" ixz="0" iyy="5.470e-04" iyz="0" izz="3.186e-04"/>
    </inertial>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/>
    <child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>
  <!-- wrist roll: its body is covered by the wrist flex link and the palm -->
  <link name="l_wrist_roll_link"/>
  <joint name="l_gripper_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/>
    <child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <visual>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0216" length="0.0125"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0835 0 0" rpy="0 0 0"/>
      <geometry><box size="0.086 0.103 0.049"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0216" length="0.0125"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0835 0 0" rpy="0 0 0"/>
      <geometry><box size="0.086 0.103 0.049"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.03425 0 0" rpy="0 1.570796 0"/>
      <mass value="0.58007"/>
      <inertia ixx="9.777e-05" ixy="0" ixz="0" iyy="9.777e-05" iyz="0" izz="1.804e-04"/>
    </inertial>
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <!-- tool frame between the fingertips (no body) -->
  <link name="l_gripper_tool_frame"/>
  <joint name="l_gripper_l_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.00475 0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.03 0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.07825 0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00475 0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03 0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="4.991e-05" ixy="0" ixz="0" iyy="4.991e-05" iyz="0" izz="1.030e-05"/>
    </inertial>
  </link>
  <joint name="l_gripper_r_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.00475 -0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.03 -0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.07825 -0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00475 -0.02325 0" rpy="0 0 0"/>
      <geometry><box size="0.0095 0.0465 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.03 -0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.056 0.056"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07825 -0.019 0" rpy="0 0 0"/>
      <geometry><box size="0.0365 0.045 0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.17389"/>
      <inertia ixx="5.067e-05" ixy="0" ixz="0" iyy="5.067e-05" iyz="0" izz="1.046e-05"/>
    </inertial>
  </link>
  <joint name="l_gripper_l_parallel_root_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_parallel_link"/>
    <origin xyz="0.05891 0.031 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <!-- parallel linkage: no body in the reference -->
  <link name="l_gripper_l_parallel_link"/>
  <joint name="l_gripper_r_parallel_root_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_r_parallel_link"/>
    <origin xyz="0.05891 -0.031 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <!-- parallel linkage: no body in the reference -->
  <link name="l_gripper_r_parallel_link"/>
  <joint name="l_gripper_l_finger_tip_joint" type="revolute">
    <parent link="l_gripper_l_finger_link"/>
    <child link="l_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="l_gripper_l_finger_tip_link">
    <visual>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0125 0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0125 0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0165 0.0175 0" rpy="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="4.069e-06" ixy="0" ixz="0" iyy="3.421e-06" iyz="0" izz="3.594e-06"/>
    </inertial>
  </link>
  <joint name="l_gripper_r_finger_tip_joint" type="revolute">
    <parent link="l_gripper_r_finger_link"/>
    <child link="l_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
  </joint>
  <link name="l_gripper_r_finger_tip_link">
    <visual>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.0125 -0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.023"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0125 -0.00465 0" rpy="0 0 0"/>
      <geometry><box size="0.038 0.0377 0.023"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0165 -0.0175 0" rpy="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="4.069e-06" ixy="0" ixz="0" iyy="3.421e-06" iyz="0" izz="3.594e-06"/>
    </inertial>
  </link>

</robot>
