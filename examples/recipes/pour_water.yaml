# The scene of examples/recipes/pour_water.txt: a one-armed robot at a
# table, a cup of water and an empty bowl on it (the grid of
# data/scenes/greek_salad.yaml). Format: include/foon/scene/scene_loader.hpp.
# Metres, radians, kilograms.
scene: pour_water
table:
  size: [0.42, 1.35]
  height: 0.75
  thickness: 0.04
  pose: {x: 0.0, y: 0.0, yaw: 0.0}
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes:
      small: [0.12, 0.12]
      long: [0.25, 0.12]
      wide: [0.25, 0.25]
    rows:
      - {depth: 0.12, cells: [small, small, small, small, long, small, small, small, small]}
      - {depth: 0.25, cells: [long, wide, wide, long]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  base: {x: -0.56, y: 0.0, z: 0.75, yaw: 0.0}
  reach: 0.75
  min_reach: 0.42
objects:
  - name: bowl
    type: bowl
    category: wide
    shape: cylinder
    radius: 0.11
    length: 0.10
    mass: 0.50
    container: {wall: 0.004, bottom: 0.006}
    cell: cell_1_1
  - name: cup_water
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.09
    mass: 0.20
    container: {wall: 0.003, bottom: 0.005}
    contents: [water]
    cell: cell_0_3
randomization:
  shuffle: true
  yaw: [-0.3, 0.3]
