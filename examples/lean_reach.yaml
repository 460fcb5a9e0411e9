# Leaning on a table to reach across it (issue 12, docs/method.md section 7) on the HRP-2-like
# model: both feet down (rooted at the right sole, the left sole an extra planar contact where it
# starts, window [0, 1]), the left fist pressed on a table 0.80 m high, 0.45 m ahead (a planar
# contact held there all along, its CoP in a 6 x 6 cm square), while the right hand reaches a
# point 1.20 m ahead at 0.85 m height at mid-duration and comes back.
#
# Beyond the standing reach: standing on the same two feet without the table, the farthest the
# right hand gets at that height and y is 1.165 m ahead (a static bound: the reach maximised over
# all postures within the joint limits with the centre of mass above the feet, x <= 0.12 m, from
# eleven starts), and the same problem without the hand contact does not plan
# (docs/method.md section 7, "The lean"). With the table the fist carries the lean: the centre of
# mass goes ahead of the toes.
robot:
  urdf: ../models/hrp2_like.urdf
  root: r_sole

spline:
  order: 5
  control_points: 10        # 6 knot spans
  knots: uniform

duration: {min: 1.0, max: 4.0, initial: 3.0}   # s

boundary:
  rest_at_start: true
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: true
  # The squat's stance, the left arm forward and down onto the table (shoulder, elbow and wrist
  # pitch adding up to 0: the fist's frame upright, z up, the table's normal).
  start_posture:
    RLEG_JOINT2: -0.30
    RLEG_JOINT3: 0.60
    RLEG_JOINT4: -0.30
    LLEG_JOINT2: -0.30
    LLEG_JOINT3: 0.60
    LLEG_JOINT4: -0.30
    RARM_JOINT3: -0.30
    LARM_JOINT0: -0.73089
    LARM_JOINT3: -0.60473
    LARM_JOINT5: 1.33561

# The seed at mid-duration: a posture with the right hand on the target, the fist where it is and
# both soles flat (found by a static least-change fit). Only the initial guess.
initial_guess:
  postures:
    - at: 0.5
      posture:
        CHEST_JOINT0: 0.7853
        CHEST_JOINT1: -0.0872
        LARM_JOINT0: -0.3734
        LARM_JOINT1: 0.2837
        LARM_JOINT2: -0.7787
        LARM_JOINT3: -1.6999
        LARM_JOINT4: 0.5261
        LARM_JOINT5: 1.4628
        LLEG_JOINT1: 0.0802
        LLEG_JOINT2: -0.1993
        LLEG_JOINT3: 0.4115
        LLEG_JOINT4: -0.5739
        LLEG_JOINT5: -0.0802
        RARM_JOINT0: -0.9363
        RARM_JOINT1: -0.8609
        RARM_JOINT2: -0.2143
        RARM_JOINT3: -0.5326
        RARM_JOINT4: -0.0089
        RARM_JOINT5: -0.0542
        RLEG_JOINT1: 0.0802
        RLEG_JOINT2: -0.1881
        RLEG_JOINT3: 0.4006
        RLEG_JOINT4: -0.5743
        RLEG_JOINT5: -0.0802

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  contact:                                 # the right sole (the root)
    frame: r_sole
    friction: 0.7
    min_normal_force: 50.0                 # N
    zmp_x: [-0.08, 0.12]                   # m, sole frame
    zmp_y: [-0.06, 0.06]
  at_instants:
    - frame: r_hand
      at: 0.5
      position: [1.20, -0.19, 0.85]        # m: 1.20 m ahead, beyond the standing reach (1.165 m)
      tolerance: 0.02                      # certified within 2 cm: at least 1.18 m ahead

contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar:
      polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]   # m, sole frame
      mu: 0.7
    min_normal_force: 50.0                 # N
    position_tolerance: 0.005              # m
    orientation_tolerance: 0.02
  - frame: l_hand                          # the fist on the table, all along
    window: [0, 1]
    target: {position: [0.45, 0.31, 0.80], rpy: [0.0, 0.0, 0.0]}   # the table top, 0.80 m high
    planar:
      polygon: [[-0.03, -0.03], [0.03, -0.03], [0.03, 0.03], [-0.03, 0.03]]   # m, the fist
      mu: 0.6
    min_normal_force: 20.0                 # N: it leans all along
    position_tolerance: 0.005
    orientation_tolerance: 0.02

objective:
  type: torque_change_squared
  contact_wrench_weight: 1.0               # the closed chains' internal forces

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
