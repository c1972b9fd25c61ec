# The object catalogue: FOON object types as physical objects on a table-top
# scene (foon/scene/object_catalogue.hpp reads it; docs/scenes.md describes it).
# Metres, kilograms. Shapes and keys as in the scene format
# (include/foon/scene/scene_loader.hpp): box (size: [x, y, z]) or cylinder
# (radius, length[, axis: z|x]); container: {wall, bottom[, opening]}.
#
# Roles:
#   container   holds ingredients (bowls, cups, bottles, pots)
#   shaker      a container sprinkled from (salt shaker)
#   board       a surface things are put on (cutting board, plate, tray)
#   cutter      cuts (knife)
#   stirrer     stirs or mixes (spoon, whisk)
#   utensil     any other hand tool (tongs, spatula, peeler)
#   food        a whole piece of food that stands on the table (tomato, cucumber)
#   ingredient  lives inside a container: no shape of its own; `held_in` names the
#               container it starts in when the recipe does not say
#   appliance   not on the table (stove, oven, faucet): left out of made scenes
#
# `type` is a FOON type, or a class rule: "* bowl" matches every type ending in
# " bowl", "bowl *" every type starting with "bowl ". An exact type wins over
# rules; among rules the longest fixed text wins. An entry without a shape takes
# the whole physical model of its role's default (`defaults`). A type no entry
# matches takes the role `fallback_role`.
#
# Every model must fit a cell of its category (cell_sizes, [length, breadth]):
# cells are those of data/scenes/*.yaml.
cell_sizes:
  small: [0.12, 0.12]
  long: [0.25, 0.12]
  wide: [0.25, 0.25]
fallback_role: food
defaults:
  container:
    {category: small, shape: cylinder, radius: 0.045, length: 0.07, mass: 0.20,
     container: {wall: 0.003, bottom: 0.005}}
  shaker:
    {category: small, shape: cylinder, radius: 0.020, length: 0.09, mass: 0.09,
     container: {wall: 0.002, bottom: 0.004, opening: 0.012}}
  board: {category: wide, shape: box, size: [0.23, 0.17, 0.02], mass: 0.60, friction: 0.6}
  cutter: {category: long, shape: box, size: [0.23, 0.025, 0.015], mass: 0.08}
  stirrer: {category: long, shape: box, size: [0.18, 0.035, 0.012], mass: 0.04}
  utensil: {category: long, shape: box, size: [0.22, 0.04, 0.015], mass: 0.10}
  food: {category: small, shape: cylinder, radius: 0.035, length: 0.06, mass: 0.12, friction: 0.6}
objects:
  # ---- containers ------------------------------------------------------------
  - {type: bowl, role: container, category: small, shape: cylinder, radius: 0.05, length: 0.05,
     mass: 0.20, container: {wall: 0.003, bottom: 0.005}}
  - {type: "* bowl", role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.10, mass: 0.50, container: {wall: 0.004, bottom: 0.006}}
  - {type: mixing bowl, role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.10, mass: 0.50, container: {wall: 0.004, bottom: 0.006}}
  - {type: cup, role: container, category: small, shape: cylinder, radius: 0.035, length: 0.09,
     mass: 0.20, container: {wall: 0.003, bottom: 0.005}}
  - {type: "* cup", role: container, category: small, shape: cylinder, radius: 0.04,
     length: 0.09, mass: 0.20, container: {wall: 0.003, bottom: 0.005}}
  - {type: mug, role: container, category: small, shape: cylinder, radius: 0.04, length: 0.10,
     mass: 0.30, container: {wall: 0.004, bottom: 0.006}}
  - {type: drinking glass, role: container, category: small, shape: cylinder, radius: 0.037,
     length: 0.115, mass: 0.30, friction: 0.4, container: {wall: 0.003, bottom: 0.012}}
  - {type: "* glass", role: container, category: small, shape: cylinder, radius: 0.035,
     length: 0.13, mass: 0.30, friction: 0.4, container: {wall: 0.003, bottom: 0.012}}
  - {type: bottle, role: container, category: small, shape: cylinder, radius: 0.035,
     length: 0.27, mass: 0.90, friction: 0.4, container: {wall: 0.004, bottom: 0.008, opening: 0.020}}
  - {type: "* bottle", role: container, category: small, shape: cylinder, radius: 0.035,
     length: 0.22, mass: 0.60, friction: 0.4, container: {wall: 0.004, bottom: 0.008, opening: 0.020}}
  - {type: can, role: container, category: small, shape: cylinder, radius: 0.033, length: 0.122,
     mass: 0.36, container: {wall: 0.002, bottom: 0.003, opening: 0.020}}
  - {type: tin can, role: container, category: small, shape: cylinder, radius: 0.038,
     length: 0.11, mass: 0.40, container: {wall: 0.002, bottom: 0.003}}
  - {type: spray can, role: container, category: small, shape: cylinder, radius: 0.03,
     length: 0.18, mass: 0.35, container: {wall: 0.002, bottom: 0.003, opening: 0.010}}
  - {type: jar, role: container, category: small, shape: cylinder, radius: 0.045, length: 0.12,
     mass: 0.40, container: {wall: 0.004, bottom: 0.006}}
  - {type: "* jar", role: container, category: small, shape: cylinder, radius: 0.05,
     length: 0.16, mass: 0.60, container: {wall: 0.004, bottom: 0.006}}
  - {type: container, role: container, category: small, shape: box, size: [0.10, 0.10, 0.07],
     mass: 0.15, container: {wall: 0.003, bottom: 0.004}}
  - {type: box, role: container, category: small, shape: box, size: [0.10, 0.08, 0.08],
     mass: 0.10, container: {wall: 0.003, bottom: 0.003}}
  - {type: carton, role: container, category: small, shape: box, size: [0.07, 0.07, 0.20],
     mass: 0.40, container: {wall: 0.002, bottom: 0.003, opening: [0.03, 0.03]}}
  - {type: packet, role: container, category: small, shape: box, size: [0.10, 0.05, 0.14],
     mass: 0.20, container: {wall: 0.002, bottom: 0.002}}
  - {type: bag, role: container, category: small, shape: box, size: [0.10, 0.06, 0.15],
     mass: 0.20, container: {wall: 0.002, bottom: 0.002}}
  - {type: "* bag", role: container, category: wide, shape: box, size: [0.20, 0.15, 0.04],
     mass: 0.05, container: {wall: 0.002, bottom: 0.002}}
  - {type: measuring cup, role: container, category: small, shape: cylinder, radius: 0.045,
     length: 0.09, mass: 0.15, container: {wall: 0.003, bottom: 0.004}}
  - {type: pitcher, role: container, category: small, shape: cylinder, radius: 0.055,
     length: 0.20, mass: 0.60, container: {wall: 0.004, bottom: 0.006}}
  - {type: jug, role: container, category: small, shape: cylinder, radius: 0.055, length: 0.20,
     mass: 0.60, container: {wall: 0.004, bottom: 0.006}}
  - {type: teapot, role: container, category: small, shape: cylinder, radius: 0.055,
     length: 0.14, mass: 0.60, container: {wall: 0.004, bottom: 0.006, opening: 0.06}}
  - {type: bucket, role: container, category: wide, shape: cylinder, radius: 0.11, length: 0.20,
     mass: 0.60, container: {wall: 0.003, bottom: 0.004}}
  - {type: pot, role: container, category: wide, shape: cylinder, radius: 0.11, length: 0.12,
     mass: 1.20, container: {wall: 0.004, bottom: 0.006}}
  - {type: "* pot", role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.12, mass: 1.20, container: {wall: 0.004, bottom: 0.006}}
  - {type: saucepan, role: container, category: wide, shape: cylinder, radius: 0.09,
     length: 0.09, mass: 0.90, container: {wall: 0.004, bottom: 0.006}}
  - {type: double boiler, role: container, category: wide, shape: cylinder, radius: 0.10,
     length: 0.14, mass: 1.30, container: {wall: 0.004, bottom: 0.006}}
  - {type: rice cooker, role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.20, mass: 2.50, container: {wall: 0.005, bottom: 0.010}}
  - {type: pan, role: container, category: wide, shape: cylinder, radius: 0.11, length: 0.05,
     mass: 0.90, container: {wall: 0.004, bottom: 0.005}}
  - {type: "* pan", role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.05, mass: 0.90, container: {wall: 0.004, bottom: 0.005}}
  - {type: muffin pan, role: container, category: wide, shape: box, size: [0.23, 0.17, 0.04],
     mass: 0.50, container: {wall: 0.003, bottom: 0.003}}
  - {type: skillet, role: container, category: wide, shape: cylinder, radius: 0.11, length: 0.05,
     mass: 1.20, container: {wall: 0.004, bottom: 0.006}}
  - {type: griddle, role: board, category: wide, shape: box, size: [0.23, 0.20, 0.02], mass: 1.5}
  - {type: strainer, role: container, category: wide, shape: cylinder, radius: 0.09,
     length: 0.08, mass: 0.25, container: {wall: 0.002, bottom: 0.002}}
  - {type: colander, role: container, category: wide, shape: cylinder, radius: 0.10,
     length: 0.09, mass: 0.30, container: {wall: 0.002, bottom: 0.002}}
  - {type: blender jar, role: container, category: small, shape: cylinder, radius: 0.055,
     length: 0.20, mass: 0.70, container: {wall: 0.004, bottom: 0.010}}
  - {type: blender cup, role: container, category: small, shape: cylinder, radius: 0.045,
     length: 0.16, mass: 0.30, container: {wall: 0.003, bottom: 0.008}}
  - {type: food processor bowl, role: container, category: wide, shape: cylinder, radius: 0.10,
     length: 0.12, mass: 0.60, container: {wall: 0.004, bottom: 0.008}}
  - {type: squeezer, role: container, category: small, shape: cylinder, radius: 0.05,
     length: 0.05, mass: 0.15, container: {wall: 0.003, bottom: 0.004}}
  - {type: glass tray, role: container, category: wide, shape: box, size: [0.23, 0.17, 0.05],
     mass: 1.00, container: {wall: 0.005, bottom: 0.005}}
  - {type: tray, role: board, category: wide, shape: box, size: [0.23, 0.17, 0.02], mass: 0.40}
  - {type: trash bin, role: container, category: wide, shape: cylinder, radius: 0.11,
     length: 0.22, mass: 1.00, container: {wall: 0.003, bottom: 0.004}}
  - {type: dropper, role: container, category: small, shape: cylinder, radius: 0.01,
     length: 0.10, mass: 0.02, container: {wall: 0.002, bottom: 0.004, opening: 0.004}}
  # ---- shakers and mills -----------------------------------------------------
  - {type: shaker, role: shaker}
  - {type: "* shaker", role: shaker}
  - {type: pepper mill, role: shaker, category: small, shape: cylinder, radius: 0.025,
     length: 0.16, mass: 0.25, container: {wall: 0.003, bottom: 0.005, opening: 0.012}}
  - {type: grinder, role: shaker, category: small, shape: cylinder, radius: 0.03, length: 0.12,
     mass: 0.25, container: {wall: 0.003, bottom: 0.005, opening: 0.012}}
  # ---- boards and surfaces ---------------------------------------------------
  - {type: cutting board, role: board, category: wide, shape: box, size: [0.23, 0.17, 0.02],
     mass: 0.60, friction: 0.6}
  - {type: "* board", role: board}
  - {type: plate, role: board, category: wide, shape: cylinder, radius: 0.11, length: 0.02,
     mass: 0.40}
  - {type: baking tray, role: board, category: wide, shape: box, size: [0.23, 0.20, 0.02],
     mass: 0.50}
  - {type: "* tray", role: board, category: wide, shape: box, size: [0.23, 0.20, 0.02],
     mass: 0.50}
  - {type: wire rack, role: board, category: wide, shape: box, size: [0.23, 0.20, 0.015],
     mass: 0.40}
  - {type: pizza pan, role: board, category: wide, shape: cylinder, radius: 0.11, length: 0.015,
     mass: 0.50}
  - {type: aluminium foil, role: board, category: wide, shape: box, size: [0.20, 0.20, 0.002],
     mass: 0.01}
  - {type: parchment paper, role: board, category: wide, shape: box, size: [0.20, 0.20, 0.002],
     mass: 0.01}
  - {type: plastic wrap, role: board, category: wide, shape: box, size: [0.20, 0.20, 0.002],
     mass: 0.01}
  - {type: saran wrap, role: board, category: wide, shape: box, size: [0.20, 0.20, 0.002],
     mass: 0.01}
  - {type: wrapping paper, role: board, category: wide, shape: box, size: [0.20, 0.20, 0.002],
     mass: 0.01}
  - {type: napkin, role: board, category: small, shape: box, size: [0.10, 0.10, 0.004],
     mass: 0.005}
  # ---- cutters ---------------------------------------------------------------
  - {type: knife, role: cutter, category: long, shape: box, size: [0.23, 0.025, 0.015],
     mass: 0.08}
  - {type: "* knife", role: cutter}
  - {type: scissors, role: cutter, category: long, shape: box, size: [0.20, 0.07, 0.015],
     mass: 0.10}
  - {type: pizza cutter, role: cutter, category: long, shape: box, size: [0.20, 0.07, 0.02],
     mass: 0.12}
  - {type: cutter, role: cutter, category: small, shape: cylinder, radius: 0.04, length: 0.03,
     mass: 0.05}
  - {type: grater, role: cutter, category: long, shape: box, size: [0.23, 0.09, 0.03],
     mass: 0.20}
  - {type: peeler, role: cutter, category: long, shape: box, size: [0.16, 0.04, 0.015],
     mass: 0.05}
  # ---- stirrers --------------------------------------------------------------
  - {type: spoon, role: stirrer, category: long, shape: box, size: [0.18, 0.035, 0.012],
     mass: 0.04}
  - {type: "* spoon", role: stirrer}
  - {type: teaspoon, role: stirrer, category: long, shape: box, size: [0.14, 0.03, 0.01],
     mass: 0.02}
  - {type: whisk, role: stirrer, category: long, shape: box, size: [0.23, 0.06, 0.06], mass: 0.10}
  - {type: fork, role: stirrer, category: long, shape: box, size: [0.19, 0.025, 0.012],
     mass: 0.04}
  - {type: chopstick, role: stirrer, category: long, shape: box, size: [0.23, 0.012, 0.012],
     mass: 0.01}
  - {type: muddler, role: stirrer, category: long, shape: cylinder, axis: x, radius: 0.012,
     length: 0.20, mass: 0.05}
  - {type: egg beater, role: stirrer, category: long, shape: box, size: [0.23, 0.06, 0.06],
     mass: 0.20}
  - {type: ladle, role: stirrer, category: long, shape: box, size: [0.23, 0.08, 0.05], mass: 0.12}
  # ---- other utensils --------------------------------------------------------
  - {type: spatula, role: utensil, category: long, shape: box, size: [0.23, 0.06, 0.015],
     mass: 0.08}
  - {type: "* spatula", role: utensil, category: long, shape: box, size: [0.23, 0.07, 0.015],
     mass: 0.10}
  - {type: turner, role: utensil, category: long, shape: box, size: [0.23, 0.07, 0.015],
     mass: 0.10}
  - {type: tongs, role: utensil, category: long, shape: box, size: [0.23, 0.04, 0.03], mass: 0.12}
  - {type: scraper, role: utensil, category: small, shape: box, size: [0.10, 0.08, 0.01],
     mass: 0.04}
  - {type: skimmer, role: utensil, category: long, shape: box, size: [0.23, 0.09, 0.02],
     mass: 0.10}
  - {type: scoop, role: utensil, category: long, shape: box, size: [0.18, 0.05, 0.04], mass: 0.08}
  - {type: brush, role: utensil, category: long, shape: box, size: [0.20, 0.03, 0.02], mass: 0.03}
  - {type: masher, role: utensil, category: long, shape: box, size: [0.23, 0.08, 0.04],
     mass: 0.20}
  - {type: rolling pin, role: utensil, category: long, shape: cylinder, axis: x, radius: 0.025,
     length: 0.23, mass: 0.40}
  - {type: garlic press, role: utensil, category: long, shape: box, size: [0.18, 0.05, 0.03],
     mass: 0.20}
  - {type: can opener, role: utensil, category: long, shape: box, size: [0.18, 0.05, 0.03],
     mass: 0.15}
  - {type: cake server, role: utensil, category: long, shape: box, size: [0.23, 0.06, 0.015],
     mass: 0.08}
  - {type: toothpick, role: utensil, category: small, shape: box, size: [0.065, 0.004, 0.004],
     mass: 0.001}
  - {type: "* lid", role: utensil, category: wide, shape: cylinder, radius: 0.11, length: 0.03,
     mass: 0.30}
  - {type: "* cover", role: utensil, category: wide, shape: cylinder, radius: 0.11,
     length: 0.03, mass: 0.30}
  - {type: blender lid, role: utensil, category: small, shape: cylinder, radius: 0.055,
     length: 0.03, mass: 0.10}
  - {type: blender cover, role: utensil, category: small, shape: cylinder, radius: 0.055,
     length: 0.03, mass: 0.10}
  - {type: hand mixer, role: appliance}
  - {type: tea bag, role: food, category: small, shape: box, size: [0.06, 0.05, 0.01], mass: 0.005}
  # ---- appliances and fixtures (not on the table) ----------------------------
  - {type: stove, role: appliance}
  - {type: oven, role: appliance}
  - {type: microwave, role: appliance}
  - {type: grill, role: appliance}
  - {type: toaster, role: appliance}
  - {type: blender, role: appliance}
  - {type: mixer, role: appliance}
  - {type: food processor, role: appliance}
  - {type: refrigerator, role: appliance}
  - {type: fridge, role: appliance}
  - {type: faucet, role: appliance}
  - {type: sink, role: appliance}
  - {type: table, role: appliance}
  - {type: surface, role: appliance}
  - {type: hand, role: appliance}
  # ---- whole food standing on the table --------------------------------------
  - {type: tomato, role: food, category: small, shape: cylinder, radius: 0.035, length: 0.06,
     mass: 0.12, friction: 0.6}
  - {type: cucumber, role: food, category: long, shape: cylinder, axis: x, radius: 0.022,
     length: 0.20, mass: 0.30, friction: 0.6}
  - {type: celery, role: food, category: long, shape: box, size: [0.22, 0.025, 0.015],
     mass: 0.04, friction: 0.6}
  - {type: carrot, role: food, category: long, shape: cylinder, axis: x, radius: 0.015,
     length: 0.18, mass: 0.08, friction: 0.6}
  - {type: potato, role: food, category: small, shape: cylinder, radius: 0.035, length: 0.07,
     mass: 0.20, friction: 0.6}
  - {type: sweet potato, role: food, category: long, shape: cylinder, axis: x, radius: 0.03,
     length: 0.18, mass: 0.30, friction: 0.6}
  - {type: onion, role: food, category: small, shape: cylinder, radius: 0.04, length: 0.07,
     mass: 0.15, friction: 0.6}
  - {type: garlic, role: food, category: small, shape: cylinder, radius: 0.025, length: 0.04,
     mass: 0.04, friction: 0.6}
  - {type: lemon, role: food, category: small, shape: cylinder, radius: 0.03, length: 0.07,
     mass: 0.10, friction: 0.6}
  - {type: lime, role: food, category: small, shape: cylinder, radius: 0.025, length: 0.05,
     mass: 0.07, friction: 0.6}
  - {type: orange, role: food, category: small, shape: cylinder, radius: 0.04, length: 0.075,
     mass: 0.20, friction: 0.6}
  - {type: blood orange, role: food, category: small, shape: cylinder, radius: 0.038,
     length: 0.07, mass: 0.18, friction: 0.6}
  - {type: apple, role: food, category: small, shape: cylinder, radius: 0.04, length: 0.075,
     mass: 0.18, friction: 0.6}
  - {type: mango, role: food, category: small, shape: cylinder, radius: 0.045, length: 0.10,
     mass: 0.30, friction: 0.6}
  - {type: avocado, role: food, category: small, shape: cylinder, radius: 0.04, length: 0.10,
     mass: 0.20, friction: 0.6}
  - {type: banana, role: food, category: long, shape: cylinder, axis: x, radius: 0.018,
     length: 0.19, mass: 0.12, friction: 0.6}
  - {type: watermelon, role: food, category: wide, shape: cylinder, radius: 0.11, length: 0.20,
     mass: 3.00, friction: 0.6}
  - {type: pineapple, role: food, category: small, shape: cylinder, radius: 0.055,
     length: 0.22, mass: 1.20, friction: 0.6}
  - {type: cabbage, role: food, category: wide, shape: cylinder, radius: 0.09, length: 0.14,
     mass: 0.90, friction: 0.6}
  - {type: lettuce, role: food, category: wide, shape: cylinder, radius: 0.08, length: 0.12,
     mass: 0.40, friction: 0.6}
  - {type: broccoli, role: food, category: small, shape: cylinder, radius: 0.05, length: 0.10,
     mass: 0.30, friction: 0.6}
  - {type: sweet pepper, role: food, category: small, shape: cylinder, radius: 0.04,
     length: 0.09, mass: 0.15, friction: 0.6}
  - {type: mushroom, role: food, category: small, shape: cylinder, radius: 0.025, length: 0.04,
     mass: 0.02, friction: 0.6}
  - {type: bread, role: food, category: long, shape: box, size: [0.22, 0.10, 0.09], mass: 0.40,
     friction: 0.6}
  - {type: loaf, role: food, category: long, shape: box, size: [0.22, 0.10, 0.09], mass: 0.40,
     friction: 0.6}
  - {type: tortilla, role: food, category: wide, shape: cylinder, radius: 0.10, length: 0.004,
     mass: 0.05, friction: 0.6}
  - {type: egg, role: food, category: small, shape: cylinder, radius: 0.022, length: 0.055,
     mass: 0.06, friction: 0.6}
  - {type: corn cob, role: food, category: long, shape: cylinder, axis: x, radius: 0.025,
     length: 0.20, mass: 0.25, friction: 0.6}
  - {type: sausage, role: food, category: long, shape: cylinder, axis: x, radius: 0.015,
     length: 0.15, mass: 0.08, friction: 0.6}
  - {type: "* sausage", role: food, category: long, shape: cylinder, axis: x, radius: 0.015,
     length: 0.15, mass: 0.08, friction: 0.6}
  - {type: beefsteak, role: food, category: small, shape: box, size: [0.11, 0.09, 0.025],
     mass: 0.30, friction: 0.6}
  - {type: porkchop, role: food, category: small, shape: box, size: [0.11, 0.09, 0.02],
     mass: 0.25, friction: 0.6}
  - {type: beef patty, role: food, category: small, shape: cylinder, radius: 0.05, length: 0.015,
     mass: 0.12, friction: 0.6}
  - {type: chicken, role: food, category: wide, shape: box, size: [0.20, 0.15, 0.10], mass: 1.2,
     friction: 0.6}
  - {type: rib, role: food, category: long, shape: box, size: [0.22, 0.08, 0.03], mass: 0.50,
     friction: 0.6}
  - {type: dough, role: food, category: small, shape: cylinder, radius: 0.05, length: 0.05,
     mass: 0.30, friction: 0.7}
  - {type: pizza dough, role: food, category: wide, shape: cylinder, radius: 0.11,
     length: 0.01, mass: 0.30, friction: 0.7}
  - {type: sandwich, role: food, category: small, shape: box, size: [0.10, 0.10, 0.04],
     mass: 0.20, friction: 0.6}
  - {type: "* sandwich", role: food, category: small, shape: box, size: [0.10, 0.10, 0.04],
     mass: 0.20, friction: 0.6}
  # ---- ingredients (inside containers) ---------------------------------------
  - {type: salt, role: ingredient, held_in: salt shaker}
  - {type: black pepper, role: ingredient, held_in: pepper shaker}
  - {type: pepper, role: ingredient, held_in: pepper shaker}
  - {type: white pepper, role: ingredient, held_in: pepper shaker}
  - {type: water, role: ingredient, held_in: measuring cup}
  - {type: milk, role: ingredient, held_in: carton}
  - {type: olive oil, role: ingredient, held_in: bottle}
  - {type: "* oil", role: ingredient, held_in: bottle}
  - {type: oil, role: ingredient, held_in: bottle}
  - {type: vodka, role: ingredient, held_in: bottle}
  - {type: "* wine", role: ingredient, held_in: bottle}
  - {type: "* juice", role: ingredient, held_in: cup}
  - {type: "* sauce", role: ingredient, held_in: cup}
  - {type: soy sauce, role: ingredient, held_in: bottle}
  - {type: "* powder", role: ingredient, held_in: bowl}
  - {type: "* mixture", role: ingredient, held_in: bowl}
  - {type: "* mix", role: ingredient, held_in: bowl}
  - {type: "* paste", role: ingredient, held_in: bowl}
  - {type: "* sugar", role: ingredient, held_in: bowl}
  - {type: sugar, role: ingredient, held_in: bowl}
  - {type: flour, role: ingredient, held_in: bowl}
  - {type: "* flour", role: ingredient, held_in: bowl}
  - {type: butter, role: ingredient, held_in: bowl}
  - {type: ice, role: ingredient, held_in: cup}
  - {type: water ice, role: ingredient, held_in: cup}
  - {type: cheese, role: ingredient, held_in: bowl}
  - {type: feta cheese, role: ingredient, held_in: bowl}
  - {type: black olive, role: ingredient, held_in: bowl}
  - {type: egg white and yolk, role: ingredient, held_in: bowl}
  - {type: white rice, role: ingredient, held_in: bowl}
  - {type: rice, role: ingredient, held_in: bowl}
  - {type: noodle, role: ingredient, held_in: bowl}
  - {type: macaroni, role: ingredient, held_in: bowl}
  - {type: honey, role: ingredient, held_in: jar}
  - {type: mayonnaise, role: ingredient, held_in: jar}
  - {type: mustard, role: ingredient, held_in: jar}
  - {type: vinegar, role: ingredient, held_in: bottle}
  - {type: vanilla extract, role: ingredient, held_in: bottle}
  - {type: heavy cream, role: ingredient, held_in: carton}
  - {type: cream, role: ingredient, held_in: carton}
  - {type: salad dressing, role: ingredient, held_in: bottle}
  - {type: bacon, role: ingredient, held_in: packet}
  - {type: shrimp, role: ingredient, held_in: bowl}
  - {type: cilantro, role: ingredient, held_in: bowl}
  - {type: parsley, role: ingredient, held_in: bowl}
  - {type: basil, role: ingredient, held_in: bowl}
  - {type: scallion, role: ingredient, held_in: bowl}
  - {type: green bean, role: ingredient, held_in: bowl}
  - {type: black bean, role: ingredient, held_in: can}
  - {type: brussel sprout, role: ingredient, held_in: bowl}
  - {type: chives, role: ingredient, held_in: bowl}
  - {type: oregano, role: ingredient, held_in: shaker}
  - {type: parmesan, role: ingredient, held_in: bowl}
  - {type: ground beef, role: ingredient, held_in: bowl}
  - {type: soup, role: ingredient, held_in: pot}
  - {type: yogurt, role: ingredient, held_in: cup}
  - {type: baking powder, role: ingredient, held_in: bowl}
  - {type: baking soda, role: ingredient, held_in: bowl}
  - {type: cinnamon, role: ingredient, held_in: shaker}
  - {type: paprika, role: ingredient, held_in: shaker}
  - {type: nutmeg, role: ingredient, held_in: shaker}
  - {type: instant coffee, role: ingredient, held_in: jar}
  - {type: coffee, role: ingredient, held_in: cup}
  - {type: tea, role: ingredient, held_in: cup}
  - {type: corn kernels, role: ingredient, held_in: can}
  - {type: tofu, role: ingredient, held_in: box}
  - {type: chicken broth, role: ingredient, held_in: carton}
  - {type: "* broth", role: ingredient, held_in: carton}
  - {type: "* stock", role: ingredient, held_in: carton}
  - {type: "* salt", role: ingredient, held_in: shaker}
  - {type: "* cheese", role: ingredient, held_in: bowl}
  - {type: "* syrup", role: ingredient, held_in: bottle}
  - {type: "* zest", role: ingredient, held_in: bowl}
  - {type: "* cream", role: ingredient, held_in: cup}
  - {type: "* milk", role: ingredient, held_in: carton}
  - {type: "* butter", role: ingredient, held_in: jar}
  - {type: "* pea", role: ingredient, held_in: bowl}
  - {type: "* nut", role: ingredient, held_in: bowl}
  - {type: "* chip", role: ingredient, held_in: bowl}
  - {type: "* starch", role: ingredient, held_in: bowl}
  - {type: "* soda", role: ingredient, held_in: bottle}
  - {type: "* beer", role: ingredient, held_in: bottle}
  - {type: cayenne pepper, role: ingredient, held_in: shaker}
  - {type: yeast, role: ingredient, held_in: bowl}
  - {type: cooking spray, role: container, category: small, shape: cylinder, radius: 0.03,
     length: 0.18, mass: 0.35, container: {wall: 0.002, bottom: 0.003, opening: 0.010}}
  - {type: ginger, role: food, category: small, shape: box, size: [0.08, 0.04, 0.03], mass: 0.05,
     friction: 0.6}
  - {type: radish, role: food, category: small, shape: cylinder, radius: 0.02, length: 0.03,
     mass: 0.02, friction: 0.6}
  - {type: jalapeno, role: food, category: small, shape: cylinder, axis: x, radius: 0.015,
     length: 0.08, mass: 0.02, friction: 0.6}
  - {type: "* pepper", role: food, category: small, shape: cylinder, axis: x, radius: 0.015,
     length: 0.09, mass: 0.03, friction: 0.6}
