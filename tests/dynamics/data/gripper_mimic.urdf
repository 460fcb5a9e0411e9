<?xml version="1.0"?>
<!-- A wrist with a parallel gripper and a two-phalanx finger driven by mimic joints:
     right_slide = -1 * left_slide, distal = 0.5 * proximal + 0.1, tip = 2 * distal - 0.05
     (a mimic of a mimic joint). Loaded as is, and with the mimic tags removed (the coupling then
     substituted by hand) in mimic_test.cpp. -->
<robot name="gripper_mimic">
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <link name="palm">
    <inertial><origin xyz="0.01 0.02 0.05" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="left_pad">
    <inertial><origin xyz="0 0.005 0.03" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="2e-5"/></inertial>
  </link>
  <link name="right_pad">
    <inertial><origin xyz="0 -0.005 0.03" rpy="0 0 0"/><mass value="0.12"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="2e-5"/></inertial>
  </link>
  <link name="proximal">
    <inertial><origin xyz="0.02 0 0" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial>
  </link>
  <link name="distal">
    <inertial><origin xyz="0.015 0 0.002" rpy="0 0 0"/><mass value="0.04"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1.5e-5" iyz="0" izz="1.5e-5"/></inertial>
  </link>
  <link name="tip">
    <inertial><origin xyz="0.01 0 0" rpy="0 0 0"/><mass value="0.02"/>
      <inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="5e-6"/></inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base"/><child link="palm"/>
    <origin xyz="0 0 0.1" rpy="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/>
  </joint>
  <joint name="left_slide" type="prismatic">
    <parent link="palm"/><child link="left_pad"/>
    <origin xyz="0 0.02 0.08" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.2"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/><child link="right_pad"/>
    <origin xyz="0 -0.02 0.08" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" effort="30" velocity="0.2"/>
    <mimic joint="left_slide" multiplier="-1" offset="0"/>
  </joint>
  <joint name="proximal_joint" type="revolute">
    <parent link="palm"/><child link="proximal"/>
    <origin xyz="0.03 0 0.07" rpy="0 -0.2 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <joint name="distal_joint" type="revolute">
    <parent link="proximal"/><child link="distal"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/><axis xyz="0 1 0.2"/>
    <limit lower="-1" upper="1.5" effort="2" velocity="2"/>
    <mimic joint="proximal_joint" multiplier="0.5" offset="0.1"/>
  </joint>
  <joint name="tip_joint" type="continuous">
    <parent link="distal"/><child link="tip"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.1"/><axis xyz="0 1 0"/>
    <mimic joint="distal_joint" multiplier="2" offset="-0.05"/>
  </joint>
</robot>
