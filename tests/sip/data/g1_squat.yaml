# tests/sip: a squat in double support on the G1-like biped (models/g1_like.urdf: 35 kg, a waist
# yaw, 5-joint arms, hands with mimic finger joints at their limit 0 in the start posture), with
# the default solver settings (no `solver:` section): rooted at the right sole, the left sole an
# extra planar contact held all along, the pelvis 12 cm lower at mid-duration (bench/zoo's
# g1_squat family, examples/squat.yaml on this model).
robot:
  urdf: ../../../models/g1_like.urdf
  root: right_sole

spline: {order: 5, control_points: 10}
duration: {min: 1.0, max: 4.0, initial: 2.0}

boundary:
  # Both feet flat side by side (the hip width, 0.13 m), knees bent 0.46 rad, elbows bent.
  start_posture:
    left_hip_pitch_joint: -0.23
    left_knee_joint: 0.46
    left_ankle_pitch_joint: -0.23
    right_hip_pitch_joint: -0.23
    right_knee_joint: 0.46
    right_ankle_pitch_joint: -0.23
    left_elbow_joint: -0.30
    right_elbow_joint: -0.30

# The seed: the same bend on both legs, 12 cm lower (hip and ankle -b, knee 2b, cos b = 1 -
# (0.725 - z) / 0.58). Only the initial guess.
initial_guess:
  postures:
    - at: 0.5
      posture:
        left_hip_pitch_joint: -0.6970
        left_knee_joint: 1.3940
        left_ankle_pitch_joint: -0.6970
        right_hip_pitch_joint: -0.6970
        right_knee_joint: 1.3940
        right_ankle_pitch_joint: -0.6970
        left_elbow_joint: -0.30
        right_elbow_joint: -0.30

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  contact:                                 # the right sole (the root)
    frame: right_sole
    friction: 0.7
    min_normal_force: 30.0                 # N
    zmp_x: [-0.07, 0.13]                   # m, sole frame (the foot: 0.20 x 0.08 m)
    zmp_y: [-0.04, 0.04]
  at_instants:
    - frame: pelvis
      at: 0.5
      position: [free, free, 0.5897]       # 12 cm below its start height (0.7097 m) ...
      tolerance: 0.02                      # ... +- 2 cm

contacts:
  - frame: left_sole
    window: [0, 1]
    target: window_start
    planar:
      polygon: [[-0.07, -0.04], [0.13, -0.04], [0.13, 0.04], [-0.07, 0.04]]
      mu: 0.7
    min_normal_force: 30.0
    position_tolerance: 0.005
    orientation_tolerance: 0.02

objective:
  type: torque_change_squared
  contact_wrench_weight: 1.0

evaluation: {method: taylor, order: 10, remainder: rigorous}
certification: {order: 10, max_depth: 6}
