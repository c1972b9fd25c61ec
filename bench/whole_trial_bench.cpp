// Wall time of whole recipe trials on the simulated robot, as
// `foon_exec --recipe NAME --trials 1 --seed S` runs them
// (foon::run_bullet_trial, include/foon/sim/bullet_trial.hpp): the scene
// randomized with the seed, settled in Bullet, the macro plan over the
// universal FOON of data/recipes/, one micro problem per macro step, each
// micro action played as DMPs at 1 kHz through IK, headless. The action
// contexts come from data/action_contexts/<recipe>.yaml when it exists (as in
// foon_exec), else from the scripted teacher; nothing learned is kept.
//
//   build/bin/foon_whole_trial_bench [--trial RECIPE:SEED]... [Google Benchmark flags]
//
// Default trials: bloody_mary:1 and greek_salad:1. One iteration per trial
// (a trial is deterministic for its seed, and takes seconds). The benchmark's
// real time is the trial's wall time, also reported as the counter wall_s
// (target: <= 15 s for the whole Greek salad on the 2-core development box);
// counters: success (1 = every macro step's effects perceived, 0 = failed),
// macro_steps (planned), completed_steps (macro steps that succeeded),
// micro_actions (the length of the micro plans last in force, summed over
// the steps, as foon_exec reports it), sim_s (simulated seconds),
// rtf (sim_s / wall_s), planning_s, demonstrations. A failed trial is still
// timed; its reason is printed on stderr ("trial RECIPE seed S failed: ...").
// A trial that cannot run (foon::Error: unreadable files, a scene that does
// not fit the recipe) is reported as the benchmark's error.
// Exit: 0 when the benchmarks ran (whatever the trials' outcomes), 2 for a
// bad --trial argument.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/motion/action_context.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/sim/bullet_trial.hpp"

namespace {

namespace fs = std::filesystem;

struct TrialSpec {
  std::string recipe;
  std::uint64_t seed = 1;
};

/// "RECIPE:SEED" with RECIPE a file stem of data/recipes/; exits with 2 otherwise.
TrialSpec parse_trial_spec(const std::string& text) {
  const auto colon = text.rfind(':');
  const auto fail = [&text](const std::string& why) {
    std::cerr << "foon_whole_trial_bench: --trial " << text << ": " << why
              << " (want RECIPE:SEED, e.g. greek_salad:1)\n";
    std::exit(2);
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) fail("no RECIPE:SEED");
  TrialSpec spec{text.substr(0, colon), 0};
  const std::string seed = text.substr(colon + 1);
  if (seed.find_first_not_of("0123456789") != std::string::npos || seed.size() > 18)
    fail("the seed is not a non-negative integer");
  spec.seed = std::stoull(seed);
  const fs::path file = fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / (spec.recipe + ".txt");
  if (!fs::exists(file)) fail("no recipe file " + file.string());
  return spec;
}

/// The options foon_exec builds for a Bullet trial of `recipe`.
foon::BulletTrialOptions trial_options(const std::string& recipe) {
  const fs::path root(FOON_SOURCE_DIR);
  foon::BulletTrialOptions options;
  for (const auto& entry : fs::directory_iterator(root / "data" / "recipes"))
    if (entry.path().extension() == ".txt") options.plan.recipe_files.push_back(entry.path());
  std::sort(options.plan.recipe_files.begin(), options.plan.recipe_files.end());
  options.plan.goal_recipe = root / "data" / "recipes" / (recipe + ".txt");
  options.plan.micro_domain = root / "pddl" / "micro_domain.pddl";
  options.executor.learn =
      false;  // as foon_exec without --learn: demonstrated contexts are used once
  return options;
}

void BM_WholeTrial(benchmark::State& state, const TrialSpec& spec) {
  const fs::path root(FOON_SOURCE_DIR);
  const foon::sim::Scene scene =
      foon::sim::load_scene_file((root / "data" / "scenes" / (spec.recipe + ".yaml")).string());
  const foon::BulletTrialOptions options = trial_options(spec.recipe);
  const fs::path contexts = root / "data" / "action_contexts" / (spec.recipe + ".yaml");
  foon::BulletTrial trial;
  for (auto _ : state) {
    try {
      foon::ActionContextLibrary library;
      if (fs::exists(contexts)) library = foon::ActionContextLibrary::load(contexts);
      trial = foon::run_bullet_trial(scene, options, spec.seed, library);
    } catch (const foon::Error&
                 e) {  // unreadable recipe, domain, URDF or contexts; a scene that does not fit
      state.SkipWithError(e.what());
      break;
    }
    state.SetIterationTime(trial.wall_s);
  }
  if (state.error_occurred()) return;
  const foon::sim::SymbolicTrial& r = trial.result;
  std::size_t completed = r.steps.size();
  if (r.failure && completed > 0) --completed;  // the last attempted step is the failing one
  if (r.failure)
    std::cerr << "trial " << spec.recipe << " seed " << spec.seed << " failed: " << *r.failure
              << "\n";
  state.counters["success"] = r.success ? 1.0 : 0.0;
  state.counters["macro_steps"] = static_cast<double>(r.macro_length);
  state.counters["completed_steps"] = static_cast<double>(completed);
  state.counters["micro_actions"] = static_cast<double>(r.micro_length);
  state.counters["wall_s"] = trial.wall_s;
  state.counters["sim_s"] = trial.sim_s;
  state.counters["rtf"] = trial.wall_s > 0.0 ? trial.sim_s / trial.wall_s : 0.0;
  state.counters["planning_s"] = r.planning_s;
  state.counters["demonstrations"] = static_cast<double>(trial.demonstrations);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<TrialSpec> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--trial" && i + 1 < argc) {
      specs.push_back(parse_trial_spec(argv[++i]));
    } else if (flag.rfind("--trial=", 0) == 0) {
      specs.push_back(parse_trial_spec(flag.substr(8)));
    } else {
      std::cerr << "foon_whole_trial_bench: unknown argument '" << flag
                << "'\nusage: foon_whole_trial_bench [--trial RECIPE:SEED]... [--benchmark_...]\n";
      return 2;
    }
  }
  if (specs.empty()) specs = {{"bloody_mary", 1}, {"greek_salad", 1}};
  for (const TrialSpec& spec : specs)
    benchmark::RegisterBenchmark(
        ("BM_WholeTrial/" + spec.recipe + "/seed:" + std::to_string(spec.seed)).c_str(),
        BM_WholeTrial, spec)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
