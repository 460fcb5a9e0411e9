robot:
  urdf: '<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint></robot>'
  root: a
spline: {order: 5, control_points: 6}
collisions:
  obstacles:
    - {name: wall, type: box, centre: [1, 0, 0], half_extents: [0.1, 1, 1]}
  pairs:
    - {a: b, b: wall}
