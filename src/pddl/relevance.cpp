// Relevance pruning: a backward fixpoint over atoms and actions, then the
// task rebuilt with the kept ones. See foon/pddl/relevance.hpp.
#include "foon/pddl/relevance.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace foon::pddl {
namespace {

constexpr AtomId kDropped = std::numeric_limits<AtomId>::max();

/// The ids of `ids` that are kept, renumbered (order kept: `ids` stays sorted).
std::vector<AtomId> renumbered(const std::vector<AtomId>& ids, const std::vector<AtomId>& new_id) {
  std::vector<AtomId> out;
  out.reserve(ids.size());
  for (AtomId id : ids) {
    if (new_id[id] != kDropped) out.push_back(new_id[id]);
  }
  return out;
}

}  // namespace

RelevancePruning prune_irrelevant(GroundTask& task) {
  RelevancePruning out;
  if (!task.solvable) return out;
  const std::size_t n_atoms = task.atoms.size();

  // The actions that change each atom: add it without requiring it, or
  // delete it without requiring it false (an effect its precondition
  // already holds changes nothing).
  std::vector<std::vector<std::uint32_t>> changed_by(n_atoms);
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const GroundAction& a = task.actions[i];
    const auto i32 = static_cast<std::uint32_t>(i);
    for (AtomId id : a.add) {
      if (!std::binary_search(a.pre.begin(), a.pre.end(), id)) changed_by[id].push_back(i32);
    }
    for (AtomId id : a.del) {
      if (!std::binary_search(a.pre_negative.begin(), a.pre_negative.end(), id))
        changed_by[id].push_back(i32);
    }
  }

  std::vector<char> atom_relevant(n_atoms, 0);
  std::vector<char> action_relevant(task.actions.size(), 0);
  std::vector<AtomId> frontier;
  auto mark = [&](AtomId id) {
    if (atom_relevant[id] != 0) return;
    atom_relevant[id] = 1;
    frontier.push_back(id);
  };
  for (AtomId id : task.goal) mark(id);
  for (AtomId id : task.goal_negative) mark(id);
  while (!frontier.empty()) {
    const AtomId id = frontier.back();
    frontier.pop_back();
    for (std::uint32_t i : changed_by[id]) {
      if (action_relevant[i] != 0) continue;
      action_relevant[i] = 1;
      for (AtomId p : task.actions[i].pre) mark(p);
      for (AtomId p : task.actions[i].pre_negative) mark(p);
    }
  }

  std::vector<AtomId> new_id(n_atoms, kDropped);
  std::vector<Atom> atoms;
  for (std::size_t id = 0; id < n_atoms; ++id) {
    if (atom_relevant[id] == 0) continue;
    new_id[id] = static_cast<AtomId>(atoms.size());
    atoms.push_back(std::move(task.atoms[id]));
  }
  out.atoms_removed = n_atoms - atoms.size();

  std::vector<GroundAction> actions;
  actions.reserve(task.actions.size());
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    GroundAction& a = task.actions[i];
    if (action_relevant[i] == 0) continue;
    a.pre = renumbered(a.pre, new_id);
    a.pre_negative = renumbered(a.pre_negative, new_id);
    a.add = renumbered(a.add, new_id);
    a.del = renumbered(a.del, new_id);
    actions.push_back(std::move(a));
  }
  out.actions_removed = task.actions.size() - actions.size();

  task.atoms = std::move(atoms);
  task.actions = std::move(actions);
  task.init = renumbered(task.init, new_id);
  task.goal = renumbered(task.goal, new_id);
  task.goal_negative = renumbered(task.goal_negative, new_id);
  if (task.goal_atom) task.goal_atom = new_id[*task.goal_atom];
  return out;
}

}  // namespace foon::pddl
