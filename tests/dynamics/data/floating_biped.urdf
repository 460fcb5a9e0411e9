<?xml version="1.0"?>
<!-- A biped as simulators publish it: a floating joint from a massless 'world' link to the pelvis,
     ankle links but no sole frames, a camera and an IMU of mass 0, a massive rod whose inertia
     is only positive semi-definite (zero about its axis). -->
<robot name="floating_biped">
  <link name="world"/>
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="8"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.08" iyz="0" izz="0.06"/></inertial>
  </link>
  <link name="camera">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="imu">
    <inertial><mass value="0"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="antenna">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0"/></inertial>
  </link>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.2" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.005"/></inertial>
  </link>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.2" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="l_ankle">
    <inertial><origin xyz="0.03 0 -0.04" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.2" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.005"/></inertial>
  </link>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.2" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="r_ankle">
    <inertial><origin xyz="0.03 0 -0.04" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="root_free" type="floating">
    <parent link="world"/><child link="pelvis"/><origin xyz="0 0 0.9" rpy="0 0 0"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="pelvis"/><child link="camera"/><origin xyz="0.1 0 0.2" rpy="0 0.4 0"/>
  </joint>
  <joint name="imu_mount" type="fixed">
    <parent link="pelvis"/><child link="imu"/><origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="antenna_joint" type="revolute">
    <parent link="pelvis"/><child link="antenna"/><origin xyz="-0.05 0 0.15" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="2" velocity="1"/>
  </joint>
  <joint name="l_hip" type="revolute">
    <parent link="pelvis"/><child link="l_thigh"/><origin xyz="0 0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/><origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/><child link="l_ankle"/><origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="60" velocity="5"/>
  </joint>
  <joint name="r_hip" type="revolute">
    <parent link="pelvis"/><child link="r_thigh"/><origin xyz="0 -0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/><origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/><child link="r_ankle"/><origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="60" velocity="5"/>
  </joint>
</robot>
