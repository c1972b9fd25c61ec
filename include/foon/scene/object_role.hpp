// foon::sim::ObjectRole: what an object is for, as the object catalogue
// (object_catalogue.hpp) classifies FOON types and as a scene object may
// state it (`role:` in a scene file, scene_loader.hpp), in which case the
// micro world takes its micro roles from it (symbolic_scene.hpp) instead of
// from its type name.
#pragma once

#include <optional>
#include <string>

namespace foon::sim {

enum class ObjectRole {
  Container,
  Shaker,
  Board,
  Cutter,
  Stirrer,
  Utensil,
  Food,
  Ingredient,  ///< inside a container: no model
  Appliance,   ///< not on the table (stove, oven, faucet): no model
};
/// "container", "shaker", "board", "cutter", "stirrer", "utensil", "food",
/// "ingredient", "appliance".
const char* to_string(ObjectRole role);
std::optional<ObjectRole> object_role_from_string(const std::string& text);
/// Roles whose objects stand on the table (every role but Ingredient and Appliance).
bool has_physical_model(ObjectRole role);

}  // namespace foon::sim
