<?xml version="1.0"?>
<!-- A small biped whose URDF has ankle links but no sole links (as many public humanoids): the
     soles are declared by Model::addFrame / the problem file's robot.frames. Hips pitch and roll,
     knees and ankles pitch; the ankle links are rotated a little so that a sole frame's
     placement is not a pure offset. -->
<robot name="ankle_biped">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="6"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.05"/></inertial>
  </link>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.18" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="r_shin">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="r_ankle">
    <inertial><origin xyz="0.02 0 -0.03" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.18" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="l_shin">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="l_ankle">
    <inertial><origin xyz="0.02 0 -0.03" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="r_hip" type="revolute">
    <parent link="pelvis"/><child link="r_thigh"/>
    <origin xyz="0 -0.09 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="120" velocity="5"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shin"/>
    <origin xyz="0 0 -0.36" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.2" effort="120" velocity="5"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shin"/><child link="r_ankle"/>
    <origin xyz="0 0 -0.34" rpy="0 0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="5"/>
  </joint>
  <joint name="l_hip" type="revolute">
    <parent link="pelvis"/><child link="l_thigh"/>
    <origin xyz="0 0.09 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="120" velocity="5"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shin"/>
    <origin xyz="0 0 -0.36" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.2" effort="120" velocity="5"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shin"/><child link="l_ankle"/>
    <origin xyz="0 0 -0.34" rpy="0.03 0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="5"/>
  </joint>
</robot>
