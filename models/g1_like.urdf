<?xml version="1.0"?>
<!--
  g1_like.urdf — a 35-joint biped with arms, a waist and hands, with the proportions of a
  Unitree G1 (about 1.3 m, 35 kg). Written for the problem zoo (bench/zoo/); it APPROXIMATES
  the real robot, it does not reproduce it (no vendor file was used):
  - segment lengths rounded from the published size (height 1.32 m, leg 0.6 m): pelvis 0.725 m
    above the soles at q = 0, hips 0.13 m apart and 0.10 m below the pelvis, thigh 0.28 m, shank
    0.30 m, ankle 0.045 m above the sole, waist yaw 0.05 m above the pelvis, shoulders 0.30 m
    above it and 0.36 m apart, upper arm and forearm 0.18 m (+ 0.03 m shoulder offset), fist
    0.08 m below the wrist;
  - masses distributed by hand to 34.5 kg; every inertia is a solid box of about the link's
    size about its centre of mass, I = m (b^2 + c^2) / 12, ... (positive definite, triangle
    inequality by construction): plausible, not measured;
  - position limits of the same order as the published joint ranges; effort limits of the
    published order (hips and knee 88-139 N m, ankles 50, waist 88, arms 25, fingers 2) and
    velocity limits of the same order (20-37 rad/s; fingers 6).

  Frames: x forward, y left, z up; at q = 0 the robot stands upright with straight legs and
  hanging arms, soles on the ground (z = 0). Every axis is a positive unit axis of its link
  frame. Bending a knee is positive; the hip and ankle pitch and the elbow bend the other way
  (negative hip pitch moves the thigh forward, negative elbow the forearm forward, negative
  shoulder pitch raises the arm forward).

  Joints (35; 27 independent, 8 mimic):
    {left,right}_hip_yaw (z), _hip_roll (x), _hip_pitch (y), _knee (y), _ankle_pitch (y),
      _ankle_roll (x)                                             12, the legs
    waist_yaw (z)                                                  1, the torso on the pelvis
    {left,right}_shoulder_pitch (y), _shoulder_roll (x), _shoulder_yaw (z), _elbow (y),
      _wrist_roll (z, about the forearm)                          10, the arms
    {left,right}_hand_thumb_0 (x), _hand_index_0 (y)               4 finger actuators
    mimic: _hand_thumb_1 = 0.8 thumb_0, _hand_index_1 = index_0, _hand_middle_0 = index_0,
      _hand_middle_1 = 1.1 index_0                                 8 (its limits narrow
      thumb_0's range to [0, 1.047] through the coupling)
  At q = 0 the fingers are open and the followers at their limit 0.
  Extra frames (fixed links): left_sole, right_sole (the ground plane under each ankle),
  left_hand, right_hand (the fist), head_top.

  Total mass: 34.5 kg.
-->
<robot name="g1_like">
  <!-- pelvis: the URDF root, 0.725 m above the soles at q = 0 -->
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="3.8"/>
      <inertia ixx="0.0198867" ixy="0" ixz="0" iyy="0.00912" iyz="0" izz="0.0198867"/>
    </inertial>
  </link>
  <!-- left leg: hip yaw housing -->
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00138667" ixy="0" ixz="0" iyy="0.00138667" iyz="0" izz="0.00138667"/>
    </inertial>
  </link>
  <!-- hip roll/pitch cross -->
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002025" ixy="0" ixz="0" iyy="0.002025" iyz="0" izz="0.002025"/>
    </inertial>
  </link>
  <!-- thigh (hip pitch), 0.28 m -->
  <link name="left_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0180208" ixy="0" ixz="0" iyy="0.0180208" iyz="0" izz="0.003375"/>
    </inertial>
  </link>
  <!-- shank (knee), 0.30 m -->
  <link name="left_shank_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0150258" ixy="0" ixz="0" iyy="0.0150258" iyz="0" izz="0.00155167"/>
    </inertial>
  </link>
  <!-- ankle cross -->
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <!-- foot (ankle roll) -->
  <link name="left_foot_link">
    <inertial>
      <origin xyz="0.03 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000365" ixy="0" ixz="0" iyy="0.002045" iyz="0" izz="0.00232"/>
    </inertial>
  </link>
  <!-- sole frame: on the ground, 0.045 m below the ankle (fixed) -->
  <link name="left_sole"/>
  <joint name="left_hip_yaw_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.065 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7576" upper="2.7576" effort="88" velocity="32"/>
  </joint>
  <joint name="left_hip_roll_joint" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="2.9671" effort="139" velocity="20"/>
  </joint>
  <joint name="left_hip_pitch_joint" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5307" upper="2.8798" effort="88" velocity="32"/>
  </joint>
  <joint name="left_knee_joint" type="revolute">
    <parent link="left_thigh_link"/>
    <child link="left_shank_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0873" upper="2.8798" effort="139" velocity="20"/>
  </joint>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <parent link="left_shank_link"/>
    <child link="left_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="0.5236" effort="50" velocity="37"/>
  </joint>
  <joint name="left_ankle_roll_joint" type="revolute">
    <parent link="left_ankle_pitch_link"/>
    <child link="left_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2618" upper="0.2618" effort="50" velocity="37"/>
  </joint>
  <joint name="left_sole_joint" type="fixed">
    <parent link="left_foot_link"/>
    <child link="left_sole"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
  </joint>
  <!-- right leg: hip yaw housing -->
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00138667" ixy="0" ixz="0" iyy="0.00138667" iyz="0" izz="0.00138667"/>
    </inertial>
  </link>
  <!-- hip roll/pitch cross -->
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002025" ixy="0" ixz="0" iyy="0.002025" iyz="0" izz="0.002025"/>
    </inertial>
  </link>
  <!-- thigh (hip pitch), 0.28 m -->
  <link name="right_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0180208" ixy="0" ixz="0" iyy="0.0180208" iyz="0" izz="0.003375"/>
    </inertial>
  </link>
  <!-- shank (knee), 0.30 m -->
  <link name="right_shank_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0150258" ixy="0" ixz="0" iyy="0.0150258" iyz="0" izz="0.00155167"/>
    </inertial>
  </link>
  <!-- ankle cross -->
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <!-- foot (ankle roll) -->
  <link name="right_foot_link">
    <inertial>
      <origin xyz="0.03 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000365" ixy="0" ixz="0" iyy="0.002045" iyz="0" izz="0.00232"/>
    </inertial>
  </link>
  <!-- sole frame: on the ground, 0.045 m below the ankle (fixed) -->
  <link name="right_sole"/>
  <joint name="right_hip_yaw_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.065 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7576" upper="2.7576" effort="88" velocity="32"/>
  </joint>
  <joint name="right_hip_roll_joint" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.9671" upper="0.5236" effort="139" velocity="20"/>
  </joint>
  <joint name="right_hip_pitch_joint" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5307" upper="2.8798" effort="88" velocity="32"/>
  </joint>
  <joint name="right_knee_joint" type="revolute">
    <parent link="right_thigh_link"/>
    <child link="right_shank_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0873" upper="2.8798" effort="139" velocity="20"/>
  </joint>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <parent link="right_shank_link"/>
    <child link="right_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="0.5236" effort="50" velocity="37"/>
  </joint>
  <joint name="right_ankle_roll_joint" type="revolute">
    <parent link="right_ankle_pitch_link"/>
    <child link="right_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2618" upper="0.2618" effort="50" velocity="37"/>
  </joint>
  <joint name="right_sole_joint" type="fixed">
    <parent link="right_foot_link"/>
    <child link="right_sole"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
  </joint>
  <!-- torso with the head (waist yaw) -->
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <mass value="8.5"/>
      <inertia ixx="0.143083" ixy="0" ixz="0" iyy="0.120417" iyz="0" izz="0.0589333"/>
    </inertial>
  </link>
  <!-- top of the head (fixed) -->
  <link name="head_top"/>
  <joint name="waist_yaw_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6180" upper="2.6180" effort="88" velocity="32"/>
  </joint>
  <joint name="head_top_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="head_top"/>
    <origin xyz="0 0 0.55" rpy="0 0 0"/>
  </joint>
  <!-- left arm: shoulder pitch -->
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00042"/>
    </inertial>
  </link>
  <!-- shoulder roll -->
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <!-- upper arm (shoulder yaw), 0.18 m -->
  <link name="left_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0024" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <!-- forearm (elbow), 0.18 m -->
  <link name="left_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001745" ixy="0" ixz="0" iyy="0.001745" iyz="0" izz="0.00025"/>
    </inertial>
  </link>
  <!-- wrist and palm (wrist roll about the forearm) -->
  <link name="left_wrist_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000373333" ixy="0" ixz="0" iyy="0.000291667" iyz="0" izz="0.000291667"/>
    </inertial>
  </link>
  <!-- grasp point / fist: 0.08 m below the wrist (fixed) -->
  <link name="left_hand"/>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="left_shoulder_pitch_link"/>
    <origin xyz="0 0.15 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0892" upper="2.6704" effort="25" velocity="37"/>
  </joint>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5882" upper="2.2515" effort="25" velocity="37"/>
  </joint>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <parent link="left_shoulder_roll_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6180" upper="2.6180" effort="25" velocity="37"/>
  </joint>
  <joint name="left_elbow_joint" type="revolute">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="1.0472" effort="25" velocity="37"/>
  </joint>
  <joint name="left_wrist_roll_joint" type="revolute">
    <parent link="left_forearm_link"/>
    <child link="left_wrist_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9720" upper="1.9720" effort="25" velocity="37"/>
  </joint>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_wrist_link"/>
    <child link="left_hand"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <!-- left hand: thumb_0 -->
  <link name="left_hand_thumb_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_thumb_0_joint" type="revolute">
    <parent link="left_wrist_link"/>
    <child link="left_hand_thumb_0_link"/>
    <origin xyz="0.03 0.02 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="2" velocity="6"/>
  </joint>
  <!-- left hand: thumb_1 -->
  <link name="left_hand_thumb_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_thumb_1_joint" type="revolute">
    <parent link="left_hand_thumb_0_link"/>
    <child link="left_hand_thumb_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0000" upper="1.7453" effort="2" velocity="6"/>
    <mimic joint="left_hand_thumb_0_joint" multiplier="0.8" offset="0"/>
  </joint>
  <!-- left hand: index_0 -->
  <link name="left_hand_index_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_index_0_joint" type="revolute">
    <parent link="left_wrist_link"/>
    <child link="left_hand_index_0_link"/>
    <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="0.0000" effort="2" velocity="6"/>
  </joint>
  <!-- left hand: index_1 -->
  <link name="left_hand_index_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_index_1_joint" type="revolute">
    <parent link="left_hand_index_0_link"/>
    <child link="left_hand_index_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="left_hand_index_0_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- left hand: middle_0 -->
  <link name="left_hand_middle_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_middle_0_joint" type="revolute">
    <parent link="left_wrist_link"/>
    <child link="left_hand_middle_0_link"/>
    <origin xyz="-0.02 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="left_hand_index_0_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- left hand: middle_1 -->
  <link name="left_hand_middle_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="left_hand_middle_1_joint" type="revolute">
    <parent link="left_hand_middle_0_link"/>
    <child link="left_hand_middle_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="left_hand_index_0_joint" multiplier="1.1" offset="0"/>
  </joint>
  <!-- right arm: shoulder pitch -->
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00042"/>
    </inertial>
  </link>
  <!-- shoulder roll -->
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <!-- upper arm (shoulder yaw), 0.18 m -->
  <link name="right_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0024" ixy="0" ixz="0" iyy="0.0024" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <!-- forearm (elbow), 0.18 m -->
  <link name="right_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001745" ixy="0" ixz="0" iyy="0.001745" iyz="0" izz="0.00025"/>
    </inertial>
  </link>
  <!-- wrist and palm (wrist roll about the forearm) -->
  <link name="right_wrist_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000373333" ixy="0" ixz="0" iyy="0.000291667" iyz="0" izz="0.000291667"/>
    </inertial>
  </link>
  <!-- grasp point / fist: 0.08 m below the wrist (fixed) -->
  <link name="right_hand"/>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="right_shoulder_pitch_link"/>
    <origin xyz="0 -0.15 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0892" upper="2.6704" effort="25" velocity="37"/>
  </joint>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <origin xyz="0 -0.03 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.2515" upper="1.5882" effort="25" velocity="37"/>
  </joint>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <parent link="right_shoulder_roll_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6180" upper="2.6180" effort="25" velocity="37"/>
  </joint>
  <joint name="right_elbow_joint" type="revolute">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="1.0472" effort="25" velocity="37"/>
  </joint>
  <joint name="right_wrist_roll_joint" type="revolute">
    <parent link="right_forearm_link"/>
    <child link="right_wrist_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9720" upper="1.9720" effort="25" velocity="37"/>
  </joint>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_wrist_link"/>
    <child link="right_hand"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <!-- right hand: thumb_0 -->
  <link name="right_hand_thumb_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_thumb_0_joint" type="revolute">
    <parent link="right_wrist_link"/>
    <child link="right_hand_thumb_0_link"/>
    <origin xyz="0.03 -0.02 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0472" upper="1.0472" effort="2" velocity="6"/>
  </joint>
  <!-- right hand: thumb_1 -->
  <link name="right_hand_thumb_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_thumb_1_joint" type="revolute">
    <parent link="right_hand_thumb_0_link"/>
    <child link="right_hand_thumb_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0000" upper="1.7453" effort="2" velocity="6"/>
    <mimic joint="right_hand_thumb_0_joint" multiplier="0.8" offset="0"/>
  </joint>
  <!-- right hand: index_0 -->
  <link name="right_hand_index_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_index_0_joint" type="revolute">
    <parent link="right_wrist_link"/>
    <child link="right_hand_index_0_link"/>
    <origin xyz="0.02 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="0.0000" effort="2" velocity="6"/>
  </joint>
  <!-- right hand: index_1 -->
  <link name="right_hand_index_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_index_1_joint" type="revolute">
    <parent link="right_hand_index_0_link"/>
    <child link="right_hand_index_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="right_hand_index_0_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- right hand: middle_0 -->
  <link name="right_hand_middle_0_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_middle_0_joint" type="revolute">
    <parent link="right_wrist_link"/>
    <child link="right_hand_middle_0_link"/>
    <origin xyz="-0.02 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="right_hand_index_0_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- right hand: middle_1 -->
  <link name="right_hand_middle_1_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/>
    </inertial>
  </link>
  <joint name="right_hand_middle_1_joint" type="revolute">
    <parent link="right_hand_middle_0_link"/>
    <child link="right_hand_middle_1_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453" upper="0.0000" effort="2" velocity="6"/>
    <mimic joint="right_hand_index_0_joint" multiplier="1.1" offset="0"/>
  </joint>
</robot>
