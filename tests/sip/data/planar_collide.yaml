# tests/sip: the planar 2-link arm (planar_reach.yaml's robot, hanging at joint1 = -1.2) with
# collision geometry on every link, an obstacle of each kind and a self pair: the clearance rows
# of collisions_test.cpp.
robot:
  urdf: ../../../models/planar_2link.urdf
  root: base

spline: {order: 5, control_points: 8}
duration: {min: 0.6, max: 3.0, initial: 1.5}

boundary:
  start_posture: {joint1: -1.2, joint2: 0.0}

constraints:
  torque_limits: {enabled: false}

collisions:
  clearance: 0.01
  max_excess: 0.01
  geometry:
    - link: base
      spheres: [{centre: [0, 0, -0.05], radius: 0.08}]
    - link: link1
      capsules: [{a: [0.05, 0, 0], b: [0.55, 0, 0], radius: 0.04}]
    - link: link2
      capsules: [{a: [0.05, 0, 0], b: [0.5, 0, 0], radius: 0.03}]
  obstacles:
    - {name: floor, type: plane, point: [0, 0, -1.4], normal: [0, 0, 1]}
    - {name: ball, type: sphere, centre: [-0.6, 0.1, -0.7], radius: 0.1}
    - {name: pole, type: capsule, a: [-0.9, 0.0, -1.5], b: [-0.9, 0.2, 0.5], radius: 0.05}
    - {name: crate, type: box, centre: [0.75, 0.05, -0.55], half_extents: [0.1, 0.2, 0.08], rpy: [0.2, 0.3, 0.4]}
  pairs:
    - {a: link2, b: floor}
    - {a: link2, b: ball, clearance: 0.02}
    - {a: link1, b: pole}
    - {a: link2, b: pole}
    - {a: link2, b: crate}
  self:
    all: true

evaluation: {order: 10, remainder: rigorous}
certification: {order: 10, max_depth: 6}
