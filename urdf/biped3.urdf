<?xml version="1.0"?>
<!--
  Planar 3-link biped (Grizzle et al. 2001; paper biped-3link-nnrl.md, Fig. 2).
  Lumped masses as in the analytic model: leg 5 kg at mid-leg (r = 1 m), hip 15 kg,
  torso 10 kg at l = 0.5 m above the hip. Tiny rotational inertias keep the engine happy and
  are overridden from Biped3Config at load time.
  Sagittal plane: a fixed world link, prismatic x and z (the hip point, which does not
  rotate and carries the hip mass) and a revolute pitch joint for the torso; the legs hang
  from the torso on the two actuated hip joints, so motor torques act between leg and torso.
  Axes: x forward, z up, rotations about +y (clockwise seen with x right, z up).
  Feet are points (fixed child links at the leg ends, small spheres as collision shapes);
  ground contact is a pivot constraint created by cpgexp/robots/biped3.py.
-->
<robot name="biped3">
  <link name="world">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <joint name="slide_x" type="prismatic">
    <parent link="world"/><child link="slider_x"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" effort="0" velocity="1000"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="slider_x">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <joint name="slide_z" type="prismatic">
    <parent link="slider_x"/><child link="hip"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="0" velocity="1000"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="hip">
    <inertial><origin xyz="0 0 0"/><mass value="15"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.06"/></geometry></visual>
  </link>

  <joint name="torso_pitch" type="continuous">
    <parent link="hip"/><child link="torso"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="torso">
    <inertial><origin xyz="0 0 0.5"/><mass value="10"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><box size="0.04 0.04 0.5"/></geometry></collision>
    <visual><origin xyz="0 0 0.25"/><geometry><box size="0.04 0.04 0.5"/></geometry></visual>
  </link>

  <joint name="hip_a" type="continuous">
    <parent link="torso"/><child link="leg_a"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="leg_a">
    <inertial><origin xyz="0 0 -0.5"/><mass value="5"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.02" length="0.96"/></geometry></collision>
    <visual><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.02" length="1.0"/></geometry></visual>
  </link>
  <joint name="ankle_a" type="fixed">
    <parent link="leg_a"/><child link="foot_a"/>
    <origin xyz="0 0 -1"/>
  </joint>
  <link name="foot_a">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></visual>
  </link>

  <joint name="hip_b" type="continuous">
    <parent link="torso"/><child link="leg_b"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="leg_b">
    <inertial><origin xyz="0 0 -0.5"/><mass value="5"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.02" length="0.96"/></geometry></collision>
    <visual><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.02" length="1.0"/></geometry></visual>
  </link>
  <joint name="ankle_b" type="fixed">
    <parent link="leg_b"/><child link="foot_b"/>
    <origin xyz="0 0 -1"/>
  </joint>
  <link name="foot_b">
    <inertial><origin xyz="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></visual>
  </link>
</robot>
