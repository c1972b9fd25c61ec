// symbolic_scene(): Scene -> MicroWorld + initial atoms.
#include "foon/scene/symbolic_scene.hpp"

#include <algorithm>
#include <set>

#include "foon/planning/macro_translator.hpp"

namespace foon::sim {

namespace {

/// The micro roles of a scene object that states its role.
void assign_role(MicroItem& item, ObjectRole role) {
  item.board = role == ObjectRole::Board;
  item.cutter = role == ObjectRole::Cutter;
  item.stirrer = role == ObjectRole::Stirrer;
  item.shaker = role == ObjectRole::Shaker;
  if (item.shaker) item.container = true;
}

SizeClass size_class(SizeCategory category) {
  switch (category) {
    case SizeCategory::Small:
      return SizeClass::Small;
    case SizeCategory::Long:
      return SizeClass::Long;
    case SizeCategory::Wide:
      return SizeClass::Wide;
  }
  return SizeClass::Small;
}

}  // namespace

SymbolicScene symbolic_scene(const Scene& scene) {
  SymbolicScene out;
  const std::vector<std::string>& obstacles = scene.randomization.obstacles;
  std::set<std::string> supporting;
  for (const SceneObject& object : scene.objects)
    supporting.insert(object.cell.empty() ? object.on_object : object.cell);
  // A free cell out of the robot's reach (a moved base) is no place to put
  // anything: it is left out.
  const auto usable = [&](const Cell& cell) {
    return supporting.count(cell.name) != 0 || within_reach(scene, cell);
  };
  for (const Cell& cell : scene.cells)
    if (usable(cell)) out.world.cells.push_back({cell.name, size_class(cell.category)});
  for (const SceneObject& object : scene.objects) {
    MicroItem item;
    item.name = object.name;
    item.type = object.type;
    item.foon_name = object.foon_name;
    item.size = size_class(object.category);
    item.container = object.is_container();
    item.contents = object.contents;
    if (object.role)
      assign_role(item, *object.role);
    else
      assign_roles_from_type(item);
    const bool obstacle =
        std::find(obstacles.begin(), obstacles.end(), object.name) != obstacles.end();
    item.food = object.role
                    ? *object.role == ObjectRole::Food && !obstacle
                    : !item.container && !item.board && !item.cutter && !item.stirrer && !obstacle;
    out.world.items.push_back(item);

    const std::string& support = object.cell.empty() ? object.on_object : object.cell;
    out.initial_state.insert({"on", {support, object.name}});
    out.initial_state.insert({"under", {object.name, support}});
    if (object.posture == Posture::Upright) out.initial_state.insert({"is-upright", {object.name}});
    if (item.container) {
      out.initial_state.insert({"in", {object.name, "air"}});
      for (const std::string& content : object.contents) {
        const std::string ingredient = MacroTranslator::sanitize(content);
        out.initial_state.insert({"in", {object.name, ingredient}});
        out.initial_state.insert({"under", {ingredient, object.name}});
      }
    }
  }
  for (const Cell& cell : scene.cells)
    if (!supporting.count(cell.name) && usable(cell))
      out.initial_state.insert({"on", {cell.name, "air"}});
  for (const SceneObject& object : scene.objects)
    if (!supporting.count(object.name)) out.initial_state.insert({"on", {object.name, "air"}});
  out.initial_state.insert({"in", {"hand", "air"}});
  return out;
}

}  // namespace foon::sim
