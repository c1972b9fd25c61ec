// Relevance pruning of a ground task: the atoms and actions that cannot
// matter for reaching the goal are removed before the search, as Fast
// Downward's translator does after grounding.
//
// Relevant atoms are the goal's (true or false) and the preconditions (true
// or false) of relevant actions; an action is relevant when it changes a
// relevant atom (adds it without requiring it, or deletes it without
// requiring it false); both to the fixpoint. Every other action touches
// only irrelevant atoms, and no relevant action's precondition reads one, so
// leaving the irrelevant actions out of any plan leaves a plan: the pruned
// task has a plan exactly when the task has one, and the same optimal cost
// (unit costs). Relevant actions lose their effects on irrelevant atoms.
//
// Atom ids are renumbered (the kept atoms keep their order); the actions keep
// theirs. A task the grounder proved unsolvable is left as it is.
#pragma once

#include <cstddef>

#include "foon/pddl/ground_task.hpp"

namespace foon::pddl {

struct RelevancePruning {
  std::size_t atoms_removed = 0;
  std::size_t actions_removed = 0;
};

/// Removes the task's irrelevant atoms and actions in place (see above).
/// GroundTask::statistics stays the grounder's (what was grounded).
RelevancePruning prune_irrelevant(GroundTask& task);

}  // namespace foon::pddl
