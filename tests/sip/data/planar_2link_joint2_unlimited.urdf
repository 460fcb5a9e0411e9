<?xml version="1.0"?>
<!--
  planar_2link_joint2_unlimited.urdf (tests/sip): models/planar_2link.urdf with no velocity
  limit on joint2 (velocity="0"). The original: a planar two-link arm in the vertical x-z plane, for comparing the inverse
  dynamics with the closed-form equations of motion.

  Both joints turn about -y, so q > 0 lifts a link from the +x axis towards +z (the usual planar
  convention with gravity along -z). Link i: length l_i (joint to joint), mass m_i, centre of
  mass at l_ci along the link, inertia I_i about the centre of mass and the joint axis:
    l1 = 0.6 m, lc1 = 0.3 m, m1 = 2.0 kg, I1 = 0.06 kg m^2
    l2 = 0.5 m, lc2 = 0.25 m, m2 = 1.5 kg, I2 = 0.03125 kg m^2
  The base is fixed; "tip" is a frame at the end of link 2.
-->
<robot name="planar_2link">
  <link name="base">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.03125"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="100" velocity="5"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="50" velocity="0"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
