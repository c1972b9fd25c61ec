// MicroProblemBuilder: macro step effects grounded into a micro problem.
#include "foon/planning/micro_problem_builder.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/planning/micro_vocabulary.hpp"

namespace foon {

MicroProblemBuilder::MicroProblemBuilder(pddl::Domain micro_domain, InstanceMap instances)
    : domain_(std::move(micro_domain)), instances_(std::move(instances)) {}

std::vector<pddl::Atom> MicroProblemBuilder::ground(const pddl::Atom& atom) const {
  const std::vector<std::string>& a = atom.args;
  if (atom.predicate == "under" || a.empty()) return {};
  if (a.size() == 2 && (a[0] == "air" || a[1] == "air")) return {};
  if (atom.predicate == "on" && a.size() == 2) {
    if (a[0] == "table") return {{micro::kOnTable, {instances_.resolve(a[1])}}};
    return {{micro::kOn, {instances_.resolve(a[0]), instances_.resolve(a[1])}}};
  }
  if (atom.predicate == "in" && a.size() == 2) {
    if (instances_.is_ingredient(a[1]) && instances_.candidates(a[1]).empty())
      return {{micro::kIn, {instances_.resolve(a[0], a[1]), a[1]}}};
    if (!instances_.candidates(a[1]).empty()) {
      const std::string container = instances_.resolve(a[0]);
      const std::string thing = instances_.resolve(a[1]);
      const MicroItem* item = instances_.world().find_item(container);
      return {{item && item->board ? micro::kOn : micro::kIn, {container, thing}}};
    }
    return {{micro::kIsMixed, {instances_.resolve(a[0])}}};
  }
  if (a.size() == 1) {
    for (const pddl::PredicateSchema& p : domain_.predicates)
      if (p.name == atom.predicate) return {{atom.predicate, {instances_.resolve(a[0])}}};
  }
  return {};
}

namespace {

/// The names of a condition's atoms (all of them, whatever the connective).
void collect_names(const pddl::Condition& condition, std::set<std::string>& names) {
  if (condition.kind == pddl::Condition::Kind::Atom)
    names.insert(condition.atom.args.begin(), condition.atom.args.end());
  for (const pddl::Condition& child : condition.children) collect_names(child, names);
}

bool names_any(const pddl::Atom& atom, const std::set<std::string>& names) {
  return std::any_of(atom.args.begin(), atom.args.end(),
                     [&](const std::string& arg) { return names.count(arg) > 0; });
}

}  // namespace

std::set<std::string> MicroProblemBuilder::products(const pddl::Action& macro_step) const {
  std::set<std::string> used;
  collect_names(macro_step.precondition, used);
  std::set<std::string> out;
  for (const pddl::Atom& atom : macro_step.add)
    for (const std::string& name : atom.args)
      if (!used.count(name) && name != "table" && name != micro::kAir && name != micro::kHand &&
          !instances_.is_ingredient(name) && instances_.candidates(name).empty())
        out.insert(name);
  return out;
}

std::optional<std::string> MicroProblemBuilder::product_container(
    const pddl::Action& macro_step, const std::string& product) const {
  for (const pddl::Atom& atom : macro_step.add)
    if (atom.predicate == "in" && atom.args.size() == 2 && atom.args[1] == product &&
        !instances_.candidates(atom.args[0]).empty())
      return atom.args[0];
  std::set<std::string> containers;  // the containers the step's effects name
  for (const pddl::Atom& atom : macro_step.add)
    for (const std::string& name : atom.args)
      for (const std::string& item : instances_.candidates(name))
        if (instances_.world().find_item(item)->container) containers.insert(name);
  if (containers.size() == 1) return *containers.begin();
  return std::nullopt;
}

std::vector<pddl::Atom> MicroProblemBuilder::micro_goal(const pddl::Action& macro_step) const {
  const std::set<std::string> made = products(macro_step);
  std::set<pddl::Atom> goal;
  for (const pddl::Atom& atom : macro_step.add) {
    // What the step says of its products other than the container they are
    // in ((on table P), (is-mixed P)) names no instance: the product is the
    // contents of its container, which the container's atoms stand for.
    if (names_any(atom, made) && !(atom.predicate == "in" && atom.args.size() == 2 &&
                                   made.count(atom.args[1]) && !made.count(atom.args[0])))
      continue;
    for (pddl::Atom& grounded : ground(atom)) goal.insert(std::move(grounded));
  }
  for (const std::string& product : made) {
    const std::optional<std::string> container = product_container(macro_step, product);
    if (!container)
      throw InputError("macro object '" + product + "', made by " + macro_step.name +
                       ", is in no container: give it `in [container]`, or let one "
                       "container output of the unit contain it");
    for (pddl::Atom& grounded : ground({"in", {*container, product}}))
      goal.insert(std::move(grounded));
  }
  return {goal.begin(), goal.end()};
}

std::vector<pddl::Atom> MicroProblemBuilder::grounded_preconditions(
    const pddl::Action& macro_step) const {
  std::set<pddl::Atom> atoms;
  std::vector<const pddl::Condition*> open{&macro_step.precondition};
  while (!open.empty()) {
    const pddl::Condition* c = open.back();
    open.pop_back();
    if (c->kind == pddl::Condition::Kind::And) {
      for (const pddl::Condition& child : c->children) open.push_back(&child);
    } else if (c->kind == pddl::Condition::Kind::Atom) {
      try {
        for (pddl::Atom& grounded : ground(c->atom)) atoms.insert(std::move(grounded));
      } catch (const InputError&) {
        // names no instance (e.g. a product not made yet): nothing to perceive
      }
    }
  }
  return {atoms.begin(), atoms.end()};
}

pddl::Problem MicroProblemBuilder::build(const pddl::Action& macro_step,
                                         const PredicateSet& perceived,
                                         const std::string& problem_name,
                                         const PredicateSet* layout,
                                         const std::vector<pddl::Atom>& extra_goals) const {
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
  std::set<std::string> moved_to;  // the cells the extra goals put something on
  for (const pddl::Atom& atom : extra_goals) {
    if (atom.predicate == micro::kOn && atom.args.size() == 2) moved_to.insert(atom.args[0]);
    if (std::find(goal.begin(), goal.end(), pddl::Condition::make_atom(atom)) == goal.end())
      goal.push_back(pddl::Condition::make_atom(atom));
    named.insert(atom.args.begin(), atom.args.end());
  }
  goal.push_back(pddl::Condition::make_atom({micro::kIn, {micro::kHand, micro::kAir}}));
  // Put back what the step only uses (when it is alone on its cell: an object
  // knocked onto an occupied cell leaves no free cell to put back into).
  std::set<std::string> cells;
  for (const MicroCell& c : instances_.world().cells) cells.insert(c.name);
  const auto items_per_cell = [&](const auto& atoms) {
    std::map<std::string, int> count;
    for (const pddl::Atom& atom : atoms)
      if (atom.predicate == micro::kOn && atom.args.size() == 2 && cells.count(atom.args[0]) &&
          instances_.world().find_item(atom.args[1]))
        ++count[atom.args[0]];
    return count;
  };
  std::map<std::string, int> items_on_now = items_per_cell(init);
  std::set<std::string> on_a_cell_now;
  for (const pddl::Atom& atom : init)
    if (atom.predicate == micro::kOn && atom.args.size() == 2 && cells.count(atom.args[0]))
      on_a_cell_now.insert(atom.args[1]);
  const PredicateSet& before = layout ? *layout : perceived;
  std::vector<pddl::Atom> put_back;
  std::map<std::string, int> items_on_before = items_per_cell(before);
  for (const pddl::Atom& atom : before) {
    if (atom.predicate != micro::kOn || atom.args.size() != 2 || !cells.count(atom.args[0]) ||
        !instances_.world().find_item(atom.args[1]) || named.count(atom.args[1]) ||
        moved_to.count(atom.args[0]) || items_on_before[atom.args[0]] != 1)
      continue;
    // Now: the item stands there alone, or the cell is free and the item is
    // on no cell (held, or on something): it goes back. An item that lies on
    // another cell now (knocked there) stays where it is.
    const int now = items_on_now[atom.args[0]];
    if ((now == 1 && init.count(atom)) || (now == 0 && !on_a_cell_now.count(atom.args[1])))
      put_back.push_back(atom);
  }
  // An item no micro action can reach back to its cell from where it lies now
  // (knocked into a container, leaning on something: no pick applies) is left
  // there: its put-back goal would leave the step without a plan. Judged by relaxed reachability
  // (the grounder's).
  if (!put_back.empty()) {
    pddl::Problem relaxed = problem;
    relaxed.goal = pddl::Condition::make_true();
    try {
      const pddl::GroundTask task = pddl::ground(domain_, relaxed);
      put_back.erase(std::remove_if(put_back.begin(), put_back.end(),
                                    [&](const pddl::Atom& atom) {
                                      return !init.count(atom) && !task.find_atom(atom);
                                    }),
                     put_back.end());
    } catch (const Error&) {
      // Not groundable here: the planner reports it for the whole problem.
    }
  }
  for (const pddl::Atom& atom : put_back) goal.push_back(pddl::Condition::make_atom(atom));
  problem.goal = pddl::Condition::make_and(std::move(goal));
  return problem;
}

}  // namespace foon
