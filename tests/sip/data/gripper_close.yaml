# tests/sip: the wrist-and-gripper of tests/dynamics/data/gripper_mimic.urdf (mimic joints:
# right_slide = -left_slide, distal = 0.5 proximal + 0.1, tip = proximal + 0.15) turns the wrist
# and closes the gripper within 0.85 s. The mimic pad's own force (right_slide, a row through
# tree_tau) has a limit that binds: gravity alone pushes 0.348 N along the slide at wrist = 0.
robot:
  urdf: ../../dynamics/data/gripper_mimic.urdf
  root: base

spline: {order: 5, control_points: 8}
duration: {min: 0.8, max: 0.85, initial: 0.85}

boundary:
  start_posture: {wrist: -0.6, left_slide: 0.035, proximal_joint: 0.0}
  end_posture: {wrist: 0.6, left_slide: 0.005, proximal_joint: 1.0}

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits:
    limits: {right_slide: 0.36}       # N (URDF: 30); gravity alone pushes 0.348 N along the slide at wrist = 0

objective:
  type: torque_change_squared

evaluation: {order: 10, remainder: rigorous}

solver:
  max_outer_iterations: 20
  max_inner_iterations: 50
  constraint_tolerance: 1.0e-4
  time_limit: 600

certification: {order: 10, max_depth: 6}
