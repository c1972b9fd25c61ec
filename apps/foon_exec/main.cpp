// foon_exec: runs libfoon's simulated robot world.
//
//   foon_exec --scene FILE --perceive [--seed S] [--json] [--settle-s T]
//     Loads the scene (randomized with --seed), lets it come to rest in the
//     Bullet world and prints the perceived predicates, one per line such as
//     "(on cell_2_3 tomato)" (sorted), or with --json one JSON list of those
//     strings.
//
//   foon_exec --recipe NAME --symbolic [--scene FILE] [--trials N] [--seed S]
//             [--partial] [--json OUT] [--keep-pddl DIR]
//     Plans the recipe on two levels (macro plan over the universal FOON of
//     data/recipes for a bundled NAME; a FOON FILE alone, or with
//     --universal merged with data/recipes; one micro problem per macro step;
//     every unit's motion in data/vocabulary/motions.yaml, else exit 2
//     naming the unit FILE:LINE) and executes it in a
//     symbolic world built from the scene, N times with randomized scenes
//     (trial k uses seed S + k); see symbolic_mode.hpp for the JSON written.
//
//   foon_exec --recipe NAME [--symbolic] ... [--out DIR] [--quiet]
//     Progress while trials run: on a terminal one status line rewritten in
//     place (trial k/N, seed, macro step i/n and its action, the micro action,
//     wall and, in Bullet, simulated time); otherwise (or with --verbose)
//     plain lines per trial, macro step start and end and repair; --quiet
//     prints only the summary table and errors. --out DIR records the run:
//     DIR/results.json (the --json report) and per trial DIR/trial_<seed>/
//     with trial.json, the macro and micro PDDL and plans, the atoms perceived
//     before and after each macro step and, in Bullet, trajectory.csv (50 Hz),
//     poses.csv (10 Hz) and scene_<k>_before/after.json (trial_recorder.hpp);
//     a --shard run also writes DIR/results_shard_<I>_of_<N>.json.
//     Files appear whole (written atomically; CSVs as .tmp until the trial
//     ends); a DIR that cannot be created or written is exit code 3.
//
//   foon_exec --recipe NAME [--symbolic] ... [--report] [--video FILE.mp4]
//     --report writes DIR/report.html (html_report.hpp) after the run, DIR
//     being --out or, without it, ./<recipe>_run; --video (Bullet only)
//     renders the first trial's recorded poses to FILE.mp4 with ffmpeg
//     (run_video.hpp; ffmpeg missing or failing is exit code 3).
//
//   foon_exec --recipe NAME [--symbolic] ... [--inject KIND[:RATE]]...
//     Injects faults (slip, knock, block, tip, perturb; rate per eligible
//     action, default 0.1; see foon/exec/fault_injection.hpp), seeded by the
//     trial's seed; the JSON counts "injected", "recoverable", "recovered"
//     and "repairs" per trial and lists the faults; the summary adds a line.
//
//   foon_exec --recipe NAME [--symbolic] ... [--jobs J] [--shard I/N]
//     --jobs J runs the trials in J worker processes (the same results as
//     --jobs 1; the workers print no progress, the parent shows the trials
//     done and running; with --out each worker writes its trial folders and
//     the parent results.json); --shard I/N runs only the trials k with k % N == I - 1 (for
//     batch schedulers; put the shards' --json files together with
//     merge-results). Refused with --learn (the library carries state from
//     trial to trial).
//
//   foon_exec --recipe NAME [--symbolic] ... --layout-variations
//   foon_exec --scene FILE --perceive --seed S --layout-variations
//     Turns on the scene's layout variations (foon::sim::add_layout_variations):
//     the robot base moved and turned, the table mirrored, extra obstacle
//     boxes; randomization keys the scene sets itself keep their values.
//     Passed on to --jobs workers, so the results are those of --jobs 1.
//
//   foon_exec --print-tuning [--tuning FILE.yaml]
//   foon_exec --recipe NAME ... --tuning FILE.yaml
//     --print-tuning prints every skill tuning parameter (foon/skills/tuning.hpp)
//     as a tuning file: name, current value, unit, default, bounds, help; exit 0.
//     --tuning reads overrides (foon/skills/tuning_file.hpp) for the simulated
//     robot's skills; an unreadable file, an unknown name, a value that is not
//     a number or is out of bounds is bad input (2, "FILE:LINE: why"), before
//     any trial runs.
//
//   foon_exec merge-results A.json B.json ... [--json OUT]
//     Merges --json reports of one recipe, mode and partial setting (see
//     merge_results.hpp) and prints the summary table.
//
//   foon_exec --version
//     Prints the version, the git commit it was built from and the Fast
//     Downward driver and search binary it will call.
//
// Modes are flags of one command line (plus the merge-results subcommand):
// exactly one mode flag is given; each mode is one run_* function below. `--json` takes an optional
// file: without one, JSON goes to stdout (perceive mode); the trials need a
// file or '-' (stdout: the per-trial lines and the summary then go to stderr).
//
// Output: stdout carries results only (the per-trial "seed S: ..." lines, the
// plan of a single trial, the summary table, JSON when asked); progress, logs
// and warnings go to stderr. '-' is stdout for every option that takes an
// output file; every output path (--json, --out, --contexts, --keep-pddl,
// --video) is checked before any trial runs: a path that exists and is not a
// regular file (a folder for --out/--keep-pddl) is bad input (2), one that
// cannot be written a system error (3). Numbers out of their range are bad
// input (2), named in the option's terms (cli_support.hpp). --timeout limits
// every planner call (macro and micro) in seconds; --micro-timeout (default
// foon::kMicroTimeoutDefaultS) limits each micro call further.
//
// Exit codes: 0 success (every trial succeeded), 1 some trial failed (the robot did not make the
// recipe), 2 bad input (a scene's problems are printed with FILE:LINE:COLUMN; a symbolic link loop
// names its path), 3 system error (I/O, a planner that is missing, crashes or answers garbage,
// physics that does not come to rest, a --jobs worker that crashed). After SIGINT or SIGTERM the
// planner process groups and the --jobs workers are killed, the temporary folders removed, and the
// exit code is 130 or 143 (foon/planning/termination_cleanup.hpp).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"

#include "foon/error.hpp"
#include "foon/exec/fault_injection.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/termination_cleanup.hpp"
#if FOON_WITH_BULLET
#include "foon/sim/bullet_perceiver.hpp"
#include "foon/sim/bullet_world.hpp"
#endif
#include "data_root.hpp"
#include "foon/scene/scene.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/skills/tuning_file.hpp"
#include "html_report.hpp"
#include "merge_results.hpp"
#include "recipe_scene.hpp"
#include "run_video.hpp"
#include "symbolic_mode.hpp"

namespace {

namespace fs = std::filesystem;

using foon_cli::kExitBadInput;
using foon_cli::kExitNotMade;
using foon_cli::kExitOk;
using foon_cli::kExitSystem;

/// An error reported with a chosen exit code.
struct ExecFailure {
  int exit_code;
  std::string message;
};

struct Options {
  std::string scene_file;
  std::optional<std::uint64_t> seed;
  bool json = false;
  std::string json_path;  ///< --json OUT; empty = stdout
  double settle_s = 5.0;
  /// --timeout: wall-clock limit of each planner call (s).
  double timeout_s = foon::FastDownwardOptions{}.timeout_s;
  /// --micro-timeout: wall-clock limit of each micro planner call (s).
  double micro_timeout_s = foon::kMicroTimeoutDefaultS;
  std::string recipe;
  bool universal = false;  ///< --universal: a recipe file merged with data/recipes
  int trials = 1;
  bool partial = false;
  std::string keep_pddl;
  // Modes.
  bool perceive = false;
  bool symbolic = false;
  bool learn = false;
  bool verbose = false;
  bool avoid_obstacles = false;
  bool layout_variations = false;  ///< --layout-variations
  std::string contexts;
  int jobs = 1;
  std::string shard;               ///< --shard I/N; empty = every trial
  std::vector<int> trial_indices;  ///< --trial-indices (internal: the workers of --jobs)
  bool trial_indices_given = false;
  std::string out;  ///< --out DIR; empty = none
  bool quiet = false;
  std::vector<std::string> inject;   ///< --inject KIND[:RATE], repeatable
  bool report = false;               ///< --report
  std::string video;                 ///< --video FILE.mp4
  bool worker = false;               ///< --worker (internal: a --jobs worker process)
  bool print_tuning = false;         ///< --print-tuning
  std::string tuning;                ///< --tuning FILE.yaml; empty = the defaults
  bool trial_options_given = false;  ///< --jobs or --shard given
  bool shard_given = false;
};

/// The numbers of the command line as typed (parsed by read_numbers()).
struct NumberTexts {
  std::string seed;
  std::string trials = "1";
  std::string jobs = "1";
  std::string settle_s = "5";
  std::string timeout_s = foon_cli::seconds_text(foon::FastDownwardOptions{}.timeout_s);
  std::string micro_timeout_s = foon_cli::seconds_text(foon::kMicroTimeoutDefaultS);
};

/// Reads the numbers into `o`; bad input (foon::InputError) names the option and its range.
void read_numbers(const NumberTexts& t, bool seed_given, Options& o) {
  if (seed_given)
    o.seed = foon_cli::parse_whole_number("--seed", t.seed, 0,
                                          std::numeric_limits<std::uint64_t>::max());
  o.trials = foon_cli::parse_count("--trials", t.trials, 1);
  o.jobs = foon_cli::parse_count("--jobs", t.jobs, 1);
  o.settle_s = foon_cli::parse_seconds("--settle-s", t.settle_s);
  o.timeout_s = foon_cli::parse_seconds("--timeout", t.timeout_s);
  o.micro_timeout_s = foon_cli::parse_seconds("--micro-timeout", t.micro_timeout_s);
  const std::uint64_t last_offset = static_cast<std::uint64_t>(o.trials) - 1;
  if (o.seed && *o.seed > std::numeric_limits<std::uint64_t>::max() - last_offset)
    throw foon::InputError("--seed " + std::to_string(*o.seed) + " with --trials " +
                           std::to_string(o.trials) +
                           ": trial k uses seed S + k, and the last one would be past " +
                           std::to_string(std::numeric_limits<std::uint64_t>::max()));
}

#if FOON_WITH_BULLET
foon::sim::Scene load_scene(const Options& o) {
  if (o.scene_file.empty() && fs::is_regular_file(o.recipe)) {  // recipe_scene.hpp
    foon::sim::Scene scene =
        foon_exec::recipe_scene(o.recipe, foon_exec::find_data_root(), o.seed.value_or(1)).scene;
    if (o.layout_variations) foon::sim::add_layout_variations(scene.randomization);
    return o.seed ? foon::sim::randomized(scene, *o.seed) : scene;
  }
  if (o.scene_file.empty()) throw ExecFailure{kExitBadInput, "--scene FILE is required"};
  foon_cli::check_input_path("--scene", o.scene_file);
  foon::sim::Scene scene = foon::sim::load_scene_file(o.scene_file);
  if (o.layout_variations) foon::sim::add_layout_variations(scene.randomization);
  if (o.seed) scene = foon::sim::randomized(scene, *o.seed);
  return scene;
}

/// Lets the world come to rest; a world that does not is a system error.
void settle(foon::sim::BulletWorld& world, double max_s) {
  const foon::sim::SettleResult r = world.settle(max_s);
  if (!r.at_rest)
    throw ExecFailure{kExitSystem, "the scene did not come to rest within " +
                                       std::to_string(max_s) + " simulated seconds"};
}

int run_perceive(const Options& o) {
  std::optional<foon_cli::OutputFile> json_file;
  if (o.json && !o.json_path.empty())
    json_file = foon_cli::check_output_file("--json", o.json_path);
  const foon::sim::Scene scene = load_scene(o);
  foon::sim::BulletWorld world(scene);
  settle(world, o.settle_s);
  foon::sim::BulletPerceiver perceiver(world);
  const foon::PredicateSet atoms = perceiver.perceive();
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& a : atoms) list.push_back(foon::to_string(a));
    if (!json_file || json_file->to_stdout) {
      std::cout << list.dump(2) << "\n";
    } else {
      foon::pddl::write_text_file_atomically(json_file->path, list.dump(2) + "\n");
    }
  } else {
    for (const auto& a : atoms) std::cout << foon::to_string(a) << "\n";
  }
  return kExitOk;
}

#endif  // FOON_WITH_BULLET

/// Checks every output path of a run before any trial (cli_support.hpp) and
/// fills in where the JSON goes.
void check_outputs(const Options& o, foon_exec::SymbolicModeOptions& s) {
  if (o.json) {
    const foon_cli::OutputFile json = foon_cli::check_output_file("--json", o.json_path);
    s.json_to_stdout = json.to_stdout;
    s.json_path = json.to_stdout ? std::string() : json.path.string();
  }
  if (!s.out_directory.empty()) foon_cli::check_output_directory("--out", s.out_directory);
  if (!o.keep_pddl.empty()) foon_cli::check_output_directory("--keep-pddl", o.keep_pddl);
  if (!o.video.empty()) {
    const foon_cli::OutputFile video = foon_cli::check_output_file("--video", o.video);
    if (video.to_stdout) throw foon::InputError("--video needs a FILE.mp4, not '-'");
  }
  if (!o.contexts.empty()) {
    if (o.contexts == "-")
      throw foon::InputError(
          "--contexts names a file that is read and, with --learn, written; '-' is not accepted");
    if (o.learn) {
      (void)foon_cli::check_output_file("--contexts", o.contexts);
    } else {
      std::error_code ec;
      const fs::file_status status = fs::status(o.contexts, ec);
      if (fs::exists(status) && !fs::is_regular_file(status))
        throw foon::InputError("--contexts " + o.contexts + ": exists and is " +
                               foon_cli::file_type_text(status.type()) + ", not a regular file");
    }
  }
}

/// --tuning FILE read onto the defaults (the defaults without it). A file
/// that cannot be used is bad input (2): "FILE:LINE: why".
foon::skills::SkillTuning read_tuning(const Options& o) {
  if (o.tuning.empty()) return {};
  foon_cli::check_input_path("--tuning", o.tuning);
  try {
    return foon::skills::load_tuning_file(o.tuning);
  } catch (const foon::skills::TuningFileError& e) {
    throw ExecFailure{kExitBadInput, e.what()};
  }
}

int run_symbolic(const Options& o) {
  if (o.recipe.empty())
    throw ExecFailure{kExitBadInput, "give --recipe NAME (or --perceive --scene FILE)"};
  if (o.json && o.json_path.empty())
    throw ExecFailure{kExitBadInput,
                      "trials write their JSON to a file or to stdout: --json OUT, --json -"};
  foon_exec::SymbolicModeOptions s;
  s.recipe = o.recipe;
  s.universal = o.universal;
  s.scene_path = o.scene_file;
  s.trials = o.trials;
  s.seed = o.seed.value_or(1);
  s.partial = o.partial;
  s.planner_timeout_s = o.timeout_s;
  s.micro_timeout_s = o.micro_timeout_s;
  s.keep_pddl_directory = o.keep_pddl;
  s.physics = !o.symbolic;
  s.learn = o.learn;
  s.verbose = o.verbose;
  s.avoid_obstacles = o.avoid_obstacles;
  s.layout_variations = o.layout_variations;
  s.contexts_path = o.contexts;
  s.jobs = o.jobs;
  s.out_directory = o.out;
  // --report / --video need the recorded run: without --out it goes to ./<recipe>_run.
  if (s.out_directory.empty() && (o.report || !o.video.empty()) && !o.worker)
    s.out_directory = fs::path(o.recipe).stem().string() + "_run";
  if (!o.video.empty() && o.symbolic)
    throw ExecFailure{kExitBadInput, "--video needs the simulated robot (leave out --symbolic)"};
  if (!o.video.empty() && fs::path(o.video).extension() != ".mp4")
    throw ExecFailure{kExitBadInput, "--video " + o.video + ": expected a .mp4 file name"};
  check_outputs(o, s);
  foon_cli::check_input_path("--recipe", o.recipe);
  foon_cli::check_input_path("--scene", o.scene_file);
  foon_cli::check_input_path("--contexts", o.contexts);
  s.quiet = o.quiet;
  s.worker = o.worker;
  s.inject = o.inject;
  for (const std::string& spec : o.inject)
    (void)foon::parse_fault_spec(spec);  // bad input before any trial
  s.tuning_path = o.tuning;
  s.tuning = read_tuning(o);  // bad input before any trial
  if (o.shard_given) {
    if (o.trial_indices_given)
      throw ExecFailure{kExitBadInput, "give --shard or --trial-indices, not both"};
    s.trial_indices = foon_cli::shard_indices(foon_cli::parse_shard("--shard", o.shard), o.trials);
    s.shard = o.shard;
    if (o.learn && o.shard != "1/1")
      throw ExecFailure{
          kExitBadInput,
          "--learn carries the learned action contexts from one trial to the next, so "
          "its trials cannot be split into shards"};
  } else if (o.trial_indices_given) {
    s.trial_indices = o.trial_indices;
  }
  const int code = foon_exec::run_symbolic_mode(s);
  if (code != kExitOk && code != kExitNotMade) return code;  // no recorded run to show
  if (o.report) {
    foon_exec::write_html_report(s.out_directory);
    if (!o.quiet)
      std::cerr << "report: " << (fs::path(s.out_directory) / "report.html").string() << "\n";
  }
  if (!o.video.empty()) {
    try {
      foon_exec::write_video(s.out_directory, s.seed, o.video);
    } catch (const foon::InputError&) {
      throw;
    } catch (const foon::ParseError&) {
      throw;
    } catch (const foon::Error& e) {  // ffmpeg missing or failing
      throw ExecFailure{kExitSystem, e.what()};
    }
    if (!o.quiet) std::cerr << "video: " << o.video << "\n";
  }
  return code;
}

/// --print-tuning: every skill tuning parameter, with the --tuning file's values when one is given.
int run_print_tuning(const Options& o) {
  const foon::skills::SkillTuning tuning = read_tuning(o);
  foon::skills::print_tuning(std::cout, tuning);
  std::cout.flush();
  return kExitOk;
}

int run(const Options& o) {
  if (o.print_tuning) return run_print_tuning(o);
  if (o.perceive && o.symbolic)
    throw ExecFailure{kExitBadInput, "give one mode: --perceive, --symbolic, or neither (Bullet)"};
#if !FOON_WITH_BULLET
  if (!o.symbolic)
    throw ExecFailure{kExitBadInput,
                      "this foon_exec is built without Bullet (FOON_WITH_BULLET=OFF): "
                      "--perceive and the simulated robot are not available; use --symbolic"};
#endif
  if (!o.perceive) return run_symbolic(o);
  if (o.trial_options_given || o.trial_indices_given)
    throw ExecFailure{kExitBadInput, "--jobs and --shard run --recipe trials, not --perceive"};
  if (!o.out.empty() || o.quiet || o.report || !o.video.empty() || !o.inject.empty())
    throw ExecFailure{
        kExitBadInput,
        "--out, --quiet, --report, --video and --inject are for --recipe trials, not --perceive"};
#if FOON_WITH_BULLET
  return run_perceive(o);
#else
  return kExitBadInput;  // not reached: without Bullet, --perceive is refused above
#endif
}

}  // namespace

int main(int argc, char** argv) {
  foon::install_termination_cleanup();
  CLI::App app{"foon_exec: libfoon's simulated robot world (Bullet)"};
  app.footer(
      "Exit codes: 0 every trial succeeded, 1 some trial failed, 2 bad input, 3 planner or system "
      "error, "
      "130/143 after SIGINT/SIGTERM.\nEnvironment: FOON_FAST_DOWNWARD overrides the Fast Downward "
      "driver, "
      "FOON_DOWNWARD its search binary, FOON_DATA_ROOT the data folder.");
  app.set_version_flag(
      "--version",
      [] {
        std::string text = foon_cli::version_text("foon_exec", foon::FastDownwardOptions{});
        if (!text.empty() && text.back() == '\n') text.pop_back();
        return text;
      },
      "print the version, the git commit and the Fast Downward it will call, and exit");
  Options o;
  NumberTexts numbers;
  app.add_option("--scene", o.scene_file, "scene file (YAML, data/scenes/*.yaml)");
  CLI::Option* seed_option =
      app.add_option("--seed", numbers.seed,
                     "randomize the scene with this seed (its randomization block; 0 to 2^64-1)");
  CLI::Option* json_option =
      app.add_option("--json", o.json_path,
                     "JSON output: to stdout, or to the file OUT ('-': stdout)")
          ->expected(0, 1);
  app.add_option("--settle-s", numbers.settle_s,
                 "longest simulated time to let the scene come to rest (s)")
      ->capture_default_str();
  app.add_option("--timeout", numbers.timeout_s,
                 "wall-clock limit of each planner call (macro and micro), s")
      ->capture_default_str();
  app.add_option("--micro-timeout", numbers.micro_timeout_s,
                 "wall-clock limit of each micro planner call, s (--timeout applies too when "
                 "shorter); reaching it counts as no micro plan: a macro re-plan follows")
      ->capture_default_str();
  app.add_flag("--perceive", o.perceive,
               "mode: print the perceived predicates of the settled scene");
  app.add_flag("--symbolic", o.symbolic,
               "mode: plan and execute --recipe in a symbolic world (no physics)");
  app.add_option("--recipe", o.recipe,
                 "greek_salad, bloody_mary, or a FOON file (planned alone; see --universal)");
  app.add_flag("--universal", o.universal,
               "plan a --recipe FILE over the universal FOON of it and data/recipes/*.txt (as a "
               "bundled name always is)");
  app.add_option("--trials", numbers.trials, "number of randomized trials (seeds S, S+1, ...)")
      ->capture_default_str();
  app.add_flag("--partial", o.partial, "leave out a random subset of the ingredients");
  app.add_flag("--learn", o.learn,
               "keep the action contexts learned from demonstrations and save them (--contexts)");
  app.add_flag(
      "--verbose", o.verbose,
      "Bullet: print each motion segment of each skill, and the candidates each skill search "
      "rejected, on stderr");
  app.add_flag("--avoid-obstacles", o.avoid_obstacles,
               "Bullet: DMP obstacle avoidance round the objects an action is not about, on the "
               "segments between "
               "places (the JSON's \"knocked\" counts what actions moved anyway)");
  app.add_flag("--layout-variations", o.layout_variations,
               "randomize the layout further (with --seed; each trial its own): the robot base "
               "moved up to +-0.10 m and turned up to +-10 deg, the table mirrored with p = 0.5, "
               "1-2 extra obstacle boxes on free cells (scene keys it sets itself win)");
  app.add_option("--contexts", o.contexts,
                 "action-context library (YAML); default data/action_contexts/<recipe>.yaml");
  app.add_option("--keep-pddl", o.keep_pddl, "keep the macro and micro PDDL and plans here");
  CLI::Option* jobs_option =
      app.add_option("--jobs", numbers.jobs,
                     "run the trials in J worker processes (same results as 1)")
          ->capture_default_str();
  CLI::Option* shard_option = app.add_option(
      "--shard", o.shard, "run only slice I of N of the trials (k % N == I - 1), e.g. 2/4");
  CLI::Option* indices_option =
      app.add_option("--trial-indices", o.trial_indices,
                     "run only these trials (0-based, comma-separated; used by --jobs)")
          ->delimiter(',')
          ->group("");  // internal: not in --help
  app.add_option(
      "--out", o.out,
      "write the run's report, plans, perceived atoms (and in Bullet trajectories, poses and "
      "scenes) under DIR");
  app.add_flag("--quiet", o.quiet, "print only the summary table and errors");
  app.add_option(
      "--inject", o.inject,
      "inject faults KIND[:RATE] (slip, knock, block, tip, perturb; rate per eligible action, "
      "default 0.1); may be repeated");
  app.add_flag("--report", o.report,
               "write DIR/report.html (DIR: --out, default ./<recipe>_run): graph, plans, plots, "
               "snapshots, replay");
  app.add_option("--video", o.video,
                 "Bullet: render the first trial to FILE.mp4 with ffmpeg (recorded under --out, "
                 "default ./<recipe>_run)");
  app.add_flag("--worker", o.worker, "internal: a --jobs worker process")->group("");
  app.add_flag(
      "--print-tuning", o.print_tuning,
      "print every skill tuning parameter (name, current value, unit, default, bounds, help) as a "
      "--tuning file, and exit");
  app.add_option(
      "--tuning", o.tuning,
      "Bullet: override skill tuning parameters from FILE.yaml (name: value per line; see "
      "--print-tuning); an unknown name or a value out of bounds is bad input (2)");
  CLI::App* merge = app.add_subcommand(
      "merge-results",
      "merge --json reports of one recipe, mode and partial setting (e.g. shards) and print the "
      "summary");
  std::vector<std::string> merge_files;
  std::string merge_json;
  merge->add_option("files", merge_files, "the --json files of the runs")->required();
  merge->add_option("--json", merge_json,
                    "write the merged report to OUT (default and '-': stdout)");
  try {
    app.parse(argc, argv);
    o.json = json_option->count() > 0;
    o.trial_options_given = jobs_option->count() > 0 || shard_option->count() > 0;
    o.trial_indices_given = indices_option->count() > 0;
    o.shard_given = shard_option->count() > 0;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (merge->parsed()) {
      std::string merged_to;  // empty: stdout
      if (!merge_json.empty()) {
        const foon_cli::OutputFile file = foon_cli::check_output_file("--json", merge_json);
        if (!file.to_stdout) merged_to = file.path.string();
      }
      return foon_exec::run_merge_results(merge_files, merged_to);
    }
    read_numbers(numbers, seed_option->count() > 0, o);
    return run(o);
  } catch (const ExecFailure& f) {
    std::cerr << "foon_exec: " << f.message << "\n";
    return f.exit_code;
  } catch (const foon::IoError& e) {
    std::cerr << "foon_exec: " << e.what() << "\n";
    return kExitSystem;
  } catch (const foon::Error& e) {  // ParseError, SceneError, InputError
    std::cerr << "foon_exec: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const fs::filesystem_error& e) {  // a symbolic link loop is bad input naming the path
    return foon_cli::report_filesystem_error(e, "foon_exec: ");
  } catch (const std::exception& e) {
    std::cerr << "foon_exec: internal error: " << e.what() << "\n";
    return kExitSystem;
  }
}
