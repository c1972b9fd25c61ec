# The scene of examples/recipes/lemonade.txt: a one-armed robot at a narrow
# table (the grid of data/scenes/bloody_mary.yaml), a drinking glass, lemon
# juice in a cup, water in a bottle, sugar in a shaker and a spoon.
# Format: include/foon/scene/scene_loader.hpp. Metres, radians, kilograms.
#
# Cells (row 0 nearest the robot; s = small 0.12 x 0.12, L = long 0.25 x 0.12):
#   row 1:    s  s  s  L  s  s
#   row 0:    s  s  L  s  s  L  s  s
#                 [ robot ]
scene: lemonade
table:
  size: [0.29, 1.35]
  height: 0.75
  thickness: 0.04
  pose: {x: 0.0, y: 0.0, yaw: 0.0}
  grid:
    margin: 0.02
    gap: 0.01
    cell_sizes:
      small: [0.12, 0.12]
      long: [0.25, 0.12]
    rows:
      - {depth: 0.12, cells: [small, small, long, small, small, long, small, small]}
      - {depth: 0.12, cells: [small, small, small, long, small, small]}
robot:
  urdf: robots/iiwa7/iiwa7.urdf
  # On a pedestal flush with the table top, 0.35 m behind its edge (x = -0.145),
  # so that row 0 starts where the arm's reach with the tool down does.
  base: {x: -0.495, y: 0.0, z: 0.75, yaw: 0.0}
  reach: 0.75
  min_reach: 0.42
objects:
  - name: drinking_glass
    type: drinking glass
    category: small
    shape: cylinder
    radius: 0.037
    length: 0.115
    mass: 0.30
    friction: 0.4
    container: {wall: 0.003, bottom: 0.012}
    cell: cell_0_3
    # Tipped by the randomization, it lies along the row (its top to one side).
    yaw: 1.5708
  - name: cup_lemon_juice
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.08
    mass: 0.15
    container: {wall: 0.003, bottom: 0.005}
    contents: [lemon juice]
    cell: cell_0_1
  - name: bottle_water
    type: bottle
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.28
    mass: 1.20
    friction: 0.4
    container: {wall: 0.004, bottom: 0.008, opening: 0.020}
    contents: [water]
    cell: cell_1_2
  - name: shaker_sugar
    type: sugar shaker
    category: small
    shape: cylinder
    radius: 0.020
    length: 0.09
    mass: 0.09
    container: {wall: 0.002, bottom: 0.004, opening: 0.012}
    contents: [sugar]
    cell: cell_1_1
  - name: spoon
    type: spoon
    category: long
    shape: box
    size: [0.18, 0.035, 0.012]
    mass: 0.04
    cell: cell_0_5
randomization:
  shuffle: true
  yaw: [-0.3, 0.3]
  tip: {objects: [drinking_glass], probability: 0.3}
