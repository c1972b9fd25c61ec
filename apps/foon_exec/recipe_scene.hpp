// The scene of `foon_exec --recipe FILE` (a path to a FOON file) given without
// --scene: a scene file beside the recipe wins when there is one
// (<folder>/<stem>.yaml, else <folder>/<file name>.yaml: salad.txt ->
// salad.yaml, salad.txt.yaml); else a scene made from the recipe's start
// nodes and the object catalogue <data root>/data/objects.yaml
// (foon/scene/scene_maker.hpp), seeded by --seed, exactly as
// `foon scene FILE --seed S` writes it.
// Scenes are loaded with the data root among the folders a `package:` robot
// is looked for in (foon/scene/scene_loader.hpp).
// Errors: as the loaders and readers throw them: foon::ParseError (a
// malformed recipe, scene or catalogue: bad input), foon::IoError (a file
// that cannot be read).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "foon/scene/scene.hpp"

namespace foon_exec {

struct RecipeScene {
  enum class Source { Beside, Made };
  Source source = Source::Made;
  /// Source::Beside: the scene file used.
  std::filesystem::path file;
  foon::sim::Scene scene;
  /// Source::Made: the scene as a scene file's text (to write beside a run's
  /// records or hand to worker processes as --scene).
  std::string yaml;
};

/// The scene file beside `recipe_file` (see above), if one exists.
std::optional<std::filesystem::path> scene_beside_recipe(const std::filesystem::path& recipe_file);

/// The scene for `recipe_file` (see above); `data_root` holds data/objects.yaml and robots/.
RecipeScene recipe_scene(const std::filesystem::path& recipe_file,
                         const std::filesystem::path& data_root, std::uint64_t seed);

}  // namespace foon_exec
