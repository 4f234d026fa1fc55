<?xml version="1.0"?>
<!--
  double_pendulum.urdf: the same planar double pendulum as double_pendulum.osim, as a URDF.

  Physics (identical to the .osim; Tests/Core/Model/UrdfReaderTest.cpp checks that inverse
  dynamics and the mass matrix agree to 1e-12): two massless links of length 1 m, a 1 kg point
  mass at the far end of each, gravity 9.81 m/s^2.

  URDF has no gravity of its own; spacetime (like ROS and Pinocchio) takes (0, 0, -9.81), z up.
  So the pendulum swings in the vertical x-z plane and the joints turn about -y: positive angles
  lift the links from +x towards +z, as positive angles lift them from +x towards +y in the .osim.
  shoulder is the angle of link1 from +x, elbow the angle of link2 relative to link1.

  Each link's frame is at its joint; its point mass sits 1 m along its x axis. The massless link
  tip, fixed at the end of link2, gives the marker "tip" (every link's origin is a marker named
  after the link: link2 is the elbow point). Both joints are actuated (effort limit 200 N m, the
  bound the swing-up setups use); velocity limits are not used.
-->
<robot name="double_pendulum">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="200" velocity="100"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="200" velocity="100"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
