// HierarchicalPlanner: macro plan, then per step micro plan and execution.
#include "foon/planning/hierarchical_planner.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <utility>

#include "foon/error.hpp"
#include "foon/graph/universal_merge.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/kitchen_reading.hpp"
#include "foon/planning/micro_vocabulary.hpp"

namespace foon {
namespace {

bool mentions(const pddl::Atom& atom, const std::set<std::string>& names) {
  for (const std::string& arg : atom.args)
    if (names.count(arg)) return true;
  return false;
}

void drop_mentions(std::vector<pddl::Atom>& atoms, const std::set<std::string>& names) {
  atoms.erase(std::remove_if(atoms.begin(), atoms.end(),
                             [&](const pddl::Atom& a) { return mentions(a, names); }),
              atoms.end());
}

pddl::Condition drop_mentions(const pddl::Condition& condition,
                              const std::set<std::string>& names) {
  using Kind = pddl::Condition::Kind;
  if (condition.kind == Kind::Atom)
    return mentions(condition.atom, names) ? pddl::Condition::make_true() : condition;
  if (condition.kind == Kind::And) {
    std::vector<pddl::Condition> children;
    for (const pddl::Condition& child : condition.children) {
      pddl::Condition kept = drop_mentions(child, names);
      if (kept.kind != Kind::True) children.push_back(std::move(kept));
    }
    return children.empty() ? pddl::Condition::make_true()
                            : pddl::Condition::make_and(std::move(children));
  }
  return condition;
}

/// True when the scene holds what the macro init atom says.
bool scene_holds(const pddl::Atom& atom, const InstanceMap& instances) {
  const auto known = [&](const std::string& name) {
    return name == "table" || name == "air" || instances.is_ingredient(name) ||
           !instances.candidates(name).empty();
  };
  for (const std::string& arg : atom.args)
    if (!known(arg)) return false;
  if (atom.args.size() == 2) {
    const std::string& container = atom.predicate == "in" ? atom.args[0] : atom.args[1];
    const std::string& thing = atom.predicate == "in" ? atom.args[1] : atom.args[0];
    if ((atom.predicate == "in" || atom.predicate == "under") && instances.is_ingredient(thing) &&
        instances.candidates(thing).empty() && container != "table")
      return instances.holds(container, thing);
  }
  return true;
}

}  // namespace

std::vector<NodeIndex> recipe_goal_nodes(const FoonGraph& recipe) {
  std::vector<NodeIndex> nodes = recipe.goal_nodes();
  const std::vector<FunctionalUnit>& units = recipe.units();
  for (auto unit = units.rbegin(); nodes.empty() && unit != units.rend(); ++unit)
    for (const UnitObject& output : unit->outputs) nodes.push_back(output.node);
  return nodes;
}

MacroTranslation scene_macro_problem(const std::vector<FoonGraph>& recipes,
                                     const FoonGraph& goal_recipe, const InstanceMap& instances,
                                     const std::set<std::string>& missing) {
  // A recipe planned alone is planned as `foon plan` plans it: read as a
  // cook (kitchen_reading.hpp) when its units do not follow in file order.
  KitchenReading reading;
  const bool alone = recipes.size() == 1 && recipes.front() == goal_recipe;
  if (alone) reading = read_as_cook(goal_recipe);
  const bool as_cook = alone && !reading.literal;
  const FoonGraph& goal_graph = as_cook ? reading.graph : goal_recipe;
  std::vector<pddl::Condition> goal;
  for (NodeIndex index : recipe_goal_nodes(goal_graph))
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(goal_graph.object(index)))
      goal.push_back(pddl::Condition::make_atom(atom));
  if (goal.empty())
    throw InputError("the goal recipe has no goal node: none marked '!' and no unit with outputs");
  MacroTranslatorOptions translator_options;
  if (as_cook) translator_options.start_nodes = reading.start_nodes;
  FoonGraph universal = as_cook ? reading.graph : merge_universal(recipes);
  for (NodeIndex index : universal.goal_nodes()) universal.set_goal(index, false);
  MacroTranslation macro = MacroTranslator(translator_options).translate(universal);
  macro.problem.goal = drop_mentions(pddl::Condition::make_and(std::move(goal)), missing);
  std::vector<pddl::Atom> init;
  for (const pddl::Atom& atom : macro.problem.init)
    if (scene_holds(atom, instances) && !mentions(atom, missing)) init.push_back(atom);
  macro.problem.init = std::move(init);
  if (!missing.empty()) {
    std::vector<pddl::Action> actions;
    std::vector<std::size_t> units;
    for (std::size_t i = 0; i < macro.domain.actions.size(); ++i) {
      pddl::Action action = macro.domain.actions[i];
      drop_mentions(action.add, missing);
      drop_mentions(action.del, missing);
      action.precondition = drop_mentions(action.precondition, missing);
      if (action.add.empty()) continue;
      actions.push_back(std::move(action));
      units.push_back(macro.operator_units[i]);
    }
    macro.domain.actions = std::move(actions);
    macro.operator_units = std::move(units);
  }
  return macro;
}

std::size_t HierarchicalResult::micro_length() const {
  std::size_t n = 0;
  for (const MacroStepRecord& step : steps) n += step.micro_plan.size();
  return n;
}

double HierarchicalResult::micro_planning_s() const {
  double s = 0.0;
  for (const MacroStepRecord& step : steps) s += step.planning_s;
  return s;
}

std::string HierarchicalResult::failure_text() const {
  if (success) return "";
  const std::string head = failed_step ? "macro step " + std::to_string(*failed_step + 1) + " (" +
                                             failed_macro_action + ")"
                                       : std::string("macro planning");
  return head + (failed_micro_action ? ", " : ": ") + failure_reason();
}

std::string HierarchicalResult::failure_reason() const {
  if (success) return "";
  if (failed_micro_action) return "micro action " + failed_micro_action->text() + ": " + reason;
  return reason;
}

std::string HierarchicalResult::failure_kind() const {
  if (failed_micro_action && skill_failure != SkillFailure::None)
    return skill_failure_name(skill_failure);
  return to_string(status);
}

const char* to_string(HierarchicalStatus status) {
  switch (status) {
    case HierarchicalStatus::Success:
      return "success";
    case HierarchicalStatus::MacroUnsolvable:
      return "macro-unsolvable";
    case HierarchicalStatus::MicroUnsolvable:
      return "micro-unsolvable";
    case HierarchicalStatus::SkillFailed:
      return "skill-failed";
    case HierarchicalStatus::Diverged:
      return "diverged";
    case HierarchicalStatus::RepairsExhausted:
      return "repairs-exhausted";
    case HierarchicalStatus::PlannerError:
      return "planner-error";
    case HierarchicalStatus::MicroTimeout:
      return "micro-timeout";
  }
  return "planner-error";
}

const char* to_string(PlanningLevel level) {
  return level == PlanningLevel::Macro ? "macro" : "micro";
}

std::optional<PlannerCallRecord> slowest_planner_call(const std::vector<PlannerCallRecord>& calls) {
  std::optional<PlannerCallRecord> slowest;
  for (const PlannerCallRecord& call : calls)
    if (!slowest || call.seconds > slowest->seconds) slowest = call;
  return slowest;
}

double planner_seconds(const std::vector<PlannerCallRecord>& calls) {
  double s = 0.0;
  for (const PlannerCallRecord& call : calls) s += call.seconds;
  return s;
}

HierarchicalPlanner::HierarchicalPlanner(Planner& macro_planner, Planner& micro_planner,
                                         MicroProblemBuilder builder,
                                         HierarchicalPlannerOptions options)
    : macro_planner_(macro_planner),
      micro_planner_(micro_planner),
      builder_(std::move(builder)),
      options_(std::move(options)) {
  if (!(options_.micro_timeout_s > 0) || !std::isfinite(options_.micro_timeout_s))
    throw Error("HierarchicalPlannerOptions::micro_timeout_s must be a positive number of seconds");
  micro::check_micro_vocabulary(builder_.domain());
}

namespace {

std::string atoms_text(const std::vector<pddl::Atom>& atoms, std::size_t at_most = 6) {
  std::string out;
  for (std::size_t i = 0; i < atoms.size() && i < at_most; ++i)
    out += (i ? " " : "") + to_string(atoms[i]);
  if (atoms.size() > at_most) out += " (+" + std::to_string(atoms.size() - at_most) + " more)";
  return out;
}

/// The macro state after `done` steps from `problem`'s init (steps that
/// applied; the prefix of a run always does).
std::vector<pddl::Atom> progressed_state(const pddl::Domain& domain, const pddl::Problem& problem,
                                         const std::vector<pddl::PlanStep>& done) {
  return pddl::validate_plan(domain, problem, done).final_state;
}

}  // namespace

std::string Divergence::text() const {
  std::string out =
      micro_action ? "after " + micro_action->text() : std::string("at the end of the step");
  if (!expected_not_observed.empty()) out += ": expected " + atoms_text(expected_not_observed);
  if (!observed_not_expected.empty()) out += ", observed " + atoms_text(observed_not_expected);
  if (!reason.empty()) out += ": " + reason;
  return out;
}

std::size_t HierarchicalResult::repaired() const {
  std::size_t n = 0;
  for (const RepairRecord& r : repairs) n += r.replanned ? 1 : 0;
  return n;
}

namespace {

/// A planner outcome that is neither a plan nor a proof that there is none.
bool planner_failed(PlanStatus status) {
  return status != PlanStatus::Solved && status != PlanStatus::Unsolvable;
}

/// What a step's attempts move out of a skill's way (see the top of the header).
struct ClearingState {
  std::vector<pddl::Atom>
      moved;  ///< (on cell object): every object moved out of the way in this step
  std::vector<pddl::Atom>
      to_clear;  ///< ... of which those not moved yet, and the held item set down
  std::vector<pddl::Atom> not_yet;  ///< the blocked skill's effects, kept false while clearing
  std::set<std::string> cleared;    ///< objects asked to move (once each per step)
  std::string detail;               ///< for the next repair record
  bool just_cleared = false;        ///< the last attempt was a clearing plan that finished
};

/// The macro step being worked on, and what its attempts found.
struct StepWork {
  std::size_t k = 0;  ///< 0-based position in the macro plan in force
  pddl::PlanStep macro_step;
  std::size_t action = 0;  ///< its operator's index in the macro domain in force
  PredicateSet layout;     ///< perceived when the step began, for put-back goals
  std::string step_name;   ///< "step_<k+1>_<action>", the stem of its PDDL files
  MacroStepRecord record;
  std::optional<Divergence> divergence;  ///< why the last attempt did not finish the step
  ClearingState clearing;
  bool clearing_phase = false;  ///< the attempt under way plans the clearing moves only
  bool replan_macro = false;    ///< the step's micro problem had no plan: a macro repair may follow
  std::string macro_detail;     ///< the step's preconditions perception contradicts
};

enum class AttemptOutcome { StepDone, Diverged, NoMicroPlan, RunEnds };
enum class StepOutcome { Done, MacroRepaired, RunEnds };

/// One HierarchicalPlanner::run: a worklist of macro steps, each worked on by
/// micro attempts with monitoring (clearing the way when a skill is blocked),
/// and a macro repair when a step's micro problem has no plan.
class HierarchicalRun {
 public:
  HierarchicalRun(Planner& macro_planner, Planner& micro_planner,
                  const MicroProblemBuilder& builder, const HierarchicalPlannerOptions& options,
                  const MacroTranslation& macro, Perceiver& perceiver, SkillExecutor& executor)
      : macro_planner_(macro_planner),
        micro_planner_(micro_planner),
        builder_(builder),
        options_(options),
        macro_(macro),
        perceiver_(perceiver),
        executor_(executor),
        observer_(options.observer ? *options.observer : no_observer_),
        macro_domain_(macro.domain) {}

  HierarchicalResult run() {
    write_run_files();
    if (!plan_macro()) return result_;
    std::size_t k = 0;
    while (k < result_.macro_plan.size()) {
      const StepOutcome outcome = run_step(k);
      if (outcome == StepOutcome::RunEnds) return result_;
      if (outcome == StepOutcome::Done)
        ++k;  // after a macro repair, position k again under the new plan
    }
    result_.failed_step.reset();
    result_.failed_macro_action.clear();
    result_.failed_micro_action.reset();
    result_.skill_failure = SkillFailure::None;
    result_.reason.clear();
    result_.success = true;
    result_.status = HierarchicalStatus::Success;
    return result_;
  }

 private:
  void write_run_files() const {
    const auto& dir = options_.problem_directory;
    if (!dir) return;
    std::error_code ec;
    std::filesystem::create_directories(*dir, ec);
    if (ec) throw IoError("cannot create directory '" + dir->string() + "': " + ec.message());
    pddl::write_text_file_atomically(*dir / "macro_domain.pddl", pddl::write_domain(macro_.domain));
    pddl::write_text_file_atomically(*dir / "macro_problem.pddl",
                                     pddl::write_problem(macro_.problem));
    pddl::write_text_file_atomically(*dir / "micro_domain.pddl",
                                     pddl::write_domain(builder_.domain()));
  }

  void write_file(const std::string& name, const std::string& text) const {
    if (options_.problem_directory)
      pddl::write_text_file_atomically(*options_.problem_directory / name, text);
  }

  /// Stage 1: the first macro plan.
  bool plan_macro() {
    const PlanResult macro_plan = macro_planner_.solve(macro_.domain, macro_.problem);
    record_call(PlanningLevel::Macro, std::nullopt, macro_plan);
    result_.macro_planning_s = macro_plan.wall_time_s;
    if (!macro_plan.solved()) {
      result_.reason =
          "no macro plan: " + std::string(to_string(macro_plan.status)) + " " + macro_plan.message;
      result_.status = planner_failed(macro_plan.status) ? HierarchicalStatus::PlannerError
                                                         : HierarchicalStatus::MacroUnsolvable;
      return false;
    }
    result_.macro_plan = macro_plan.steps;
    observer_.on_macro_plan(result_.macro_plan, macro_plan.wall_time_s, 0);
    return true;
  }

  /// One macro step: micro attempts until its effects hold, the run ends, or
  /// its micro problem has no plan (then a macro repair, when one is left).
  StepOutcome run_step(std::size_t k) {
    StepWork work;
    work.k = k;
    work.macro_step = result_.macro_plan[k];
    work.record.index = k;
    work.record.macro_action = work.macro_step.action;
    result_.failed_step = k;
    result_.failed_macro_action = work.macro_step.action;
    result_.failed_micro_action.reset();
    result_.skill_failure = SkillFailure::None;
    const auto action =
        std::find_if(macro_domain_.actions.begin(), macro_domain_.actions.end(),
                     [&](const pddl::Action& a) { return a.name == work.macro_step.action; });
    if (action == macro_domain_.actions.end()) {
      result_.reason = "the macro plan names an unknown operator";
      result_.status = HierarchicalStatus::PlannerError;
      result_.steps.push_back(work.record);
      return StepOutcome::RunEnds;
    }
    work.action = static_cast<std::size_t>(action - macro_domain_.actions.begin());
    work.record.micro_goal = builder_.micro_goal(*action);
    work.layout = perceiver_.perceive();
    observer_.on_step_start(k, work.macro_step, work.layout);
    work.step_name = "step_" + std::to_string(k + 1) + "_" + work.macro_step.action;
    for (std::size_t attempt = 0;; ++attempt) {
      const AttemptOutcome outcome = attempt_micro(work, attempt);
      if (outcome == AttemptOutcome::StepDone) {
        result_.steps.push_back(work.record);
        observer_.on_step_end(k, perceiver_.perceive(), true);
        return StepOutcome::Done;
      }
      if (outcome == AttemptOutcome::RunEnds) return StepOutcome::RunEnds;
      if (outcome == AttemptOutcome::NoMicroPlan) break;
    }
    end_failed_step(work);
    if (!work.replan_macro || macro_replans_ >= options_.max_macro_replans)
      return StepOutcome::RunEnds;
    return repair_macro(work) ? StepOutcome::MacroRepaired : StepOutcome::RunEnds;
  }

  void end_failed_step(const StepWork& work) {
    result_.steps.push_back(work.record);
    observer_.on_step_end(work.k, perceiver_.perceive(), false);
  }

  const pddl::Action& macro_action(const StepWork& work) const {
    return macro_domain_.actions[work.action];
  }

  /// The step's micro problem from `state`; while clearing, its goal is the
  /// clearing moves with the blocked skill's effects kept false.
  pddl::Problem micro_problem(const StepWork& work, const PredicateSet& state) const {
    pddl::Problem p = builder_.build(macro_action(work), state, "micro-" + work.macro_step.action,
                                     &work.layout, work.clearing.moved);
    if (work.clearing_phase) {
      std::vector<pddl::Condition> goals;
      for (const pddl::Atom& atom : work.clearing.to_clear)
        goals.push_back(pddl::Condition::make_atom(atom));
      for (const pddl::Atom& atom : work.clearing.not_yet)
        goals.push_back(pddl::Condition::make_not(pddl::Condition::make_atom(atom)));
      p.goal = pddl::Condition::make_and(std::move(goals));
    }
    return p;
  }

  /// Stage 2: one micro attempt (the first plan, or a micro repair), with
  /// monitoring. An object in a skill's way is moved first, by a plan of its
  /// own (one plan for both could do the skill before the move); the step is
  /// then planned again with the object where it went.
  AttemptOutcome attempt_micro(StepWork& work, std::size_t attempt) {
    ClearingState& clearing = work.clearing;
    // (An object just moved out of the way: the skill is tried again.)
    if (attempt > 0 && attempt > options_.max_micro_repairs + clearing.cleared.size() &&
        !clearing.just_cleared) {
      end_repairs_exhausted(work, attempt);
      return AttemptOutcome::RunEnds;
    }
    clearing.just_cleared = false;
    work.clearing_phase = !clearing.to_clear.empty();
    const PredicateSet perceived = perceiver_.perceive();
    const pddl::Problem problem = micro_problem(work, perceived);
    const std::string suffix = attempt == 0 ? "" : ".repair" + std::to_string(attempt);
    if (options_.problem_directory)
      write_file(work.step_name + suffix + ".pddl", pddl::write_problem(problem));
    const PlanResult micro_plan =
        micro_planner_.solve_within(builder_.domain(), problem, options_.micro_timeout_s);
    record_call(PlanningLevel::Micro, work.k, micro_plan);
    work.record.planning_s += micro_plan.wall_time_s;
    if (attempt > 0) {
      RepairRecord repair{RepairRecord::Level::Micro, work.k, *work.divergence, micro_plan.solved(),
                          clearing.detail};
      clearing.detail.clear();
      result_.repairs.push_back(repair);
      observer_.on_repair(repair);
    }
    if (!micro_plan.solved()) {
      note_no_micro_plan(work, micro_plan, perceived);
      return AttemptOutcome::NoMicroPlan;
    }
    work.record.micro_plan = micro_plan.steps;
    observer_.on_micro_plan(work.k, micro_plan.steps, micro_plan.wall_time_s);
    if (options_.problem_directory) {
      std::string text;
      for (const pddl::PlanStep& step : micro_plan.steps) text += step.text() + "\n";
      write_file(work.step_name + suffix + ".plan", text);
    }
    work.divergence.reset();
    if (!execute_micro_plan(work, problem, micro_plan.steps)) return AttemptOutcome::RunEnds;
    if (work.divergence) return AttemptOutcome::Diverged;
    if (work.clearing_phase) {
      // Moved: the step's own plan next (made even at the repair bound).
      Divergence d;
      d.step = work.k;
      d.reason = "moved out of the way: " + atoms_text(clearing.to_clear, 12);
      clearing.to_clear.clear();
      clearing.not_yet.clear();
      clearing.just_cleared = true;
      work.divergence = d;
      return AttemptOutcome::Diverged;
    }
    return check_step_effects(work);
  }

  /// The micro repairs are used up (or none are allowed): the run ends with the last divergence.
  void end_repairs_exhausted(StepWork& work, std::size_t attempt) {
    const Divergence& divergence = *work.divergence;
    result_.reason = divergence.reason.empty() ? divergence.text() : divergence.reason;
    if (options_.max_micro_repairs > 0) {
      result_.reason += " (after " + std::to_string(attempt - 1) + " micro repairs)";
      result_.status = HierarchicalStatus::RepairsExhausted;
    } else {
      result_.status = divergence.skill_failure != SkillFailure::None
                           ? HierarchicalStatus::SkillFailed
                           : HierarchicalStatus::Diverged;
    }
    end_failed_step(work);
  }

  /// The micro problem has no plan: why, naming which of the step's own
  /// preconditions perception contradicted when the step began, or
  /// contradicts now without the step consuming them itself (its delete
  /// effects). A macro repair may follow.
  void note_no_micro_plan(StepWork& work, const PlanResult& micro_plan,
                          const PredicateSet& perceived) {
    result_.reason =
        "no micro plan: " + std::string(to_string(micro_plan.status)) + " " + micro_plan.message;
    // A micro call that reached its limit is stuck, not failed: like no plan, typed as such.
    result_.status = micro_plan.status == PlanStatus::Timeout ? HierarchicalStatus::MicroTimeout
                     : planner_failed(micro_plan.status)      ? HierarchicalStatus::PlannerError
                                                              : HierarchicalStatus::MicroUnsolvable;
    const MicroWorld& world = builder_.instances().world();
    const PredicateSet at_start = world.completed(work.layout);
    const PredicateSet now = world.completed(perceived);
    std::set<pddl::Atom> consumed;
    for (const pddl::Atom& atom : macro_action(work).del) {
      try {
        for (const pddl::Atom& g : builder_.ground(atom)) consumed.insert(g);
      } catch (const InputError&) {
      }
    }
    std::vector<pddl::Atom> contradicted;
    for (const pddl::Atom& atom : builder_.grounded_preconditions(macro_action(work)))
      if (!at_start.count(atom) || (!now.count(atom) && !consumed.count(atom)))
        contradicted.push_back(atom);
    if (!contradicted.empty()) {
      work.macro_detail = "no longer holds: " + atoms_text(contradicted, 12);
      result_.reason += " (" + work.macro_detail + ")";
    }
    work.replan_macro = options_.max_macro_replans > 0;
  }

  /// Executes the micro plan, monitoring after each action (options.monitor).
  /// Stops at the first divergence (work.divergence). False: the run ends
  /// (a skill failed without monitoring).
  bool execute_micro_plan(StepWork& work, const pddl::Problem& problem,
                          const std::vector<pddl::PlanStep>& plan) {
    const pddl::PlanValidator expected_model(builder_.domain(), problem);
    for (std::size_t m = 0; m < plan.size() && !work.divergence; ++m) {
      const pddl::PlanStep& micro_step = plan[m];
      SkillContext context;
      context.previous = previous_micro_;
      if (m + 1 < plan.size()) context.next = plan[m + 1];
      observer_.on_micro_action(work.k, micro_step);
      const SkillResult done = executor_.execute_in_context(micro_step, context);
      observer_.on_micro_action_done(work.k, micro_step, done);
      previous_micro_ = micro_step;
      work.record.actions.push_back({micro_step, done});
      if (done.success) work.record.executed.push_back(micro_step);
      if (!done.success && !options_.monitor) {
        result_.failed_micro_action = micro_step;
        result_.skill_failure = done.failure;
        result_.reason = done.reason;
        result_.status = HierarchicalStatus::SkillFailed;
        end_failed_step(work);
        return false;
      }
      if (options_.monitor) monitor_after(work, expected_model, plan, m, done);
    }
    return true;
  }

  /// Monitoring after micro action m: what the plan expected against what is
  /// perceived; sets work.divergence when the action failed or the rest of
  /// the plan no longer applies or no longer reaches the step's goal.
  void monitor_after(StepWork& work, const pddl::PlanValidator& expected_model,
                     const std::vector<pddl::PlanStep>& plan, std::size_t m,
                     const SkillResult& done) {
    const pddl::PlanStep& micro_step = plan[m];
    const PredicateSet observed_raw = perceiver_.perceive();
    const pddl::Problem now = micro_problem(work, observed_raw);
    const std::vector<pddl::PlanStep> prefix(plan.begin(), plan.begin() + m + 1);
    const ClearingState& clearing = work.clearing;
    if (!done.success && options_.max_micro_repairs > 0 && !done.blocked_by.empty() &&
        !done.clear_to.empty() && builder_.instances().world().find_item(done.blocked_by) &&
        !clearing.cleared.count(done.blocked_by))
      start_clearing(work, expected_model, plan, m, observed_raw, done);
    const std::vector<pddl::PlanStep> rest(plan.begin() + m + 1, plan.end());
    const pddl::PlanValidation still = pddl::PlanValidator(builder_.domain(), now).validate(rest);
    if (done.success && still.valid) return;
    Divergence d;
    d.step = work.k;
    d.micro_action = micro_step;
    const std::vector<pddl::Atom> expected_state = expected_model.validate(prefix).final_state;
    const std::set<pddl::Atom> expected(expected_state.begin(), expected_state.end());
    const std::set<pddl::Atom> observed(now.init.begin(), now.init.end());
    for (const pddl::Atom& atom : expected)
      if (!observed.count(atom)) d.expected_not_observed.push_back(atom);
    for (const pddl::Atom& atom : observed)
      if (!expected.count(atom)) d.observed_not_expected.push_back(atom);
    d.reason = !done.success ? done.reason : "the rest of the plan fails: " + still.message;
    if (!done.success) {
      d.skill_failure = done.failure;
      result_.failed_micro_action = micro_step;
      result_.skill_failure = done.failure;
    }
    work.divergence = d;
  }

  /// Stage 3, clearing the way: micro action m failed with an object in its
  /// way; the goal (on clear_to blocked_by) joins the step's micro problems.
  void start_clearing(StepWork& work, const pddl::PlanValidator& expected_model,
                      const std::vector<pddl::PlanStep>& plan, std::size_t m,
                      const PredicateSet& observed_raw, const SkillResult& done) {
    ClearingState& clearing = work.clearing;
    const MicroWorld& world = builder_.instances().world();
    clearing.cleared.insert(done.blocked_by);
    const pddl::Atom moved{micro::kOn, {done.clear_to, done.blocked_by}};
    // (a regrasp: set down and taken again; the step need not leave it there)
    if (!done.regrasp) clearing.moved.push_back(moved);
    clearing.to_clear.push_back(moved);
    // The clearing plan must not do the blocked skill to free the hand:
    // what it would add (apart from the hand's atoms) stays false.
    const std::vector<pddl::PlanStep> before_it(plan.begin(), plan.begin() + m);
    const std::vector<pddl::PlanStep> prefix(plan.begin(), plan.begin() + m + 1);
    const std::vector<pddl::Atom> state_before = expected_model.validate(before_it).final_state;
    const std::vector<pddl::Atom> state_after = expected_model.validate(prefix).final_state;
    const std::set<pddl::Atom> had(state_before.begin(), state_before.end());
    const auto names = [](const pddl::Atom& atom, const char* word) {
      return std::find(atom.args.begin(), atom.args.end(), word) != atom.args.end();
    };
    for (const pddl::Atom& atom : state_after)
      if (!had.count(atom) && !observed_raw.count(atom) && !names(atom, micro::kHand) &&
          !names(atom, micro::kAir))
        clearing.not_yet.push_back(atom);
    // What the hand holds is set down on the table first (not put into
    // some container to free the hand).
    for (const pddl::Atom& atom : observed_raw)
      if (atom.predicate == micro::kIn && atom.args.size() == 2 && atom.args[0] == micro::kHand &&
          atom.args[1] != micro::kAir && world.find_item(atom.args[1]))
        clearing.to_clear.push_back({micro::kOnTable, {atom.args[1]}});
    clearing.detail =
        done.regrasp
            ? "setting " + done.blocked_by + " down on " + done.clear_to + " to grasp it again"
            : "moving " + done.blocked_by + " out of the way to " + done.clear_to;
  }

  /// The micro plan ran: do the step's effects hold by perception?
  AttemptOutcome check_step_effects(StepWork& work) {
    const PredicateSet after = builder_.instances().world().completed(perceiver_.perceive());
    std::vector<pddl::Atom> unmet;
    for (const pddl::Atom& atom : work.record.micro_goal)
      if (!after.count(atom)) unmet.push_back(atom);
    if (unmet.empty()) return AttemptOutcome::StepDone;
    Divergence d;
    d.step = work.k;
    d.expected_not_observed = unmet;
    d.reason = "effect " + to_string(unmet.front()) + " does not hold after the micro plan";
    if (!options_.monitor) {
      result_.reason = d.reason;
      result_.status = HierarchicalStatus::Diverged;
      end_failed_step(work);
      return AttemptOutcome::RunEnds;
    }
    work.divergence = d;
    return AttemptOutcome::Diverged;
  }

  /// Stage 4, macro repair: plan again from the current symbolic state (the
  /// macro init progressed by the steps done, minus what perception
  /// contradicts; minus the failing operator when nothing is contradicted).
  /// True: the plan from position k on is replaced.
  bool repair_macro(StepWork& work) {
    const std::size_t k = work.k;
    ++macro_replans_;
    const std::vector<pddl::PlanStep> done(result_.macro_plan.begin(),
                                           result_.macro_plan.begin() + k);
    std::vector<pddl::Atom> state = progressed_state(macro_.domain, macro_.problem, done);
    const bool contradicted = drop_contradicted(state);
    RepairRecord repair;
    repair.level = RepairRecord::Level::Macro;
    repair.step = k;
    repair.cause.step = k;
    repair.cause.reason = result_.reason;
    repair.detail = work.macro_detail;
    if (!contradicted) {
      // Everything the step needs holds, yet its micro problem has no plan: choose another unit.
      macro_domain_.actions.erase(macro_domain_.actions.begin() +
                                  static_cast<std::ptrdiff_t>(work.action));
      repair.detail += (repair.detail.empty() ? "" : "; ") + std::string("operator ") +
                       work.macro_step.action + " left out";
    }
    pddl::Problem replanned = macro_.problem;
    replanned.init = state;
    const PlanResult again = macro_planner_.solve(macro_domain_, replanned);
    record_call(PlanningLevel::Macro, k, again);
    result_.macro_planning_s += again.wall_time_s;
    repair.replanned = again.solved();
    result_.repairs.push_back(repair);
    observer_.on_repair(repair);
    if (!again.solved()) {
      result_.reason +=
          "; macro re-plan from the current state: " + std::string(to_string(again.status)) +
          (again.message.empty() ? "" : " " + again.message);
      result_.status = planner_failed(again.status) ? HierarchicalStatus::PlannerError
                                                    : HierarchicalStatus::MacroUnsolvable;
      return false;
    }
    result_.macro_plan.resize(k);
    result_.macro_plan.insert(result_.macro_plan.end(), again.steps.begin(), again.steps.end());
    result_.steps.pop_back();  // the step is attempted again under the new plan
    observer_.on_macro_plan(again.steps, again.wall_time_s, k);
    return true;
  }

  void record_call(PlanningLevel level, std::optional<std::size_t> step, const PlanResult& r) {
    result_.planner_calls.push_back({level, step, r.wall_time_s, r.status});
  }

  /// Drops from the macro `state` the atoms whose grounding perception
  /// contradicts; true when there was one.
  bool drop_contradicted(std::vector<pddl::Atom>& state) const {
    const PredicateSet now = builder_.instances().world().completed(perceiver_.perceive());
    bool contradicted = false;
    state.erase(std::remove_if(state.begin(), state.end(),
                               [&](const pddl::Atom& atom) {
                                 std::vector<pddl::Atom> grounded;
                                 try {
                                   grounded = builder_.ground(atom);
                                 } catch (const InputError&) {
                                   return false;  // names nothing perception can check
                                 }
                                 for (const pddl::Atom& g : grounded)
                                   if (!now.count(g)) {
                                     contradicted = true;
                                     return true;
                                   }
                                 return false;
                               }),
                state.end());
    return contradicted;
  }

  Planner& macro_planner_;
  Planner& micro_planner_;
  const MicroProblemBuilder& builder_;
  const HierarchicalPlannerOptions& options_;
  const MacroTranslation& macro_;
  Perceiver& perceiver_;
  SkillExecutor& executor_;
  HierarchicalObserver no_observer_;
  HierarchicalObserver& observer_;
  /// The macro domain in force: a macro repair may forbid an operator whose
  /// micro problem has no plan although its preconditions hold.
  pddl::Domain macro_domain_;
  std::size_t macro_replans_ = 0;
  std::optional<pddl::PlanStep> previous_micro_;  ///< the last micro action executed
  HierarchicalResult result_;
};

}  // namespace

HierarchicalResult HierarchicalPlanner::run(const MacroTranslation& macro, Perceiver& perceiver,
                                            SkillExecutor& executor) const {
  return HierarchicalRun(macro_planner_, micro_planner_, builder_, options_, macro, perceiver,
                         executor)
      .run();
}

}  // namespace foon
