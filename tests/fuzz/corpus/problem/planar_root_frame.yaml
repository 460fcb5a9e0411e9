# A root in a declared frame (the sole case), a payload at a fixed offset, mimic-free arm. Taylor
# order 5 (the fuzz build's only order): a seed of the view harness too (corpus/view).
robot:
  urdf: ../../../../models/planar_2link.urdf
  root: foot
  frames:
    - {name: foot, parent: base, xyz: [0, 0, -0.1], rpy: [0, 0, 0.5]}
spline: {order: 4, control_points: 7, knots: [0, 0, 0, 0, 0.3, 0.6, 0.8, 1, 1, 1, 1]}
duration: {min: 0.5, max: 2.0}
constraints:
  contact: {frame: foot, friction: 0.5, zmp_x: [-0.1, 0.1], zmp_y: [-0.1, 0.1]}
  hold_pose:
    - {frame: tip, position_tolerance: 0.5}
  at_instants:
    - {frame: tip, at: 0.5, position: [0.5, free, free]}
uncertain:
  payload:
    - {frame: tip, mass: [0.2, 0.2], offset: [0.01, 0, 0]}
    - {frame: link1, mass: [0, 1], nominal: 0.3}
  plan: corners
evaluation: {order: 5}
certification: {order: 5}
