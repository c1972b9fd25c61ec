// foon::SkillExecutor: how libfoon asks a robot (real, simulated or symbolic)
// to carry out one grounded micro-level action, e.g. (pick-from-cell
// cup_lemon_juice cell_1_5) of pddl/micro_domain.pddl.
//
// The outcome is a value: a skill that cannot be done (its precondition does
// not hold, the grasp slipped) is a SkillResult with success = false and a
// reason for people; only misuse (an action the executor does not know) may
// throw foon::Error.
#pragma once

#include <optional>
#include <string>

#include "foon/pddl/plan.hpp"

namespace foon {

struct SkillResult {
  bool success = false;
  /// Why the skill failed ("precondition (on cup_ice air) does not hold"); empty on success.
  std::string reason;
  explicit operator bool() const { return success; }
};

/// Where an action stands in the run: the action executed before it (none at
/// the start) and the one planned after it (none at the end of a micro plan).
/// Executors that choose motions by action context use it.
struct SkillContext {
  std::optional<pddl::PlanStep> previous;
  std::optional<pddl::PlanStep> next;
};

class SkillExecutor {
 public:
  virtual ~SkillExecutor() = default;
  /// Executes one ground action of the micro domain.
  virtual SkillResult execute(const pddl::PlanStep& action) = 0;
  /// Executes it knowing its neighbours (the HierarchicalPlanner calls this);
  /// by default the context is ignored.
  virtual SkillResult execute_in_context(const pddl::PlanStep& action, const SkillContext& context) {
    (void)context;
    return execute(action);
  }
};

}  // namespace foon
