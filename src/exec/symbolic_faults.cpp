// SymbolicFaults: faults as changes of a SymbolicWorld's atoms.
#include "foon/exec/symbolic_faults.hpp"

#include "foon/planning/micro_vocabulary.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace foon {
namespace {

using Atoms = std::vector<pddl::Atom>;

template <typename T>
const T& draw(const std::vector<T>& from, std::mt19937_64& random) {
  return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(random)];
}

struct Layout {
  std::map<std::string, std::vector<std::string>> items_on_cell;  // cell -> items on it
  std::map<std::string, std::string> cell_of;                     // item -> its cell
  std::optional<std::string> held;
};

Layout layout_of(const SymbolicWorld& world) {
  Layout layout;
  std::set<std::string> cells;
  for (const MicroCell& c : world.world().cells) cells.insert(c.name);
  for (const pddl::Atom& atom : world.state()) {
    if (atom.predicate == micro::kOn && atom.args.size() == 2 && cells.count(atom.args[0]) &&
        world.world().find_item(atom.args[1])) {
      layout.items_on_cell[atom.args[0]].push_back(atom.args[1]);
      layout.cell_of[atom.args[1]] = atom.args[0];
    }
    if (atom.predicate == micro::kIn && atom.args.size() == 2 && atom.args[0] == micro::kHand &&
        atom.args[1] != micro::kAir)
      layout.held = atom.args[1];
  }
  return layout;
}

std::vector<std::string> free_cells(const SymbolicWorld& world, const Layout& layout,
                                    SizeClass size) {
  std::vector<std::string> out;
  for (const MicroCell& c : world.world().cells)
    if (c.size == size && !layout.items_on_cell.count(c.name)) out.push_back(c.name);
  return out;
}

bool nothing_on(const SymbolicWorld& world, const std::string& item) {
  return world.state().count({micro::kOn, {item, micro::kAir}}) > 0;
}

/// Items alone on a cell with nothing on them and not named by `action`.
std::vector<std::string> movable_items(const SymbolicWorld& world, const Layout& layout,
                                       const pddl::PlanStep& action) {
  std::vector<std::string> out;
  for (const auto& [cell, items] : layout.items_on_cell) {
    if (items.size() != 1) continue;
    const std::string& item = items.front();
    if (std::find(action.args.begin(), action.args.end(), item) != action.args.end()) continue;
    if (nothing_on(world, item)) out.push_back(item);
  }
  return out;
}

void move_atoms(const std::string& item, const std::string& from, const std::string& to,
                Atoms& removed, Atoms& added) {
  removed.push_back({micro::kOn, {from, item}});
  removed.push_back({micro::kUnder, {item, from}});
  added.push_back({micro::kOn, {from, micro::kAir}});
  removed.push_back({micro::kOn, {to, micro::kAir}});
  added.push_back({micro::kOn, {to, item}});
  added.push_back({micro::kUnder, {item, to}});
}

}  // namespace

std::optional<std::string> SymbolicFaults::make_fault(FaultKind kind, const pddl::PlanStep& action,
                                                      bool before, std::mt19937_64& random,
                                                      bool* recoverable) {
  if (!fault_eligible(kind, action, before)) return std::nullopt;
  const Layout layout = layout_of(world_);
  Atoms removed, added;
  std::string description;
  switch (kind) {
    case FaultKind::Perturb:
      if (!layout.held) return std::nullopt;
      if (std::uniform_int_distribution<int>(0, 1)(random) == 0)
        return "pushed the held " + *layout.held + "; the grasp held";
      [[fallthrough]];
    case FaultKind::Slip: {
      if (!layout.held) return std::nullopt;
      const MicroItem* item = world_.world().find_item(*layout.held);
      if (!item) return std::nullopt;
      const std::vector<std::string> cells = free_cells(world_, layout, item->size);
      if (cells.empty()) return std::nullopt;
      const std::string& cell = draw(cells, random);
      removed = {{micro::kIn, {micro::kHand, *layout.held}},
                 {micro::kUnder, {*layout.held, micro::kHand}},
                 {micro::kOn, {cell, micro::kAir}}};
      added = {{micro::kIn, {micro::kHand, micro::kAir}},
               {micro::kOn, {cell, *layout.held}},
               {micro::kUnder, {*layout.held, cell}},
               {micro::kIsUpright, {*layout.held}}};
      description =
          std::string(kind == FaultKind::Slip ? "the grasp broke: " : "a push broke the grasp: ") +
          *layout.held + " fell onto " + cell;
      break;
    }
    case FaultKind::Knock: {
      std::vector<std::string> candidates;
      for (const std::string& item : movable_items(world_, layout, action)) {
        const MicroItem* m = world_.world().find_item(item);
        if (m && !free_cells(world_, layout, m->size).empty()) candidates.push_back(item);
      }
      if (candidates.empty()) return std::nullopt;
      const std::string& item = draw(candidates, random);
      const std::string from = layout.cell_of.at(item);
      const std::string to =
          draw(free_cells(world_, layout, world_.world().find_item(item)->size), random);
      move_atoms(item, from, to, removed, added);
      description = "knocked " + item + " from " + from + " to " + to;
      break;
    }
    case FaultKind::Block: {
      if (action.args.size() < 2) return std::nullopt;
      const std::string& target = action.args[1];
      if (layout.items_on_cell.count(target)) return std::nullopt;
      // An obstacle (not a container) of the target cell's size: the cell it
      // leaves is one the held item can go to.
      const auto cell = std::find_if(world_.world().cells.begin(), world_.world().cells.end(),
                                     [&](const MicroCell& c) { return c.name == target; });
      if (cell == world_.world().cells.end()) return std::nullopt;
      std::vector<std::string> candidates;
      for (const std::string& item : movable_items(world_, layout, action))
        if (world_.world().find_item(item)->size == cell->size &&
            !world_.world().find_item(item)->container)
          candidates.push_back(item);
      if (candidates.empty()) return std::nullopt;
      const std::string& item = draw(candidates, random);
      const std::string from = layout.cell_of.at(item);
      move_atoms(item, from, target, removed, added);
      description = "dropped " + item + " (from " + from + ") onto the target " + target;
      break;
    }
    case FaultKind::Tip: {
      std::vector<std::string> candidates;
      for (const auto& [item, cell] : layout.cell_of) {
        const MicroItem* m = world_.world().find_item(item);
        if (!m || !m->container || m->board) continue;
        if (std::find(action.args.begin(), action.args.end(), item) != action.args.end()) continue;
        if (world_.state().count({micro::kIsUpright, {item}}) && nothing_on(world_, item))
          candidates.push_back(item);
      }
      if (candidates.empty()) return std::nullopt;
      const std::string& item = draw(candidates, random);
      removed.push_back({micro::kIsUpright, {item}});
      std::string spilled;
      for (const pddl::Atom& atom : world_.state())
        if (atom.predicate == micro::kIn && atom.args.size() == 2 && atom.args[0] == item &&
            !world_.world().find_item(atom.args[1]) && atom.args[1] != micro::kAir) {
          removed.push_back(atom);
          removed.push_back({micro::kUnder, {atom.args[1], item}});
          spilled += (spilled.empty() ? "" : ", ") + atom.args[1];
        }
      description = item + " fell over" + (spilled.empty() ? " (empty)" : "; spilled " + spilled);
      if (!spilled.empty() && recoverable) *recoverable = false;
      break;
    }
  }
  world_.disturb(removed, added);
  return description;
}

}  // namespace foon
