<?xml version="1.0"?>
<!--
  Every URDF feature spacetime reads, for Tests/Core/Model/UrdfReaderTest.cpp and the Pinocchio
  cross-check (Tests/CrossCheck/check_urdf_with_pinocchio.py; reference values in
  pinocchio_reference.txt):
  a root link with mass (fixed to ground), joints out of tree order, two branches, a revolute
  joint about a skew unnormalized axis with an rpy origin, a prismatic joint along a skew axis, a
  continuous joint about -z (the opposite of the description's pin axis), a prismatic joint
  along -x, a fixed joint carrying mass (merged into its parent), a massless link at the end of
  a fixed joint, a planar joint (axis z: Pinocchio ignores a planar joint's axis), a passive
  revolute joint (no effort limit), inertials with rotated frames and products of inertia, a
  limit with only a lower bound, visual, collision and material elements (skipped).
-->
<robot name="urdf_features">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <mass value="5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual><geometry><box size="0.2 0.2 0.2"/></geometry><material name="grey"/></visual>
  </link>
  <joint name="skew_slide" type="prismatic">
    <parent link="upper"/>
    <child link="slider"/>
    <origin xyz="0.1 -0.05 0.3" rpy="0.2 0 -0.4"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.3" upper="0.4" effort="50" velocity="1"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.02 0.01 0.15" rpy="0.3 -0.2 0.5"/>
      <mass value="2.5"/>
      <inertia ixx="0.04" ixy="0.002" ixz="-0.001" iyy="0.05" iyz="0.003" izz="0.02"/>
    </inertial>
    <collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/>
    <axis xyz="0.3 -0.5 0.8"/>
    <limit lower="-2" upper="2.5" effort="80" velocity="2"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/>
    </inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="slider"/>
    <child link="wheel"/>
    <origin xyz="0 0.1 0.05" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="wheel">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0.7 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0.0001" ixz="0" iyy="0.002" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="weight_mount" type="fixed">
    <parent link="wheel"/>
    <child link="weight"/>
    <origin xyz="0.05 0.02 0" rpy="0.5 0 0"/>
  </joint>
  <link name="weight">
    <inertial>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="retract" type="prismatic">
    <parent link="wheel"/>
    <child link="plunger"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.1" effort="20" velocity="1"/>
  </joint>
  <link name="plunger">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="plunger"/>
    <child link="tool"/>
    <origin xyz="0.1 0 0"/>
  </joint>
  <link name="tool"/>
  <joint name="cart" type="planar">
    <parent link="base"/>
    <child link="carriage"/>
    <origin xyz="0.5 0 0" rpy="0 0 0.25"/>
    <axis xyz="0 0 1"/>
    <limit effort="30" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0.05 0.02 0.01" rpy="0.1 0.2 0.3"/>
      <mass value="3"/>
      <inertia ixx="0.05" ixy="0.001" ixz="0.002" iyy="0.06" iyz="-0.001" izz="0.07"/>
    </inertial>
  </link>
  <joint name="pendulum" type="revolute">
    <parent link="carriage"/>
    <child link="bob"/>
    <origin xyz="0.1 0 -0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="0" velocity="5"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.3"/>
      <mass value="0.7"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>
