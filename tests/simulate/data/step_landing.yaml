# tests/simulate: the step of examples/step.yaml with a landing MuJoCo's soft contacts can follow
# (issue 33: the certified step stands in simulation with every sole slipping at most 1 mm and
# every joint tracking within 1e-2 rad; docs/simulate.md, "A step that lands"). The same motion
# problem (the HRP-2-like model rooted at the right sole, the left sole held where it starts until
# lift-off at 0.3 T and at its target 17 cm ahead from touch-down at 0.7 T), with:
# - three knots after touch-down (0.72, 0.74, 0.76): the landing window's wrench envelope s_c,
#   0 at 0.7 T and 1 four knot spans later (docs/method.md, section 7), rises to 1 by 0.8 T
#   instead of staying below it to T: the planned normal force on the landing foot is 330 N at
#   0.74 T, where the same rows on uniform knots plan 9 N at 0.8 T; a foot the plan loads is
#   pressed down by the feedforward and stays on the ground instead of bouncing;
# - the swing foot's touch-down rows: clear of the ground at 0.4 T and 0.6 T, at rest at lift-off
#   and touch-down, above its spot and coming straight down at 0.65 T, its corners (robot.frames)
#   above the ground, the root's CoP 2 cm inside its sole;
# - held soles within 1 mm / 0.005 rad until lift-off and 0.5 mm / 0.002 rad after touch-down.
#   sipline plan tests/simulate/data/step_landing.yaml --out out/step-landing
#   sipline simulate out/step-landing
robot:
  urdf: ../../../models/hrp2_like.urdf
  root: r_sole
  frames:                                  # the left sole's corners
    - {name: l_sole_fl, parent: l_sole, xyz: [0.12, 0.06, 0.0]}
    - {name: l_sole_fr, parent: l_sole, xyz: [0.12, -0.06, 0.0]}
    - {name: l_sole_bl, parent: l_sole, xyz: [-0.08, 0.06, 0.0]}
    - {name: l_sole_br, parent: l_sole, xyz: [-0.08, -0.06, 0.0]}

spline:
  order: 5
  control_points: 17        # 12 knot spans: tenths of T, and 0.72, 0.74, 0.76 after touch-down
  knots: [0, 0, 0, 0, 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.72, 0.74, 0.76, 0.8, 0.9, 1, 1, 1, 1, 1]

duration: {min: 1.0, max: 4.0, initial: 2.5}   # s

boundary:
  rest_at_start: true
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: false   # the end posture (left foot ahead) is optimised
  # Both feet flat side by side, the weight already over the right foot (both legs rolled
  # 0.1 rad: a parallelogram, the left sole still flat where it is), knees slightly bent.
  start_posture:
    RLEG_JOINT1: 0.10
    RLEG_JOINT2: -0.30
    RLEG_JOINT3: 0.60
    RLEG_JOINT4: -0.30
    RLEG_JOINT5: -0.10
    LLEG_JOINT1: 0.10
    LLEG_JOINT2: -0.30
    LLEG_JOINT3: 0.60
    LLEG_JOINT4: -0.30
    LLEG_JOINT5: -0.10
    RARM_JOINT3: -0.30
    LARM_JOINT3: -0.30

# The seed: the left leg lifted at mid-swing, and from touch-down on both feet flat with the
# pelvis between them (two-link inverse kinematics of the 0.3 m thigh and shank, 55 cm from hip
# to ankle), the legs still rolled 0.1 rad (the rolls of both legs keep the soles' relative pose).
initial_guess:
  postures:
    - at: 0.5
      posture:
        RLEG_JOINT1: 0.10
        RLEG_JOINT2: -0.30
        RLEG_JOINT3: 0.60
        RLEG_JOINT4: -0.30
        RLEG_JOINT5: -0.10
        LLEG_JOINT1: 0.10
        LLEG_JOINT2: -0.60
        LLEG_JOINT3: 1.00
        LLEG_JOINT4: -0.40
        LLEG_JOINT5: -0.10
        RARM_JOINT3: -0.30
        LARM_JOINT3: -0.30
    - at: 0.7
      posture: &landed
        RLEG_JOINT1: 0.10
        RLEG_JOINT2: -0.230
        RLEG_JOINT3: 0.767
        RLEG_JOINT4: -0.537
        RLEG_JOINT5: -0.10
        LLEG_JOINT1: 0.10
        LLEG_JOINT2: -0.537
        LLEG_JOINT3: 0.767
        LLEG_JOINT4: -0.230
        LLEG_JOINT5: -0.10
        RARM_JOINT3: -0.30
        LARM_JOINT3: -0.30
    - at: 1
      posture: *landed

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  contact:                                 # the right sole (the root), in contact all along
    frame: r_sole
    friction: 0.7
    min_normal_force: 50.0                 # N
    zmp_x: [-0.08, 0.12]                   # m, sole frame
    zmp_y: [-0.06, 0.06]
    cop_margin: 0.02                       # m, the CoP this far inside the sole
  frame_box:
    - frame: l_sole                        # the swing foot never goes below the ground
      min: [-0.6, -0.6, -0.003]
      max: [0.6, 0.6, 0.5]
    - frame: l_sole_fl
      min: [-0.6, -0.6, -0.001]
      max: [0.6, 0.6, 0.5]
    - frame: l_sole_fr
      min: [-0.6, -0.6, -0.001]
      max: [0.6, 0.6, 0.5]
    - frame: l_sole_bl
      min: [-0.6, -0.6, -0.001]
      max: [0.6, 0.6, 0.5]
    - frame: l_sole_br
      min: [-0.6, -0.6, -0.001]
      max: [0.6, 0.6, 0.5]
  at_instants:
    - frame: l_sole
      at: 0.3                              # lift-off
      velocity: [0.0, 0.0, 0.0]
      tolerance: 0.005
    - frame: l_sole
      at: 0.4                              # after lift-off
      position: [free, free, 0.02]
      tolerance: 0.01
    - frame: l_sole
      at: 0.6                              # before touch-down
      position: [free, free, 0.02]
      tolerance: 0.01
    - frame: l_sole
      at: 0.65                             # above the landing spot
      position: [0.17, 0.12, free]
      tolerance: 0.001
    - frame: l_sole
      at: 0.65                             # coming straight down
      velocity: [0.0, 0.0, free]
      tolerance: 0.005
    - frame: l_sole
      at: 0.7                              # touch-down
      velocity: [0.0, 0.0, 0.0]
      tolerance: 0.005
    - frame: l_sole
      at: 0.5                              # mid-swing
      position: [free, free, 0.05]         # 5 cm above the ground ...
      tolerance: 0.02                      # ... +- 2 cm: clears it by at least 3 cm

contacts:
  - frame: l_sole                          # double support until lift-off
    window: [0, 0.3]
    target: window_start
    planar: &sole
      polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]   # m, sole frame
      mu: 0.7
    min_normal_force: 20.0                 # N, ramped to 0 at lift-off
    position_tolerance: 0.001              # m
    orientation_tolerance: 0.005
  - frame: l_sole                          # double support from touch-down on
    window: [0.7, 1]
    target: {position: [0.17, 0.12, 0.0], rpy: [0.0, 0.0, 0.0]}   # landed 17 cm ahead
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.0005
    orientation_tolerance: 0.002

objective:
  type: torque_change_squared
  # The feet's wrenches at 3 % of the objective: at weight 1 they were 0.02 % of it, the
  # internal force between the feet in double support all but free (12 outer iterations from
  # standing still at weight 1, 5 at 100; docs/reproduction.md, "The step").
  contact_wrench_weight: 100.0

evaluation:
  method: taylor
  order: 10
  remainder: rigorous

solver:
  max_outer_iterations: 40
  max_inner_iterations: 15
  constraint_tolerance: 1.0e-3
  time_limit: 900

certification:
  order: 10
  max_depth: 6
