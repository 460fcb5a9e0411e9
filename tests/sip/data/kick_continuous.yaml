# tests/sip: examples/kick.yaml without the kick itself (no instant constraint at mid-duration),
# so that a small hand-made motion near the standing posture is feasible. Every continuous
# constraint of the paper's task is kept: torque, torque change, friction, ZMP, held hand pose,
# the kicking foot above the ground.
robot:
  urdf: ../../../models/hrp2_like.urdf
  root: r_sole              # support link fixed to the ground (the paper: the right foot)

spline:
  order: 5                  # K = 5 (quartic), as in the paper
  control_points: 14        # 14 per joint -> 10 knot spans
  knots: uniform

duration: {min: 0.8, max: 3.0, initial: 1.6}   # s

boundary:
  rest_at_start: true       # zero velocity and acceleration at t = 0 and t = T
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: true
  # Single support on the right foot: weight shifted over it (hip/ankle roll), knees bent.
  start_posture:
    RLEG_JOINT1: 0.10
    RLEG_JOINT2: -0.40
    RLEG_JOINT3: 0.80
    RLEG_JOINT4: -0.40
    RLEG_JOINT5: -0.10
    LLEG_JOINT1: 0.10
    LLEG_JOINT2: -0.40
    LLEG_JOINT3: 0.80
    LLEG_JOINT4: -0.40
    LLEG_JOINT5: -0.10
    RARM_JOINT0: -0.40
    RARM_JOINT3: -1.20
    LARM_JOINT3: -0.30

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}             # URDF effort limits
  torque_change:                           # the ankle's compliance: bounded torque variation
    joints: [RLEG_JOINT4, RLEG_JOINT5]
    max: 600.0                             # N m / s
  power_limits:                            # the knees' and the supporting hip's actuators
    joints: [RLEG_JOINT2, RLEG_JOINT3, LLEG_JOINT3]
    max: 800.0                             # W
  contact:
    frame: r_sole
    friction: 0.7
    min_normal_force: 50.0                 # N
    zmp_x: [-0.08, 0.12]                   # support polygon in the sole frame, m
    zmp_y: [-0.06, 0.06]
    torsion: true                          # the moment about the normal (rows torsion.k)
  hold_pose:
    - frame: r_hand
      position_tolerance: 0.005            # m
      orientation_tolerance: 0.02
  frame_box:
    - frame: l_sole
      min: [-0.6, -0.6, -0.002]            # the kicking foot stays above the ground
      max: [0.6, 0.6, 0.5]

objective:
  type: torque_change_squared              # integral of the sum of squared torque changes

evaluation:
  method: taylor
  order: 10
  remainder: rigorous

solver:
  max_outer_iterations: 25
  max_inner_iterations: 40
  constraint_tolerance: 1.0e-4
  time_limit: 600

certification:
  order: 10
  max_depth: 6
