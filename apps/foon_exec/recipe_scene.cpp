// The scene of a recipe file without --scene: see recipe_scene.hpp.
#include "recipe_scene.hpp"

#include "foon/graph/foon_reader.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/scene/object_catalogue.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/scene_maker.hpp"
#include "foon/scene/scene_writer.hpp"

namespace foon_exec {
namespace fs = std::filesystem;

std::optional<fs::path> scene_beside_recipe(const fs::path& recipe_file) {
  std::error_code ec;
  for (const fs::path& candidate :
       {fs::path(recipe_file).replace_extension(".yaml"), fs::path(recipe_file.string() + ".yaml")})
    if (candidate != recipe_file && fs::is_regular_file(candidate, ec)) return candidate;
  return std::nullopt;
}

RecipeScene recipe_scene(const fs::path& recipe_file, const fs::path& data_root,
                         std::uint64_t seed) {
  foon::sim::SceneLoadOptions load_options;
  if (!data_root.empty())
    load_options.data_folders.insert(load_options.data_folders.begin(), data_root.string());
  RecipeScene out;
  if (const auto beside = scene_beside_recipe(recipe_file)) {
    out.source = RecipeScene::Source::Beside;
    out.file = *beside;
    out.scene = foon::sim::load_scene_file(beside->string(), load_options);
    return out;
  }
  const foon::sim::ObjectCatalogue catalogue =
      foon::sim::load_object_catalogue_file((data_root / "data" / "objects.yaml").string());
  foon::ReadReport report;
  const foon::FoonGraph recipe =
      foon::read_foon_file(recipe_file, foon::lenient_read_options(), report);
  // Nothing left to make a scene for: the first unit left out says why, at its line.
  if (recipe.units().empty() && !report.units_left_out.empty()) throw report.units_left_out.front();
  foon::sim::SceneMakerOptions options;
  options.seed = seed;
  options.scene_name = foon::MacroTranslator::sanitize(recipe_file.stem().string());
  const foon::sim::MadeScene made = foon::sim::make_recipe_scene(recipe, catalogue, options);
  foon::sim::SceneWriteOptions write_options;
  write_options.robot_package = made.robot_package;
  out.source = RecipeScene::Source::Made;
  out.yaml = foon::sim::write_scene_string(made.scene, write_options);
  // Read back as a file would be (the robot's package resolved): the same
  // Scene that `foon scene` then `--scene` gives.
  out.scene = foon::sim::load_scene_string(
      out.yaml, "<scene made for " + recipe_file.string() + ">", load_options);
  return out;
}

}  // namespace foon_exec
