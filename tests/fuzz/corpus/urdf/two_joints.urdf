<?xml version="1.0"?>
<robot name="two" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="a"><collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
    <inertial><mass value="1"/><origin xyz="0 0 0.15"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial></link>
  <link name="b"><visual><geometry><mesh filename="package://iiwa14_description/meshes/visual/link_1.obj" scale="1 1 1"/></geometry></visual></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3" rpy="1.5707963 0 0"/>
    <axis xyz="0 1 0"/></joint>
  <joint name="fixed" type="fixed"><parent link="b"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
</robot>
