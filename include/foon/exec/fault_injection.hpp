// Fault injection (issue 8): `foon_exec ... --inject KIND[:rate]` makes the
// world misbehave on purpose, so that monitoring and repair
// (foon::HierarchicalPlanner) can be tested and measured.
//
// Kinds, and when each may happen (an action is eligible, then the fault
// happens with probability `rate`, at most one fault per action):
//   slip     the grasp breaks mid-transport: before an action that uses the
//            held item (place, insert, pour, sprinkle, stir, cut), the item
//            drops out of the hand;
//   knock    after an action, an unrelated item standing alone on a cell is
//            pushed to another free cell;
//   block    before a place onto a cell, an unrelated obstacle (not a
//            container) of the cell's size is dropped onto that cell;
//   tip      after an action, an upright container not named by the action
//            falls over (its ingredients spill when it has any);
//   perturb  before an action that uses the held item, a random push on it
//            (it may or may not break the grasp).
// Choices are drawn from a generator seeded with the trial's seed, so a run
// is reproducible. What a fault does to the world is the FaultTarget's (the
// symbolic world, the Bullet world); a target that cannot make a fault at an
// eligible action (no free cell, nothing held) makes none.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "foon/planning/hierarchical_planner.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

enum class FaultKind { Slip, Knock, Block, Tip, Perturb };
/// "slip", "knock", "block", "tip", "perturb".
const char* to_string(FaultKind kind);

struct FaultSpec {
  FaultKind kind = FaultKind::Knock;
  double rate = 0.1;  ///< probability per eligible action, in (0, 1]
};

/// Parses "knock" or "knock:0.25" (rate default 0.1). Throws foon::InputError
/// naming the text for an unknown kind or a rate outside (0, 1].
FaultSpec parse_fault_spec(const std::string& text);

/// One fault that happened.
struct InjectedFault {
  FaultKind kind = FaultKind::Knock;
  std::size_t step = 0;       ///< 0-based macro step it happened in
  std::string action;         ///< the micro action it happened at, "(place-small cup cell_0_1)"
  bool before_action = true;  ///< happened before the action ran (else after)
  std::string description;    ///< what happened, e.g. "knocked cup_ice from cell_0_1 to cell_1_3"
  /// False when the fault destroyed something the recipe needs (spilled
  /// ingredients): no repair can recover it.
  bool recoverable = true;
};

/// A world faults can be made in. Implementations: SymbolicFaults
/// (foon/exec/symbolic_faults.hpp) and the Bullet executor's.
class FaultTarget {
 public:
  virtual ~FaultTarget() = default;
  /// Makes a fault of `kind` at `action` (`before`: before it runs, else
  /// after); returns what it did, or nothing when it cannot happen here.
  /// May set *recoverable = false.
  virtual std::optional<std::string> make_fault(FaultKind kind, const pddl::PlanStep& action,
                                                bool before, std::mt19937_64& random,
                                                bool* recoverable) = 0;
};

/// True when `kind` may happen at `action` (`before` or after it), by the
/// rules at the top of this file.
bool fault_eligible(FaultKind kind, const pddl::PlanStep& action, bool before);

/// A SkillExecutor that runs `inner` and makes the faults of `specs` in
/// `target` around its actions. Register it as (one of) the HierarchicalPlanner's
/// observers so each fault knows its macro step, and so that, at the end,
/// recovered() can tell which faults the run got past.
class FaultInjectingExecutor : public SkillExecutor, public HierarchicalObserver {
 public:
  FaultInjectingExecutor(SkillExecutor& inner, FaultTarget& target, std::vector<FaultSpec> specs,
                         std::uint64_t seed);

  SkillResult execute(const pddl::PlanStep& action) override;
  SkillResult execute_in_context(const pddl::PlanStep& action,
                                 const SkillContext& context) override;
  void on_step_start(std::size_t step, const pddl::PlanStep& macro_step,
                     const PredicateSet& perceived) override;
  void on_step_end(std::size_t step, const PredicateSet& perceived, bool success) override;

  const std::vector<InjectedFault>& faults() const { return faults_; }
  /// Faults the run got past: the macro step each happened in was completed
  /// afterwards (the step ended with its effects holding).
  std::size_t recovered() const;
  /// Per fault (same order as faults()): whether it was recovered.
  std::vector<bool> recovered_flags() const;

 private:
  void maybe_inject(const pddl::PlanStep& action, bool before);

  SkillExecutor& inner_;
  FaultTarget& target_;
  std::vector<FaultSpec> specs_;
  std::mt19937_64 random_;
  std::size_t step_ = 0;
  std::vector<InjectedFault> faults_;
  std::vector<bool> recovered_;
};

}  // namespace foon
