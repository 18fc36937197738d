<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="l" value="0.3"/>
  <xacro:macro name="link_m" params="n"><link name="${n}"/></xacro:macro>
  <xacro:link_m n="world"/>
  <link name="x"><visual><geometry><mesh filename="$(find pkg)/m.stl"/></geometry></visual></link>
</robot>
