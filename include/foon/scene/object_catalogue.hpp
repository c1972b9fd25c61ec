// foon::sim::ObjectCatalogue: FOON object types as physical objects (data/objects.yaml).
//
// The catalogue maps a FOON object type ("mixing bowl", "salt") to a role
// (container, shaker, board, cutter, stirrer, utensil, food, ingredient,
// appliance) and, for the roles that stand on the table, a physical model in
// the scene format's terms (foon/scene/scene.hpp: size category, shape in
// metres, mass in kg, friction, container walls). Entries are exact types or
// class rules ("* bowl": every type ending in " bowl"; "bowl *": every type
// starting with "bowl "). classify() looks a type up: an exact entry first,
// else the matching rule with the longest fixed text, else nothing matched
// and the file's fallback role applies. An entry without a shape takes the
// model of its role's default. Ingredients and appliances have no model.
//
// File format (YAML, one document; lengths in metres):
//   cell_sizes: {small: [0.12, 0.12], long: [0.25, 0.12], wide: [0.25, 0.25]}
//   fallback_role: food
//   defaults:                     # per role: a model, keys as a scene object's
//     container: {category: small, shape: cylinder, radius: 0.045, length: 0.07,
//                 mass: 0.2, container: {wall: 0.003, bottom: 0.005}}
//   objects:
//     - {type: "* bowl", role: container, category: wide, shape: cylinder, ...}
//     - {type: salt, role: ingredient, held_in: salt shaker}
// Every model must fit a cell of its category (cell_sizes: [length, breadth]).
//
// Errors: foon::IoError when the file cannot be read; CatalogueError (a
// foon::ParseError, "FILE:LINE:COLUMN: MESSAGE" per problem, all problems at
// once) when its contents are wrong.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foon/scene/object_role.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/scene_error.hpp"

namespace foon::sim {

/// Every problem of an object catalogue file.
class CatalogueError : public SceneError {
 public:
  using SceneError::SceneError;
};

/// An object's body in the scene format's terms.
struct PhysicalModel {
  SizeCategory category = SizeCategory::Small;
  Shape shape;
  double mass_kg = 0.0;
  double friction = 0.5;
  std::optional<ContainerSpec> container;
};

struct CatalogueEntry {
  std::string type;  ///< as written: "bowl" or a rule "* bowl"
  ObjectRole role = ObjectRole::Food;
  std::optional<PhysicalModel> model;  ///< none: the role's default
  /// Ingredients: the container type it starts in when the recipe does not say.
  std::optional<std::string> held_in;
  std::size_t source_line = 0;
};

/// How classify() found a type.
enum class CatalogueMatch {
  Exact,      ///< an entry of that very type
  ClassRule,  ///< a rule such as "* bowl"
  None,       ///< no entry: the fallback role
};
const char* to_string(CatalogueMatch match);

struct Classification {
  std::string type;  ///< the type looked up, instance suffix removed
  CatalogueMatch match = CatalogueMatch::None;
  const CatalogueEntry* entry = nullptr;  ///< the entry matched; null for None
  ObjectRole role = ObjectRole::Food;
  /// The entry's model, else its role's default; none for ingredients and
  /// appliances, or when the role has no default.
  std::optional<PhysicalModel> model;
  bool model_from_role_default = false;
  std::optional<std::string> held_in;
};

class ObjectCatalogue {
 public:
  /// Looks `type` up ("bowl#2" is looked up as "bowl"; see strip_instance_suffix).
  Classification classify(const std::string& type) const;

  const std::vector<CatalogueEntry>& entries() const { return entries_; }
  const std::map<SizeCategory, Eigen::Vector2d>& cell_sizes() const { return cell_sizes_; }
  /// The role's default model; null when the file gives none.
  const PhysicalModel* role_default(ObjectRole role) const;
  ObjectRole fallback_role() const { return fallback_role_; }
  const std::string& source_file() const { return source_file_; }

 private:
  friend ObjectCatalogue load_object_catalogue_string(const std::string&, const std::string&);
  std::vector<CatalogueEntry> entries_;
  std::map<SizeCategory, Eigen::Vector2d> cell_sizes_;
  std::map<ObjectRole, PhysicalModel> defaults_;
  ObjectRole fallback_role_ = ObjectRole::Food;
  std::string source_file_;
};

/// Reads and checks a catalogue file (format above).
ObjectCatalogue load_object_catalogue_file(const std::string& path);
/// The same for YAML text; `file_name` names it in messages.
ObjectCatalogue load_object_catalogue_string(const std::string& yaml_text,
                                             const std::string& file_name = "<catalogue>");

/// A FOON type without its instance suffix: "bowl#2" -> "bowl" (a second
/// bowl); a type without '#' is returned as is.
std::string strip_instance_suffix(const std::string& type);

}  // namespace foon::sim
