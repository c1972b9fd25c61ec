// PlanExplanation: why a FOON's macro problem has no plan, told in the
// FOON's own terms: the first functional unit (in file order) whose inputs
// are not there when the units before it are done in file order, the input
// and the predicates it misses, what the state holds about that object
// instead and which unit left it so; or, when every unit applies, the goal
// predicates that do not hold at the end.
//
// It is computed with run_in_order (in_order_run.hpp) on the translation of
// `graph` (the translation must come from `graph`, its operators from its
// units: MacroTranslation::operator_units). Input and object names are the
// FOON's; predicates are the macro PDDL's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/pddl/model.hpp"
#include "foon/planning/macro_translator.hpp"

namespace foon {

struct BlockedInput {
  std::size_t input = 0;               ///< index into the unit's inputs
  std::string object;                  ///< FOON type, "bowl"
  std::vector<pddl::Atom> missing;     ///< the input's predicates that do not hold
  std::vector<pddl::Atom> instead;     ///< what holds about the object then
  std::optional<std::size_t> left_by;  ///< the unit that last changed the object
};

struct PlanExplanation {
  /// The first unit whose inputs are not all there (index into graph.units()).
  std::optional<std::size_t> blocked_unit;
  std::vector<BlockedInput> inputs;  ///< its inputs that are not there
  /// Predicates missing that belong to no input (a name shared by two objects).
  std::vector<pddl::Atom> other_missing;
  /// When every unit applies: the goal predicates false at the end.
  std::vector<pddl::Atom> goal_missing;
};

PlanExplanation explain_plan_failure(const FoonGraph& graph, const MacroTranslation& translation);

/// "(in bowl air) (is-clean knife)"; "nothing" for none.
std::string atoms_text(const std::vector<pddl::Atom>& atoms);

}  // namespace foon
