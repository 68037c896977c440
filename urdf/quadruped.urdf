<?xml version="1.0"?>
<!-- Lilibot-like quadruped (Sun et al. 2020): body 0.30 x 0.175 x 0.05 m, hip offset 40.53 mm,
     thigh 70.02 mm (hip1 sits 40.53 mm inboard of the body's side so the 17.5 cm width holds),
     shank 86.36 mm, 2.5 kg in total, 12 XM430-W350-class servos (4.1 N m stall,
     46 rpm = 4.8 rad/s no-load). Axes: x forward, y left, z up. hip2 and knee turn about +y, so a
     positive angle swings the distal segment backward; hip1 (abduction) turns about +x.
     Masses: body with battery, boards and the four hip1 servos 1.54 kg; per leg hip1 bracket with
     the hip2 servo 0.09 kg, thigh with the knee servo 0.10 kg, shank with foot 0.05 kg. -->
<robot name="lilibot_like">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5400"/>
      <inertia ixx="4.251e-03" ixy="0" ixz="0" iyy="1.187e-02" iyz="0" izz="1.548e-02"/>
    </inertial>
    <visual><geometry><box size="0.30 0.175 0.05"/></geometry><material name="grey"><color rgba="0.6 0.6 0.65 1"/></material></visual>
    <collision><geometry><box size="0.30 0.175 0.05"/></geometry></collision>
  </link>
  <link name="RF_hip1">
    <inertial>
      <origin xyz="0 -0.02026 0" rpy="0 0 0"/>
      <mass value="0.0900"/>
      <inertia ixx="1.907e-05" ixy="0" ixz="0" iyy="1.350e-05" iyz="0" izz="1.907e-05"/>
    </inertial>
    <visual><origin xyz="0 -0.02026 0"/><geometry><box size="0.03 0.04053 0.03"/></geometry><material name="dark"><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="RF_hip1" type="revolute"><parent link="base"/><child link="RF_hip1"/>
    <origin xyz="0.105 -0.04697 0"/><axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RF_thigh">
    <inertial>
      <origin xyz="0 0 -0.03501" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="4.446e-05" ixy="0" ixz="0" iyy="4.446e-05" iyz="0" izz="7.200e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.01" length="0.07002"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.008" length="0.05002"/></geometry></collision>
  </link>
  <joint name="RF_hip2" type="revolute"><parent link="RF_hip1"/><child link="RF_thigh"/>
    <origin xyz="0 -0.04053 0"/><axis xyz="0 1 0"/><limit lower="-1.57" upper="1.57" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RF_shank">
    <inertial>
      <origin xyz="0 0 -0.05182" rpy="0 0 0"/>
      <mass value="0.0500"/>
      <inertia ixx="3.188e-05" ixy="0" ixz="0" iyy="3.188e-05" iyz="0" izz="1.600e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.04318"/><geometry><cylinder radius="0.007" length="0.08636"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry><material name="black"><color rgba="0 0 0 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="RF_knee" type="revolute"><parent link="RF_thigh"/><child link="RF_shank"/>
    <origin xyz="0 0 -0.07002"/><axis xyz="0 1 0"/><limit lower="-2.4" upper="2.4" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_hip1">
    <inertial>
      <origin xyz="0 -0.02026 0" rpy="0 0 0"/>
      <mass value="0.0900"/>
      <inertia ixx="1.907e-05" ixy="0" ixz="0" iyy="1.350e-05" iyz="0" izz="1.907e-05"/>
    </inertial>
    <visual><origin xyz="0 -0.02026 0"/><geometry><box size="0.03 0.04053 0.03"/></geometry><material name="dark"><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="RH_hip1" type="revolute"><parent link="base"/><child link="RH_hip1"/>
    <origin xyz="-0.105 -0.04697 0"/><axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_thigh">
    <inertial>
      <origin xyz="0 0 -0.03501" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="4.446e-05" ixy="0" ixz="0" iyy="4.446e-05" iyz="0" izz="7.200e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.01" length="0.07002"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.008" length="0.05002"/></geometry></collision>
  </link>
  <joint name="RH_hip2" type="revolute"><parent link="RH_hip1"/><child link="RH_thigh"/>
    <origin xyz="0 -0.04053 0"/><axis xyz="0 1 0"/><limit lower="-1.57" upper="1.57" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="RH_shank">
    <inertial>
      <origin xyz="0 0 -0.05182" rpy="0 0 0"/>
      <mass value="0.0500"/>
      <inertia ixx="3.188e-05" ixy="0" ixz="0" iyy="3.188e-05" iyz="0" izz="1.600e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.04318"/><geometry><cylinder radius="0.007" length="0.08636"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry><material name="black"><color rgba="0 0 0 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="RH_knee" type="revolute"><parent link="RH_thigh"/><child link="RH_shank"/>
    <origin xyz="0 0 -0.07002"/><axis xyz="0 1 0"/><limit lower="-2.4" upper="2.4" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_hip1">
    <inertial>
      <origin xyz="0 0.02026 0" rpy="0 0 0"/>
      <mass value="0.0900"/>
      <inertia ixx="1.907e-05" ixy="0" ixz="0" iyy="1.350e-05" iyz="0" izz="1.907e-05"/>
    </inertial>
    <visual><origin xyz="0 0.02026 0"/><geometry><box size="0.03 0.04053 0.03"/></geometry><material name="dark"><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="LF_hip1" type="revolute"><parent link="base"/><child link="LF_hip1"/>
    <origin xyz="0.105 0.04697 0"/><axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_thigh">
    <inertial>
      <origin xyz="0 0 -0.03501" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="4.446e-05" ixy="0" ixz="0" iyy="4.446e-05" iyz="0" izz="7.200e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.01" length="0.07002"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.008" length="0.05002"/></geometry></collision>
  </link>
  <joint name="LF_hip2" type="revolute"><parent link="LF_hip1"/><child link="LF_thigh"/>
    <origin xyz="0 0.04053 0"/><axis xyz="0 1 0"/><limit lower="-1.57" upper="1.57" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LF_shank">
    <inertial>
      <origin xyz="0 0 -0.05182" rpy="0 0 0"/>
      <mass value="0.0500"/>
      <inertia ixx="3.188e-05" ixy="0" ixz="0" iyy="3.188e-05" iyz="0" izz="1.600e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.04318"/><geometry><cylinder radius="0.007" length="0.08636"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry><material name="black"><color rgba="0 0 0 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="LF_knee" type="revolute"><parent link="LF_thigh"/><child link="LF_shank"/>
    <origin xyz="0 0 -0.07002"/><axis xyz="0 1 0"/><limit lower="-2.4" upper="2.4" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_hip1">
    <inertial>
      <origin xyz="0 0.02026 0" rpy="0 0 0"/>
      <mass value="0.0900"/>
      <inertia ixx="1.907e-05" ixy="0" ixz="0" iyy="1.350e-05" iyz="0" izz="1.907e-05"/>
    </inertial>
    <visual><origin xyz="0 0.02026 0"/><geometry><box size="0.03 0.04053 0.03"/></geometry><material name="dark"><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="LH_hip1" type="revolute"><parent link="base"/><child link="LH_hip1"/>
    <origin xyz="-0.105 0.04697 0"/><axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_thigh">
    <inertial>
      <origin xyz="0 0 -0.03501" rpy="0 0 0"/>
      <mass value="0.1000"/>
      <inertia ixx="4.446e-05" ixy="0" ixz="0" iyy="4.446e-05" iyz="0" izz="7.200e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.01" length="0.07002"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.03501"/><geometry><cylinder radius="0.008" length="0.05002"/></geometry></collision>
  </link>
  <joint name="LH_hip2" type="revolute"><parent link="LH_hip1"/><child link="LH_thigh"/>
    <origin xyz="0 0.04053 0"/><axis xyz="0 1 0"/><limit lower="-1.57" upper="1.57" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
  <link name="LH_shank">
    <inertial>
      <origin xyz="0 0 -0.05182" rpy="0 0 0"/>
      <mass value="0.0500"/>
      <inertia ixx="3.188e-05" ixy="0" ixz="0" iyy="3.188e-05" iyz="0" izz="1.600e-06"/>
    </inertial>
    <visual><origin xyz="0 0 -0.04318"/><geometry><cylinder radius="0.007" length="0.08636"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry><material name="black"><color rgba="0 0 0 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08636"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="LH_knee" type="revolute"><parent link="LH_thigh"/><child link="LH_shank"/>
    <origin xyz="0 0 -0.07002"/><axis xyz="0 1 0"/><limit lower="-2.4" upper="2.4" effort="4.1" velocity="4.8"/><dynamics damping="0.01" friction="0.0"/></joint>
</robot>
