# tests/sip: a small biped whose URDF has ankle links and no sole links
# (tests/dynamics/data/ankle_biped.urdf). The problem declares both soles (robot.frames) and uses
# them: the contact on the right sole, the left sole kept above the ground and swung forward.
robot:
  urdf: ../../dynamics/data/ankle_biped.urdf
  root: r_ankle
  frames:
    - {name: r_sole, parent: r_ankle, xyz: [0.03, 0.0, -0.08]}
    - {name: l_sole, parent: l_ankle, xyz: [0.03, 0.0, -0.08], rpy: [-0.03, -0.05, 0.0]}
    - {name: l_toe, parent: l_sole, xyz: [0.08, 0.0, 0.0]}

spline: {order: 5, control_points: 8}
duration: {min: 0.6, max: 2.5, initial: 1.2}

boundary:
  start_posture: {r_hip: -0.2, r_knee: 0.4, r_ankle_pitch: -0.2, l_hip: -0.2, l_knee: 0.4, l_ankle_pitch: -0.2}

constraints:
  joint_limits: {position: true, velocity: true}
  torque_limits: {scale: 1.0}
  contact:
    frame: r_sole
    friction: 0.8
    min_normal_force: 20.0
    zmp_x: [-0.1, 0.16]
    zmp_y: [-0.06, 0.25]
  frame_box:
    - frame: l_toe
      min: [-1.0, -1.0, -0.078]              # the toe stays above the ground (start: -0.0760)
      max: [1.0, 1.0, 0.5]
  at_instants:
    - frame: l_sole
      at: 0.5
      velocity: [0.3, free, free]

objective:
  type: torque_change_squared

evaluation: {order: 10, remainder: rigorous}

solver:
  max_outer_iterations: 20
  max_inner_iterations: 50
  constraint_tolerance: 1.0e-4
  time_limit: 600

certification: {order: 10, max_depth: 6}
