# tests/sip: the double-support squat of examples/squat.yaml on a free base (robot.free_base,
# docs/method.md section 7, "A free base"): both soles are supports held where they start, the
# right one carries what the motion needs beyond the left's free wrench; the pelvis 12 +- 2 cm
# down at T/2. Plans and certifies with the default solver settings (sip.cli.plan_free_base_squat).
robot:
  urdf: ../../../models/hrp2_like.urdf
  free_base: BODY
spline: {order: 5, control_points: 10, knots: uniform}
duration: {min: 1.0, max: 4.0, initial: 2.0}
boundary:
  rest_at_start: true
  rest_at_end: true
  fix_start_posture: true
  end_at_start_posture: true
  start_posture: {RLEG_JOINT2: -0.30, RLEG_JOINT3: 0.60, RLEG_JOINT4: -0.30, LLEG_JOINT2: -0.30, LLEG_JOINT3: 0.60, LLEG_JOINT4: -0.30, RARM_JOINT3: -0.30, LARM_JOINT3: -0.30}
initial_guess:
  postures:
    - at: 0.5
      posture: {RLEG_JOINT2: -0.74, RLEG_JOINT3: 1.48, RLEG_JOINT4: -0.74, LLEG_JOINT2: -0.74, LLEG_JOINT3: 1.48, LLEG_JOINT4: -0.74, RARM_JOINT3: -0.30, LARM_JOINT3: -0.30}
constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  at_instants:
    - {frame: BODY, at: 0.5, position: [free, free, 0.558], tolerance: 0.02}
contacts:
  - frame: r_sole
    window: [0, 1]
    target: window_start
    support: true
    planar: &sole
      polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]
      mu: 0.7
    min_normal_force: 50.0
    position_tolerance: 0.0005
    orientation_tolerance: 0.002
  - frame: l_sole
    window: [0, 1]
    target: window_start
    support: true
    planar: *sole
    min_normal_force: 50.0
    position_tolerance: 0.0005
    orientation_tolerance: 0.002
objective: {type: torque_change_squared, contact_wrench_weight: 100.0}
