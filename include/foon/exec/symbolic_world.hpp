// foon::SymbolicWorld: a world without physics. Its state is a PredicateSet
// in the micro domain's vocabulary (pddl/micro_domain.pddl); executing an
// action applies the action's effects from the parsed domain (delete list,
// then add list), after checking its precondition with
// foon::pddl::PlanValidator (foon::apply_ground_action). A step whose
// precondition does not hold (or that names an unknown object) is refused
// with SkillFailure::PreconditionFalse, missing_atom the condition that does
// not hold (precondition only); one naming an action the domain lacks with
// SkillFailure::UnknownAction. The reason is the validator's message naming
// the failing atom, and the state is unchanged.
//
// perceive() returns the whole state: what a perception would see (support,
// upright, hand) and the symbolic facts it cannot (ingredients in containers,
// the static roles, the helper atoms on-table and clutter-free). The states
// of matter of the MicroWorld's items are kept apart (states_of_matter()).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/micro_world.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

class SymbolicWorld : public Perceiver, public SkillExecutor {
 public:
  /// `initial` holds the perceivable atoms; the world's static facts and
  /// helper facts are added to it. Copies everything.
  SymbolicWorld(pddl::Domain micro_domain, MicroWorld world, const PredicateSet& initial);

  PredicateSet perceive() override { return state_; }
  SkillResult execute(const pddl::PlanStep& action) override;

  /// The world changes by itself (a fault, a person): `removed` atoms go,
  /// `added` atoms come, and the helper atoms (on-table, clutter-free) are
  /// derived again. Not an action: history() does not change.
  void disturb(const std::vector<pddl::Atom>& removed, const std::vector<pddl::Atom>& added);

  const PredicateSet& state() const { return state_; }
  const MicroWorld& world() const { return world_; }
  /// Every action executed successfully so far, in order.
  const std::vector<pddl::PlanStep>& history() const { return history_; }
  /// FOON states of matter per item (from MicroWorld::items[].states).
  const std::map<std::string, std::vector<std::string>>& states_of_matter() const {
    return states_;
  }

 private:
  pddl::Domain domain_;
  MicroWorld world_;
  std::vector<pddl::TypedName> objects_;
  PredicateSet state_;
  std::vector<pddl::PlanStep> history_;
  std::map<std::string, std::vector<std::string>> states_;
};

}  // namespace foon
