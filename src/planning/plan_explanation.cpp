// PlanExplanation: the first unit, in file order, whose inputs are not there.
#include "foon/planning/plan_explanation.hpp"

#include <algorithm>
#include <set>

#include "foon/planning/in_order_run.hpp"

namespace foon {

std::string atoms_text(const std::vector<pddl::Atom>& atoms) {
  std::string text;
  for (const pddl::Atom& atom : atoms) {
    text += (text.empty() ? "(" : " (") + atom.predicate;
    for (const std::string& arg : atom.args) text += " " + arg;
    text += ")";
  }
  return text.empty() ? "nothing" : text;
}

PlanExplanation explain_plan_failure(const FoonGraph& graph, const MacroTranslation& translation) {
  PlanExplanation explanation;
  const InOrderRun run = run_in_order(translation);
  if (!run.first_blocked) {
    explanation.goal_missing = run.goal_missing;
    return explanation;
  }
  const std::size_t unit_index = translation.operator_units.at(*run.first_blocked);
  explanation.blocked_unit = unit_index;
  const FunctionalUnit& unit = graph.units().at(unit_index);
  std::set<pddl::Atom> unexplained(run.missing.begin(), run.missing.end());
  for (std::size_t i = 0; i < unit.inputs.size(); ++i) {
    const ObjectNode& node = graph.object(unit.inputs[i].node);
    BlockedInput blocked;
    blocked.input = i;
    blocked.object = node.type;
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(node))
      if (std::binary_search(run.missing.begin(), run.missing.end(), atom)) {
        blocked.missing.push_back(atom);
        unexplained.erase(atom);
      }
    if (blocked.missing.empty()) continue;
    const std::string name = MacroTranslator::sanitize(node.type);
    blocked.instead = run.about(name);
    if (auto it = run.last_changed_by.find(name); it != run.last_changed_by.end())
      blocked.left_by = translation.operator_units.at(it->second);
    explanation.inputs.push_back(std::move(blocked));
  }
  explanation.other_missing.assign(unexplained.begin(), unexplained.end());
  return explanation;
}

}  // namespace foon
