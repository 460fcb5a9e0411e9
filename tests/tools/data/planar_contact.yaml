# tests/tools: a short plan with an extra contact for `sipline plot`'s contacts figure: the planar
# arm's tip reaches a point and is held there (a point contact) from T/2 on.
robot:
  urdf: ../../../models/planar_2link.urdf
  root: base

spline: {order: 5, control_points: 8}
duration: {min: 0.5, max: 2.0, initial: 1.0}

boundary:
  start_posture: {joint1: 0.0, joint2: 0.0}
  end_at_start_posture: false

contacts:
  - frame: tip
    window: [0.5, 1]
    target: {position: [0.8, 0.0, 0.3]}
    point: {mu: 0.8}
    min_normal_force: 1.0
    position_tolerance: 0.005

objective: {type: torque_squared}

evaluation: {order: 5, remainder: rigorous}

solver:
  max_outer_iterations: 6
  max_inner_iterations: 20
