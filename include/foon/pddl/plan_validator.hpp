// Plan validation, independent of any planner: replays a plan from the initial
// state and says whether every step is applicable and the goal holds at the end.
//
// Each step is grounded against its action schema (the action exists, the
// arity matches, every argument is an object of the problem or a constant of
// the domain whose type is the parameter's type or a subtype of it); its
// precondition (and, or, not, exists over the typed objects, =) is evaluated in
// the current state under the closed-world assumption; then the delete list and
// afterwards the add list are applied. The initial state is problem.init. After
// the last step the goal is evaluated.
//
// The outcome is a value, never an exception (only validate_plan_text throws,
// foon::ParseError, when the text is not a sas_plan). Cost: linear in the plan
// length (each step: its precondition, with `exists` enumerating objects).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/pddl/plan.hpp"

namespace foon::pddl {

/// Why a plan is not valid.
enum class PlanFailure {
  None,                ///< the plan is valid
  UnknownAction,       ///< a step names no action of the domain
  WrongArity,          ///< a step has more or fewer arguments than its action's parameters
  UnknownObject,       ///< an argument is neither an object nor a constant
  TypeMismatch,        ///< an argument's type is not (a subtype of) its parameter's type
  PreconditionFailed,  ///< the step's precondition does not hold in the current state
  GoalNotReached,      ///< every step applied, but the goal does not hold at the end
};

/// "none", "unknown-action", "wrong-arity", "unknown-object", "type-mismatch",
/// "precondition-failed", "goal-not-reached".
std::string_view to_string(PlanFailure failure);

/// A ground atom, possibly negated: `(clear b)` or `(not (holding a))`.
/// Equality is the atom with predicate "=".
struct GroundLiteral {
  Atom atom;
  bool positive = true;

  /// "(clear b)" or "(not (holding a))"
  std::string text() const;
  bool operator==(const GroundLiteral& o) const { return positive == o.positive && atom == o.atom; }
  bool operator!=(const GroundLiteral& o) const { return !(*this == o); }
};

struct PlanValidation {
  bool valid = false;
  PlanFailure failure = PlanFailure::None;
  /// 0-based index of the failing step; for GoalNotReached (and for a valid
  /// plan) the number of steps.
  std::size_t step = 0;
  /// The failing step as "(pick b a)"; empty for GoalNotReached and valid plans.
  std::string step_text;
  /// The part of the precondition or goal that does not hold, ground, as PDDL
  /// text: a literal ("(clear b)", "(not (holding a))", "(= a b)"), or the
  /// or / exists / negated conjunction none of whose alternatives holds.
  std::string failed_condition;
  /// True when failed_condition is a choice (or, exists, not-and) none of
  /// whose alternatives holds; false when it is a single literal.
  bool no_alternative_holds = false;
  /// The failing literal (one), or for a failed choice the first failing
  /// literal of each alternative when there are such (none for exists).
  std::vector<GroundLiteral> failed_literals;
  /// One line for people, e.g. "step 3 (pick b a): precondition (clear b)
  /// does not hold". Step numbers in messages are 1-based (step + 1).
  std::string message;
  /// The state after the last step applied (all steps when valid), sorted.
  std::vector<Atom> final_state;

  explicit operator bool() const { return valid; }
};

/// Validates plans of one domain and problem. Construction indexes the
/// domain and problem (copied; the validator does not refer to them later).
class PlanValidator {
 public:
  PlanValidator(const Domain& domain, const Problem& problem);

  PlanValidation validate(const std::vector<PlanStep>& steps) const;
  PlanValidation validate(const Plan& plan) const { return validate(plan.steps); }

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

PlanValidation validate_plan(const Domain& domain, const Problem& problem,
                             const std::vector<PlanStep>& steps);
PlanValidation validate_plan(const Domain& domain, const Problem& problem, const Plan& plan);

/// Parses `sas_plan_text` with parse_sas_plan (throws foon::ParseError naming
/// `source_name` when it is not a plan) and validates it.
PlanValidation validate_plan_text(const Domain& domain, const Problem& problem,
                                  std::string_view sas_plan_text,
                                  const std::string& source_name = "sas_plan");

}  // namespace foon::pddl
