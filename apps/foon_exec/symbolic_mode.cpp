// foon_exec --symbolic: see symbolic_mode.hpp.
#include "symbolic_mode.hpp"

#include "recipe_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "data_root.hpp"
#include "foon/error.hpp"
#include "foon/exec/symbolic_trial.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/planning/motion_vocabulary.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_trial.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "skill_search.hpp"
#include "trial_recorder.hpp"
#include "workers.hpp"

namespace foon_exec {
namespace fs = std::filesystem;
namespace {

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
      {"failure_kind",
       trial.success ? nlohmann::json(nullptr) : nlohmann::json(trial.failure_kind)},
      {"failed_step", nullptr},
      {"failed_macro_action", nullptr},
      {"failure_reason",
       trial.failure_reason ? nlohmann::json(*trial.failure_reason) : nlohmann::json(nullptr)}};
  if (!trial.success && trial.failed_step) {
    entry["failed_step"] = *trial.failed_step + 1;
    entry["failed_macro_action"] = trial.failed_macro_action;
  }
  std::size_t repairs = 0, recoverable = 0, recovered = 0;
  for (const foon::RepairRecord& r : trial.repairs) repairs += r.replanned ? 1 : 0;
  nlohmann::json faults = nlohmann::json::array();
  for (std::size_t i = 0; i < trial.faults.size(); ++i) {
    const foon::InjectedFault& f = trial.faults[i];
    const bool got_past = i < trial.fault_recovered.size() && trial.fault_recovered[i];
    recoverable += f.recoverable ? 1 : 0;
    recovered += f.recoverable && got_past ? 1 : 0;
    faults.push_back({{"kind", foon::to_string(f.kind)},
                      {"step", f.step + 1},
                      {"action", f.action},
                      {"before", f.before_action},
                      {"description", f.description},
                      {"recoverable", f.recoverable},
                      {"recovered", got_past}});
  }
  entry["repairs"] = repairs;
  entry["planner_calls"] = trial.planner_calls.size();
  entry["planner_s"] = foon::planner_seconds(trial.planner_calls);
  entry["slowest_planner_call"] = nullptr;
  if (const auto slowest = foon::slowest_planner_call(trial.planner_calls))
    entry["slowest_planner_call"] = {
        {"level", foon::to_string(slowest->level)},
        {"step", slowest->step ? nlohmann::json(*slowest->step + 1) : nlohmann::json(nullptr)},
        {"seconds", slowest->seconds},
        {"outcome", std::string(foon::to_string(slowest->status))}};
  entry["injected"] = trial.faults.size();
  entry["recoverable"] = recoverable;
  entry["recovered"] = recovered;
  entry["faults"] = faults;
  if (physical) {
    entry["demonstrations"] = physical->demonstrations;
    entry["exact_matches"] = physical->exact_matches;
    entry["generalized_matches"] = physical->generalized_matches;
    entry["knocked"] = physical->knocked;
    entry["unchecked_motions"] = physical->unchecked_plays;
    entry["joint_space_segments"] = physical->joint_space_segments;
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

/// Copies the PDDL problems and plans of a trial folder to `to` (--keep-pddl with --out).
void copy_pddl_files(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) throw foon::IoError("cannot create " + to.string() + ": " + ec.message());
  for (const auto& entry : fs::directory_iterator(from)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".pddl" && ext != ".plan") continue;
    foon::pddl::write_text_file_atomically(to / entry.path().filename(), read_text(entry.path()));
  }
}

/// The trials `indices` run by worker processes, at most options.jobs at a
/// time; returns their JSON entries in the order of `indices`.
nlohmann::json run_in_workers(const SymbolicModeOptions& options, const fs::path& root,
                              const std::vector<int>& indices, ProgressDisplay& display) {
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
                "--recipe",
                options.recipe,
                "--trials",
                std::to_string(options.trials),
                "--seed",
                std::to_string(options.seed),
                "--timeout",
                foon_cli::seconds_text(options.planner_timeout_s),
                "--micro-timeout",
                foon_cli::seconds_text(options.micro_timeout_s),
                "--trial-indices",
                std::to_string(k),
                "--json",
                base.string() + ".json",
                "--worker",
                "--quiet"};
    if (!options.physics) job.argv.push_back("--symbolic");
    if (options.partial) job.argv.push_back("--partial");
    if (options.verbose) job.argv.push_back("--verbose");
    if (options.avoid_obstacles) job.argv.push_back("--avoid-obstacles");
    if (options.layout_variations) job.argv.push_back("--layout-variations");
    const auto add = [&job](const char* flag, const std::string& value) {
      if (value.empty()) return;
      job.argv.push_back(flag);
      job.argv.push_back(value);
    };
    add("--scene", options.scene_path);
    add("--keep-pddl", options.keep_pddl_directory);
    add("--contexts", options.contexts_path);
    add("--tuning", options.tuning_path);
    if (options.universal) job.argv.push_back("--universal");
    for (const std::string& spec : options.inject) add("--inject", spec);
    if (!options.out_directory.empty()) add("--out", fs::absolute(options.out_directory).string());
    job.stdout_file = base.string() + ".out";
    job.stderr_file = base.string() + ".err";
    jobs.push_back(std::move(job));
  }
  std::vector<std::uint64_t> seeds;
  for (int k : indices) seeds.push_back(options.seed + static_cast<std::uint64_t>(k));
  JobsProgress progress(display, seeds);
  const std::vector<WorkerOutcome> outcomes =
      run_workers(jobs, environment_with("FOON_DATA_ROOT", fs::absolute(root).string()),
                  options.jobs, [&progress](std::size_t job, bool finished) {
                    if (finished)
                      progress.finished(job);
                    else
                      progress.started(job);
                  });
  display.clear();
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(indices[j]);
    const std::string trial =
        "trial " + std::to_string(indices[j]) + " (seed " + std::to_string(seed) + ")";
    const WorkerOutcome& outcome = outcomes[j];
    if (!outcome.started) break;  // a failure stopped the run; reported below
    const std::string err = read_text(jobs[j].stderr_file);
    if (!outcome.ok()) {
      const int code = outcome.exited && outcome.exit_code == foon_cli::kExitBadInput
                           ? foon_cli::kExitBadInput
                           : foon_cli::kExitSystem;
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
    if (!report.contains("trials") || !report["trials"].is_array() ||
        report["trials"].size() != 1 || report["trials"][0].value("seed", std::uint64_t{0}) != seed)
      throw RunFailure{3, trial + ": the worker's report does not hold this one trial"};
    entries.push_back(report["trials"][0]);
  }
  if (entries.size() != indices.size())
    throw RunFailure{3, "worker processes stopped before every trial ran"};
  return entries;
}

/// Every unit's motion is in the motion vocabulary (whose skills the micro
/// domain has): otherwise bad input naming each unit FILE:LINE and the motions supported.
void check_motions(const fs::path& vocabulary_file, const fs::path& micro_domain,
                   const std::vector<fs::path>& recipe_files) {
  const foon::MotionVocabulary vocabulary = foon::MotionVocabulary::load(vocabulary_file);
  vocabulary.check_skills(foon::pddl::parse_domain_file(micro_domain));
  std::string unsupported;
  for (const fs::path& file : recipe_files) {
    std::vector<foon::UnitSourceLines> lines;
    const foon::FoonGraph graph = foon::read_foon_file(file, foon::ReadOptions{}, nullptr, &lines);
    for (std::size_t u = 0; u < graph.units().size(); ++u) {
      const std::string& motion = graph.units()[u].motion.type;
      if (vocabulary.find(motion)) continue;
      unsupported +=
          (unsupported.empty() ? "" : "\n") +
          foon::ParseError::format(file.string(), lines[u].motion, 0,
                                   "motion '" + motion + "' is not in the motion vocabulary");
    }
  }
  if (unsupported.empty()) return;
  std::string supported;
  for (const std::string& name : vocabulary.supported_names())
    supported += (supported.empty() ? "" : ", ") + name;
  throw RunFailure{foon_cli::kExitBadInput, unsupported + "\nsupported motions (" +
                                                vocabulary_file.string() + "): " + supported};
}

/// One line on stderr when the recipe marks no goal: what is planned for instead.
void tell_default_goal(const fs::path& recipe_file) {
  const foon::FoonGraph recipe = foon::read_foon_file(recipe_file);
  if (!recipe.goal_nodes().empty()) return;
  std::string goal;
  for (foon::NodeIndex node : foon::recipe_goal_nodes(recipe))
    goal += (goal.empty() ? "" : ", ") + recipe.object(node).type;
  if (goal.empty()) return;  // no goal at all: scene_macro_problem says so
  std::cerr << "foon_exec: " << recipe_file.string()
            << ": no goal node ('!'); the goal is the outputs of its last unit with outputs, as "
               "in foon plan: "
            << goal << "\n";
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
    // A bundled name, or --universal: merged with data/recipes; a file of one's own: alone.
    if (!is_path || options.universal) {
      for (const auto& entry : fs::directory_iterator(root / "data" / "recipes"))
        if (entry.path().extension() == ".txt") trial_options.recipe_files.push_back(entry.path());
      std::sort(trial_options.recipe_files.begin(), trial_options.recipe_files.end());
    }
    if (std::find(trial_options.recipe_files.begin(), trial_options.recipe_files.end(),
                  recipe_file) == trial_options.recipe_files.end())
      trial_options.recipe_files.push_back(recipe_file);
    trial_options.goal_recipe = recipe_file;
    trial_options.micro_domain = root / "pddl" / "micro_domain.pddl";
    check_motions(root / "data" / "vocabulary" / "motions.yaml", trial_options.micro_domain,
                  trial_options.recipe_files);
    if (!options.worker && !options.quiet) tell_default_goal(recipe_file);
    trial_options.planner.timeout_s = options.planner_timeout_s;
    // Each trial plans one call after another: the next search starts while
    // this process executes a step and builds the next micro problem.
    trial_options.planner.start_search_ahead = true;
    trial_options.micro_timeout_s = options.micro_timeout_s;
    trial_options.partial = options.partial;
    for (const std::string& spec : options.inject)
      trial_options.faults.push_back(foon::parse_fault_spec(spec));
    if (!options.keep_pddl_directory.empty())
      trial_options.problem_directory = options.keep_pddl_directory;

    // A recipe file of one's own without --scene: the scene beside it, else one
    // made for it from the object catalogue (recipe_scene.hpp), the same in
    // every worker (made from the base --seed).
    foon::sim::Scene scene;
    if (is_path && options.scene_path.empty()) {
      const RecipeScene chosen = recipe_scene(recipe_file, root, options.seed);
      if (!options.worker && !options.quiet)
        std::cerr << "foon_exec: scene: "
                  << (chosen.source == RecipeScene::Source::Beside
                          ? chosen.file.string() + " (beside the recipe)"
                          : "made for " + recipe_file.string() +
                                " from data/objects.yaml (`foon scene " + recipe_file.string() +
                                " --seed " + std::to_string(options.seed) + "` writes it)")
                  << "\n";
      scene = chosen.scene;
    } else {
      scene = foon::sim::load_scene_file(scene_file.string());
    }
    if (options.layout_variations) foon::sim::add_layout_variations(scene.randomization);
    const fs::path contexts_file = options.contexts_path.empty()
                                       ? root / "data" / "action_contexts" / (recipe_name + ".yaml")
                                       : fs::path(options.contexts_path);
    const fs::path out_dir = options.out_directory;
    if (!out_dir.empty()) {
      create_output_directory(out_dir);
      trial_options.problem_directory = out_dir;
      trial_options.problem_folder_prefix = "trial_";
    }
    const std::string mode = options.physics ? "bullet" : "symbolic";
    ProgressDisplay display(std::cerr, options.worker
                                           ? ProgressStyle::Quiet
                                           : progress_style(options.quiet, options.verbose));
    // Results on stdout, unless the JSON report is printed there.
    std::ostream& results = options.json_to_stdout ? std::cerr : std::cout;
    nlohmann::json trials = nlohmann::json::array();
    if (options.jobs > 1 && indices.size() > 1) {
      trials = run_in_workers(options, root, indices, display);
      if (!options.quiet)
        for (const auto& entry : trials) results << trial_line(entry) << "\n";
    } else {
      foon::ActionContextLibrary library;
      if (options.physics && fs::exists(contexts_file))
        library = foon::ActionContextLibrary::load(contexts_file);
      for (std::size_t position = 0; position < indices.size(); ++position) {
        const int k = indices[position];
        const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(k);
        foon::BulletTrial physical;
        foon::sim::SymbolicTrial trial;
        const auto start = std::chrono::steady_clock::now();
        TrialProgress progress(display, position + 1, indices.size(), seed);
        std::optional<TrialRecorder> recorder;
        if (!out_dir.empty())
          recorder.emplace(trial_output_directory(out_dir, seed), recipe_name, mode, seed);
        foon::HierarchicalObserverList observers;
        observers.add(&progress);
        observers.add(recorder ? &*recorder : nullptr);
        SkillSearchTrace search_trace(std::cerr);
        if (options.verbose) observers.add(&search_trace);
        foon::sim::SymbolicTrialOptions this_trial = trial_options;
        this_trial.observer = &observers;
        std::optional<foon::PlanResult> planner_failure;  // the first of this trial
        this_trial.planner.on_result = [&planner_failure](const foon::PlanResult& r) {
          if (!planner_failure && foon_cli::stops_the_run(r.status)) planner_failure = r;
        };
        if (options.physics) {
#if FOON_WITH_BULLET
          foon::BulletTrialOptions bullet_options;
          bullet_options.plan = this_trial;
          bullet_options.executor.learn = options.learn;
          bullet_options.executor.avoid_obstacles = options.avoid_obstacles;
          bullet_options.tuning = options.tuning;
          if (options.verbose)
            bullet_options.executor.trace = bullet_options.executor.skills.trace = &std::cerr;
          double robot_start_s = 0.0;  // world time when the robot started
          bullet_options.on_world_ready = [&](const foon::sim::Scene& trial_scene,
                                              foon::sim::BulletWorld& world,
                                              foon::sim::BulletRobot& robot) {
            robot_start_s = world.time_s();
            if (recorder) recorder->attach_bullet(trial_scene, world, robot);
          };
          bullet_options.executor.log_every_steps = 20;  // 50 Hz at the world's 1 kHz
          bullet_options.executor.on_sample =
              [&](double time_s, const Eigen::Isometry3d& T_world_tcp, const Eigen::VectorXd& q,
                  double gripper_opening_m) {
                progress.set_sim_time(time_s - robot_start_s);
                if (recorder) recorder->sample(time_s, T_world_tcp, q, gripper_opening_m);
              };
          physical = foon::run_bullet_trial(scene, bullet_options, seed, library);
          if (options.learn) library.save(contexts_file);
          trial = physical.result;
#else
          throw RunFailure{
              foon_cli::kExitBadInput,
              "built without Bullet (FOON_WITH_BULLET=OFF): no simulated robot; use --symbolic"};
#endif
        } else {
          trial = foon::sim::run_symbolic_trial(scene, this_trial, seed);
        }
        if (recorder) {
          recorder->finish(trial);
          if (!options.keep_pddl_directory.empty())
            copy_pddl_files(recorder->directory(), fs::path(options.keep_pddl_directory) /
                                                       ("seed_" + std::to_string(seed)));
        }
        if (planner_failure) {  // after the recorder: its trial folder is whole
          display.clear();
          throw RunFailure{foon_cli::exit_code_for(planner_failure->status),
                           "trial " + std::to_string(k) + " (seed " + std::to_string(seed) +
                               "): the planner failed (" +
                               std::string(foon::to_string(planner_failure->status)) +
                               "): " + planner_failure->message};
        }
        const double wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const nlohmann::json entry =
            trial_entry(trial, options.physics ? &physical : nullptr, wall_s);
        display.clear();
        if (!options.quiet) results << trial_line(entry) << "\n";
        if (options.trials == 1 && !options.quiet) {
          // One trial: show the plan, each macro step with the micro plan that realised it.
          for (const foon::MacroStepRecord& step : trial.steps) {
            results << "  " << step.index + 1 << ". " << step.macro_action << "\n";
            for (const foon::pddl::PlanStep& micro : step.micro_plan)
              results << "       " << micro.text() << "\n";
          }
        }
        results.flush();
        trials.push_back(entry);
      }
    }
    std::size_t successes = 0;
    for (const auto& t : trials) successes += t["success"].get<bool>() ? 1 : 0;
    display.clear();
    if (!options.quiet)
      results << recipe_name << ": " << successes << "/" << trials.size() << " trials succeeded\n";
    nlohmann::json report =
        make_report(recipe_name, mode, options.partial, options.seed,
                    static_cast<std::uint64_t>(options.trials), options.shard, trials);
    report["recipe_file"] = fs::absolute(recipe_file).lexically_normal().string();  // for --report
    print_summary(results, report);
    results.flush();
    // The recorded run first: a --json file that cannot be written (checked
    // before the trials, but the disk may fill) does not lose results.json.
    if (!out_dir.empty() && !options.worker) {
      foon::pddl::write_text_file_atomically(out_dir / "results.json", report.dump(2) + "\n");
      if (!options.shard.empty()) {  // "2/4": shards sharing DIR each keep their own report too
        std::string name = "results_shard_" + options.shard + ".json";
        name.replace(name.find('/'), 1, "_of_");
        foon::pddl::write_text_file_atomically(out_dir / name, report.dump(2) + "\n");
      }
    }
    if (!options.json_path.empty())
      foon::pddl::write_text_file_atomically(options.json_path, report.dump(2) + "\n");
    if (options.json_to_stdout) {
      std::cout << report.dump(2) << "\n";
      std::cout.flush();
    }
    return successes == trials.size() ? foon_cli::kExitOk : foon_cli::kExitNotMade;
  } catch (const RunFailure& f) {
    std::cerr << "foon_exec: " << f.message << "\n";
    return f.exit_code;
  } catch (const foon::IoError& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return foon_cli::kExitSystem;
  } catch (const foon::Error& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return foon_cli::kExitBadInput;
  }
}

}  // namespace foon_exec
