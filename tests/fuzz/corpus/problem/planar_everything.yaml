# Every section the problem builder resolves, on the planar arm: frames (chained), the root
# contact, an extra contact, collisions (all obstacle types, capsules, self pairs with except),
# uncertain parameters (a payload's offset box, a mass scale, a friction range). Taylor order 5,
# the fuzz build's only order: the view harness's seeds are this problem's plan (corpus/view).
robot:
  urdf: ../../../../models/planar_2link.urdf
  root: base
  frames:
    - {name: palm, parent: link2, xyz: [0.45, 0, 0], rpy: [0, 0.1, 0]}
    - {name: finger, parent: palm, xyz: [0.05, 0, 0]}
spline: {order: 5, control_points: 8}
duration: {min: 0.5, max: 2.0, initial: 1.0}
boundary:
  start_posture: {joint1: -1.2, joint2: 0.3}
  end_posture: {joint1: -1.0}
constraints:
  contact: {frame: base, friction: 0.7, min_normal_force: 1.0, zmp_x: [-0.2, 0.2], zmp_y: [-0.1, 0.1]}
  frame_box:
    - {frame: finger, min: [-2, -2, -2], max: [2, 2, 2]}
contacts:
  - frame: tip
    window: [0.5, 1]
    target: {position: [0.8, 0.0, 0.3]}
    point: {mu: 0.8, friction_model: pyramid, pyramid_sides: 5}
    min_normal_force: 1.0
collisions:
  clearance: 0.01
  geometry:
    - link: link1
      capsules: [{a: [0.05, 0, 0], b: [0.55, 0, 0], radius: 0.04}]
    - link: link2
      replace: true
      spheres: [{centre: [0.25, 0, 0], radius: 0.05}]
    - link: finger
      spheres: [{centre: [0, 0, 0], radius: 0.02}]
  obstacles:
    - {name: floor, type: plane, point: [0, 0, -1.4], normal: [0, 0, 1]}
    - {name: ball, type: sphere, centre: [-0.6, 0.1, -0.7], radius: 0.1}
    - {name: pole, type: capsule, a: [-0.9, 0.0, -1.5], b: [-0.9, 0.2, 0.5], radius: 0.05}
    - {name: crate, type: box, centre: [0.75, 0.05, -0.55], half_extents: [0.1, 0.2, 0.08], rpy: [0.2, 0.3, 0.4]}
  pairs:
    - {a: link2, b: floor}
    - {a: finger, b: ball, clearance: 0.02}
    - {a: link1, b: pole}
    - {a: link2, b: crate}
  self: {all: true, except: [[link1, finger]], clearance: 0.0}
uncertain:
  payload:
    - {frame: palm, mass: [0.1, 0.5], offset: [[-0.01, 0.01], [-0.02, 0.0], [0.0, 0.03]]}
  mass_scale:
    - {link: link1, scale: [0.9, 1.1]}
  friction:
    - {contact: base, mu: [0.5, 0.7]}
    - {contact: tip, mu: [0.6, 0.8]}
  plan: nominal
evaluation: {order: 5}
certification: {order: 5}
