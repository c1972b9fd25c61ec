// InOrderRun: the macro operators applied in the FOON's unit order.
#include "foon/planning/in_order_run.hpp"

#include <algorithm>

#include "foon/error.hpp"

namespace foon {

std::vector<pddl::Atom> conjunction_atoms(const pddl::Condition& condition) {
  using Kind = pddl::Condition::Kind;
  switch (condition.kind) {
    case Kind::True:
      return {};
    case Kind::Atom:
      return {condition.atom};
    case Kind::And: {
      std::vector<pddl::Atom> atoms;
      for (const pddl::Condition& child : condition.children) {
        std::vector<pddl::Atom> part = conjunction_atoms(child);
        atoms.insert(atoms.end(), part.begin(), part.end());
      }
      return atoms;
    }
    default:
      throw Error("run_in_order: a macro condition is not a conjunction of atoms");
  }
}

std::vector<pddl::Atom> InOrderRun::about(const std::string& object) const {
  std::vector<pddl::Atom> out;
  for (const pddl::Atom& atom : state)
    if (std::find(atom.args.begin(), atom.args.end(), object) != atom.args.end())
      out.push_back(atom);
  return out;
}

InOrderRun run_in_order(const MacroTranslation& translation) {
  InOrderRun run;
  run.state.insert(translation.problem.init.begin(), translation.problem.init.end());
  const auto& actions = translation.domain.actions;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const pddl::Action& action = actions[i];
    std::set<pddl::Atom> missing;
    for (const pddl::Atom& atom : conjunction_atoms(action.precondition))
      if (!run.state.count(atom)) missing.insert(atom);
    if (!missing.empty()) {
      run.first_blocked = i;
      run.missing.assign(missing.begin(), missing.end());
      return run;
    }
    for (const pddl::Atom& atom : action.del) {
      run.state.erase(atom);
      for (const std::string& arg : atom.args) run.last_changed_by[arg] = i;
    }
    for (const pddl::Atom& atom : action.add) {
      run.state.insert(atom);
      for (const std::string& arg : atom.args) run.last_changed_by[arg] = i;
    }
  }
  std::set<pddl::Atom> goal_missing;
  for (const pddl::Atom& atom : conjunction_atoms(translation.problem.goal))
    if (!run.state.count(atom)) goal_missing.insert(atom);
  run.goal_missing.assign(goal_missing.begin(), goal_missing.end());
  return run;
}

}  // namespace foon
