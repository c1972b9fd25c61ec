// foon_exec --symbolic: a recipe planned and executed in a symbolic world (no
// physics) built from its scene, N times with randomized scenes.
//
//   foon_exec --recipe NAME --symbolic [--scene FILE] [--trials N] [--seed S]
//             [--partial] [--json OUT] [--keep-pddl DIR]
//
// Trial k (0-based) uses seed S + k. Prints one line per trial and the success
// rate. With --json OUT writes
//   {"recipe": str, "trials": [{"seed": int, "success": bool, "macro_length": int,
//    "micro_length": int, "planning_s": number, "failure": str|null}],
//    "success_rate": number}
// Returns 0 when every trial succeeded, 1 when some failed, 2 on bad input
// (the error is printed to stderr).
#pragma once

#include <cstdint>
#include <string>

namespace foon_exec {

struct SymbolicModeOptions {
  /// greek_salad, bloody_mary (data/recipes/<name>.txt), or a path to a FOON file.
  std::string recipe;
  /// Scene file; empty = data/scenes/<recipe name>.yaml.
  std::string scene_path;
  int trials = 1;
  std::uint64_t seed = 1;
  bool partial = false;
  /// Where to write the JSON report; empty = none.
  std::string json_path;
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
};

int run_symbolic_mode(const SymbolicModeOptions& options);

}  // namespace foon_exec
