// foon_exec --symbolic: a recipe planned and executed in a symbolic world (no
// physics) built from its scene, N times with randomized scenes.
//
//   foon_exec --recipe NAME --symbolic [--scene FILE] [--trials N] [--seed S]
//             [--partial] [--json OUT] [--keep-pddl DIR] [--out DIR] [--quiet]
//             [--inject KIND[:RATE]]...
//
// Trial k (0-based) uses seed S + k, so a trial's outcome does not depend on
// which other trials run or where. Prints one line per trial, the success rate
// and the summary table (report.hpp) on stdout; progress goes to stderr. With
// --json OUT writes the report described in report.hpp (atomically); with
// json_to_stdout prints it on stdout and the lines above go to stderr.
//
// A planner call that ends in a planner failure (missing, rejecting its
// input, crashing or answering garbage; not "no plan" or a time-out) stops
// the run after its trial: exit code 3 naming the trial, the planner's status
// and message; no report is written (with out_directory, the trial's own
// folder is recorded whole, results.json is not written).
//
// trial_indices selects the trials to run (--shard, and the workers of
// --jobs); jobs > 1 runs each trial in its own worker process (the foon_exec
// binary, re-executed with --trial-indices K and a temporary --json), at most
// `jobs` at a time, and puts their reports together in trial order: the
// output and the JSON are those of jobs = 1 (up to wall-clock times). --learn
// carries the action-context library from trial to trial, so it cannot be
// combined with jobs > 1. The workers' stderr (--verbose traces) is passed on
// in trial order once they are done; a worker that crashes or fails stops the
// run (no new workers start) with an error naming its trial.
//
// Progress (progress.hpp): a live status line on a terminal, plain lines
// otherwise, nothing with quiet; with jobs > 1 the parent shows the trials
// done and running, the workers print nothing. out_directory: the layout of
// trial_recorder.hpp under DIR/trial_<seed>/ (with the macro and micro PDDL,
// which also go to keep_pddl_directory/seed_<S>/ when both are given) plus
// DIR/results.json (a shard also writes DIR/results_shard_<I>_of_<N>.json, so
// shards sharing DIR can be put together with merge-results); a DIR that
// cannot be created or written is a system error (3) before any trial runs.
//
// Recipes: a bundled name (data/recipes/<name>.txt) is planned over the
// universal FOON of data/recipes/*.txt; a recipe given as a path is planned
// alone, or with `universal` (--universal) merged with data/recipes. Its goal
// is its '!' nodes, else (said in one line on stderr, unless quiet) the
// outputs of its last unit that has outputs, as `foon plan` takes it. Before
// any trial, every unit of the recipes planned with must have its motion in
// the motion vocabulary data/vocabulary/motions.yaml
// (foon/planning/motion_vocabulary.hpp), whose skills the micro domain must
// have: otherwise bad input (2), one "FILE:LINE: motion 'M' is not in the
// motion vocabulary" line per such unit, then the motions supported.
//
// Returns 0 when every trial succeeded, 1 when some failed, 2 on bad input,
// 3 on a system error (I/O, a planner failure, a worker that crashed); the
// error is printed to stderr.
#pragma once

#include "foon/planning/hierarchical_planner.hpp"
#include "foon/skills/tuning.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace foon_exec {

struct SymbolicModeOptions {
  /// greek_salad, bloody_mary (data/recipes/<name>.txt), or a path to a FOON file.
  std::string recipe;
  /// A recipe given as a path is planned alone (its own units only); with
  /// `universal` it is merged with data/recipes/*.txt, as a bundled name always is.
  bool universal = false;
  /// Scene file; empty = data/scenes/<recipe name>.yaml.
  std::string scene_path;
  int trials = 1;
  std::uint64_t seed = 1;
  bool partial = false;
  /// Where to write the JSON report; empty = none (see json_to_stdout).
  std::string json_path;
  /// Print the JSON report on stdout (--json -); the per-trial lines and the
  /// summary then go to stderr, so that stdout is the JSON alone.
  bool json_to_stdout = false;
  /// Wall-clock limit of each planner call, macro and micro (s, > 0).
  double planner_timeout_s = 300.0;
  /// Wall-clock limit of each micro planner call (s, > 0; --micro-timeout,
  /// HierarchicalPlannerOptions::micro_timeout_s).
  double micro_timeout_s = foon::kMicroTimeoutDefaultS;
  /// When not empty, the macro and micro PDDL of each trial are kept under it.
  std::string keep_pddl_directory;
  /// Directory holding data/recipes, data/scenes and pddl/; empty = found from
  /// FOON_DATA_ROOT, then the ancestors of the executable and of the working
  /// directory (a source tree or an install's share/foon).
  std::string data_root;
  /// Run on the simulated robot in Bullet (foon::run_bullet_trial) instead of
  /// the symbolic world; the JSON then adds "demonstrations", "sim_s", "wall_s".
  bool physics = false;
  /// Action-context library (YAML); empty = data/action_contexts/<recipe>.yaml
  /// under the data root. Loaded when it exists.
  std::string contexts_path;
  /// Keep the contexts learned in each trial for the next and save the
  /// library to contexts_path after every trial.
  bool learn = false;
  /// Bullet: one line per motion segment on stderr.
  bool verbose = false;
  /// Bullet: BulletSkillExecutorOptions::avoid_obstacles (--avoid-obstacles).
  bool avoid_obstacles = false;
  /// --layout-variations: foon::sim::add_layout_variations on the scene's
  /// randomization before the trials (each trial's randomized scene varies).
  bool layout_variations = false;
  /// The trials to run, as indices k in 0..trials-1 (seed + k); nullopt = all.
  std::optional<std::vector<int>> trial_indices;
  /// Written to the report as "shard" (e.g. "2/4"); empty = not a shard.
  std::string shard;
  /// Worker processes running trials at the same time (1 = in this process).
  int jobs = 1;
  /// The foon_exec binary the workers run; empty = /proc/self/exe.
  std::string worker_executable;
  /// When not empty, every trial is recorded under it (trial_recorder.hpp)
  /// and the report is written to <out_directory>/results.json.
  std::string out_directory;
  /// Print only the summary table and errors (no progress, no per-trial lines).
  bool quiet = false;
  /// Faults to inject, "KIND[:RATE]" (foon/exec/fault_injection.hpp); a bad
  /// one is bad input (2).
  std::vector<std::string> inject;
  /// This process is a --jobs worker: no progress, and with out_directory only
  /// the trial folders (the parent writes results.json).
  bool worker = false;
  /// Bullet: the skills' tuning (BulletTrialOptions::tuning), read from
  /// tuning_path (--tuning FILE, passed on to the workers) or the defaults.
  foon::skills::SkillTuning tuning;
  std::string tuning_path;
};

int run_symbolic_mode(const SymbolicModeOptions& options);

}  // namespace foon_exec
