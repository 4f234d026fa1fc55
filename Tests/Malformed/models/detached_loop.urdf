<?xml version="1.0"?>
<!-- Links a and b are each other's child: a loop beside the root link, which urdfdom leaks. -->
<robot name="detached_loop">
  <link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="ab" type="continuous">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="ba" type="continuous">
    <parent link="b"/>
    <child link="a"/>
  </joint>
</robot>
