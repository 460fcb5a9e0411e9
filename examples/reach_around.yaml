# Collision avoidance, certified (docs/method.md, section 8): the 7-DoF arm moves its hand from
# one side of a vertical pole to the other, around it, keeping 2 cm from it with the forearm,
# the wrist and the hand, under torque, velocity and acceleration limits. The straight sweep of
# joint 1 between the two postures would pass the hand through the pole: the arm must draw it
# in (or reach past) on the way. arm7.urdf has no <collision> elements: the geometry is here.
robot:
  urdf: ../models/arm7.urdf
  root: arm_base

spline: {order: 5, control_points: 10}
duration: {min: 1.0, max: 4.0, initial: 2.5}

boundary:
  start_posture: {joint1: -0.6, joint2: 0.5, joint4: -1.6, joint6: 2.1}
  end_posture: {joint1: 0.6, joint2: 0.5, joint4: -1.6, joint6: 2.1}

constraints:
  joint_limits: {position: true, velocity: true, acceleration: 10.0}
  torque_limits: {scale: 1.0}

collisions:
  clearance: 0.02            # m, every pair
  max_excess: 0.01           # capsule coverings: spheres at most 1 cm fatter than the capsule
  geometry:                  # capsules in each link's frame, joint to joint
    - link: arm_link4        # forearm: elbow to wrist
      capsules: [{a: [0, 0, 0], b: [-0.0825, 0.384, 0], radius: 0.05}]
    - link: arm_link6        # wrist
      capsules: [{a: [0, 0, 0], b: [0.088, 0, 0], radius: 0.05}]
    - link: arm_link7        # hand, to the flange
      capsules: [{a: [0, 0, 0], b: [0, 0, 0.107], radius: 0.05}]
  obstacles:
    - {name: pole, type: capsule, a: [0.65, 0, 0], b: [0.65, 0, 1.2], radius: 0.03}
  pairs:
    - {a: arm_link4, b: pole}
    - {a: arm_link6, b: pole}
    - {a: arm_link7, b: pole}

objective: {type: torque_squared}

evaluation: {order: 10, remainder: rigorous}
solver: {max_outer_iterations: 20, max_inner_iterations: 50, constraint_tolerance: 1.0e-4, time_limit: 600}
certification: {order: 10, max_depth: 6}
