<?xml version="1.0"?>
<!--
  arm7.urdf — a 7-DoF serial arm with the kinematic layout of a Franka-Emika-Panda-like arm
  (alternating axes through rotated joint frames), for tests and benchmarks of a serial chain.

  Geometry and limits are rounded from the published Panda kinematics (Denavit-Hartenberg offsets
  0.333, 0.316, 0.0825, 0.384, 0.088, 0.107 m); masses and inertias are plausible values chosen
  for the tests, with off-diagonal products of inertia and rotated inertial frames so that no
  algorithm can rely on diagonal inertias. joint7 turns about an oblique axis (0, 0.6, 0.8).
  Frames: "flange" at the tool flange.
-->
<robot name="arm7">
  <link name="arm_base">
    <inertial>
      <origin xyz="-0.04 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0.001" iyy="0.025" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="arm_link1">
    <inertial>
      <origin xyz="0.003 -0.03 -0.07" rpy="0.1 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.07" ixy="-0.0001" ixz="0.003" iyy="0.07" iyz="0.002" izz="0.01"/>
    </inertial>
  </link>
  <link name="arm_link2">
    <inertial>
      <origin xyz="-0.003 -0.03 0.03" rpy="0 0.2 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="-0.003" ixz="0.0003" iyy="0.01" iyz="0.004" izz="0.03"/>
    </inertial>
  </link>
  <link name="arm_link3">
    <inertial>
      <origin xyz="0.04 0.03 -0.06" rpy="0 0 0.3"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="-0.005" ixz="-0.004" iyy="0.02" iyz="-0.004" izz="0.01"/>
    </inertial>
  </link>
  <link name="arm_link4">
    <inertial>
      <origin xyz="-0.04 0.04 0.03" rpy="0.2 -0.1 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="0.007" ixz="-0.001" iyy="0.02" iyz="0.003" izz="0.015"/>
    </inertial>
  </link>
  <link name="arm_link5">
    <inertial>
      <origin xyz="0.0 0.04 -0.1" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="-0.001" ixz="0.001" iyy="0.027" iyz="0.002" izz="0.005"/>
    </inertial>
  </link>
  <link name="arm_link6">
    <inertial>
      <origin xyz="0.05 -0.01 0.01" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="-0.0005" iyy="0.004" iyz="0.0002" izz="0.005"/>
    </inertial>
  </link>
  <link name="arm_link7">
    <inertial>
      <origin xyz="0.01 0.01 0.08" rpy="0.3 0.2 0.1"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0.0001" ixz="0.0001" iyy="0.001" iyz="0.0001" izz="0.0012"/>
    </inertial>
  </link>
  <link name="flange"/>
  <joint name="joint1" type="revolute">
    <parent link="arm_base"/>
    <child link="arm_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="arm_link1"/>
    <child link="arm_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="arm_link2"/>
    <child link="arm_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="arm_link3"/>
    <child link="arm_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="arm_link4"/>
    <child link="arm_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="arm_link5"/>
    <child link="arm_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint7" type="revolute">
    <parent link="arm_link6"/>
    <child link="arm_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="arm_link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.785398163397"/>
  </joint>
</robot>
