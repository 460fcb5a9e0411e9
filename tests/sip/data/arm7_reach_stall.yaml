# tests/sip: the zoo's arm7_reach_07 (bench/zoo/zoo.py, seed 30): the 7-DoF arm reaches a point
# (x, y at t = T, z free) from a bent posture above a table. The Taylor solve from standing
# still stalls at the penalty cap with the target missed by 3 cm (an at_instants row: a point,
# which more intervals do not tighten); the grid method's solve from the same start reaches it,
# and its motion is certified (plan's continuation, label e2e: sip.cli.plan_arm7_continuation).
robot:
  urdf: ../../../models/arm7.urdf
  root: arm_base
spline:
  order: 5
  control_points: 9
duration:
  min: 0.8
  max: 3.0
  initial: 1.5
boundary:
  start_posture:
    joint2: -0.243
    joint4: -2.315
    joint6: 1.358
  end_at_start_posture: false
constraints:
  joint_limits:
    acceleration: 15.0
  torque_limits:
    scale: 1.0
  torque_change:
    max: 400.0
  contact:
    frame: arm_base
    friction: 0.8
    min_normal_force: 5.0
    zmp_x: [-0.3, 0.3]
    zmp_y: [-0.3, 0.3]
  frame_box:
  - frame: flange
    min: [-1.0, -1.0, 0.046]
    max: [1.0, 1.0, 1.5]
  at_instants:
  - frame: flange
    at: 1.0
    position: [0.519, 0.088, free]
    tolerance: 0.002
objective:
  type: torque_squared
evaluation:
  method: taylor
  order: 10
  remainder: rigorous
certification:
  order: 10
  max_depth: 6
