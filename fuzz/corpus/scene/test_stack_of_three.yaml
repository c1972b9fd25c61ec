scene: test
table:
  size: [0.6, 0.9]
  height: 0.75
  thickness: 0.04
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes: {small: [0.15, 0.15], long: [0.31, 0.15], wide: [0.31, 0.31]}
    rows:
      - {depth: 0.15, cells: [small, small, small, small, small]}
      - {depth: 0.31, cells: [wide, long, wide]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.42, y: 0.0, z: 0.75}
  reach: 0.8
objects:
  - {name: board, type: cutting board, category: wide, shape: box, size: [0.25, 0.18, 0.02], mass: 0.6, cell: cell_1_0}
  - {name: box_a, type: box, category: small, shape: box, size: [0.08, 0.08, 0.05], mass: 0.15, on: board}
  - {name: box_b, type: box, category: small, shape: box, size: [0.06, 0.06, 0.04], mass: 0.1, on: box_a, yaw: 0.4}
