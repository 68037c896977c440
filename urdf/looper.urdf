<?xml version="1.0"?>
<!--
  Looper-like robot (Makino et al., CPG-actor-critic): three links (head, centre, tail) in a row
  along +x (head in front), joined by prismatic body actuators, with two vertical prismatic foot
  pads ("leg actuators") under the head and two under the tail, and two passive wheels per link.

  - body_front / body_rear: centre-to-head and centre-to-tail distance, 13 cm (joint 0) to 18 cm
    (joint 0.05). Each stands for the pair of parallel body actuators of that gap in the paper
    (its actuators 1-4); the paper drives all four from one oscillator, so the body never bends
    and the ball joints are not modelled.
  - head_pad_left/right, tail_pad_left/right (paper actuators 5-8): joint 0 holds the pad bottom
    5 mm above the ground, joint 0.02 pushes it 15 mm below the wheels' contact line, which lifts
    that end off its wheels and clamps it by the pad's friction (set in cpgexp/robots/looper.py).
  - six wheels, radius 3 cm, on continuous joints with no damping; the body rides on them at
    3 cm axle height when no pad is pressed.
  Masses: 0.30 kg per link, 0.02 kg per wheel and per pad; 1.10 kg in all.
  Inertias are those of the primitive (solid box / solid cylinder) of each link.
-->
<robot name="looper">
  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>
  <link name="centre">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00029" ixy="0" ixz="0" iyy="0.00029" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
    </collision>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00029" ixy="0" ixz="0" iyy="0.00029" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
    </collision>
  </link>
  <joint name="body_front" type="prismatic">
    <parent link="centre"/>
    <child link="head"/>
    <origin xyz="0.13 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.05" effort="10.0" velocity="0.1"/>
  </joint>
  <link name="tail">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00029" ixy="0" ixz="0" iyy="0.00029" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><box size="0.1 0.1 0.04"/></geometry>
    </collision>
  </link>
  <joint name="body_rear" type="prismatic">
    <parent link="centre"/>
    <child link="tail"/>
    <origin xyz="-0.13 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="0.05" effort="10.0" velocity="0.1"/>
  </joint>
  <link name="head_wheel_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="head_wheel_left_joint" type="continuous">
    <parent link="head"/>
    <child link="head_wheel_left"/>
    <origin xyz="0 0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="head_wheel_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="head_wheel_right_joint" type="continuous">
    <parent link="head"/>
    <child link="head_wheel_right"/>
    <origin xyz="0 -0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="centre_wheel_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="centre_wheel_left_joint" type="continuous">
    <parent link="centre"/>
    <child link="centre_wheel_left"/>
    <origin xyz="0 0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="centre_wheel_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="centre_wheel_right_joint" type="continuous">
    <parent link="centre"/>
    <child link="centre_wheel_right"/>
    <origin xyz="0 -0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="tail_wheel_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="tail_wheel_left_joint" type="continuous">
    <parent link="tail"/>
    <child link="tail_wheel_left"/>
    <origin xyz="0 0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="tail_wheel_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.875e-06" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.03" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="tail_wheel_right_joint" type="continuous">
    <parent link="tail"/>
    <child link="tail_wheel_right"/>
    <origin xyz="0 -0.065 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="head_pad_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.667e-06" ixy="0" ixz="0" iyy="1.667e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
    </collision>
  </link>
  <joint name="head_pad_left" type="prismatic">
    <parent link="head"/>
    <child link="head_pad_left"/>
    <origin xyz="0 0.03 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.02" effort="20.0" velocity="0.1"/>
  </joint>
  <link name="head_pad_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.667e-06" ixy="0" ixz="0" iyy="1.667e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
    </collision>
  </link>
  <joint name="head_pad_right" type="prismatic">
    <parent link="head"/>
    <child link="head_pad_right"/>
    <origin xyz="0 -0.03 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.02" effort="20.0" velocity="0.1"/>
  </joint>
  <link name="tail_pad_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.667e-06" ixy="0" ixz="0" iyy="1.667e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
    </collision>
  </link>
  <joint name="tail_pad_left" type="prismatic">
    <parent link="tail"/>
    <child link="tail_pad_left"/>
    <origin xyz="0 0.03 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.02" effort="20.0" velocity="0.1"/>
  </joint>
  <link name="tail_pad_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.667e-06" ixy="0" ixz="0" iyy="1.667e-06" iyz="0" izz="3e-06"/>
    </inertial>
    <visual>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <geometry><box size="0.03 0.03 0.01"/></geometry>
    </collision>
  </link>
  <joint name="tail_pad_right" type="prismatic">
    <parent link="tail"/>
    <child link="tail_pad_right"/>
    <origin xyz="0 -0.03 -0.02" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.02" effort="20.0" velocity="0.1"/>
  </joint>
</robot>
