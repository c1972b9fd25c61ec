// MicroProblemBuilder: macro step effects grounded into a micro problem.
#include "foon/planning/micro_problem_builder.hpp"

#include <map>
#include <set>
#include <utility>

namespace foon {

MicroProblemBuilder::MicroProblemBuilder(pddl::Domain micro_domain, InstanceMap instances)
    : domain_(std::move(micro_domain)), instances_(std::move(instances)) {}

std::vector<pddl::Atom> MicroProblemBuilder::micro_goal(const pddl::Action& macro_step) const {
  std::set<std::string> micro_predicates;
  for (const pddl::PredicateSchema& p : domain_.predicates) micro_predicates.insert(p.name);
  std::set<pddl::Atom> goal;
  for (const pddl::Atom& atom : macro_step.add) {
    const std::vector<std::string>& a = atom.args;
    if (atom.predicate == "under" || a.empty()) continue;
    if (a.size() == 2 && (a[0] == "air" || a[1] == "air")) continue;
    if (atom.predicate == "on" && a.size() == 2) {
      if (a[0] == "table") {
        goal.insert({"on-table", {instances_.resolve(a[1])}});
      } else {
        goal.insert({"on", {instances_.resolve(a[0]), instances_.resolve(a[1])}});
      }
    } else if (atom.predicate == "in" && a.size() == 2) {
      if (instances_.is_ingredient(a[1]) && instances_.candidates(a[1]).empty()) {
        goal.insert({"in", {instances_.resolve(a[0], a[1]), a[1]}});
      } else if (!instances_.candidates(a[1]).empty()) {
        const std::string container = instances_.resolve(a[0]);
        const std::string thing = instances_.resolve(a[1]);
        const MicroItem* item = instances_.world().find_item(container);
        goal.insert({item && item->board ? "on" : "in", {container, thing}});
      } else {
        goal.insert({"is-mixed", {instances_.resolve(a[0])}});
      }
    } else if (a.size() == 1 && micro_predicates.count(atom.predicate)) {
      goal.insert({atom.predicate, {instances_.resolve(a[0])}});
    }
  }
  return {goal.begin(), goal.end()};
}

pddl::Problem MicroProblemBuilder::build(const pddl::Action& macro_step,
                                         const PredicateSet& perceived,
                                         const std::string& problem_name) const {
  pddl::Problem problem;
  problem.name = problem_name;
  problem.domain_name = domain_.name;
  problem.objects = instances_.world().pddl_objects();
  std::set<std::string> names;
  for (const pddl::TypedName& o : problem.objects) names.insert(o.name);
  for (const pddl::TypedName& c : domain_.constants) names.insert(c.name);
  std::set<std::string> predicates;
  for (const pddl::PredicateSchema& p : domain_.predicates) predicates.insert(p.name);
  PredicateSet init;
  for (const pddl::Atom& atom : perceived) {
    if (!predicates.count(atom.predicate)) continue;
    bool known = true;
    for (const std::string& arg : atom.args) known = known && names.count(arg) > 0;
    if (known) init.insert(atom);
  }
  init = instances_.world().completed(init);
  problem.init.assign(init.begin(), init.end());
  std::vector<pddl::Condition> goal;
  std::set<std::string> named;
  for (const pddl::Atom& atom : micro_goal(macro_step)) {
    goal.push_back(pddl::Condition::make_atom(atom));
    named.insert(atom.args.begin(), atom.args.end());
  }
  goal.push_back(pddl::Condition::make_atom({"in", {"hand", "air"}}));
  // Put back what the step only uses (when it is alone on its cell: an object
  // knocked onto an occupied cell leaves no free cell to put back into).
  std::set<std::string> cells;
  for (const MicroCell& c : instances_.world().cells) cells.insert(c.name);
  std::map<std::string, int> items_on;
  for (const pddl::Atom& atom : init)
    if (atom.predicate == "on" && atom.args.size() == 2 && cells.count(atom.args[0]) &&
        instances_.world().find_item(atom.args[1]))
      ++items_on[atom.args[0]];
  for (const pddl::Atom& atom : init)
    if (atom.predicate == "on" && atom.args.size() == 2 && cells.count(atom.args[0]) &&
        instances_.world().find_item(atom.args[1]) && !named.count(atom.args[1]) && items_on[atom.args[0]] == 1)
      goal.push_back(pddl::Condition::make_atom(atom));
  problem.goal = pddl::Condition::make_and(std::move(goal));
  return problem;
}

}  // namespace foon
