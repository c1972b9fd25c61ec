// SymbolicWorld: micro actions applied to a set of atoms.
#include "foon/exec/symbolic_world.hpp"

#include <utility>

#include "foon/pddl/plan_validator.hpp"

namespace foon {

SymbolicWorld::SymbolicWorld(pddl::Domain micro_domain, MicroWorld world,
                             const PredicateSet& initial)
    : domain_(std::move(micro_domain)),
      world_(std::move(world)),
      objects_(world_.pddl_objects()),
      state_(world_.completed(initial)) {
  for (const MicroItem& item : world_.items) states_[item.name] = item.states;
}

SkillResult SymbolicWorld::execute(const pddl::PlanStep& action) {
  pddl::Problem problem;
  problem.name = "symbolic-world-step";
  problem.domain_name = domain_.name;
  problem.objects = objects_;
  problem.init.assign(state_.begin(), state_.end());
  problem.goal = pddl::Condition::make_true();
  const pddl::PlanValidation validation = pddl::validate_plan(domain_, problem, {action});
  if (!validation.valid) return {false, validation.message};
  state_ = PredicateSet(validation.final_state.begin(), validation.final_state.end());
  history_.push_back(action);
  return {true, ""};
}

void SymbolicWorld::disturb(const std::vector<pddl::Atom>& removed, const std::vector<pddl::Atom>& added) {
  PredicateSet base;
  for (const pddl::Atom& atom : state_)
    if (atom.predicate != "on-table" && atom.predicate != "clutter-free") base.insert(atom);
  for (const pddl::Atom& atom : removed) base.erase(atom);
  for (const pddl::Atom& atom : added) base.insert(atom);
  state_ = world_.completed(base);
}

}  // namespace foon
