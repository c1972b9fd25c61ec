// ObjectRole: the printable names of the roles.
#include "foon/scene/object_role.hpp"

namespace foon::sim {

namespace {

constexpr ObjectRole kRoles[] = {
    ObjectRole::Container, ObjectRole::Shaker,     ObjectRole::Board,
    ObjectRole::Cutter,    ObjectRole::Stirrer,    ObjectRole::Utensil,
    ObjectRole::Food,      ObjectRole::Ingredient, ObjectRole::Appliance};

}  // namespace

const char* to_string(ObjectRole role) {
  switch (role) {
    case ObjectRole::Container:
      return "container";
    case ObjectRole::Shaker:
      return "shaker";
    case ObjectRole::Board:
      return "board";
    case ObjectRole::Cutter:
      return "cutter";
    case ObjectRole::Stirrer:
      return "stirrer";
    case ObjectRole::Utensil:
      return "utensil";
    case ObjectRole::Food:
      return "food";
    case ObjectRole::Ingredient:
      return "ingredient";
    case ObjectRole::Appliance:
      return "appliance";
  }
  return "food";
}

std::optional<ObjectRole> object_role_from_string(const std::string& text) {
  for (ObjectRole role : kRoles)
    if (text == to_string(role)) return role;
  return std::nullopt;
}

bool has_physical_model(ObjectRole role) {
  return role != ObjectRole::Ingredient && role != ObjectRole::Appliance;
}

}  // namespace foon::sim
