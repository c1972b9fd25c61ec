# bad input: one scene with a wrong type (line 7), an unknown key (line 21), a
# negative size (line 22), an object on a missing cell (line 23) and two
# objects in one cell (line 24).
scene: bad_input
table:
  size: [0.42, 1.35]
  height: high
  thickness: 0.04
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes: {small: [0.12, 0.12], long: [0.25, 0.12], wide: [0.25, 0.25]}
    rows:
      - {depth: 0.12, cells: [small, small, small, small, long, small, small, small, small]}
      - {depth: 0.25, cells: [long, wide, wide, long]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.56, y: 0.0, z: 0.75}
  reach: 0.75
objects:
  - {name: tomato, type: tomato, category: small, shape: cylinder, radius: 0.035, length: 0.06, mass: 0.12, colour: red, cell: cell_0_3}
  - {name: olives, type: bowl, category: small, shape: cylinder, radius: -0.05, length: 0.05, mass: 0.2, cell: cell_0_2}
  - {name: mango, type: mango, category: small, shape: cylinder, radius: 0.04, length: 0.08, mass: 0.2, cell: cell_7_7}
  - {name: feta, type: bowl, category: small, shape: cylinder, radius: 0.05, length: 0.05, mass: 0.2, cell: cell_0_3}
