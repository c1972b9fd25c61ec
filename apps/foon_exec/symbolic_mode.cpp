// foon_exec --symbolic: see symbolic_mode.hpp.
#include "symbolic_mode.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "foon/error.hpp"
#include "foon/exec/bullet_trial.hpp"
#include "foon/sim/scene_loader.hpp"
#include "foon/sim/symbolic_trial.hpp"

namespace foon_exec {
namespace fs = std::filesystem;
namespace {

bool is_data_root(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "data" / "recipes", ec) &&
         fs::exists(dir / "pddl" / "micro_domain.pddl", ec);
}

fs::path find_data_root(const std::string& given) {
  if (!given.empty()) {
    if (!is_data_root(given))
      throw foon::IoError("--data-root " + given +
                          " has no data/recipes and pddl/micro_domain.pddl");
    return given;
  }
  if (const char* env = std::getenv("FOON_DATA_ROOT"); env && is_data_root(env)) return env;
  std::vector<fs::path> starts;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) starts.push_back(exe.parent_path());
  starts.push_back(fs::current_path());
  for (fs::path dir : starts) {
    for (; !dir.empty(); dir = dir.parent_path()) {
      if (is_data_root(dir)) return dir;
      if (is_data_root(dir / "share" / "foon")) return dir / "share" / "foon";
      if (dir == dir.parent_path()) break;
    }
  }
  throw foon::IoError(
      "cannot find the data root (data/recipes, pddl/micro_domain.pddl); set FOON_DATA_ROOT");
}

}  // namespace

int run_symbolic_mode(const SymbolicModeOptions& options) {
  try {
    if (options.trials < 1) throw foon::InputError("--trials must be at least 1");
    const fs::path root = find_data_root(options.data_root);
    const bool is_path =
        options.recipe.find('/') != std::string::npos || fs::exists(options.recipe);
    const fs::path recipe_file =
        is_path ? fs::path(options.recipe) : root / "data" / "recipes" / (options.recipe + ".txt");
    if (!fs::exists(recipe_file))
      throw foon::IoError("recipe " + options.recipe + ": no file " + recipe_file.string());
    const std::string recipe_name = recipe_file.stem().string();
    const fs::path scene_file = options.scene_path.empty()
                                    ? root / "data" / "scenes" / (recipe_name + ".yaml")
                                    : fs::path(options.scene_path);

    foon::sim::SymbolicTrialOptions trial_options;
    for (const auto& entry : fs::directory_iterator(root / "data" / "recipes"))
      if (entry.path().extension() == ".txt") trial_options.recipe_files.push_back(entry.path());
    std::sort(trial_options.recipe_files.begin(), trial_options.recipe_files.end());
    if (std::find(trial_options.recipe_files.begin(), trial_options.recipe_files.end(),
                  recipe_file) == trial_options.recipe_files.end())
      trial_options.recipe_files.push_back(recipe_file);
    trial_options.goal_recipe = recipe_file;
    trial_options.micro_domain = root / "pddl" / "micro_domain.pddl";
    trial_options.partial = options.partial;
    if (!options.keep_pddl_directory.empty())
      trial_options.problem_directory = options.keep_pddl_directory;

    const foon::sim::Scene scene = foon::sim::load_scene_file(scene_file.string());
    const fs::path contexts_file = options.contexts_path.empty()
                                       ? root / "data" / "action_contexts" / (recipe_name + ".yaml")
                                       : fs::path(options.contexts_path);
    foon::ActionContextLibrary library;
    if (options.physics && fs::exists(contexts_file))
      library = foon::ActionContextLibrary::load(contexts_file);
    nlohmann::json trials = nlohmann::json::array();
    int successes = 0;
    for (int k = 0; k < options.trials; ++k) {
      const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
      foon::BulletTrial physical;
      if (options.physics) {
        foon::BulletTrialOptions bullet_options;
        bullet_options.plan = trial_options;
        bullet_options.executor.learn = options.learn;
        if (options.verbose) bullet_options.executor.trace = bullet_options.executor.skills.trace = &std::cerr;
        physical = foon::run_bullet_trial(scene, bullet_options, seed, library);
        if (options.learn) library.save(contexts_file);
      }
      const foon::sim::SymbolicTrial trial =
          options.physics ? physical.result : foon::sim::run_symbolic_trial(scene, trial_options, seed);
      successes += trial.success ? 1 : 0;
      std::cout << "seed " << seed << ": " << (trial.success ? "success" : "failure") << ", macro "
                << trial.macro_length << " steps, micro " << trial.micro_length << " steps";
      if (!trial.left_out.empty()) {
        std::cout << ", left out:";
        for (const std::string& name : trial.left_out) std::cout << " " << name;
      }
      if (options.physics)
        std::cout << ", " << physical.demonstrations << " demonstrations, " << physical.sim_s
                  << " s simulated in " << physical.wall_s << " s";
      if (trial.failure) std::cout << ": " << *trial.failure;
      std::cout << "\n";
      if (options.trials == 1) {
        // One trial: show the plan, each macro step with the micro plan that realised it.
        for (const foon::MacroStepRecord& step : trial.steps) {
          std::cout << "  " << step.index + 1 << ". " << step.macro_action << "\n";
          for (const foon::pddl::PlanStep& micro : step.micro_plan)
            std::cout << "       " << micro.text() << "\n";
        }
      }
      nlohmann::json entry{
          {"seed", seed},
          {"success", trial.success},
          {"macro_length", trial.macro_length},
          {"micro_length", trial.micro_length},
          {"planning_s", trial.planning_s},
          {"failure", trial.failure ? nlohmann::json(*trial.failure) : nlohmann::json(nullptr)}};
      if (options.physics) {
        entry["demonstrations"] = physical.demonstrations;
        entry["exact_matches"] = physical.exact_matches;
        entry["generalized_matches"] = physical.generalized_matches;
        entry["sim_s"] = physical.sim_s;
        entry["wall_s"] = physical.wall_s;
      }
      trials.push_back(entry);
    }
    const double rate = static_cast<double>(successes) / options.trials;
    std::cout << recipe_name << ": " << successes << "/" << options.trials << " trials succeeded\n";
    if (!options.json_path.empty()) {
      const nlohmann::json report{
          {"recipe", recipe_name}, {"trials", trials}, {"success_rate", rate}};
      std::ofstream out(options.json_path);
      if (!(out << report.dump(2) << "\n"))
        throw foon::IoError("cannot write " + options.json_path);
    }
    return successes == options.trials ? 0 : 1;
  } catch (const foon::Error& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace foon_exec
