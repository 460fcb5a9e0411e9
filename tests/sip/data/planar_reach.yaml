# tests/sip: the planar 2-link arm (gravity along -z) reaches from hanging low to a raised tip
# position under torque, velocity and acceleration limits. The end posture is free (a decision
# block); the tip position at t = T, a frame instant constraint, fixes it.
robot:
  urdf: ../../../models/planar_2link.urdf
  root: base

spline: {order: 5, control_points: 8}
duration: {min: 0.6, max: 3.0, initial: 1.5}

boundary:
  rest_at_start: true
  rest_at_end: true
  start_posture: {joint1: -1.2, joint2: 0.0}
  fix_start_posture: true
  end_at_start_posture: false

constraints:
  joint_limits: {position: true, velocity: true, acceleration: 20.0}
  torque_limits:
    limits: {joint1: 20.0, joint2: 3.78}   # N m (URDF: 100, 50); joint 2 binds when its link passes horizontal (static 3.68)
  at_instants:
    - frame: tip
      at: 1.0
      position: [0.884, free, 0.569]       # q = (0.3, 0.6)
      tolerance: 1.0e-3

objective:
  type: torque_change_squared

evaluation: {order: 10, remainder: rigorous}

solver:
  max_outer_iterations: 20
  max_inner_iterations: 50
  constraint_tolerance: 1.0e-4
  time_limit: 600                        # s; never the binding limit in a test (CI under the sanitizers is slow)

certification: {order: 10, max_depth: 6}
