# A walk of four steps on the HRP-2-like model with a free base (docs/method.md, section 7, "A
# free base"): the pelvis floats, and the feet are `support` contacts, each window a stance.
# Left, right, left, right: each step lifts a foot, swings it 2-6 cm above the ground and lands it
# 10 cm further on, ending with the feet side by side 30 cm ahead of where they started. In
# double support the load passes from the foot about to lift to the one that landed (the
# transfer ramp); in single support the stance foot carries all of it. Every foot's wrench is
# certified in its friction cone, above its minimum normal force and with its centre of pressure
# in its sole, and every held foot within 3 mm and 0.005 rad of its footprint while it is down.
#   sipline plan examples/walk.yaml --out out/walk
# Certified with the default solver settings: 2375 of 2375 entries proven, 54 s CPU (71 s wall on
# 2 shared cores; docs/reproduction.md, "A walk on a free base").
# The timeline, 36 knot spans (h = T / 36): double support [0, 4h], left swing to 8h, double
# support to 12h, right swing to 16h, double support to 20h, left swing to 24h, double support to
# 28h, right swing to 32h, double support to the end. The spline is cubic (order 4): a cubic
# B-spline basis function spans exactly 4 knot spans, so a swing of 4 spans can rise and fall
# while both neighbouring stances stay flat (with order 5 every basis function reaches into a
# stance, and the swing sole dipped below the ground next to its lift-off: 2373 of 2375 proven).
robot:
  urdf: ../models/hrp2_like.urdf
  free_base: BODY                  # the pelvis; the world frame is the right sole at the start

spline:
  order: 4
  control_points: 39        # 36 knot spans
  knots: uniform

duration: {min: 4.0, max: 10.0, initial: 7.0}   # s

boundary:
  rest_at_start: true
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: false      # the end posture (30 cm ahead) is optimised
  start_posture:                   # both feet flat side by side, knees slightly bent
    RLEG_JOINT2: -0.30
    RLEG_JOINT3: 0.60
    RLEG_JOINT4: -0.30
    LLEG_JOINT2: -0.30
    LLEG_JOINT3: 0.60
    LLEG_JOINT4: -0.30
    RARM_JOINT3: -0.30
    LARM_JOINT3: -0.30

# The seed: postures from a least-squares inverse kinematics of the footprints (the stance soles
# on their targets, a swing sole 5 cm up half-way, the pelvis at 0.64 m over the stance foot or
# between the feet), one at every touch-down and lift-off too, so that the blend between them
# keeps the feet down in double support; the base's coordinates follow from the stance sole's
# target.
initial_guess:
  postures:
    - at: 0.1111111111
      posture: {LLEG_JOINT1: 0.056, LLEG_JOINT2: -0.459, LLEG_JOINT3: 0.918, LLEG_JOINT4: -0.459, LLEG_JOINT5: -0.056, RLEG_JOINT1: 0.056, RLEG_JOINT2: -0.459, RLEG_JOINT3: 0.918, RLEG_JOINT4: -0.459, RLEG_JOINT5: -0.056, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.1666666667
      posture: {LLEG_JOINT1: 0.122, LLEG_JOINT2: -0.705, LLEG_JOINT3: 1.208, LLEG_JOINT4: -0.502, LLEG_JOINT5: -0.122, RLEG_JOINT1: 0.111, RLEG_JOINT2: -0.448, RLEG_JOINT3: 0.895, RLEG_JOINT4: -0.448, RLEG_JOINT5: -0.111, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.2222222222
      posture: {LLEG_JOINT2: -0.546, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.361, RLEG_JOINT2: -0.361, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.546, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.3333333333
      posture: {LLEG_JOINT2: -0.546, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.361, RLEG_JOINT2: -0.361, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.546, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.3888888889
      posture: {LLEG_JOINT1: -0.111, LLEG_JOINT2: -0.447, LLEG_JOINT3: 0.895, LLEG_JOINT4: -0.448, LLEG_JOINT5: 0.111, RLEG_JOINT1: -0.122, RLEG_JOINT2: -0.611, RLEG_JOINT3: 1.223, RLEG_JOINT4: -0.611, RLEG_JOINT5: 0.122, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.4444444444
      posture: {LLEG_JOINT2: -0.361, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.546, RLEG_JOINT2: -0.546, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.361, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.5555555556
      posture: {LLEG_JOINT2: -0.361, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.546, RLEG_JOINT2: -0.546, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.361, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.6111111111
      posture: {LLEG_JOINT1: 0.122, LLEG_JOINT2: -0.611, LLEG_JOINT3: 1.223, LLEG_JOINT4: -0.611, LLEG_JOINT5: -0.122, RLEG_JOINT1: 0.111, RLEG_JOINT2: -0.447, RLEG_JOINT3: 0.895, RLEG_JOINT4: -0.448, RLEG_JOINT5: -0.111, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.6666666667
      posture: {LLEG_JOINT2: -0.546, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.361, RLEG_JOINT2: -0.361, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.546, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.7777777778
      posture: {LLEG_JOINT2: -0.546, LLEG_JOINT3: 0.907, LLEG_JOINT4: -0.361, RLEG_JOINT2: -0.361, RLEG_JOINT3: 0.907, RLEG_JOINT4: -0.546, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.8333333333
      posture: {LLEG_JOINT1: -0.111, LLEG_JOINT2: -0.448, LLEG_JOINT3: 0.895, LLEG_JOINT4: -0.448, LLEG_JOINT5: 0.111, RLEG_JOINT1: -0.122, RLEG_JOINT2: -0.503, RLEG_JOINT3: 1.208, RLEG_JOINT4: -0.705, RLEG_JOINT5: 0.122, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 0.8888888889
      posture: {LLEG_JOINT2: -0.462, LLEG_JOINT3: 0.924, LLEG_JOINT4: -0.462, RLEG_JOINT2: -0.462, RLEG_JOINT3: 0.924, RLEG_JOINT4: -0.462, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}
    - at: 1
      posture: {LLEG_JOINT2: -0.462, LLEG_JOINT3: 0.924, LLEG_JOINT4: -0.462, RLEG_JOINT2: -0.462, RLEG_JOINT3: 0.924, RLEG_JOINT4: -0.462, LARM_JOINT3: -0.3, RARM_JOINT3: -0.3}

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  frame_box:                       # no sole more than 5 mm below the ground
    - {frame: l_sole, min: [-1, -1, -0.005], max: [1, 1, 0.5]}
    - {frame: r_sole, min: [-1, -1, -0.005], max: [1, 1, 0.5]}
  at_instants:                     # each swing sole 4 cm +- 2 cm up half-way
    - {frame: l_sole, at: 0.1666666667, position: [free, free, 0.04], tolerance: 0.02}
    - {frame: r_sole, at: 0.3888888889, position: [free, free, 0.04], tolerance: 0.02}
    - {frame: l_sole, at: 0.6111111111, position: [free, free, 0.04], tolerance: 0.02}
    - {frame: r_sole, at: 0.8333333333, position: [free, free, 0.04], tolerance: 0.02}

contacts:                          # position [m] and rpy [rad] of each footprint, world frame
  - frame: r_sole
    window: [0, 0.3333333333]
    target: window_start
    support: true
    planar: &sole
      polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]   # m, sole frame
      mu: 0.7
    min_normal_force: 20.0           # N, on the normalised wrench (ramped in double support)
    position_tolerance: 0.003        # m
    orientation_tolerance: 0.005
  - frame: l_sole
    window: [0, 0.1111111111]
    target: window_start
    support: true
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.003
    orientation_tolerance: 0.005
  - frame: l_sole
    window: [0.2222222222, 0.5555555556]
    target: {position: [0.10, 0.12, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: true
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.003
    orientation_tolerance: 0.005
  - frame: r_sole
    window: [0.4444444444, 0.7777777778]
    target: {position: [0.20, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: true
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.003
    orientation_tolerance: 0.005
  - frame: l_sole
    window: [0.6666666667, 1]
    target: {position: [0.30, 0.12, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: true
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.003
    orientation_tolerance: 0.005
  - frame: r_sole
    window: [0.8888888889, 1]
    target: {position: [0.30, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: true
    planar: *sole
    min_normal_force: 20.0
    position_tolerance: 0.003
    orientation_tolerance: 0.005

objective:
  type: torque_change_squared
  contact_wrench_weight: 100.0
