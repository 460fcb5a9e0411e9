# A step (issue 12, docs/method.md section 7) on the HRP-2-like model, rooted at the right sole:
# double support (the weight over the right foot), then single support on the right foot while the left foot swings forward
# (clearing the ground by 3-7 cm at mid-swing), then double support with the left foot landed
# 17 cm ahead. The left sole is an extra planar contact with two windows: held where it starts
# until lift-off at 0.3 T, held at its touch-down pose from 0.7 T on. Both feet's wrenches are
# certified in their friction cones, above their minimum normal forces and with their centres of
# pressure in their soles, while in contact.
# It plans and certifies in one run from standing still (docs/method.md, section 7):
#   sipline plan examples/step.yaml --out out/step
# It is also the step's problem for the grid-versus-certified comparison
# (tools/grid_vs_certified.py).
robot:
  urdf: ../models/hrp2_like.urdf
  root: r_sole

spline:
  order: 5
  control_points: 14        # 10 knot spans: knots at tenths of T
  knots: uniform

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
  frame_box:
    - frame: l_sole                        # the swing foot never goes below the ground
      min: [-0.6, -0.6, -0.003]
      max: [0.6, 0.6, 0.5]
  at_instants:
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
    position_tolerance: 0.005              # m
    orientation_tolerance: 0.02
  - frame: l_sole                          # double support from touch-down on
    window: [0.7, 1]
    target: {position: [0.17, 0.12, 0.0], rpy: [0.0, 0.0, 0.0]}   # landed 17 cm ahead
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.005
    orientation_tolerance: 0.02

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
