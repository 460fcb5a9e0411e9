# tests/tools: planar_contact.yaml with friction pyramids, for contacts.png's certified friction
# bound of a pyramid (tools/plot.py, plot_contacts_test.py): the arm's base a root contact with a
# 4-sided pyramid (mu 2, a wide support rectangle), the tip's point contact a 6-sided one. The
# plan is cut short (6 outer iterations): the test needs the certificate's rows, not convergence.
robot:
  urdf: ../../../models/planar_2link.urdf
  root: base

spline: {order: 5, control_points: 8}
duration: {min: 0.5, max: 2.0, initial: 1.0}

boundary:
  start_posture: {joint1: 0.0, joint2: 0.0}
  end_at_start_posture: false

constraints:
  contact:
    frame: base
    friction: 2.0
    friction_model: pyramid
    min_normal_force: 1.0
    zmp_x: [-2.0, 2.0]
    zmp_y: [-2.0, 2.0]

contacts:
  - frame: tip
    window: [0.5, 1]
    target: {position: [0.8, 0.0, 0.3]}
    point: {mu: 0.8, friction_model: pyramid, pyramid_sides: 6}
    min_normal_force: 1.0
    position_tolerance: 0.005

objective: {type: torque_squared}

evaluation: {order: 5, remainder: rigorous}

solver:
  max_outer_iterations: 6
  max_inner_iterations: 20
