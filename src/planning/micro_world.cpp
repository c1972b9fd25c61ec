// MicroWorld: objects, static facts and helper facts of micro problems.
#include "foon/planning/micro_world.hpp"

#include <algorithm>
#include <set>

#include "foon/planning/macro_translator.hpp"
#include "foon/planning/micro_vocabulary.hpp"

namespace foon {

const MicroItem* MicroWorld::find_item(const std::string& name) const {
  for (const MicroItem& item : items)
    if (item.name == name) return &item;
  return nullptr;
}

std::vector<std::string> MicroWorld::ingredients() const {
  std::set<std::string> names;
  for (const MicroItem& item : items)
    for (const std::string& content : item.contents)
      names.insert(MacroTranslator::sanitize(content));
  return {names.begin(), names.end()};
}

std::vector<pddl::TypedName> MicroWorld::pddl_objects() const {
  std::vector<pddl::TypedName> out;
  for (const MicroCell& cell : cells)
    out.push_back({cell.name, std::string(to_string(cell.size)) + micro::kCellTypeSuffix});
  for (const MicroItem& item : items)
    out.push_back({item.name, std::string(to_string(item.size)) + micro::kItemTypeSuffix});
  for (const std::string& ingredient : ingredients())
    out.push_back({ingredient, micro::kIngredientType});
  return out;
}

PredicateSet MicroWorld::static_facts() const {
  PredicateSet out;
  for (const MicroItem& item : items) {
    if (item.container) out.insert({micro::kContainer, {item.name}});
    if (item.shaker) out.insert({micro::kShaker, {item.name}});
    if (item.board) out.insert({micro::kBoard, {item.name}});
    if (item.cutter) out.insert({micro::kCutter, {item.name}});
    if (item.stirrer) out.insert({micro::kStirrer, {item.name}});
    if (item.food) out.insert({micro::kFood, {item.name}});
  }
  return out;
}

PredicateSet MicroWorld::completed(const PredicateSet& perceived) const {
  PredicateSet state = perceived;
  for (const pddl::Atom& atom : static_facts()) state.insert(atom);
  for (const pddl::Atom& atom : helper_facts(state)) state.insert(atom);
  return state;
}

PredicateSet MicroWorld::helper_facts(const PredicateSet& perceived) const {
  std::set<std::string> cell_names;
  for (const MicroCell& cell : cells) cell_names.insert(cell.name);
  PredicateSet out;
  for (const pddl::Atom& atom : perceived) {
    if (atom.predicate == micro::kOn && atom.args.size() == 2 && cell_names.count(atom.args[0]) &&
        find_item(atom.args[1]))
      out.insert({micro::kOnTable, {atom.args[1]}});
  }
  for (const MicroItem& item : items) {
    bool clutter_free = true;
    for (const pddl::Atom& atom : perceived) {
      if (atom.predicate != micro::kOn || atom.args.size() != 2 || atom.args[0] != item.name)
        continue;
      const MicroItem* on_top = find_item(atom.args[1]);
      if (on_top && !on_top->food) clutter_free = false;
    }
    if (clutter_free) out.insert({micro::kClutterFree, {item.name}});
  }
  return out;
}

void assign_roles_from_type(MicroItem& item) {
  const std::string& type = item.type;
  if (type == "cutting board") item.board = true;
  if (type == "knife") item.cutter = true;
  if (type == "spoon") item.stirrer = true;
  const std::string shaker = "shaker";
  if (type.size() >= shaker.size() &&
      type.compare(type.size() - shaker.size(), shaker.size(), shaker) == 0) {
    item.shaker = true;
    item.container = true;
  }
}

}  // namespace foon
