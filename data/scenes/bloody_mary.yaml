# The Bloody Mary (cocktail) scene of Paulius, Agostini & Lee, "Long-Horizon
# Planning and Execution with Functional Object-Oriented Networks" (RA-L 2023),
# for data/recipes/bloody_mary.txt: a one-armed robot facing the middle of a
# table's long edge, the ingredients in their containers on a grid of cells.
# Format: include/foon/scene/scene_loader.hpp. Metres, radians, kilograms.
#
# Cells (row 0 nearest the robot; s = small 0.12 x 0.12, L = long 0.25 x 0.12
# lying along the row):
#   row 1:          s  s  s  L  s  s
#   row 0:    s  s  L  s  s  L  s  s
#                     [ robot ]
# Every cell centre lies 0.43-0.73 m from the robot's base axis: with the tool
# pointing down near the table top the iiwa 7 R800 reaches about 0.40-0.80 m
# (its elbow, A4, stops at 120 degrees, so the wrist cannot come nearer to the
# shoulder than 0.40 m), less for the higher poses of pouring.
scene: bloody_mary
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
  - name: bottle_vodka
    type: bottle
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.28
    mass: 1.20
    friction: 0.4
    container: {wall: 0.004, bottom: 0.008, opening: 0.020}
    contents: [vodka]
    cell: cell_1_2
  - name: cup_ice
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.09
    mass: 0.20
    container: {wall: 0.003, bottom: 0.005}
    contents: [ice]
    cell: cell_0_1
  - name: can_tomato_juice
    type: can
    category: small
    shape: cylinder
    radius: 0.033
    length: 0.122
    mass: 0.36
    container: {wall: 0.002, bottom: 0.003, opening: 0.020}
    contents: [tomato juice]
    cell: cell_1_4
  - name: cup_worcestershire_sauce
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.08
    mass: 0.15
    container: {wall: 0.003, bottom: 0.005}
    contents: [worcestershire sauce]
    cell: cell_0_6
  - name: cup_lemon_juice
    type: cup
    category: small
    shape: cylinder
    radius: 0.035
    length: 0.08
    mass: 0.15
    container: {wall: 0.003, bottom: 0.005}
    contents: [lemon juice]
    cell: cell_1_5
  - name: shaker_salt
    type: salt shaker
    category: small
    shape: cylinder
    radius: 0.020
    length: 0.09
    mass: 0.09
    container: {wall: 0.002, bottom: 0.004, opening: 0.012}
    contents: [salt]
    cell: cell_1_0
  - name: shaker_black_pepper
    type: pepper shaker
    category: small
    shape: cylinder
    radius: 0.020
    length: 0.09
    mass: 0.08
    container: {wall: 0.002, bottom: 0.004, opening: 0.012}
    contents: [black pepper]
    cell: cell_1_1
  - name: spoon
    type: spoon
    category: long
    shape: box
    size: [0.18, 0.035, 0.012]
    mass: 0.04
    cell: cell_0_5
  - name: knife
    type: knife
    category: long
    shape: box
    size: [0.23, 0.025, 0.015]
    mass: 0.08
    cell: cell_0_2
  - name: celery
    type: celery
    category: long
    shape: box
    size: [0.22, 0.025, 0.015]
    mass: 0.04
    friction: 0.6
    cell: cell_1_3
  - name: obstacle_box_1
    type: box
    category: small
    shape: box
    size: [0.07, 0.07, 0.05]
    mass: 0.12
    friction: 0.6
    cell: cell_0_0
  - name: obstacle_box_2
    type: box
    category: small
    shape: box
    size: [0.07, 0.07, 0.05]
    mass: 0.12
    friction: 0.6
    cell: cell_0_7
randomization:
  shuffle: true
  yaw: [-0.3, 0.3]
  tip: {objects: [drinking_glass], probability: 0.3}
  obstacles: [obstacle_box_1, obstacle_box_2]
  stack:
    targets: [drinking_glass, cup_ice, cup_lemon_juice, cup_worcestershire_sauce, can_tomato_juice]
    probability: 0.4
  between: {probability: 0.4}
