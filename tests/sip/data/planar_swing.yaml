# tests/sip: the planar 2-link arm (gravity along -z) swings between two postures, from hanging
# low (-1.2, 0) to raised (0.3, 0.6), under torque, velocity and acceleration limits. Joint 2's
# limit binds when its link passes the horizontal (3.68 N m of gravity torque there).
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
  end_posture: {joint1: 0.3, joint2: 0.6}

constraints:
  joint_limits: {position: true, velocity: true, acceleration: 20.0}
  torque_limits:
    limits: {joint1: 20.0, joint2: 3.78}   # N m (URDF: 100, 50); joint 2 binds when its link passes horizontal (static 3.68)

objective:
  type: torque_change_squared

evaluation: {order: 10, remainder: rigorous}

solver:
  max_outer_iterations: 20
  max_inner_iterations: 50
  constraint_tolerance: 1.0e-4
  time_limit: 600                        # s; never the binding limit in a test (CI under the sanitizers is slow)

certification: {order: 10, max_depth: 6}
