// foon::apply_ground_action: one ground action of a domain applied to a state,
// as the executors that keep or read a symbolic state do it (the
// SymbolicWorld applying a micro action, a robot executor predicting what the
// action adds to what it perceives).
//
// The action is checked with foon::pddl::PlanValidator against `state` (its
// arguments among `objects` and the domain's constants, its precondition
// true under the closed-world assumption); when it applies, the result's
// final_state is `state` after its delete list, then its add list (sorted).
// When it does not, the result says why (failure, failed_literals, message)
// and final_state is `state`. A value, never an exception.
#pragma once

#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/perceiver.hpp"

namespace foon {

pddl::PlanValidation apply_ground_action(const pddl::Domain& domain,
                                         const std::vector<pddl::TypedName>& objects,
                                         const PredicateSet& state, const pddl::PlanStep& action);

}  // namespace foon
