// foon_exec --symbolic: see symbolic_mode.hpp.
#include "symbolic_mode.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foon/error.hpp"
#include "foon/exec/bullet_trial.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/sim/scene_loader.hpp"
#include "foon/sim/symbolic_trial.hpp"
#include "report.hpp"
#include "workers.hpp"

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

/// A run that cannot go on, with its exit code.
struct RunFailure {
  int exit_code;
  std::string message;
};

/// The JSON entry of one trial (report.hpp).
nlohmann::json trial_entry(const foon::sim::SymbolicTrial& trial, const foon::BulletTrial* physical,
                           double wall_s) {
  nlohmann::json entry{
      {"seed", trial.seed},
      {"success", trial.success},
      {"macro_length", trial.macro_length},
      {"micro_length", trial.micro_length},
      {"planning_s", trial.planning_s},
      {"wall_s", physical ? physical->wall_s : wall_s},
      {"left_out", trial.left_out},
      {"failure", trial.failure ? nlohmann::json(*trial.failure) : nlohmann::json(nullptr)},
      {"failed_step", nullptr},
      {"failed_macro_action", nullptr},
      {"failure_reason", trial.failure ? nlohmann::json(failure_reason(*trial.failure))
                                       : nlohmann::json(nullptr)}};
  if (trial.failure && !trial.steps.empty() && trial.failure->rfind("macro step ", 0) == 0) {
    entry["failed_step"] = trial.steps.back().index + 1;
    entry["failed_macro_action"] = trial.steps.back().macro_action;
  }
  if (physical) {
    entry["demonstrations"] = physical->demonstrations;
    entry["exact_matches"] = physical->exact_matches;
    entry["generalized_matches"] = physical->generalized_matches;
    entry["sim_s"] = physical->sim_s;
  }
  return entry;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The trials `indices` run by worker processes, at most options.jobs at a
/// time; returns their JSON entries in the order of `indices`.
nlohmann::json run_in_workers(const SymbolicModeOptions& options, const fs::path& root,
                              const std::vector<int>& indices) {
  std::string exe = options.worker_executable;
  if (exe.empty()) {
    std::error_code ec;
    exe = fs::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw foon::IoError("cannot find this program to run workers: " + ec.message());
  }
  const TempDirectory tmp;
  std::vector<WorkerJob> jobs;
  for (int k : indices) {
    const fs::path base = tmp.path() / ("trial_" + std::to_string(k));
    WorkerJob job;
    job.argv = {exe,
                "--recipe", options.recipe,
                "--trials", std::to_string(options.trials),
                "--seed", std::to_string(options.seed),
                "--trial-indices", std::to_string(k),
                "--json", base.string() + ".json"};
    if (!options.physics) job.argv.push_back("--symbolic");
    if (options.partial) job.argv.push_back("--partial");
    if (options.verbose) job.argv.push_back("--verbose");
    const auto add = [&job](const char* flag, const std::string& value) {
      if (value.empty()) return;
      job.argv.push_back(flag);
      job.argv.push_back(value);
    };
    add("--scene", options.scene_path);
    add("--keep-pddl", options.keep_pddl_directory);
    add("--contexts", options.contexts_path);
    job.stdout_file = base.string() + ".out";
    job.stderr_file = base.string() + ".err";
    jobs.push_back(std::move(job));
  }
  const std::vector<WorkerOutcome> outcomes =
      run_workers(jobs, environment_with("FOON_DATA_ROOT", fs::absolute(root).string()), options.jobs);
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(indices[j]);
    const std::string trial = "trial " + std::to_string(indices[j]) + " (seed " + std::to_string(seed) + ")";
    const WorkerOutcome& outcome = outcomes[j];
    if (!outcome.started) break;  // a failure stopped the run; reported below
    const std::string err = read_text(jobs[j].stderr_file);
    if (!outcome.ok()) {
      const int code = outcome.exited && outcome.exit_code == 2 ? 2 : 3;
      std::string message = trial + ": worker " + outcome.describe();
      if (!err.empty()) message += ":\n" + err;
      if (!message.empty() && message.back() == '\n') message.pop_back();
      throw RunFailure{code, message};
    }
    std::cerr << err;
    nlohmann::json report;
    try {
      report = nlohmann::json::parse(
          read_text(tmp.path() / ("trial_" + std::to_string(indices[j]) + ".json")));
    } catch (const nlohmann::json::exception& e) {
      throw RunFailure{3, trial + ": the worker wrote no readable report: " + e.what()};
    }
    if (!report.contains("trials") || !report["trials"].is_array() || report["trials"].size() != 1 ||
        report["trials"][0].value("seed", std::uint64_t{0}) != seed)
      throw RunFailure{3, trial + ": the worker's report does not hold this one trial"};
    entries.push_back(report["trials"][0]);
  }
  if (entries.size() != indices.size())
    throw RunFailure{3, "worker processes stopped before every trial ran"};
  return entries;
}

}  // namespace

int run_symbolic_mode(const SymbolicModeOptions& options) {
  try {
    if (options.trials < 1) throw foon::InputError("--trials must be at least 1");
    if (options.jobs < 1) throw foon::InputError("--jobs must be at least 1");
    if (options.learn && options.jobs > 1)
      throw foon::InputError(
          "--learn carries the learned action contexts from one trial to the next, so its trials "
          "cannot run in parallel: leave out --jobs (or give --jobs 1)");
    std::vector<int> indices;
    if (options.trial_indices) {
      for (int k : *options.trial_indices) {
        if (k < 0 || k >= options.trials)
          throw foon::InputError("trial index " + std::to_string(k) + " is not in 0.." +
                                 std::to_string(options.trials - 1));
        if (std::find(indices.begin(), indices.end(), k) != indices.end())
          throw foon::InputError("trial index " + std::to_string(k) + " is given twice");
        indices.push_back(k);
      }
      std::sort(indices.begin(), indices.end());
    } else {
      for (int k = 0; k < options.trials; ++k) indices.push_back(k);
    }
    const fs::path root = find_data_root(options.data_root);
    const bool is_path =
        options.recipe.find('/') != std::string::npos || fs::exists(options.recipe);
    const fs::path recipe_file =
        is_path ? fs::path(options.recipe) : root / "data" / "recipes" / (options.recipe + ".txt");
    if (!fs::exists(recipe_file))
      throw foon::InputError("recipe " + options.recipe + ": no file " + recipe_file.string());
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
    nlohmann::json trials = nlohmann::json::array();
    if (options.jobs > 1 && indices.size() > 1) {
      trials = run_in_workers(options, root, indices);
      for (const auto& entry : trials) std::cout << trial_line(entry) << "\n";
    } else {
      foon::ActionContextLibrary library;
      if (options.physics && fs::exists(contexts_file))
        library = foon::ActionContextLibrary::load(contexts_file);
      for (int k : indices) {
        const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
        foon::BulletTrial physical;
        foon::sim::SymbolicTrial trial;
        const auto start = std::chrono::steady_clock::now();
        if (options.physics) {
          foon::BulletTrialOptions bullet_options;
          bullet_options.plan = trial_options;
          bullet_options.executor.learn = options.learn;
          if (options.verbose)
            bullet_options.executor.trace = bullet_options.executor.skills.trace = &std::cerr;
          physical = foon::run_bullet_trial(scene, bullet_options, seed, library);
          if (options.learn) library.save(contexts_file);
          trial = physical.result;
        } else {
          trial = foon::sim::run_symbolic_trial(scene, trial_options, seed);
        }
        const double wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const nlohmann::json entry = trial_entry(trial, options.physics ? &physical : nullptr, wall_s);
        std::cout << trial_line(entry) << "\n";
        if (options.trials == 1) {
          // One trial: show the plan, each macro step with the micro plan that realised it.
          for (const foon::MacroStepRecord& step : trial.steps) {
            std::cout << "  " << step.index + 1 << ". " << step.macro_action << "\n";
            for (const foon::pddl::PlanStep& micro : step.micro_plan)
              std::cout << "       " << micro.text() << "\n";
          }
        }
        trials.push_back(entry);
      }
    }
    std::size_t successes = 0;
    for (const auto& t : trials) successes += t["success"].get<bool>() ? 1 : 0;
    std::cout << recipe_name << ": " << successes << "/" << trials.size() << " trials succeeded\n";
    const nlohmann::json report =
        make_report(recipe_name, options.physics ? "bullet" : "symbolic", options.partial, options.seed,
                    static_cast<std::uint64_t>(options.trials), options.shard, trials);
    print_summary(std::cout, report);
    std::cout.flush();
    if (!options.json_path.empty())
      foon::pddl::write_text_file_atomically(options.json_path, report.dump(2) + "\n");
    return successes == trials.size() ? 0 : 1;
  } catch (const RunFailure& f) {
    std::cerr << "foon_exec: " << f.message << "\n";
    return f.exit_code;
  } catch (const foon::IoError& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return 3;
  } catch (const foon::Error& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace foon_exec
