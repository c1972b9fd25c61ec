// foon::MicroWorld: the things of a table-top scene as the micro domain
// (pddl/micro_domain.pddl) names them: the table's cells, the items on it with
// their FOON type, size category, roles, contents and states of matter.
//
// It is the part of a scene that perception does not report: which PDDL type
// an instance has, its static roles (container, shaker, board, cutter,
// stirrer, food), the ingredients in its containers. Built from a
// foon::sim::Scene by foon/scene/symbolic_scene.hpp, or in code.
//
// Ingredient names are FOON names sanitized with MacroTranslator::sanitize
// ("tomato juice" -> tomato_juice), so that macro and micro atoms agree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/size_class.hpp"

namespace foon {

struct MicroCell {
  std::string name;  ///< "cell_0_3"
  SizeClass size = SizeClass::Small;
};

struct MicroItem {
  std::string name;                      ///< instance name, a PDDL name: "bottle_vodka"
  std::string type;                      ///< FOON type: "bottle"
  std::optional<std::string> foon_name;  ///< FOON object it stands for when not `type`
  SizeClass size = SizeClass::Small;
  bool container = false;
  bool shaker = false;
  bool board = false;
  bool cutter = false;
  bool stirrer = false;
  bool food = false;
  /// FOON ingredient names in it ("tomato juice"), containers only.
  std::vector<std::string> contents;
  /// FOON states of matter ("whole", "cubed"): kept symbolically, not planned on.
  std::vector<std::string> states;
};

struct MicroWorld {
  std::vector<MicroCell> cells;
  std::vector<MicroItem> items;

  const MicroItem* find_item(const std::string& name) const;
  /// Every ingredient name (sanitized) in some item's contents, sorted, unique.
  std::vector<std::string> ingredients() const;
  /// The :objects of a micro problem: cells as <size>-cell, items as
  /// <size>-item, ingredients as ingredient.
  std::vector<pddl::TypedName> pddl_objects() const;
  /// The static role atoms: (container X), (shaker X), (board X), (cutter X),
  /// (stirrer X), (food X).
  PredicateSet static_facts() const;
  /// The helper atoms of the micro domain derived from perceived atoms:
  /// (on-table X) for each item X with (on cell_k X), and (clutter-free B)
  /// for each item B on which only food rests (pick-from-object adds it for
  /// any item it unstacks from; place-on-board needs it of boards).
  PredicateSet helper_facts(const PredicateSet& perceived) const;
  /// `perceived` with the static role atoms and the helper atoms derived from
  /// it added: the state the micro domain's actions and goals are read against.
  PredicateSet completed(const PredicateSet& perceived) const;
};

/// Reads the type, category and roles of the FOON type name of a scene object
/// with no role given: cutting board -> board, knife -> cutter, spoon ->
/// stirrer, "* shaker" -> shaker (and container).
void assign_roles_from_type(MicroItem& item);

}  // namespace foon
