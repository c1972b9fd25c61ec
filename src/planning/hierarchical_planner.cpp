// HierarchicalPlanner: macro plan, then per step micro plan and execution.
#include "foon/planning/hierarchical_planner.hpp"

#include <algorithm>
#include <system_error>
#include <utility>

#include "foon/error.hpp"
#include "foon/graph/universal_merge.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/writer.hpp"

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

MacroTranslation scene_macro_problem(const std::vector<FoonGraph>& recipes,
                                     const FoonGraph& goal_recipe, const InstanceMap& instances,
                                     const std::set<std::string>& missing) {
  std::vector<pddl::Condition> goal;
  for (NodeIndex index : goal_recipe.goal_nodes())
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(goal_recipe.object(index)))
      goal.push_back(pddl::Condition::make_atom(atom));
  if (goal.empty()) throw InputError("the goal recipe has no goal node ('!')");
  FoonGraph universal = merge_universal(recipes);
  for (NodeIndex index : universal.goal_nodes()) universal.set_goal(index, false);
  MacroTranslation macro = MacroTranslator().translate(universal);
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
  std::string out = failed_step ? "macro step " + std::to_string(*failed_step + 1) + " (" +
                                      failed_macro_action + ")"
                                : std::string("macro planning");
  if (failed_micro_action) out += ", micro action " + failed_micro_action->text();
  return out + ": " + reason;
}

HierarchicalPlanner::HierarchicalPlanner(Planner& macro_planner, Planner& micro_planner,
                                         MicroProblemBuilder builder,
                                         HierarchicalPlannerOptions options)
    : macro_planner_(macro_planner),
      micro_planner_(micro_planner),
      builder_(std::move(builder)),
      options_(std::move(options)) {}

namespace {

std::string atoms_text(const std::vector<pddl::Atom>& atoms, std::size_t at_most = 6) {
  std::string out;
  for (std::size_t i = 0; i < atoms.size() && i < at_most; ++i) out += (i ? " " : "") + to_string(atoms[i]);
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
  std::string out = micro_action ? "after " + micro_action->text() : std::string("at the end of the step");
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

HierarchicalResult HierarchicalPlanner::run(const MacroTranslation& macro, Perceiver& perceiver,
                                            SkillExecutor& executor) const {
  HierarchicalResult result;
  HierarchicalObserver no_observer;
  HierarchicalObserver& observer = options_.observer ? *options_.observer : no_observer;
  const auto& dir = options_.problem_directory;
  if (dir) {
    std::error_code ec;
    std::filesystem::create_directories(*dir, ec);
    if (ec) throw IoError("cannot create directory '" + dir->string() + "': " + ec.message());
    pddl::write_text_file_atomically(*dir / "macro_domain.pddl", pddl::write_domain(macro.domain));
    pddl::write_text_file_atomically(*dir / "macro_problem.pddl",
                                     pddl::write_problem(macro.problem));
    pddl::write_text_file_atomically(*dir / "micro_domain.pddl",
                                     pddl::write_domain(builder_.domain()));
  }
  const PlanResult macro_plan = macro_planner_.solve(macro.domain, macro.problem);
  result.macro_planning_s = macro_plan.wall_time_s;
  if (!macro_plan.solved()) {
    result.reason =
        "no macro plan: " + std::string(to_string(macro_plan.status)) + " " + macro_plan.message;
    return result;
  }
  result.macro_plan = macro_plan.steps;
  observer.on_macro_plan(result.macro_plan, macro_plan.wall_time_s, 0);
  // The macro domain in force: a macro repair may forbid an operator whose
  // micro problem has no plan although its preconditions hold.
  pddl::Domain macro_domain = macro.domain;
  std::size_t macro_replans = 0;
  std::optional<pddl::PlanStep> previous_micro;  // the last micro action executed
  const pddl::Domain& micro_domain = builder_.domain();
  const MicroWorld& world = builder_.instances().world();

  for (std::size_t k = 0; k < result.macro_plan.size(); ++k) {
    const pddl::PlanStep macro_step = result.macro_plan[k];
    const auto action =
        std::find_if(macro_domain.actions.begin(), macro_domain.actions.end(),
                     [&](const pddl::Action& a) { return a.name == macro_step.action; });
    MacroStepRecord record;
    record.index = k;
    record.macro_action = macro_step.action;
    result.failed_step = k;
    result.failed_macro_action = macro_step.action;
    result.failed_micro_action.reset();
    if (action == macro_domain.actions.end()) {
      result.reason = "the macro plan names an unknown operator";
      result.steps.push_back(record);
      return result;
    }
    record.micro_goal = builder_.micro_goal(*action);
    const PredicateSet layout = perceiver.perceive();  // the step's start, for put-back goals
    observer.on_step_start(k, macro_step, layout);
    const std::string step_name = "step_" + std::to_string(k + 1) + "_" + macro_step.action;
    const auto end_failed_step = [&]() -> HierarchicalResult& {
      result.steps.push_back(record);
      observer.on_step_end(k, perceiver.perceive(), false);
      return result;
    };

    // Attempts: the first plan, then one per micro repair.
    std::optional<Divergence> divergence;  // why the last attempt did not finish the step
    std::vector<pddl::Atom> clearing;      // objects moved out of a skill's way (on cell object)
    std::vector<pddl::Atom> to_clear;      // ... of which those not moved yet
    std::vector<pddl::Atom> not_yet;       // the blocked skill's effects, kept off while clearing
    std::set<std::string> cleared;
    std::string clearing_detail;           // for the next repair record
    bool just_cleared = false;             // the last attempt was a clearing plan that finished
    bool step_done = false;
    bool replan_macro = false;
    std::string macro_detail;
    for (std::size_t attempt = 0; !step_done; ++attempt) {
      if (attempt > 0) {
        // (An object just moved out of the way: the skill is tried again.)
        if (attempt > options_.max_micro_repairs + cleared.size() && !just_cleared) {
          result.reason = divergence->reason.empty() ? divergence->text() : divergence->reason;
          if (options_.max_micro_repairs > 0)
            result.reason += " (after " + std::to_string(attempt - 1) + " micro repairs)";
          return end_failed_step();
        }
      }
      // An object in a skill's way is moved first, by a plan of its own (one
      // plan for both could do the skill before the move); the step is then
      // planned again with the object where it went.
      just_cleared = false;
      const bool clearing_phase = !to_clear.empty();
      const auto micro_problem = [&](const PredicateSet& state) {
        pddl::Problem p = builder_.build(*action, state, "micro-" + macro_step.action, &layout, clearing);
        if (clearing_phase) {
          std::vector<pddl::Condition> goals;
          for (const pddl::Atom& atom : to_clear) goals.push_back(pddl::Condition::make_atom(atom));
          for (const pddl::Atom& atom : not_yet)
            goals.push_back(pddl::Condition::make_not(pddl::Condition::make_atom(atom)));
          p.goal = pddl::Condition::make_and(std::move(goals));
        }
        return p;
      };
      const PredicateSet perceived = perceiver.perceive();
      const pddl::Problem problem = micro_problem(perceived);
      const std::string suffix = attempt == 0 ? "" : ".repair" + std::to_string(attempt);
      if (dir) pddl::write_text_file_atomically(*dir / (step_name + suffix + ".pddl"), pddl::write_problem(problem));
      const PlanResult micro_plan = micro_planner_.solve(micro_domain, problem);
      record.planning_s += micro_plan.wall_time_s;
      if (attempt > 0) {
        RepairRecord repair{RepairRecord::Level::Micro, k, *divergence, micro_plan.solved(), clearing_detail};
        clearing_detail.clear();
        result.repairs.push_back(repair);
        observer.on_repair(repair);
      }
      if (!micro_plan.solved()) {
        result.reason =
            "no micro plan: " + std::string(to_string(micro_plan.status)) + " " + micro_plan.message;
        // Which of the step's own preconditions perception contradicted when
        // the step began, or contradicts now without the step consuming them
        // itself (its delete effects).
        const PredicateSet at_start = world.completed(layout);
        const PredicateSet now = world.completed(perceived);
        std::set<pddl::Atom> consumed;
        for (const pddl::Atom& atom : action->del) {
          try {
            for (const pddl::Atom& g : builder_.ground(atom)) consumed.insert(g);
          } catch (const InputError&) {
          }
        }
        std::vector<pddl::Atom> contradicted;
        for (const pddl::Atom& atom : builder_.grounded_preconditions(*action))
          if (!at_start.count(atom) || (!now.count(atom) && !consumed.count(atom))) contradicted.push_back(atom);
        if (!contradicted.empty()) {
          macro_detail = "no longer holds: " + atoms_text(contradicted, 12);
          result.reason += " (" + macro_detail + ")";
        }
        replan_macro = options_.max_macro_replans > 0;
        break;
      }
      record.micro_plan = micro_plan.steps;
      observer.on_micro_plan(k, micro_plan.steps, micro_plan.wall_time_s);
      if (dir) {
        std::string text;
        for (const pddl::PlanStep& step : micro_plan.steps) text += step.text() + "\n";
        pddl::write_text_file_atomically(*dir / (step_name + suffix + ".plan"), text);
      }
      divergence.reset();
      const pddl::PlanValidator expected_model(micro_domain, problem);
      for (std::size_t m = 0; m < micro_plan.steps.size() && !divergence; ++m) {
        const pddl::PlanStep& micro_step = micro_plan.steps[m];
        SkillContext context;
        context.previous = previous_micro;
        if (m + 1 < micro_plan.steps.size()) context.next = micro_plan.steps[m + 1];
        observer.on_micro_action(k, micro_step);
        const SkillResult done = executor.execute_in_context(micro_step, context);
        observer.on_micro_action_done(k, micro_step, done);
        previous_micro = micro_step;
        if (done.success) record.executed.push_back(micro_step);
        if (!done.success && !options_.monitor) {
          result.failed_micro_action = micro_step;
          result.reason = done.reason;
          return end_failed_step();
        }
        if (!options_.monitor) continue;
        // Monitoring: what the plan expected after this action against what is perceived.
        const PredicateSet observed_raw = perceiver.perceive();
        const pddl::Problem now = micro_problem(observed_raw);
        const std::vector<pddl::PlanStep> prefix(micro_plan.steps.begin(), micro_plan.steps.begin() + m + 1);
        if (!done.success && options_.max_micro_repairs > 0 && !done.blocked_by.empty() && !done.clear_to.empty() &&
            world.find_item(done.blocked_by) && !cleared.count(done.blocked_by)) {
          cleared.insert(done.blocked_by);
          clearing.push_back({"on", {done.clear_to, done.blocked_by}});
          to_clear.push_back(clearing.back());
          // The clearing plan must not do the blocked skill to free the hand:
          // what it would add (apart from the hand's atoms) stays false.
          const std::vector<pddl::PlanStep> before_it(micro_plan.steps.begin(), micro_plan.steps.begin() + m);
          const std::vector<pddl::Atom> state_before = expected_model.validate(before_it).final_state;
          const std::vector<pddl::Atom> state_after = expected_model.validate(prefix).final_state;
          const std::set<pddl::Atom> had(state_before.begin(), state_before.end());
          for (const pddl::Atom& atom : state_after)
            if (!had.count(atom) && !observed_raw.count(atom) &&
                std::find(atom.args.begin(), atom.args.end(), "hand") == atom.args.end() &&
                std::find(atom.args.begin(), atom.args.end(), "air") == atom.args.end())
              not_yet.push_back(atom);
          // What the hand holds is set down on the table first (not put into
          // some container to free the hand).
          for (const pddl::Atom& atom : observed_raw)
            if (atom.predicate == "in" && atom.args.size() == 2 && atom.args[0] == "hand" && atom.args[1] != "air" &&
                world.find_item(atom.args[1]))
              to_clear.push_back({"on-table", {atom.args[1]}});
          clearing_detail = "moving " + done.blocked_by + " out of the way to " + done.clear_to;
        }
        const std::vector<pddl::PlanStep> rest(micro_plan.steps.begin() + m + 1, micro_plan.steps.end());
        const pddl::PlanValidation still = pddl::PlanValidator(micro_domain, now).validate(rest);
        if (done.success && still.valid) continue;
        Divergence d;
        d.step = k;
        d.micro_action = micro_step;
        const std::vector<pddl::Atom> expected_state = expected_model.validate(prefix).final_state;
        const std::set<pddl::Atom> expected(expected_state.begin(), expected_state.end());
        const std::set<pddl::Atom> observed(now.init.begin(), now.init.end());
        for (const pddl::Atom& atom : expected)
          if (!observed.count(atom)) d.expected_not_observed.push_back(atom);
        for (const pddl::Atom& atom : observed)
          if (!expected.count(atom)) d.observed_not_expected.push_back(atom);
        d.reason = !done.success ? done.reason : "the rest of the plan fails: " + still.message;
        if (!done.success) result.failed_micro_action = micro_step;
        divergence = d;
      }
      if (divergence) continue;
      if (clearing_phase) {
        // Moved: the step's own plan next (made even at the repair bound).
        to_clear.clear();
        not_yet.clear();
        just_cleared = true;
        Divergence d;
        d.step = k;
        d.reason = "moved out of the way: " + atoms_text(clearing, 12);
        divergence = d;
        continue;
      }
      const PredicateSet after = world.completed(perceiver.perceive());
      std::vector<pddl::Atom> unmet;
      for (const pddl::Atom& atom : record.micro_goal)
        if (!after.count(atom)) unmet.push_back(atom);
      if (unmet.empty()) {
        step_done = true;
        break;
      }
      Divergence d;
      d.step = k;
      d.expected_not_observed = unmet;
      d.reason = "effect " + to_string(unmet.front()) + " does not hold after the micro plan";
      if (!options_.monitor) {
        result.reason = d.reason;
        return end_failed_step();
      }
      divergence = d;
    }
    if (step_done) {
      result.steps.push_back(record);
      observer.on_step_end(k, perceiver.perceive(), true);
      continue;
    }
    // Macro repair: plan again from the current symbolic state.
    end_failed_step();
    if (!replan_macro || macro_replans >= options_.max_macro_replans) return result;
    ++macro_replans;
    const std::vector<pddl::PlanStep> done(result.macro_plan.begin(), result.macro_plan.begin() + k);
    std::vector<pddl::Atom> state = progressed_state(macro.domain, macro.problem, done);
    // Drop what perception contradicts: the step's precondition atoms whose grounding fails.
    const PredicateSet now = world.completed(perceiver.perceive());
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
    RepairRecord repair;
    repair.level = RepairRecord::Level::Macro;
    repair.step = k;
    repair.cause.step = k;
    repair.cause.reason = result.reason;
    repair.detail = macro_detail;
    if (!contradicted) {
      // Everything the step needs holds, yet its micro problem has no plan: choose another unit.
      macro_domain.actions.erase(action);
      repair.detail += (repair.detail.empty() ? "" : "; ") + std::string("operator ") + macro_step.action + " left out";
    }
    pddl::Problem replanned = macro.problem;
    replanned.init = state;
    const PlanResult again = macro_planner_.solve(macro_domain, replanned);
    result.macro_planning_s += again.wall_time_s;
    repair.replanned = again.solved();
    result.repairs.push_back(repair);
    observer.on_repair(repair);
    if (!again.solved()) {
      result.reason += "; macro re-plan from the current state: " + std::string(to_string(again.status)) +
                       (again.message.empty() ? "" : " " + again.message);
      return result;
    }
    result.macro_plan.resize(k);
    result.macro_plan.insert(result.macro_plan.end(), again.steps.begin(), again.steps.end());
    result.steps.pop_back();  // the step is attempted again under the new plan
    observer.on_macro_plan(again.steps, again.wall_time_s, k);
    --k;  // the loop's ++k brings it back to position k
  }
  result.failed_step.reset();
  result.failed_macro_action.clear();
  result.failed_micro_action.reset();
  result.reason.clear();
  result.success = true;
  return result;
}

}  // namespace foon
