<?xml version="1.0"?>
<!-- <intertial>: urdfdom would silently make the link massless. -->
<robot name="pendulum">
  <link name="base"/>
  <link name="bob">
    <intertial>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </intertial>
  </link>
  <joint name="q" type="continuous">
    <parent link="base"/>
    <child link="bob"/>
    <axis xyz="0 -1 0"/>
  </joint>
</robot>
