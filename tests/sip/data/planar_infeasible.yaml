# tests/sip: the infeasible variant — torque limits at 1% of the URDF efforts (1 and 0.5 N m)
# while the fixed start posture alone needs 18.4 N m at joint 1 against gravity. The optimiser
# must stop with a non-converged status, naming the torque rows, after a few outer iterations.
robot:
  urdf: ../../../models/planar_2link.urdf
  root: base

spline: {order: 5, control_points: 7}
duration: {min: 0.5, max: 2.0, initial: 1.0}

boundary:
  start_posture: {joint1: 0.0, joint2: 0.0}
  end_at_start_posture: false

constraints:
  torque_limits: {scale: 0.01}
  at_instants:
    - frame: tip
      at: 1.0
      position: [0.6, free, 0.5]

objective: {type: torque_squared}

evaluation: {order: 5, remainder: rigorous}

solver:
  max_outer_iterations: 12
  max_inner_iterations: 20
  time_limit: 600                        # s; the iteration limit bounds the run
