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
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0, contents: [tea]}
  - {name: mug, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0}
  - {name: tray, type: tray, category: small, shape: box, size: [0.2, 0.1, 0.02], mass: 0.1, cell: cell_0_1}
  - {name: air, type: thing, category: small, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, cell: cell_0_2}
  - {name: pot, type: pot, category: small, shape: cylinder, radius: 0.03, length: 0.05, mass: 0.1, container: {wall: 0.02, bottom: 0.06}, cell: cell_0_3}
  - {name: lid, type: lid, category: small, shape: box, size: [0.05, 0.05, 0.01], mass: 0.1, cell: cell_0_4, on: cup}
randomization:
  tip: {objects: [ghost], probability: 1.5}
