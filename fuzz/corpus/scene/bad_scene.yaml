# A scene with three mistakes (test/sim/foon_exec_test.cpp expects their lines).
scene: bad
table:
  size: [0.6, 0.9]
  height: 0.75
  thickness: 0.04
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes: {small: [0.15, 0.15]}
    rows:
      - {depth: 0.15, cells: [small, small, small]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.42, y: 0.0, z: 0.75}
  reach: 0.8
objects:
  - name: cup
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: -0.08
    mass: 0.15
    cell: cell_0_0
  - name: glass
    type: drinking glass
    category: small
    shape: cylinder
    radius: 0.037
    length: 0.14
    mass: 0.3
    cell: cell_5_0
  - name: spoon
    type: spoon
    category: long
    shape: box
    size: [0.18, 0.035, 0.012]
    mass: 0.04
    cell: cell_0_1
    handle: wooden
