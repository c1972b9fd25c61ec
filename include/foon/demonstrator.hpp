// foon::Demonstrator: who shows the robot a motion it has no action context
// for. A skill executor that finds no context for a micro action asks its
// Demonstrator; the demonstration is learned as DMPs (learn_action_context)
// and kept in the action-context library.
//
// Implementations: the simulation's scripted teacher (foon::sim, from the
// objects' geometry), a person teaching a real robot (kinesthetic teaching,
// motion capture), a file of recorded demonstrations.
//
// A teacher that cannot demonstrate an action (it does not know the skill, the
// target is out of reach) returns std::nullopt with `why` set; only misuse
// throws foon::Error.
#pragma once

#include <optional>
#include <string>

#include "foon/motion/demonstration.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

class Demonstrator {
 public:
  virtual ~Demonstrator() = default;
  /// A demonstration of `action` from the robot's current state; poses are
  /// T_target_tcp in the target frame the executor uses for the action.
  virtual std::optional<Demonstration> demonstrate(const pddl::PlanStep& action,
                                                   const SkillContext& context,
                                                   std::string& why) = 0;
};

}  // namespace foon
