# The FOON motions libfoon's robot can carry out: each entry maps motion names,
# as FOON files write them (the public FOON dataset's spellings included), to
# the micro skills of pddl/micro_domain.pddl a unit of that motion is made of,
# and to the kind of micro goal the unit's effects ground to.
# Format and matching: include/foon/planning/motion_vocabulary.hpp (a name
# ending in '*' is a prefix pattern; case, spaces, underscores and hyphens do
# not matter). foon_exec refuses a recipe with a motion not listed here.
motions:
  # An object picked up and set down on the table, on a board or in a container.
  - names: [pick-and-place, pick-and-drop, place, put inside, put in]
    skills: [pick-from-cell, pick-from-object, pick-from-board, place-small, place-long, place-wide,
             place-on-board, place-in-container]
    goal: placement
  # A long food item stood upright in a small container (the celery stick in the glass).
  - names: [insert]
    skills: [pick-from-cell, pick-from-object, pick-from-board, insert]
    goal: insertion
  # An ingredient poured from a held container into another.
  - names: [pour, "pour*", scoop and pour, "scoop and pour*", "add*"]
    skills: [pick-from-cell, pick-from-object, pour, sprinkle, place-in-container, place-small,
             place-long, place-wide]
    goal: transfer
  # An ingredient shaken from a held shaker, which keeps its contents.
  - names: [sprinkle, "sprinkle*"]
    skills: [pick-from-cell, pick-from-object, sprinkle, place-small, place-long, place-wide]
    goal: transfer
  # A container's contents stirred or mixed with a held spoon.
  - names: ["mix*", "stir*", "combine*"]
    skills: [pick-from-cell, pick-from-object, stir, place-small, place-long, place-wide]
    goal: mixing
  # A food item on a board cut with a held knife.
  - names: [slice, dice, chop, cut]
    skills: [pick-from-cell, pick-from-object, pick-from-board, place-on-board, slice, dice, chop,
             place-small, place-long, place-wide]
    goal: cutting
