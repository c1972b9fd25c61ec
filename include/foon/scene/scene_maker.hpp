// foon::sim::make_scene(): a table-top Scene for a FOON recipe, from the
// object catalogue (foon/scene/object_catalogue.hpp).
//
// Which objects: those of the recipe's start nodes (FoonGraph::start_nodes(),
// or the nodes the caller lists).
// * An object `in [C]` (C not table, hand or an appliance), or listed in the
//   `contains {...}` of a start node of type C, is an ingredient: it becomes
//   contents of a container item of type C, not an item. A start node of a
//   container type with `contains {a, b}` is one item holding a and b; each
//   ingredient `in [C]` that no such node holds gets an item of type C of its
//   own (two ingredients `in [bowl]` are two bowls, as the macro planner tells
//   items of one type apart by their contents). An ingredient neither in a
//   container nor with a model of its own starts in a new container of its
//   catalogue `held_in` type (else a bowl).
// * Every other start node is one item per type (its states do not make it
//   another object). A type may carry an instance suffix "#<k>" ("bowl#2": a
//   second bowl): the catalogue looks up "bowl", the item keeps foon_name
//   "bowl#2" so that it stands for the macro object bowl_2.
// * Appliances (stove, oven, faucet; also table, hand) are left out.
// * A container that some node of the recipe puts a food item with a body of
//   its own into (`in [bowl]`, or the bowl `contains {tomato}`) takes the
//   catalogue's first wide container model when its own is not wide: the
//   micro domain places food items into wide containers only.
// * An object `on [X]` with X an item of the scene stands on X (stacked, as
//   the scene format allows one object on another) unless X already carries
//   one; every other item stands on a cell of its size category.
// Names: sanitize(type) for the first item of a type, then sanitize(type) +
// "_" + sanitize(first content) for containers, with "_2", "_3" ... on clashes.
//
// The grid: rows from the robot's edge outwards, each shallow (small cells,
// long cells lying along it) or deep (wide cells, long cells across it,
// small cells), whichever choice leaves the fewest objects without a cell
// (a shallow row first on a tie); each row holds as many cells as keep their
// centres within the robot's reach; the table is sized to the rows. The robot
// (the iiwa 7 on a pedestal flush with the table top, as in
// data/scenes/*.yaml) stands behind the table's -x edge so that row 0's
// centre is `min_reach + 0.01` m away; every cell centre lies within
// [min_reach + 0.01, reach - 0.02] of its base axis.
// The seed permutes the cells within each row and which object takes which
// cell of its category (the same for every platform: libfoon's own generator).
// When more objects need cells of a category than there are within reach,
// those the recipe's units use least (as inputs, counting their contents)
// are left out and listed in `left_out`.
//
// Errors: foon::InputError for a start node index out of range.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/scene/object_catalogue.hpp"
#include "foon/scene/scene.hpp"

namespace foon::sim {

struct SceneMakerOptions {
  std::uint64_t seed = 1;
  /// The nodes whose objects are on the table; none: recipe.start_nodes().
  std::optional<std::vector<NodeIndex>> start_nodes;
  std::string scene_name = "recipe";
  /// The robot: a package name (robots/<package>/<package>.urdf, see
  /// scene_loader.hpp), its reach and inner limit (metres).
  std::string robot_package = "iiwa7";
  double reach_m = 0.75;
  double min_reach_m = 0.42;
  /// Added to the scene: randomization `shuffle: true` and yaw in +-this (rad); 0: none.
  double randomization_yaw_rad = 0.3;
};

/// How one FOON type of the recipe was turned into scene objects.
struct MadeType {
  std::string type;  ///< as in the recipe ("bowl#2")
  Classification classification;
  enum class Use { Item, Contents, LeftOutAppliance, LeftOutNoCell, LeftOutNoModel };
  Use use = Use::Item;
};
const char* to_string(MadeType::Use use);

struct MadeScene {
  Scene scene;
  /// The package the robot was named by (writes `package:` instead of `urdf:`).
  std::string robot_package;
  /// Every type of the start nodes (and the containers they are in), in first-seen order.
  std::vector<MadeType> types;
  /// Items that found no cell, by type.
  std::vector<std::string> left_out;
};

/// The scene for `recipe` (see above). scene.robot.urdf is
/// robots/<package>/<package>.urdf; the written scene names the package.
MadeScene make_scene(const FoonGraph& recipe, const ObjectCatalogue& catalogue,
                     const SceneMakerOptions& options = {});

/// The scene for `recipe` as it is planned: read as a cook (read_as_cook,
/// foon/planning/kitchen_reading.hpp, default rules), so that a second bowl
/// of the reading ("bowl#2") is a second item and each object stands in the
/// state in which the reading first uses it. options.start_nodes is ignored.
MadeScene make_recipe_scene(const FoonGraph& recipe, const ObjectCatalogue& catalogue,
                            const SceneMakerOptions& options = {});

}  // namespace foon::sim
