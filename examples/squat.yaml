# A squat in double support (issue 12, docs/method.md section 7) on the HRP-2-like model:
# rooted at the right sole, the left sole is an extra planar contact held where it starts for the
# whole motion (window [0, 1]); the pelvis (BODY) goes down by 10-14 cm at mid-duration and back
# up, the hands free. Each foot's wrench is certified inside its friction cone, above its minimum
# normal force and with its centre of pressure at least 1 cm inside its sole, each sole's moment
# about its normal within what friction on the rigid sole can give (torsion); the left sole's pose
# is certified held within 0.5 mm and 0.002 rad, so that the motion stands in MuJoCo without
# sliding a foot (docs/simulate.md: sole slip 0.65 mm, against 1.95 mm at the 5 mm tolerance).
robot:
  urdf: ../models/hrp2_like.urdf
  root: r_sole

spline:
  order: 5
  control_points: 10        # 6 knot spans
  knots: uniform

duration: {min: 1.0, max: 4.0, initial: 2.0}   # s

boundary:
  rest_at_start: true
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: true
  # Both feet flat, side by side (the model's hip width), knees slightly bent.
  start_posture:
    RLEG_JOINT2: -0.30
    RLEG_JOINT3: 0.60
    RLEG_JOINT4: -0.30
    LLEG_JOINT2: -0.30
    LLEG_JOINT3: 0.60
    LLEG_JOINT4: -0.30
    RARM_JOINT3: -0.30
    LARM_JOINT3: -0.30

# The seed: the same knee bend on both legs at mid-duration (hip and ankle pitch -a, knee 2a keep
# the trunk upright and both soles flat, 13 cm lower). Only the initial guess: nothing holds the
# motion to it.
initial_guess:
  postures:
    - at: 0.5
      posture:
        RLEG_JOINT2: -0.74
        RLEG_JOINT3: 1.48
        RLEG_JOINT4: -0.74
        LLEG_JOINT2: -0.74
        LLEG_JOINT3: 1.48
        LLEG_JOINT4: -0.74
        RARM_JOINT3: -0.30
        LARM_JOINT3: -0.30

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  contact:                                 # the right sole (the root)
    frame: r_sole
    friction: 0.7
    min_normal_force: 50.0                 # N
    zmp_x: [-0.08, 0.12]                   # m, sole frame
    zmp_y: [-0.06, 0.06]
    cop_margin: 0.01                       # m: the CoP 1 cm inside the sole
    torsion: true                          # the moment about the normal (rows torsion.k)
  at_instants:
    - frame: BODY
      at: 0.5
      position: [free, free, 0.558]        # 12 cm below its start height (0.678 m) ...
      tolerance: 0.02                      # ... +- 2 cm: lowered by at least 10 cm

contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar:
      polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]   # m, sole frame
      mu: 0.7
      cop_margin: 0.01                     # m
      torsion: true
    min_normal_force: 50.0                 # N
    position_tolerance: 0.0005             # m: MuJoCo's ground does not let a loaded foot move
    orientation_tolerance: 0.002

objective:
  type: torque_change_squared
  contact_wrench_weight: 1.0               # the closed chain's internal force: split the weight

evaluation:
  method: taylor
  order: 10
  remainder: rigorous

solver:
  max_outer_iterations: 40
  max_inner_iterations: 15
  constraint_tolerance: 1.0e-3
  time_limit: 600

certification:
  order: 10
  max_depth: 6
