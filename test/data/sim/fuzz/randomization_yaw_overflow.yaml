# Found by fuzz/scene_loader_fuzz.cpp: a randomization yaw range so wide that
# max - min overflows; randomized() then drew infinite yaws and threw.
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
  - {name: cup, type: cup, category: small, shape: cylinder, radius: 0.035, length: 0.08, mass: 0.1, cell: cell_0_0, container: {wall: 0.004, bottom: 0.008}, contents: [tea]}
  - {name: glass, type: drinking glass, category: small, shape: cylinder, radius: 0.03, length: 0.1, mass: 0.2, cell: cell_0_2, container: {wall: 0.003, bottom: 0.01, opening: 0.05}}
  - {name: knife, type: knife, category: long, shape: box, size: [0.25, 0.03, 0.02], mass: 0.1, cell: cell_1_1, posture: upright}
  - {name: obstacle_box_1, type: box, category: small, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1, cell: cell_0_4}
  - {name: cucumber, type: cucumber, category: wide, shape: cylinder, radius: 0.02, length: 0.2, axis: x, mass: 0.3, cell: cell_1_2, foon_name: cucumber}
randomization:
  shuffle: true
  yaw: [-1e308, 1e308]
  tip: {objects: [glass], probability: 0.5}
  obstacles: [obstacle_box_1]
  stack: {targets: [glass, cup], probability: 0.5}
  between: {probability: 0.5}
