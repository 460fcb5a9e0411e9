<?xml version="1.0"?>
<!--
  hrp2_like.urdf — a 30-DoF humanoid with the joint structure of Kawada/AIST HRP-2 (HRP-2 "Promet").

  It APPROXIMATES the real robot; it does not reproduce it. Where the numbers come from:
  - overall size and mass from the published specifications (Kaneko et al., "Humanoid robot
    HRP-2", ICRA 2004): height 1.539 m, mass 58 kg with batteries, 30 DoF;
  - segment lengths rounded from the same paper and the public OpenHRP model's joint offsets
    (thigh 0.30 m, shank 0.30 m, ankle height 0.105 m, hip width 0.12 m, chest joint 0.35 m above
    the waist, shoulders 0.50 m apart, upper arm and forearm 0.25 m);
  - link masses distributed by hand to total 58 kg; inertias of solid boxes of about the link's
    size (I = m (b^2 + c^2) / 12, ...) about the centre of mass: plausible, not measured;
  - position limits from the published joint ranges, rounded; effort and velocity limits
    plausible for its harmonic-drive actuators, not the manufacturer's values.

  Frames: x forward, y left, z up, at q = 0 the robot stands upright with straight legs and
  hanging arms, soles on the ground (z = 0), waist (BODY) 0.705 m above them, top of the head
  1.54 m. Every joint axis is a positive unit axis of its link frame.

  Joints (HRP-2 naming), 30 in all:
    RLEG_JOINT0..5  right hip yaw (z), hip roll (x), hip pitch (y), knee (y), ankle pitch (y), ankle roll (x)
    LLEG_JOINT0..5  left leg, same order
    CHEST_JOINT0..1 chest yaw (z), chest pitch (y)
    HEAD_JOINT0..1  neck yaw (z), neck pitch (y)
    RARM_JOINT0..6  right shoulder pitch (y), shoulder roll (x), shoulder yaw (z), elbow (y),
                    wrist yaw (z), wrist pitch (y), gripper (x)
    LARM_JOINT0..6  left arm, same order
  Extra frames (fixed links): r_sole, l_sole (ground plane under each ankle, 0.105 m below it;
  the paper fixes the right one to the ground), r_hand, l_hand (grasp point, 0.17 m below the
  wrist), head_top.

  Total mass: 58.0 kg.
-->
<robot name="hrp2_like">
  <!-- waist: pelvis frame, battery-free lower trunk -->
  <link name="BODY">
    <inertial>
      <origin xyz="-0.01 0 0.07" rpy="0 0 0"/>
      <mass value="11"/>
      <inertia ixx="0.119167" ixy="0" ixz="0" iyy="0.0733333" iyz="0" izz="0.119167"/>
    </inertial>
  </link>
  <!-- hip yaw housing -->
  <link name="RLEG_LINK0">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <!-- hip roll/pitch cross -->
  <link name="RLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00166667" ixy="0" ixz="0" iyy="0.00166667" iyz="0" izz="0.00166667"/>
    </inertial>
  </link>
  <!-- thigh -->
  <link name="RLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.2"/>
      <inertia ixx="0.03654" ixy="0" ixz="0" iyy="0.03654" iyz="0" izz="0.01008"/>
    </inertial>
  </link>
  <!-- shank -->
  <link name="RLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <!-- ankle cross -->
  <link name="RLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.000746667" ixy="0" ixz="0" iyy="0.000746667" iyz="0" izz="0.000746667"/>
    </inertial>
  </link>
  <!-- foot -->
  <link name="RLEG_LINK5">
    <inertial>
      <origin xyz="0.02 0 -0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0029" ixy="0" ixz="0" iyy="0.0070625" iyz="0" izz="0.0090625"/>
    </inertial>
  </link>
  <!-- sole frame: the ground plane under the ankle (fixed) -->
  <link name="r_sole"/>
  <!-- hip yaw housing -->
  <link name="LLEG_LINK0">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <!-- hip roll/pitch cross -->
  <link name="LLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00166667" ixy="0" ixz="0" iyy="0.00166667" iyz="0" izz="0.00166667"/>
    </inertial>
  </link>
  <!-- thigh -->
  <link name="LLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.2"/>
      <inertia ixx="0.03654" ixy="0" ixz="0" iyy="0.03654" iyz="0" izz="0.01008"/>
    </inertial>
  </link>
  <!-- shank -->
  <link name="LLEG_LINK3">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <!-- ankle cross -->
  <link name="LLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.000746667" ixy="0" ixz="0" iyy="0.000746667" iyz="0" izz="0.000746667"/>
    </inertial>
  </link>
  <!-- foot -->
  <link name="LLEG_LINK5">
    <inertial>
      <origin xyz="0.02 0 -0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0029" ixy="0" ixz="0" iyy="0.0070625" iyz="0" izz="0.0090625"/>
    </inertial>
  </link>
  <!-- sole frame: the ground plane under the ankle (fixed) -->
  <link name="l_sole"/>
  <!-- chest yaw housing -->
  <link name="CHEST_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00166667" ixy="0" ixz="0" iyy="0.00166667" iyz="0" izz="0.00166667"/>
    </inertial>
  </link>
  <!-- chest: upper trunk with computers and batteries -->
  <link name="CHEST_LINK1">
    <inertial>
      <origin xyz="-0.03 0 0.15" rpy="0 0 0"/>
      <mass value="11.5"/>
      <inertia ixx="0.234792" ixy="0" ixz="0" iyy="0.177292" iyz="0" izz="0.177292"/>
    </inertial>
  </link>
  <!-- neck -->
  <link name="HEAD_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00024" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00024"/>
    </inertial>
  </link>
  <!-- head with stereo cameras -->
  <link name="HEAD_LINK1">
    <inertial>
      <origin xyz="0.01 0 0.09" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.0107975" ixy="0" ixz="0" iyy="0.0119875" iyz="0" izz="0.01015"/>
    </inertial>
  </link>
  <!-- top of the head (fixed): 1.54 m above the soles at q = 0 -->
  <link name="head_top"/>
  <!-- shoulder pitch housing -->
  <link name="RARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00135" ixy="0" ixz="0" iyy="0.00135" iyz="0" izz="0.00135"/>
    </inertial>
  </link>
  <!-- shoulder roll cross -->
  <link name="RARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
  </link>
  <!-- upper arm -->
  <link name="RARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00746417" ixy="0" ixz="0" iyy="0.00746417" iyz="0" izz="0.00138667"/>
    </inertial>
  </link>
  <!-- forearm -->
  <link name="RARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.005055" ixy="0" ixz="0" iyy="0.005055" iyz="0" izz="0.000735"/>
    </inertial>
  </link>
  <!-- wrist yaw housing -->
  <link name="RARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <!-- palm -->
  <link name="RARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00103875" ixy="0" ixz="0" iyy="0.00087" iyz="0" izz="0.00043875"/>
    </inertial>
  </link>
  <!-- gripper finger -->
  <link name="RARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000145" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="2.5e-05"/>
    </inertial>
  </link>
  <!-- hand frame: grasp point of the palm (fixed) -->
  <link name="r_hand"/>
  <!-- shoulder pitch housing -->
  <link name="LARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00135" ixy="0" ixz="0" iyy="0.00135" iyz="0" izz="0.00135"/>
    </inertial>
  </link>
  <!-- shoulder roll cross -->
  <link name="LARM_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
  </link>
  <!-- upper arm -->
  <link name="LARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00746417" ixy="0" ixz="0" iyy="0.00746417" iyz="0" izz="0.00138667"/>
    </inertial>
  </link>
  <!-- forearm -->
  <link name="LARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.005055" ixy="0" ixz="0" iyy="0.005055" iyz="0" izz="0.000735"/>
    </inertial>
  </link>
  <!-- wrist yaw housing -->
  <link name="LARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <!-- palm -->
  <link name="LARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00103875" ixy="0" ixz="0" iyy="0.00087" iyz="0" izz="0.00043875"/>
    </inertial>
  </link>
  <!-- gripper finger -->
  <link name="LARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000145" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="2.5e-05"/>
    </inertial>
  </link>
  <!-- hand frame: grasp point of the palm (fixed) -->
  <link name="l_hand"/>
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.523599" effort="120" velocity="5.2"/>
  </joint>
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.296706" effort="250" velocity="4.4"/>
  </joint>
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181662" upper="0.733038" effort="300" velocity="4.0"/>
  </joint>
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.034907" upper="2.617994" effort="330" velocity="4.0"/>
  </joint>
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.733038" effort="230" velocity="4.4"/>
  </joint>
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" effort="150" velocity="5.2"/>
  </joint>
  <joint name="r_sole_joint" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.785398" effort="120" velocity="5.2"/>
  </joint>
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.296706" upper="0.610865" effort="250" velocity="4.4"/>
  </joint>
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181662" upper="0.733038" effort="300" velocity="4.0"/>
  </joint>
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.034907" upper="2.617994" effort="330" velocity="4.0"/>
  </joint>
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.733038" effort="230" velocity="4.4"/>
  </joint>
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.349066" effort="150" velocity="5.2"/>
  </joint>
  <joint name="l_sole_joint" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0.032 0 0.3507" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="180" velocity="4.0"/>
  </joint>
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.087266" upper="1.047198" effort="320" velocity="4.0"/>
  </joint>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="-0.007 0 0.2943" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="20" velocity="6.0"/>
  </joint>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.785398" effort="20" velocity="6.0"/>
  </joint>
  <joint name="head_top_joint" type="fixed">
    <parent link="HEAD_LINK1"/>
    <child link="head_top"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
  </joint>
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0.008 -0.25 0.1855" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" effort="110" velocity="4.0"/>
  </joint>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.658063" upper="0.174533" effort="110" velocity="4.0"/>
  </joint>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="60" velocity="4.4"/>
  </joint>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0.000000" effort="80" velocity="4.4"/>
  </joint>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="35" velocity="5.2"/>
  </joint>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" effort="35" velocity="5.2"/>
  </joint>
  <joint name="RARM_JOINT6" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RARM_LINK6"/>
    <origin xyz="0 -0.03 -0.08" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.279253" upper="1.047198" effort="10" velocity="3.0"/>
  </joint>
  <joint name="r_hand_joint" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
  </joint>
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0.008 0.25 0.1855" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" effort="110" velocity="4.0"/>
  </joint>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="1.658063" effort="110" velocity="4.0"/>
  </joint>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="60" velocity="4.4"/>
  </joint>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0.000000" effort="80" velocity="4.4"/>
  </joint>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="35" velocity="5.2"/>
  </joint>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" effort="35" velocity="5.2"/>
  </joint>
  <joint name="LARM_JOINT6" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LARM_LINK6"/>
    <origin xyz="0 0.03 -0.08" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.279253" upper="1.047198" effort="10" velocity="3.0"/>
  </joint>
  <joint name="l_hand_joint" type="fixed">
    <parent link="LARM_LINK5"/>
    <child link="l_hand"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
  </joint>
</robot>
