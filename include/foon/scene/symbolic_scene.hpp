// foon::sim::symbolic_scene(): a Scene (foon/scene/scene.hpp) as the initial
// state of a symbolic world (foon/exec/symbolic_world.hpp), without physics.
//
// * Items: every scene object, with its instance name, FOON type, foon_name
//   and size category; `container` for container objects; roles from the
//   object's `role` when the scene states one (board, cutter, stirrer,
//   shaker; `food` for role food only), else from the type
//   (assign_roles_from_type: cutting board, knife, spoon, shakers) and `food`
//   for every other object that is not a container, not a tool, not a board;
//   never for one of the randomization's obstacles.
//   Contents are the scene's FOON ingredient names.
// * Cells: the scene's cells with their categories, but for free cells out of
//   the robot's reach (within_reach(), e.g. after a base offset): no plan can
//   put anything there.
// * Atoms, in the perception's vocabulary (foon/sim/bullet_perceiver.hpp):
//   (on cell_k X) (under X cell_k) for an object on a cell, (on B X) (under X B)
//   for one stacked on B, (on X air) for every object and cell nothing rests
//   on, (in C air) for every container, (in C i) (under i C) for its contents
//   (sanitized), (is-upright X) for upright objects, (in hand air).
#pragma once

#include "foon/perceiver.hpp"
#include "foon/planning/micro_world.hpp"
#include "foon/scene/scene.hpp"

namespace foon::sim {

struct SymbolicScene {
  MicroWorld world;
  PredicateSet initial_state;
};

SymbolicScene symbolic_scene(const Scene& scene);

}  // namespace foon::sim
