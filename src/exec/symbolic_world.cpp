// SymbolicWorld: micro actions applied to a set of atoms.
#include "foon/exec/symbolic_world.hpp"

#include <utility>

#include "foon/planning/ground_action.hpp"
#include "foon/planning/micro_vocabulary.hpp"

namespace foon {
namespace {

/// The failure kind of a refused step: an action the domain lacks, or a
/// step that does not apply (wrong arguments, a precondition false).
SkillFailure failure_of(const pddl::PlanValidation& validation) {
  return validation.failure == pddl::PlanFailure::UnknownAction ? SkillFailure::UnknownAction
                                                                : SkillFailure::PreconditionFalse;
}

}  // namespace

SymbolicWorld::SymbolicWorld(pddl::Domain micro_domain, MicroWorld world,
                             const PredicateSet& initial)
    : domain_(std::move(micro_domain)),
      world_(std::move(world)),
      objects_(world_.pddl_objects()),
      state_(world_.completed(initial)) {
  for (const MicroItem& item : world_.items) states_[item.name] = item.states;
}

SkillResult SymbolicWorld::execute(const pddl::PlanStep& action) {
  const pddl::PlanValidation validation = apply_ground_action(domain_, objects_, state_, action);
  if (!validation.valid) {
    SkillResult refused(failure_of(validation), validation.message);
    if (validation.failure == pddl::PlanFailure::PreconditionFailed)
      refused.missing_atom = validation.failed_condition;
    return refused;
  }
  state_ = PredicateSet(validation.final_state.begin(), validation.final_state.end());
  history_.push_back(action);
  return {SkillFailure::None, ""};
}

void SymbolicWorld::disturb(const std::vector<pddl::Atom>& removed,
                            const std::vector<pddl::Atom>& added) {
  PredicateSet base;
  for (const pddl::Atom& atom : state_)
    if (atom.predicate != micro::kOnTable && atom.predicate != micro::kClutterFree)
      base.insert(atom);
  for (const pddl::Atom& atom : removed) base.erase(atom);
  for (const pddl::Atom& atom : added) base.insert(atom);
  state_ = world_.completed(base);
}

}  // namespace foon
