<?xml version="1.0"?>
<!-- not a tree on purpose: the joint pair 'lost_mount' / 'lost_back' makes links island and
     islet a two-link cycle with no path to the root link 'base' -->
<robot name="disconnected">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><i iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="island"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="islet"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><chilÿÿÿÿÿÿÿÿÿd link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="lost_mount" type="revolute"><parent link="island"/><child link="islet"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="lost_back" type="revolute"><parent link="islet"/><child link="island"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
