// foon::HierarchicalPlanner: two-level planning and execution with
// closed-loop monitoring and two-level repair (issues 5 and 8).
//
// Macro level: a MacroTranslation (usually of a universal FOON, see
// scene_macro_problem()) is solved by the macro Planner. Micro level: for each
// macro step in order: perceive -> MicroProblemBuilder::build -> the micro
// Planner -> execute the micro actions with the SkillExecutor -> perceive
// again and check that the step's grounded effects (micro_goal()) hold in the
// perceived atoms completed with the MicroWorld's static and helper atoms
// (MicroWorld::completed, as the micro problem's :init is) -> next step.
//
// Monitoring (options.monitor): after every micro action the world is
// perceived and the rest of the micro plan is replayed (pddl::PlanValidator)
// from the perceived state. When the action failed, or the rest of the plan no
// longer applies or no longer reaches the step's goal, that is a Divergence:
// the atoms the plan expected after the action and does not see, and those it
// sees and did not expect (the plan's own model of the action's effects
// compared with perception).
//
// Repair: on a divergence, or when the effects do not hold at the end of a
// step, the step's micro problem is built again from the perceived state and
// planned again (the macro plan stands), at most options.max_micro_repairs
// times per macro step. A skill that failed with an object in its way
// (SkillResult::blocked_by, clear_to) adds the goal (on clear_to blocked_by)
// to the step's micro problems from then on, once per object and step: a
// plan of its own first moves the object aside (what the hand holds set
// down on the table, the skill's effects kept false), then the step is
// planned again and the skill tried again (that attempt is made even at the
// bound). When the micro problem has no plan, the step's own
// macro preconditions are grounded (as the goal is) and checked against
// perception; the macro level is then planned again from the current symbolic
// state: the macro init progressed by the steps done, minus the grounded
// preconditions perception contradicts, and minus the failing operator when
// all its preconditions still hold (so another unit is chosen), at most
// options.max_macro_replans times per run. A repair that cannot be made (e.g.
// a spilled ingredient: no macro plan from the current state) ends the run
// with a report naming what no longer holds. Every repair is a RepairRecord
// in the result.
//
// Planner calls: every micro call is limited to options.micro_timeout_s
// (Planner::solve_within; a micro problem plans in milliseconds, so a call
// that runs long is stuck, not nearly done). A micro call that reaches the
// limit is treated as a micro problem without a plan (a macro repair
// follows), but typed as such: HierarchicalStatus::MicroTimeout when it ends
// the run, PlanStatus::Timeout in its PlannerCallRecord. Every planner call,
// macro and micro, is a PlannerCallRecord in the result (level, step,
// seconds, outcome).
//
// The first failure that cannot be repaired ends the run; the result says
// which macro step, which micro action (if any) and why, as fields (status,
// failed_step, failed_macro_action, failed_micro_action, skill_failure) and
// as text (failure_text()). Every micro action tried is kept with its
// SkillResult (MacroStepRecord::actions). Outcomes are values;
// the InstanceMap may throw foon::InputError for a scene that does not fit
// the recipe, and foon::IoError is thrown when options.problem_directory
// cannot be created or written.
//
// scene_macro_problem(): merge every recipe into one universal FOON
// (foon::merge_universal), translate it, take the goal of the recipe named by
// `goal_recipe` (its '!' nodes' predicates; without any, the outputs of its
// last unit that has outputs, as `foon plan`), keep in :init only atoms the
// scene holds (every name an item type, an ingredient some item of that type
// contains, table or air) and drop the atoms of `missing` ingredients from
// every operator, the init and the goal, removing operators left with no add
// effect (partial recipes). Fast Downward then chooses the units. A recipe
// planned alone (`recipes` is the goal recipe only) is read as a cook
// (read_as_cook, kitchen_reading.hpp), as `foon plan` reads one file: the
// literal translation when its units follow in file order, else instances
// such as "bowl#2" (macro object bowl_2) that the scene must have.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/micro_problem_builder.hpp"
#include "foon/planning/planner.hpp"
#include "foon/skill_executor.hpp"

namespace foon {

/// The goal nodes of a recipe, as `foon plan` (MacroTranslator) takes them:
/// its '!' nodes, else the outputs of the last unit that has outputs (empty
/// when no unit has any).
std::vector<NodeIndex> recipe_goal_nodes(const FoonGraph& recipe);

/// The macro problem of `goal_recipe` over the universal FOON of `recipes`
/// (see above); its goal: the predicates of recipe_goal_nodes(goal_recipe).
/// `missing`: sanitized ingredient / item names left out.
/// Throws foon::InputError when the goal recipe has no goal node.
MacroTranslation scene_macro_problem(const std::vector<FoonGraph>& recipes,
                                     const FoonGraph& goal_recipe, const InstanceMap& instances,
                                     const std::set<std::string>& missing = {});

/// One micro action the SkillExecutor was asked to do, and its outcome
/// (with the strategy it was done under and the candidates rejected first).
struct MicroActionRecord {
  pddl::PlanStep action;
  SkillResult result;
};

struct MacroStepRecord {
  std::size_t index = 0;               ///< 0-based position in the macro plan
  std::string macro_action;            ///< "pour_vodka_0"
  std::vector<pddl::Atom> micro_goal;  ///< grounded effects checked after execution
  std::vector<pddl::PlanStep>
      micro_plan;  ///< the micro plan last in force (after repairs, the last one)
  std::vector<pddl::PlanStep>
      executed;  ///< the micro actions that succeeded, in order, over all attempts
  std::vector<MicroActionRecord>
      actions;  ///< every micro action tried (succeeded or not), in order, over all attempts
  double planning_s = 0.0;
};

/// What monitoring saw differ from what the micro plan expected.
struct Divergence {
  std::size_t step = 0;                           ///< 0-based macro step
  std::optional<pddl::PlanStep> micro_action;     ///< after which it was seen (none: end of step)
  std::vector<pddl::Atom> expected_not_observed;  ///< the plan expected them, perception lacks them
  std::vector<pddl::Atom> observed_not_expected;  ///< perceived, the plan expected them not to hold
  std::string reason;  ///< the skill's failure reason, or why the rest of the plan fails
  /// The failure kind of the skill that failed (None: the skill succeeded, or none ran).
  SkillFailure skill_failure = SkillFailure::None;
  /// "after (pick-from-cell cup cell_0_1): expected (in hand cup), observed (in hand air): REASON"
  std::string text() const;
};

/// One repair made (or attempted) during a run.
struct RepairRecord {
  enum class Level { Micro, Macro };
  Level level = Level::Micro;
  std::size_t step = 0;  ///< 0-based macro step (of the macro plan in force when it happened)
  Divergence cause;
  bool replanned = false;  ///< a new plan was found (the run went on with it)
  std::string detail;      ///< e.g. the macro preconditions perception contradicts
};

/// Receives the run's progress (all calls default to nothing). Arguments are
/// valid during the call only; steps are 0-based.
class HierarchicalObserver {
 public:
  virtual ~HierarchicalObserver() = default;
  /// A macro plan (the first, or a re-plan after a macro repair: `first_step`
  /// is then the index in the run at which the new plan starts).
  virtual void on_macro_plan(const std::vector<pddl::PlanStep>& plan, double planning_s,
                             std::size_t first_step) {
    (void)plan, (void)planning_s, (void)first_step;
  }
  /// A macro step begins (once per step, before its first micro plan).
  virtual void on_step_start(std::size_t step, const pddl::PlanStep& macro_step,
                             const PredicateSet& perceived) {
    (void)step, (void)macro_step, (void)perceived;
  }
  /// A micro plan for the step (again after each micro repair).
  virtual void on_micro_plan(std::size_t step, const std::vector<pddl::PlanStep>& plan,
                             double planning_s) {
    (void)step, (void)plan, (void)planning_s;
  }
  virtual void on_micro_action(std::size_t step, const pddl::PlanStep& action) {
    (void)step, (void)action;
  }
  virtual void on_micro_action_done(std::size_t step, const pddl::PlanStep& action,
                                    const SkillResult& result) {
    (void)step, (void)action, (void)result;
  }
  virtual void on_repair(const RepairRecord& repair) { (void)repair; }
  /// A macro step ends (success: its effects hold by perception).
  virtual void on_step_end(std::size_t step, const PredicateSet& perceived, bool success) {
    (void)step, (void)perceived, (void)success;
  }
};

/// Passes every call on to several observers, in order (not owned).
class HierarchicalObserverList : public HierarchicalObserver {
 public:
  void add(HierarchicalObserver* observer) {
    if (observer) observers_.push_back(observer);
  }
  void on_macro_plan(const std::vector<pddl::PlanStep>& plan, double planning_s,
                     std::size_t first_step) override {
    for (auto* o : observers_) o->on_macro_plan(plan, planning_s, first_step);
  }
  void on_step_start(std::size_t step, const pddl::PlanStep& macro_step,
                     const PredicateSet& perceived) override {
    for (auto* o : observers_) o->on_step_start(step, macro_step, perceived);
  }
  void on_micro_plan(std::size_t step, const std::vector<pddl::PlanStep>& plan,
                     double planning_s) override {
    for (auto* o : observers_) o->on_micro_plan(step, plan, planning_s);
  }
  void on_micro_action(std::size_t step, const pddl::PlanStep& action) override {
    for (auto* o : observers_) o->on_micro_action(step, action);
  }
  void on_micro_action_done(std::size_t step, const pddl::PlanStep& action,
                            const SkillResult& result) override {
    for (auto* o : observers_) o->on_micro_action_done(step, action, result);
  }
  void on_repair(const RepairRecord& repair) override {
    for (auto* o : observers_) o->on_repair(repair);
  }
  void on_step_end(std::size_t step, const PredicateSet& perceived, bool success) override {
    for (auto* o : observers_) o->on_step_end(step, perceived, success);
  }

 private:
  std::vector<HierarchicalObserver*> observers_;
};

/// Default of HierarchicalPlannerOptions::micro_timeout_s, in seconds: a
/// micro problem (tens of objects) plans in tens of milliseconds (a planner
/// call on one: median 62 ms; a whole recipe, its macro and every micro
/// problem: under 1 s; docs/benchmarks.md).
inline constexpr double kMicroTimeoutDefaultS = 5.0;

/// The level of the hierarchy a planner call was made for.
enum class PlanningLevel { Macro, Micro };
/// "macro", "micro".
const char* to_string(PlanningLevel level);

/// One planner call of a run.
struct PlannerCallRecord {
  PlanningLevel level = PlanningLevel::Micro;
  /// 0-based macro step the call was made for (micro calls and macro
  /// re-plans); none for the first macro plan.
  std::optional<std::size_t> step;
  double seconds = 0.0;  ///< the call's wall clock (PlanResult::wall_time_s)
  PlanStatus status = PlanStatus::PlannerError;
};

/// The call that took longest (the first of equals); none without calls.
std::optional<PlannerCallRecord> slowest_planner_call(const std::vector<PlannerCallRecord>& calls);
/// The calls' seconds added up.
double planner_seconds(const std::vector<PlannerCallRecord>& calls);

/// How a run ended. The printable name (to_string) is the run reports'
/// `failure_kind` when no skill failed.
enum class HierarchicalStatus {
  Success,          ///< every macro step's effects hold
  MacroUnsolvable,  ///< no macro plan (at the start, or on a macro re-plan)
  MicroUnsolvable,  ///< a step's micro problem has no plan and no macro re-plan is left
  SkillFailed,      ///< a micro action failed and no repair was allowed (no monitoring, or no micro
                    ///< repairs)
  Diverged,         ///< the world differs from what the micro plan needs and no repair was allowed
  RepairsExhausted,  ///< a step still diverged after options.max_micro_repairs micro repairs
  PlannerError,      ///< a planner failed (a macro time-out, crash, rejected input) or a plan names
                     ///< an unknown operator
  MicroTimeout,      ///< a step's micro planner call reached options.micro_timeout_s and no macro
                     ///< re-plan is left
};
/// "success", "macro-unsolvable", "micro-unsolvable", "skill-failed",
/// "diverged", "repairs-exhausted", "planner-error", "micro-timeout".
const char* to_string(HierarchicalStatus status);

struct HierarchicalResult {
  bool success = false;
  HierarchicalStatus status = HierarchicalStatus::PlannerError;
  std::vector<pddl::PlanStep> macro_plan;
  double macro_planning_s = 0.0;
  std::vector<MacroStepRecord> steps;  ///< the steps attempted (the last is the failing one)
  /// On failure: the macro step, the micro action (when one was refused) and why.
  std::optional<std::size_t> failed_step;
  std::string failed_macro_action;
  std::optional<pddl::PlanStep> failed_micro_action;
  /// The failure kind of the SkillResult of failed_micro_action (None when no
  /// micro action failed).
  SkillFailure skill_failure = SkillFailure::None;
  std::string reason;
  std::vector<RepairRecord> repairs;             ///< in order
  std::vector<PlannerCallRecord> planner_calls;  ///< every planner call, in order
  /// Repairs whose re-plan was found.
  std::size_t repaired() const;
  std::size_t micro_length() const;
  double micro_planning_s() const;
  /// "macro step 3 (pour_ice_1), micro action (pick-from-cell cup_ice cell_0_1): REASON"; "" on
  /// success.
  std::string failure_text() const;
  /// failure_text() without its "macro step N (ACTION)" or "macro planning"
  /// head: "micro action (pick-from-cell cup_ice cell_0_1): REASON" or
  /// "REASON"; "" on success.
  std::string failure_reason() const;
  /// The skill's failure kind (skill_failure_name) when a micro action
  /// failed, else the status (to_string(status)): "no-candidate",
  /// "micro-unsolvable", ...; "success" on success.
  std::string failure_kind() const;
};

struct HierarchicalPlannerOptions {
  /// When set, every micro problem is written there as step_<k>_<macro action>.pddl
  /// and its plan as step_<k>_<macro action>.plan (k 1-based), with
  /// micro_domain.pddl, macro_domain.pddl and macro_problem.pddl.
  std::optional<std::filesystem::path> problem_directory;
  /// Perceive after every micro action and check the rest of the plan (see above).
  bool monitor = true;
  /// Micro re-plans per macro step (0: a divergence ends the run).
  std::size_t max_micro_repairs = 3;
  /// Macro re-plans per run (0: a micro problem without a plan ends the run).
  std::size_t max_macro_replans = 2;
  /// Wall-clock limit of each micro planner call, seconds (> 0, finite; the
  /// micro planner's own limit applies too when shorter). Reaching it counts
  /// as "no micro plan" (see above).
  double micro_timeout_s = kMicroTimeoutDefaultS;
  /// Told of the run's progress; not owned, may be null.
  HierarchicalObserver* observer = nullptr;
};

class HierarchicalPlanner {
 public:
  /// The planners must outlive this object. Throws foon::InputError when the
  /// builder's micro domain lacks a word of foon/planning/micro_vocabulary.hpp,
  /// foon::Error when options.micro_timeout_s is not a positive number.
  HierarchicalPlanner(Planner& macro_planner, Planner& micro_planner, MicroProblemBuilder builder,
                      HierarchicalPlannerOptions options = {});
  HierarchicalResult run(const MacroTranslation& macro, Perceiver& perceiver,
                         SkillExecutor& executor) const;

 private:
  Planner& macro_planner_;
  Planner& micro_planner_;
  MicroProblemBuilder builder_;
  HierarchicalPlannerOptions options_;
};

}  // namespace foon
