# tests/sip: the 7-DoF arm reaches forward from a bent posture and stays above a table, with its
# base wrench checked as a contact (friction, normal force, ZMP in the base frame): every row kind
# that does not need a second limb, on a model with offsets and non-parallel axes.
robot:
  urdf: ../../../models/arm7.urdf
  root: arm_base

spline: {order: 5, control_points: 9}
duration: {min: 0.8, max: 3.0, initial: 1.5}

boundary:
  start_posture: {joint2: -0.3, joint4: -2.0, joint6: 1.6}
  end_at_start_posture: false

constraints:
  joint_limits: {acceleration: 15.0}
  torque_limits: {scale: 1.0}
  torque_change: {max: 400.0}
  contact:
    frame: arm_base
    friction: 0.8
    min_normal_force: 5.0
    zmp_x: [-0.3, 0.3]
    zmp_y: [-0.3, 0.3]
  frame_box:
    - frame: flange
      min: [-1.0, -1.0, 0.05]
      max: [1.0, 1.0, 1.5]
  at_instants:
    - frame: flange
      at: 1.0
      position: [0.55, 0.0, free]
      tolerance: 2.0e-3

objective: {type: torque_squared}

evaluation: {order: 10, remainder: rigorous}
solver: {max_outer_iterations: 10, max_inner_iterations: 30, constraint_tolerance: 1.0e-4, time_limit: 600}
