// foon::SkillExecutor: how libfoon asks a robot (real, simulated or symbolic)
// to carry out one grounded micro-level action, e.g. (pick-from-cell
// cup_lemon_juice cell_1_5) of pddl/micro_domain.pddl.
//
// The outcome is a value: a skill that cannot be done (its precondition does
// not hold, the grasp slipped) is a SkillResult with success = false, a typed
// failure kind with structured detail (the blocking object and link, the
// missing atom) and a reason for people. Code decides from the fields, never
// from the text. Only misuse (an action the executor does not know) may throw
// foon::Error.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "foon/pddl/plan.hpp"

namespace foon {

/// Why a skill failed. The printable name (skill_failure_name) is the value
/// of the run reports' `failure_kind` key.
enum class SkillFailure {
  None,               ///< success
  UnknownAction,      ///< the executor has no skill for the action's name
  PreconditionFalse,  ///< a precondition of the action does not hold in the world (missing_atom)
  NoCandidate,        ///< every candidate motion was rejected (SkillResult::rejected says why)
  IkUnreachable,      ///< the arm cannot reach a pose the skill needs
  Blocked,            ///< something stood in the arm's way (blocking_object, blocking_link)
  GraspMissed,        ///< the gripper closed on nothing
  Dropped,            ///< the held object was lost during the motion
  KnockedOff,         ///< an object the skill must not move was knocked over or off its place
  EffectNotAchieved,  ///< the motion ran but the action's effect was not perceived (missing_atom)
  Interrupted,        ///< stopped from outside (a time limit, a fault injected by a test)
};

/// "precondition-false", "no-candidate", ...; "none" for None.
const char* skill_failure_name(SkillFailure failure);

/// One candidate motion that the skill search rejected, and why.
struct RejectedCandidate {
  std::string
      strategy;  ///< the named strategy it was tried under ("checked", "more-clearance", ...)
  std::string candidate;        ///< which candidate ("top grasp, yaw +90 deg")
  std::string reason;           ///< why it was rejected, for people
  std::string blocking_object;  ///< the object in its way, when one was ("" otherwise)
};

struct SkillResult {
  SkillResult() = default;
  SkillResult(bool success_, std::string reason_ = {})
      : success(success_),
        failure(success_ ? SkillFailure::None : SkillFailure::PreconditionFalse),
        reason(std::move(reason_)) {}
  SkillResult(SkillFailure failure_, std::string reason_)
      : success(failure_ == SkillFailure::None), failure(failure_), reason(std::move(reason_)) {}
  bool success = false;
  SkillFailure failure = SkillFailure::None;
  /// Why the skill failed ("precondition (on cup_ice air) does not hold"); empty on success.
  std::string reason;
  /// Structured detail of the failure, where it applies ("" when it does not).
  std::string blocking_object;  ///< Blocked: what the arm or the held object ran into
  std::string blocking_link;    ///< Blocked: which link of the robot touched it
  std::string missing_atom;     ///< PreconditionFalse, EffectNotAchieved: "(on cup_ice air)"
  /// The strategy whose motion was played ("" when none was, or the
  /// executor does not search candidates). A motion played without the
  /// collision checks is reported here by name, never silently.
  std::string strategy;
  /// The candidates the skill search rejected before it found one (or
  /// before it gave up), in the order they were tried.
  std::vector<RejectedCandidate> rejected;
  /// A failed skill whose way an object stood in, not one the action names
  /// (the arm blocked by a tall bottle between the base and the glass): that
  /// object, and a free cell of its size the executor suggests moving it to
  /// so that the action can be tried again. Empty: no such suggestion. The
  /// HierarchicalPlanner's micro repair then plans the move as part of the step.
  std::string blocked_by;
  std::string clear_to;
  /// blocked_by is the held item, to be set down on clear_to and grasped
  /// again (a regrasp): the step need not leave it there, as it must leave an
  /// object moved out of the way or to where a skill is within reach.
  bool regrasp = false;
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
  virtual SkillResult execute_in_context(const pddl::PlanStep& action,
                                         const SkillContext& context) {
    (void)context;
    return execute(action);
  }
};

}  // namespace foon
