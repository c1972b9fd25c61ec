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
#include <utility>

#include "foon/pddl/plan.hpp"

namespace foon {

struct SkillResult {
  SkillResult() = default;
  SkillResult(bool success_, std::string reason_ = {}) : success(success_), reason(std::move(reason_)) {}
  bool success = false;
  /// Why the skill failed ("precondition (on cup_ice air) does not hold"); empty on success.
  std::string reason;
  /// A failed skill whose way an object stood in, not one the action names
  /// (the arm blocked by a tall bottle between the base and the glass): that
  /// object, and a free cell of its size the executor suggests moving it to
  /// so that the action can be tried again. Empty: no such suggestion. The
  /// HierarchicalPlanner's micro repair then plans the move as part of the step.
  std::string blocked_by;
  std::string clear_to;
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
