<?xml version="1.0"?>
<!--
  sparse_chain.urdf — a test chain whose constants are as sparse as possible: isotropic
  (sphere) inertias, centres of mass and joint offsets along single axes, axis-aligned joints and
  one prismatic joint. The algorithms skip the angular-velocity products such a model never
  reads; the balance tests on this model check that they skip none that it does read.
-->
<robot name="sparse_chain">
  <link name="l0"/>
  <link name="l1"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0 0.1 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l3"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l4"><inertial><origin xyz="0 -0.08 0" rpy="0 0 0"/><mass value="1.6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l5"><inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l6"><inertial><origin xyz="0.05 0 0" rpy="0 0 0"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l7"><inertial><origin xyz="0.03 0 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0.2 0" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="0.15 0 0" rpy="0 0 0"/><axis xyz="0 0 -1"/><limit lower="-2" upper="2" effort="100" velocity="5"/></joint>
  <joint name="slide" type="prismatic"><parent link="l6"/><child link="l7"/><origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-0.2" upper="0.2" effort="50" velocity="1"/></joint>
</robot>
