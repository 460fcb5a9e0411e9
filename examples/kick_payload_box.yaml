# The kick of examples/kick_payload.yaml (the ball in the right hand weighs 0.1-1.0 kg), robust
# to where the hand holds it too: the ball's centre is anywhere in a 6 x 6 x 8 cm box of the hand's
# frame around the grasp point (`offset` as a box, docs/method.md section 9). The rows are
# quadratic in the offset, so the certificate proves every torque, torque-change, normal-force and
# ZMP row over the whole box with Taylor models in (t, offset) at each end of the mass range, and
# the friction cone at the box's corners (convex in the wrench). It plans for the nominal ball
# (0.55 kg at the box's centre, `plan: nominal`): none of the payload's rows binds on this kick,
# and `plan: corners` would add the payload's rows at the 16 corners of the mass range and the box.
# The certificate at the end is the box's either way.
robot:
  urdf: ../models/hrp2_like.urdf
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
      min: [-0.6, -0.6, -0.002]            # the kicking foot stays above the ground
      max: [0.6, 0.6, 0.5]
  at_instants:
    - frame: l_sole
      at: 0.5                              # mid-duration: the impact
      velocity: [0.5, free, free]          # m/s forward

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

uncertain:
  payload:
    - frame: r_hand                        # the grasp point
      mass: [0.1, 1.0]                     # kg; nominal: the midpoint
      offset: [[-0.03, 0.03], [-0.03, 0.03], [-0.08, 0.0]]   # m in the hand's frame; nominal: the centre
  plan: nominal
