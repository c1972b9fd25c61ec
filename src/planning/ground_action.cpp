// apply_ground_action: a one-step plan replayed by the PlanValidator.
#include "foon/planning/ground_action.hpp"

namespace foon {

pddl::PlanValidation apply_ground_action(const pddl::Domain& domain,
                                         const std::vector<pddl::TypedName>& objects,
                                         const PredicateSet& state, const pddl::PlanStep& action) {
  pddl::Problem problem;
  problem.name = "apply-ground-action";
  problem.domain_name = domain.name;
  problem.objects = objects;
  problem.init.assign(state.begin(), state.end());
  problem.goal = pddl::Condition::make_true();
  return pddl::validate_plan(domain, problem, {action});
}

}  // namespace foon
