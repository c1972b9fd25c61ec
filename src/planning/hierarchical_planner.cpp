// HierarchicalPlanner: macro plan, then per step micro plan and execution.
#include "foon/planning/hierarchical_planner.hpp"

#include <algorithm>
#include <utility>

#include "foon/error.hpp"
#include "foon/graph/universal_merge.hpp"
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

HierarchicalResult HierarchicalPlanner::run(const MacroTranslation& macro, Perceiver& perceiver,
                                            SkillExecutor& executor) const {
  HierarchicalResult result;
  const auto& dir = options_.problem_directory;
  if (dir) {
    std::filesystem::create_directories(*dir);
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
  std::optional<pddl::PlanStep> previous_micro;  // the last micro action executed
  for (std::size_t k = 0; k < macro_plan.steps.size(); ++k) {
    const pddl::PlanStep& macro_step = macro_plan.steps[k];
    const auto action =
        std::find_if(macro.domain.actions.begin(), macro.domain.actions.end(),
                     [&](const pddl::Action& a) { return a.name == macro_step.action; });
    MacroStepRecord record;
    record.index = k;
    record.macro_action = macro_step.action;
    result.failed_step = k;
    result.failed_macro_action = macro_step.action;
    if (action == macro.domain.actions.end()) {
      result.reason = "the macro plan names an unknown operator";
      result.steps.push_back(record);
      return result;
    }
    const pddl::Problem problem =
        builder_.build(*action, perceiver.perceive(), "micro-" + macro_step.action);
    record.micro_goal = builder_.micro_goal(*action);
    if (dir)
      pddl::write_text_file_atomically(
          *dir / ("step_" + std::to_string(k + 1) + "_" + macro_step.action + ".pddl"),
          pddl::write_problem(problem));
    const PlanResult micro_plan = micro_planner_.solve(builder_.domain(), problem);
    record.planning_s = micro_plan.wall_time_s;
    if (!micro_plan.solved()) {
      result.reason =
          "no micro plan: " + std::string(to_string(micro_plan.status)) + " " + micro_plan.message;
      result.steps.push_back(record);
      return result;
    }
    record.micro_plan = micro_plan.steps;
    result.steps.push_back(record);
    if (dir) {
      std::string text;
      for (const pddl::PlanStep& step : micro_plan.steps) text += step.text() + "\n";
      pddl::write_text_file_atomically(
          *dir / ("step_" + std::to_string(k + 1) + "_" + macro_step.action + ".plan"), text);
    }
    for (std::size_t m = 0; m < micro_plan.steps.size(); ++m) {
      const pddl::PlanStep& micro_step = micro_plan.steps[m];
      SkillContext context;
      context.previous = previous_micro;
      if (m + 1 < micro_plan.steps.size()) context.next = micro_plan.steps[m + 1];
      const SkillResult done = executor.execute_in_context(micro_step, context);
      previous_micro = micro_step;
      if (!done.success) {
        result.failed_micro_action = micro_step;
        result.reason = done.reason;
        return result;
      }
    }
    const PredicateSet after = builder_.instances().world().completed(perceiver.perceive());
    for (const pddl::Atom& atom : record.micro_goal) {
      if (!after.count(atom)) {
        result.reason = "effect " + to_string(atom) + " does not hold after the micro plan";
        return result;
      }
    }
  }
  result.failed_step.reset();
  result.failed_macro_action.clear();
  result.success = true;
  return result;
}

}  // namespace foon
