<?xml version="1.0"?>
<!--
  branchy.urdf — a small test tree mixing every supported feature: revolute, continuous,
  prismatic and fixed joints (massive links behind fixed joints, merged into their parent),
  rotated joint and inertial origins, non-unit and oblique axes, and a branch. Rooting it at
  "foot" reverses base_to_leg, knee and ankle, including the prismatic knee.
-->
<robot name="branchy">
  <link name="base">
    <inertial>
      <origin xyz="0.01 -0.02 0.03" rpy="0.1 0.2 0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.001" izz="0.025"/>
    </inertial>
  </link>
  <link name="leg">
    <inertial>
      <origin xyz="0 0.01 -0.15" rpy="0 0 0.4"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0.0005" iyy="0.012" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="shin">
    <inertial>
      <origin xyz="0.02 0 -0.1" rpy="0.3 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.006" ixy="0.0002" ixz="0" iyy="0.007" iyz="0.0001" izz="0.001"/>
    </inertial>
  </link>
  <link name="foot">
    <inertial>
      <origin xyz="0.03 0 -0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="sole"/>
  <link name="sensor">
    <inertial>
      <origin xyz="0.01 0.01 0.01" rpy="0.5 0.1 -0.2"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0.00001" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0.3 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="base_to_leg" type="revolute">
    <parent link="base"/>
    <child link="leg"/>
    <origin xyz="0.05 -0.1 -0.05" rpy="0.2 -0.1 0.3"/>
    <axis xyz="0 2 0"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="4"/>
  </joint>
  <joint name="knee" type="prismatic">
    <parent link="leg"/>
    <child link="shin"/>
    <origin xyz="0.01 0 -0.3" rpy="0 0.2 0"/>
    <axis xyz="0.1 0 -1"/>
    <limit lower="-0.05" upper="0.1" effort="300" velocity="0.5"/>
  </joint>
  <joint name="ankle" type="revolute">
    <parent link="shin"/>
    <child link="foot"/>
    <origin xyz="0 0.01 -0.25" rpy="-0.3 0 0.1"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="80" velocity="4"/>
  </joint>
  <joint name="sole_joint" type="fixed">
    <parent link="foot"/>
    <child link="sole"/>
    <origin xyz="0.02 0 -0.04" rpy="0 0 0.1"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="shin"/>
    <child link="sensor"/>
    <origin xyz="0.04 0.02 -0.1" rpy="0.3 0.4 0.5"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0.12 0.2" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2" upper="2" effort="40" velocity="5"/>
  </joint>
  <joint name="wheel_spin" type="continuous">
    <parent link="arm"/>
    <child link="wheel"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/>
    <child link="slider"/>
    <origin xyz="0.1 0.05 0" rpy="0 0 0.7"/>
    <axis xyz="0.3 0.4 0.5"/>
    <limit lower="-0.1" upper="0.1" effort="20" velocity="0.3"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="slider"/>
    <child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0.1 0.2 0.3"/>
  </joint>
</robot>
