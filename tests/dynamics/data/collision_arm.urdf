<?xml version="1.0"?>
<!-- Collision primitives of every kind, with rotated origins, for collision_test.cpp. -->
<robot name="collision_arm">
  <link name="base">
    <collision name="base_box">
      <origin xyz="0 0 0.05" rpy="0 0 0.3"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="upper">
    <collision>
      <origin xyz="0 0 0.2" rpy="0.4 -0.2 0.1"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 0.42" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="hand">
    <collision>
      <origin xyz="0.02 -0.01 0.05" rpy="1.0 0.5 -0.7"/>
      <geometry><box size="0.04 0.12 0.08"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="package://collision_arm/hand.stl"/></geometry>
    </collision>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="upper"/><child link="hand"/>
    <origin xyz="0 0 0.45"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="hand"/><child link="tip"/>
    <origin xyz="0 0 0.1"/>
  </joint>
</robot>
