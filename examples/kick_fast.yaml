# The harder kick (issue 14): the kick of examples/kick_paper.yaml (start and end postures free
# within the joint limits, rest conditions only: 301 variables) with the swing foot struck
# through the ball at 1 m/s forward at mid-duration (twice kick.yaml's 0.5 m/s), beside the
# support foot (x = 0 in the support sole's frame) and 2 cm above the ground, the kicking sole
# kept above the ground all along, a shorter duration range (0.5-2 s) and self-collision rows
# between the legs (the pairs of examples/kick_selfcollide.yaml): the swing foot passes the
# support ankle at speed. The start posture below is the initial guess of both ends, the left
# leg rolled out (hip and ankle roll 0.25 rad) so that the guess's swing passes clear of the
# support leg. The fixed-posture variant (kick.yaml's ends) does not converge with these rows:
# docs/reproduction.md, Table II.
robot:
  urdf: ../models/hrp2_like.urdf
  root: r_sole              # support link fixed to the ground (the paper: the right foot)

spline:
  order: 5                  # K = 5 (quartic), as in the paper
  control_points: 14        # 14 per joint -> 10 knot spans
  knots: uniform

duration: {min: 0.5, max: 2.0, initial: 1.0}   # s: a fast kick

boundary:
  rest_at_start: true       # zero velocity and acceleration at t = 0 and t = T
  rest_at_end: true
  fix_start_posture: false    # both postures optimised (the paper's 301 variables)
  end_at_start_posture: false
  # The initial guess of both ends: single support on the right foot, knees bent, the left leg
  # rolled out (kick_paper.yaml: 0.10 and -0.10).
  start_posture:
    RLEG_JOINT1: 0.10
    RLEG_JOINT2: -0.40
    RLEG_JOINT3: 0.80
    RLEG_JOINT4: -0.40
    RLEG_JOINT5: -0.10
    LLEG_JOINT1: 0.25
    LLEG_JOINT2: -0.40
    LLEG_JOINT3: 0.80
    LLEG_JOINT4: -0.40
    LLEG_JOINT5: -0.25
    RARM_JOINT0: -0.40
    RARM_JOINT3: -1.20
    LARM_JOINT3: -0.30

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}             # URDF effort limits
  torque_change:                           # the ankle's compliance: bounded torque variation
    joints: [RLEG_JOINT4, RLEG_JOINT5]
    max: 600.0                             # N m / s
  contact:
    frame: r_sole
    friction: 0.7
    min_normal_force: 50.0                 # N
    zmp_x: [-0.08, 0.12]                   # support polygon in the sole frame, m
    zmp_y: [-0.06, 0.06]
  hold_pose:
    - frame: r_hand
      position_tolerance: 0.005            # m
      orientation_tolerance: 0.02
  frame_box:
    - frame: l_sole
      min: [-0.6, -0.6, 0.0]               # the kicking foot stays above the ground
      max: [0.6, 0.6, 0.5]
  at_instants:
    - frame: l_sole
      at: 0.5                              # mid-duration: the impact
      velocity: [1.0, free, free]          # m/s forward (tolerance 1e-3 m/s)
    - frame: l_sole
      at: 0.5                              # the ball: beside the support foot, 2 cm up
      position: [0.0, free, 0.02]          # m, support sole frame; y free
      tolerance: 0.005                     # m

objective:
  type: torque_change_squared              # integral of the sum of squared torque changes

evaluation:
  method: taylor
  order: 10
  remainder: rigorous

solver:
  max_outer_iterations: 60
  max_inner_iterations: 15               # inexact inner solves: multipliers do the work
  constraint_tolerance: 1.0e-3           # scaled; inside the 2e-3 safety margin of every limit
  time_limit: 600

certification:
  order: 10
  max_depth: 6

collisions:
  # The legs' lower parts, in their link frames (the model has no <collision> primitives): each
  # foot a capsule heel to toe 3 cm above the sole (the ankle frame is 0.105 m above it), each
  # shin a capsule over its lower two thirds, to the ankle. Covering spheres at most 2 cm larger
  # than the capsule: 3 per foot, 4 per shin.
  max_excess: 0.02
  geometry:
    - link: LLEG_LINK5
      capsules: [{a: [-0.06, 0, -0.075], b: [0.10, 0, -0.075], radius: 0.03}]
    - link: RLEG_LINK5
      capsules: [{a: [-0.06, 0, -0.075], b: [0.10, 0, -0.075], radius: 0.03}]
    - link: LLEG_LINK3
      capsules: [{a: [0, 0, -0.10], b: [0, 0, -0.30], radius: 0.035}]
    - link: RLEG_LINK3
      capsules: [{a: [0, 0, -0.10], b: [0, 0, -0.30], radius: 0.035}]
  clearance: 0.01
  pairs:
    - {a: LLEG_LINK5, b: RLEG_LINK5}   # swing foot - support foot
    - {a: LLEG_LINK5, b: RLEG_LINK3}   # swing foot - support shin and ankle
    - {a: LLEG_LINK3, b: RLEG_LINK3}   # swing shin - support shin
