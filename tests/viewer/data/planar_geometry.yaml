# tests/viewer: a short plan of the planar arm with visual geometry (planar_geometry.urdf: a box,
# an STL mesh that exists, a mesh that does not, a sphere), for the page's robot drawing. Cut
# short (a few outer iterations): the page needs the files, not a converged motion.
robot:
  urdf: planar_geometry.urdf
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
    limits: {joint1: 20.0, joint2: 3.78}
  at_instants:
    - frame: tip
      at: 1.0
      position: [0.884, free, 0.569]
      tolerance: 1.0e-3

objective:
  type: torque_change_squared

evaluation: {order: 5, remainder: rigorous}

solver:
  max_outer_iterations: 3
  max_inner_iterations: 20
  constraint_tolerance: 1.0e-4
  time_limit: 120

certification: {order: 5, max_depth: 2}
