# The Greek salad scene of Paulius, Agostini & Lee, "Long-Horizon Planning and
# Execution with Functional Object-Oriented Networks" (RA-L 2023), for
# data/recipes/greek_salad.txt: a one-armed robot facing the middle of a
# table's long edge, a cutting board and a mixing bowl in wide cells, the
# ingredients and tools around them.
# Format: include/foon/scene/scene_loader.hpp. Metres, radians, kilograms.
#
# Cells (row 0 nearest the robot; s = small 0.12 x 0.12, L = long 0.25 x 0.12
# (along the row in row 0, across it in row 1), W = wide 0.25 x 0.25):
#   row 1:             L  W  W  L
#   row 0:    s  s  s  s  L  s  s  s  s
#                     [ robot ]
# Every cell centre lies 0.43-0.73 m from the robot's base axis: with the tool
# pointing down near the table top the iiwa 7 R800 reaches about 0.40-0.80 m
# (its elbow, A4, stops at 120 degrees, so the wrist cannot come nearer to the
# shoulder than 0.40 m), less for the higher poses of pouring.
scene: greek_salad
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
  # On a pedestal flush with the table top, 0.35 m behind its edge (x = -0.21),
  # so that row 0 starts where the arm's reach with the tool down does.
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
  - name: mixing_bowl
    type: mixing bowl
    category: wide
    shape: cylinder
    # 22 cm across in a 25 cm cell: the open fingers and the palm (12 cm
    # across) picking a tool in the next cell clear its rim.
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
  - name: bottle_olive_oil
    type: bottle
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.27
    mass: 0.90
    friction: 0.4
    container: {wall: 0.004, bottom: 0.008, opening: 0.020}
    contents: [olive oil]
    cell: cell_0_0
  - name: bowl_feta_cheese
    type: bowl
    category: small
    shape: cylinder
    radius: 0.05
    length: 0.05
    mass: 0.20
    container: {wall: 0.003, bottom: 0.005}
    contents: [feta cheese]
    cell: cell_0_5
  - name: bowl_black_olives
    type: bowl
    category: small
    shape: cylinder
    radius: 0.05
    length: 0.05
    mass: 0.20
    container: {wall: 0.003, bottom: 0.005}
    contents: [black olive]
    cell: cell_0_2
  - name: shaker_salt
    type: salt shaker
    category: small
    shape: cylinder
    radius: 0.020
    length: 0.09
    mass: 0.09
    container: {wall: 0.002, bottom: 0.004, opening: 0.012}
    contents: [salt]
    cell: cell_0_6
  - name: shaker_black_pepper
    type: pepper shaker
    category: small
    shape: cylinder
    radius: 0.020
    length: 0.09
    mass: 0.08
    container: {wall: 0.002, bottom: 0.004, opening: 0.012}
    contents: [black pepper]
    cell: cell_0_7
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
  - name: obstacle_box_1
    type: box
    category: small
    shape: box
    size: [0.07, 0.07, 0.05]
    mass: 0.12
    friction: 0.6
    cell: cell_0_1
  - name: obstacle_box_2
    type: box
    category: small
    shape: box
    size: [0.07, 0.07, 0.05]
    mass: 0.12
    friction: 0.6
    cell: cell_0_8
randomization:
  shuffle: true
  yaw: [-0.3, 0.3]
  tip: {objects: [shaker_salt, shaker_black_pepper], probability: 0.2}
  obstacles: [obstacle_box_1, obstacle_box_2]
  stack: {targets: [cutting_board, tomato], probability: 0.4}
  between: {probability: 0.4}
