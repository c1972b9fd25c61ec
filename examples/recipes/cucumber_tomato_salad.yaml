# The scene of examples/recipes/cucumber_tomato_salad.txt: a one-armed robot
# facing the middle of a table's long edge, a cutting board and a bowl in wide
# cells, a whole cucumber, a whole tomato, a knife and a spoon around them.
# Format: include/foon/scene/scene_loader.hpp. Metres, radians, kilograms.
#
# Cells (row 0 nearest the robot; s = small 0.12 x 0.12, L = long 0.25 x 0.12
# (along the row in row 0, across it in row 1), W = wide 0.25 x 0.25):
#   row 1:             L  W  W  L
#   row 0:    s  s  s  s  L  s  s  s  s
#                     [ robot ]
scene: cucumber_tomato_salad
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
  - name: cutting_board
    type: cutting board
    category: wide
    shape: box
    size: [0.23, 0.17, 0.02]
    mass: 0.60
    friction: 0.6
    cell: cell_1_2
  - name: bowl
    type: bowl
    category: wide
    shape: cylinder
    radius: 0.11
    length: 0.10
    mass: 0.50
    container: {wall: 0.004, bottom: 0.006}
    cell: cell_1_1
  - name: cucumber
    type: cucumber
    category: long
    shape: cylinder
    axis: x
    radius: 0.022
    length: 0.20
    mass: 0.30
    friction: 0.6
    cell: cell_1_0
  - name: tomato
    type: tomato
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.06
    mass: 0.12
    friction: 0.6
    cell: cell_0_3
  - name: knife
    type: knife
    category: long
    shape: box
    size: [0.23, 0.025, 0.015]
    mass: 0.08
    cell: cell_1_3
  - name: spoon
    type: spoon
    category: long
    shape: box
    size: [0.18, 0.035, 0.012]
    mass: 0.04
    cell: cell_0_4
randomization:
  shuffle: true
  yaw: [-0.3, 0.3]
