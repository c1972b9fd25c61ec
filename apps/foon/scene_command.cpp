// foon scene: see scene_command.hpp.
#include "scene_command.hpp"

#include <filesystem>
#include <iostream>
#include <map>

#include "cli_support.hpp"
#include "data_root.hpp"
#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/scene/object_catalogue.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/scene_maker.hpp"
#include "foon/scene/scene_writer.hpp"

namespace foon_cli {
namespace fs = std::filesystem;

SceneCommand::SceneCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "scene", "Make a table-top scene (YAML) for a FOON recipe from the object catalogue");
  command_->add_option("recipe", recipe_, "FOON file")->required()->check(CLI::ExistingFile);
  command_->add_option("-o,--output", output_, "Scene file to write ('-': stdout, the default)");
  command_->add_option("--seed", seed_, "Varies which object takes which cell (0 to 2^64-1)")
      ->capture_default_str();
  command_->add_option("--catalogue", catalogue_,
                       "Object catalogue (default: data/objects.yaml of the data root)");
  command_->add_option("--data-root", data_root_,
                       "Folder holding data/ and robots/ (default: found as foon_exec finds it)");
  command_->add_flag("--coverage", coverage_,
                     "Print how the catalogue classified each start type instead of the scene");
}

int SceneCommand::run() const {
  const std::uint64_t seed = parse_whole_number("--seed", seed_, 0, UINT64_MAX);
  const OutputFile target = check_output_file("-o", output_);
  fs::path root;
  if (!data_root_.empty() || catalogue_.empty()) root = foon_exec::find_data_root(data_root_);
  if (root.empty()) root = foon_exec::find_data_root_or_empty();
  const std::string catalogue_file =
      catalogue_.empty() ? (root / "data" / "objects.yaml").string() : catalogue_;
  check_input_path("--catalogue", catalogue_file);
  const foon::sim::ObjectCatalogue catalogue =
      foon::sim::load_object_catalogue_file(catalogue_file);

  foon::ReadReport report;
  const foon::FoonGraph recipe =
      foon::read_foon_file(recipe_, foon::lenient_read_options(), report);
  // Nothing left to make a scene for: the first unit left out says why, at its line.
  if (recipe.units().empty() && !report.units_left_out.empty()) throw report.units_left_out.front();
  for (const auto& e : report.normalized) std::cerr << "foon: warning: " << e.what() << "\n";
  for (const auto& e : report.units_left_out)
    std::cerr << "foon: warning: " << e.what() << "; unit left out\n";

  foon::sim::SceneMakerOptions options;
  options.seed = seed;
  options.scene_name = foon::MacroTranslator::sanitize(fs::path(recipe_).stem().string());
  const foon::sim::MadeScene made = foon::sim::make_recipe_scene(recipe, catalogue, options);

  std::map<std::string, int> by_match;
  std::vector<std::string> missing;
  for (const auto& t : made.types) {
    std::string key = to_string(t.classification.match);
    if (t.classification.match != foon::sim::CatalogueMatch::None &&
        t.classification.model_from_role_default)
      key += " (role default model)";
    ++by_match[key];
    if (t.classification.match == foon::sim::CatalogueMatch::None) missing.push_back(t.type);
  }
  if (coverage_) {
    std::cout << "type\tmatch\trule\trole\tmodel\tuse\n";
    for (const auto& t : made.types) {
      const auto& c = t.classification;
      std::cout << t.type << "\t" << to_string(c.match) << "\t" << (c.entry ? c.entry->type : "-")
                << "\t" << to_string(c.role) << "\t"
                << (!c.model                    ? "none"
                    : c.model_from_role_default ? "role default"
                                                : "own")
                << "\t" << to_string(t.use) << "\n";
    }
    return kExitOk;
  }

  foon::sim::SceneWriteOptions write_options;
  // Without a data root the package could not be looked up: name the URDF path.
  if (!root.empty()) write_options.robot_package = made.robot_package;
  write_options.header_comment =
      "Made by `foon scene " + fs::path(recipe_).filename().string() + " --seed " +
      std::to_string(seed) + "` from " + fs::path(catalogue_file).filename().string() +
      ".\nFormat: include/foon/scene/scene_loader.hpp. Metres, radians, kilograms.";
  const std::string text = foon::sim::write_scene_string(made.scene, write_options);
  // The scene must read back (a failure here is a libfoon bug, not bad input).
  foon::sim::SceneLoadOptions load_options;
  if (!root.empty()) load_options.data_folders.push_back(root.string());
  try {
    (void)foon::sim::load_scene_string(text, target.to_stdout ? "<stdout>" : target.path.string(),
                                       load_options);
  } catch (const foon::Error& e) {
    throw std::runtime_error(std::string("the made scene does not read back: ") + e.what());
  }
  if (target.to_stdout)
    std::cout << text;
  else
    foon::sim::write_scene_file(made.scene, target.path.string(), write_options);

  std::cerr << "foon: scene " << made.scene.name << ": " << made.scene.objects.size()
            << " objects on " << made.scene.cells.size() << " cells; " << made.types.size()
            << " types:";
  for (const auto& [key, n] : by_match) std::cerr << " " << n << " " << key << ";";
  std::cerr << "\n";
  if (!missing.empty()) {
    std::cerr << "foon: scene: not in the catalogue (role " << to_string(catalogue.fallback_role())
              << "):";
    for (const auto& m : missing) std::cerr << " '" << m << "'";
    std::cerr << "\n";
  }
  for (const auto& t : made.types)
    if (t.use == foon::sim::MadeType::Use::LeftOutNoCell ||
        t.use == foon::sim::MadeType::Use::LeftOutNoModel)
      std::cerr << "foon: warning: '" << t.type << "' " << to_string(t.use) << "\n";
  if (!target.to_stdout) std::cerr << "wrote " << target.path.string() << "\n";
  return kExitOk;
}

}  // namespace foon_cli
