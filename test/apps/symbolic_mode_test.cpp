// foon_exec's symbolic mode (apps/foon_exec/symbolic_mode.cpp): trials, the
// JSON report, bad input, the --out layout (trial_recorder.hpp).
#include "symbolic_mode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foon/exec/symbolic_trial.hpp"
#include "foon/exec/symbolic_world.hpp"
#include "foon/scene/scene_loader.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using foon::test::slurp;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::vector<std::string> text_lines(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// Every file under `dir` whose name ends in ".tmp" or holds ".tmp-" (half-written).
std::vector<std::string> temporary_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp") != std::string::npos) out.push_back(entry.path().string());
  }
  return out;
}

/// What a symbolic trial of the recipe with this seed perceives before its first step.
std::set<std::string> initial_perception(const std::string& recipe, std::uint64_t seed) {
  const fs::path root = FOON_SOURCE_DIR;
  foon::sim::SymbolicTrialOptions options;
  for (const auto& entry : fs::directory_iterator(root / "data" / "recipes"))
    if (entry.path().extension() == ".txt") options.recipe_files.push_back(entry.path());
  std::sort(options.recipe_files.begin(), options.recipe_files.end());
  options.goal_recipe = root / "data" / "recipes" / (recipe + ".txt");
  options.micro_domain = root / "pddl" / "micro_domain.pddl";
  const foon::sim::Scene scene =
      foon::sim::load_scene_file((root / "data" / "scenes" / (recipe + ".yaml")).string());
  const foon::sim::TrialSetup setup = foon::sim::prepare_trial(scene, options, seed);
  foon::SymbolicWorld world(setup.micro_domain, setup.symbolic.world, setup.symbolic.initial_state);
  std::set<std::string> atoms;
  for (const auto& atom : world.perceive()) atoms.insert(foon::to_string(atom));
  return atoms;
}

std::filesystem::path tmp_dir() {
  const char* env = std::getenv("FOON_TEST_TMP");
  std::filesystem::path dir = std::filesystem::path(env ? env : "/tmp") / "symbolic_mode";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SymbolicMode, WritesJsonReport) {
  foon_exec::SymbolicModeOptions options;
  options.recipe = "greek_salad";
  options.trials = 3;
  options.seed = 11;
  options.partial = true;
  options.data_root = FOON_SOURCE_DIR;
  options.json_path = (tmp_dir() / "greek.json").string();
  options.keep_pddl_directory = (tmp_dir() / "pddl").string();
  ASSERT_EQ(foon_exec::run_symbolic_mode(options), 0);
  std::ifstream in(options.json_path);
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["recipe"], "greek_salad");
  ASSERT_EQ(report["trials"].size(), 3u);
  EXPECT_EQ(report["trials"][0]["seed"], 11);
  EXPECT_EQ(report["trials"][2]["seed"], 13);
  int planner_calls = 0;
  for (const auto& trial : report["trials"]) {
    EXPECT_TRUE(trial["success"].get<bool>());
    EXPECT_GT(trial["macro_length"].get<int>(), 0);
    EXPECT_GT(trial["micro_length"].get<int>(), trial["macro_length"].get<int>());
    EXPECT_GT(trial["planning_s"].get<double>(), 0.0);
    EXPECT_TRUE(trial["failure"].is_null());
    // One macro call, at least one micro call per macro step; the slowest of them.
    EXPECT_GT(trial["planner_calls"].get<int>(), trial["macro_length"].get<int>());
    planner_calls += trial["planner_calls"].get<int>();
    const nlohmann::json& slowest = trial["slowest_planner_call"];
    ASSERT_TRUE(slowest.is_object()) << slowest.dump();
    EXPECT_TRUE(slowest["level"] == "macro" || slowest["level"] == "micro") << slowest.dump();
    EXPECT_EQ(slowest["level"] == "macro" && slowest["step"].is_null(),
              !slowest["step"].is_number_unsigned())
        << slowest.dump();
    EXPECT_EQ(slowest["outcome"], "solved");
    EXPECT_GT(slowest["seconds"].get<double>(), 0.0);
    EXPECT_LE(slowest["seconds"].get<double>(), trial["planner_s"].get<double>());
  }
  EXPECT_EQ(report["summary"]["planner_calls"], planner_calls);
  EXPECT_TRUE(report["summary"]["slowest_planner_call"]["seed"].is_number_unsigned());
  EXPECT_DOUBLE_EQ(report["success_rate"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(tmp_dir() / "pddl" / "seed_11" / "micro_domain.pddl"));
}

// One whole Bloody Mary trial on the simulated robot from an empty context
// library, quiet, its JSON report under `name`.
foon_exec::SymbolicModeOptions bullet_bloody_mary_trial(int seed, const std::string& name) {
  foon_exec::SymbolicModeOptions options;
  options.recipe = "bloody_mary";
  options.trials = 1;
  options.seed = seed;
  options.physics = true;
  options.data_root = FOON_SOURCE_DIR;
  options.contexts_path = (tmp_dir() / (name + "_no_contexts.yaml")).string();
  std::filesystem::remove(options.contexts_path);
  options.json_path = (tmp_dir() / (name + ".json")).string();
  options.quiet = true;
  return options;
}

// Runs a one-trial mode and checks that the trial succeeded (exit code 0, the report's one trial).
void expect_the_trial_succeeds(const foon_exec::SymbolicModeOptions& options) {
  EXPECT_EQ(foon_exec::run_symbolic_mode(options), 0);
  std::ifstream in(options.json_path);
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report["trials"].size(), 1u);
  EXPECT_TRUE(report["trials"][0]["success"].get<bool>()) << report["trials"][0]["failure"].dump();
}

// Bloody Mary seed 11: the glass stands with the vodka bottle (28 cm) between
// it and the base. Every straight candidate path of the insert puts the
// forearm (links 5 and 6) on the bottle. The arm gets past it either along a
// path planned round it in joint space (the joint-space strategy), or, where
// none is found, by the repair that moves the bottle (the executor names it
// as in the way with a free cell off the line from the base to the glass;
// the micro repair sets the celery down, moves the bottle, takes the celery
// again and inserts it). Either way nothing is played unchecked.
TEST(BulletMode, BloodyMarySeed11GetsPastTheVodkaBottleInTheInsertsWay) {
  foon_exec::SymbolicModeOptions options =
      bullet_bloody_mary_trial(11, "bullet_bloody_mary_seed_11");
  const fs::path out = tmp_dir() / "out_bullet_seed_11";
  fs::remove_all(out);
  options.out_directory = out.string();
  expect_the_trial_succeeds(options);
  std::string plans;
  for (const auto& entry : fs::directory_iterator(out / "trial_11"))
    if (entry.path().filename().string().rfind("step_9_", 0) == 0 &&
        entry.path().extension() == ".plan") {
      std::ifstream plan(entry.path());
      plans += std::string(std::istreambuf_iterator<char>(plan), {});
    }
  std::ifstream in(options.json_path);
  const nlohmann::json trial = nlohmann::json::parse(in)["trials"][0];
  const bool moved = plans.find("(pick-from-cell bottle_vodka") != std::string::npos;
  EXPECT_TRUE(moved || trial["joint_space_segments"].get<std::size_t>() > 0) << plans;
  EXPECT_EQ(trial["unchecked_motions"].get<std::size_t>(), 0u);
}

// Bloody Mary seed 7: no checked path of the ice pour clears the vodka
// bottle (link 6 on it in all of them). Brushed past by the unchecked
// fallback, the bottle moved 18 cm and a knife 11 cm into the next cell,
// where the Worcestershire cup could not be set down later. The executor
// asks for the bottle to be moved before it pours (the cup set down, the
// bottle carried off the line to the glass, the cup taken again).
TEST(BulletMode, BloodyMarySeed7MovesTheVodkaBottleBeforeTheIcePour) {
  expect_the_trial_succeeds(bullet_bloody_mary_trial(7, "bullet_bloody_mary_seed_7"));
}

// Bloody Mary seed 15: swung straight back from the tilt to where it began,
// the salt shaker caught the glass's rim and tipped the glass 23 deg onto its
// neighbour; the celery could not be inserted later. The untilt ends 3 cm
// higher, and the tilt's path check keeps the source 1 cm off the receiver.
TEST(BulletMode, BloodyMarySeed15SprinklesWithoutTippingTheGlass) {
  const foon_exec::SymbolicModeOptions options =
      bullet_bloody_mary_trial(15, "bullet_bloody_mary_seed_15");
  expect_the_trial_succeeds(options);
}

// The whole recipe on the simulated iiwa: two-level planning with real Fast
// Downward, every skill demonstrated, learned as DMPs and played at 1 kHz in
// Bullet, every macro step's effects perceived. Seed 1 is one of the scenes the
// skills handle today (see docs/benchmarks.md for the success rate over seeds).
TEST(BulletMode, WholeBloodyMaryOnTheSimulatedRobot) {
  foon_exec::SymbolicModeOptions options = bullet_bloody_mary_trial(1, "bullet_bloody_mary");
  const fs::path out = tmp_dir() / "out_bullet";
  fs::remove_all(out);
  options.out_directory = out.string();
  ASSERT_EQ(foon_exec::run_symbolic_mode(options), 0);
  std::ifstream in(options.json_path);
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report["trials"].size(), 1u);
  const auto& trial = report["trials"][0];
  EXPECT_TRUE(trial["success"].get<bool>()) << trial.dump();
  EXPECT_EQ(trial["macro_length"].get<int>(), 9);
  // The library started empty: demonstrations were asked for, at most one per micro action.
  EXPECT_GT(trial["demonstrations"].get<int>(), 0);
  EXPECT_LE(trial["demonstrations"].get<int>(), trial["micro_length"].get<int>());
  const double sim_s = trial["sim_s"].get<double>();
  EXPECT_GT(sim_s, 60.0);

  // --out: the recording of the run (trial_recorder.hpp).
  EXPECT_EQ(read_json(out / "results.json"), report);
  EXPECT_TRUE(temporary_files(out).empty());
  const fs::path dir = out / "trial_1";
  const nlohmann::json record = read_json(dir / "trial.json");
  EXPECT_EQ(record["mode"], "bullet");
  EXPECT_EQ(record["success"], true);
  ASSERT_EQ(record["steps"].size(), 9u);
  double previous_end = 0.0;
  for (const auto& step : record["steps"]) {
    const double start = step["sim_s_start"].get<double>();
    const double end = step["sim_s_end"].get<double>();
    EXPECT_GE(start, previous_end - 1e-9);
    EXPECT_GT(end, start);
    previous_end = end;
  }
  EXPECT_NEAR(previous_end, sim_s, 0.05);

  // trajectory.csv: 50 Hz, the tcp pose, 7 joints and the gripper, steps 1..9 in order.
  const std::vector<std::string> trajectory = text_lines(dir / "trajectory.csv");
  ASSERT_GT(trajectory.size(), 50 * 60u);
  EXPECT_EQ(trajectory[0],
            "t_s,step,x_m,y_m,z_m,qw,qx,qy,qz,a1_rad,a2_rad,a3_rad,a4_rad,a5_rad,a6_rad,a7_rad,"
            "gripper_m");
  const auto fields = [](const std::string& line) {
    std::vector<double> values;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) values.push_back(std::stod(f));
    return values;
  };
  double previous_t = -1.0;
  int previous_step = 1;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const std::vector<double> row = fields(trajectory[i]);
    ASSERT_EQ(row.size(), 17u) << trajectory[i];
    if (previous_t >= 0.0) {
      ASSERT_LE(row[0] - previous_t, 0.0201) << trajectory[i];  // >= 50 Hz
    }
    ASSERT_GT(row[0], previous_t) << trajectory[i];
    ASSERT_GE(static_cast<int>(row[1]), previous_step) << trajectory[i];
    ASSERT_LE(row[1], 9.0);
    EXPECT_NEAR(row[5] * row[5] + row[6] * row[6] + row[7] * row[7] + row[8] * row[8], 1.0, 1e-4);
    previous_t = row[0];
    previous_step = static_cast<int>(row[1]);
  }
  EXPECT_EQ(previous_step, 9);
  EXPECT_NEAR(previous_t, sim_s, 0.05);

  // poses.csv: every object and every robot link at each 10 Hz sample.
  const std::vector<std::string> poses = text_lines(dir / "poses.csv");
  ASSERT_GT(poses.size(), 2u);
  EXPECT_EQ(poses[0], "t_s,body,x_m,y_m,z_m,qw,qx,qy,qz");
  std::map<std::string, std::vector<double>> times;  // body -> sample times
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const std::size_t a = poses[i].find(','), b = poses[i].find(',', a + 1);
    ASSERT_NE(b, std::string::npos) << poses[i];
    times[poses[i].substr(a + 1, b - a - 1)].push_back(std::stod(poses[i].substr(0, a)));
  }
  for (const char* body :
       {"link_0", "link_7", "left_finger", "right_finger", "bottle_vodka", "drinking_glass"})
    EXPECT_TRUE(times.count(body)) << body;
  const std::vector<double>& link_times = times["link_0"];
  ASSERT_GT(link_times.size(), 10 * 60u);
  for (std::size_t i = 1; i < link_times.size(); ++i)
    ASSERT_NEAR(link_times[i] - link_times[i - 1], 0.1, 1e-3);
  for (const auto& [body, t] : times) EXPECT_EQ(t.size(), link_times.size()) << body;

  // A scene before and after each step.
  for (std::size_t k = 1; k <= 9; ++k)
    for (const char* side : {"before", "after"}) {
      const fs::path file = dir / ("scene_" + std::to_string(k) + "_" + side + ".json");
      ASSERT_TRUE(fs::is_regular_file(file)) << file;
      const nlohmann::json scene = read_json(file);
      EXPECT_EQ(scene["robot"]["joints_rad"].size(), 7u) << file;
      EXPECT_GE(scene["robot"]["links"].size(), 10u) << file;
      EXPECT_EQ(scene["table"]["size_m"].size(), 3u) << file;
      EXPECT_FALSE(scene["objects"].empty()) << file;
      for (const auto& object : scene["objects"]) {
        EXPECT_TRUE(object["shape"] == "box" || object["shape"] == "cylinder") << object.dump();
        EXPECT_EQ(object["orientation_wxyz"].size(), 4u);
        EXPECT_TRUE(object["upright"].is_boolean());
      }
      const std::string key =
          std::string("sim_s_") + (std::string(side) == "before" ? "start" : "end");
      EXPECT_NEAR(scene["t_s"].get<double>(), record["steps"][k - 1][key].get<double>(), 1e-9)
          << file;
    }
}

// --out in symbolic mode: results.json is the --json report; each trial's
// folder holds trial.json (agreeing with results.json), the macro PDDL and
// plan, and per step the micro problem, its plan and the perceived atoms
// before and after it, which chain from the scene's first perception.
TEST(SymbolicMode, OutDirectoryHoldsTheLayout) {
  const fs::path out = tmp_dir() / "out_symbolic";
  fs::remove_all(out);
  fs::create_directories(out / "trial_7");
  {
    std::ofstream stale(out / "trial_7" / "step_99_stale.before.txt");
    stale << "(stale)\n";
  }
  foon_exec::SymbolicModeOptions options;
  options.recipe = "bloody_mary";
  options.trials = 2;
  options.seed = 7;
  options.data_root = FOON_SOURCE_DIR;
  options.json_path = (tmp_dir() / "out_symbolic.json").string();
  options.out_directory = out.string();
  options.quiet = true;
  ASSERT_EQ(foon_exec::run_symbolic_mode(options), 0);
  const nlohmann::json report = read_json(options.json_path);
  EXPECT_EQ(read_json(out / "results.json"), report);
  ASSERT_EQ(report["trials"].size(), 2u);
  EXPECT_TRUE(temporary_files(out).empty());
  for (const auto& entry : report["trials"]) {
    const std::uint64_t seed = entry["seed"].get<std::uint64_t>();
    SCOPED_TRACE("seed " + std::to_string(seed));
    const fs::path dir = out / ("trial_" + std::to_string(seed));
    const nlohmann::json trial = read_json(dir / "trial.json");
    EXPECT_EQ(trial["seed"], seed);
    EXPECT_EQ(trial["recipe"], "bloody_mary");
    EXPECT_EQ(trial["mode"], "symbolic");
    EXPECT_EQ(trial["success"], entry["success"]);
    EXPECT_EQ(trial["failure"], entry["failure"]);
    EXPECT_TRUE(trial["repairs"].is_array());
    EXPECT_GT(trial["macro_planning_s"].get<double>(), 0.0);
    ASSERT_EQ(trial["macro_plan"].size(), entry["macro_length"].get<std::size_t>());
    std::vector<std::string> macro_plan = trial["macro_plan"].get<std::vector<std::string>>();
    EXPECT_EQ(text_lines(dir / "macro_plan.txt"), macro_plan);
    for (const char* file : {"macro_domain.pddl", "macro_problem.pddl", "micro_domain.pddl"})
      EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
    EXPECT_FALSE(fs::exists(dir / "step_99_stale.before.txt"));  // the folder was emptied first
    EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));            // Bullet only
    ASSERT_EQ(trial["steps"].size(), macro_plan.size());
    std::size_t micro_length = 0;
    std::set<std::string> previous_after = initial_perception("bloody_mary", seed);
    for (std::size_t k = 0; k < macro_plan.size(); ++k) {
      const nlohmann::json& step = trial["steps"][k];
      EXPECT_EQ(step["index"], k + 1);
      EXPECT_EQ("(" + step["macro_action"].get<std::string>() + ")", macro_plan[k]);
      EXPECT_TRUE(step["success"].get<bool>());
      EXPECT_TRUE(step["reason"].is_null());
      EXPECT_TRUE(step["sim_s_start"].is_null());
      EXPECT_GE(step["planning_s"].get<double>(), 0.0);
      const std::vector<std::string> micro = step["micro_plan"].get<std::vector<std::string>>();
      EXPECT_FALSE(micro.empty());
      micro_length += micro.size();
      const std::string stem =
          "step_" + std::to_string(k + 1) + "_" + step["macro_action"].get<std::string>();
      EXPECT_TRUE(fs::is_regular_file(dir / (stem + ".pddl"))) << stem;
      EXPECT_EQ(text_lines(dir / (stem + ".plan")), micro) << stem;
      const std::vector<std::string> before = text_lines(dir / (stem + ".before.txt"));
      const std::vector<std::string> after = text_lines(dir / (stem + ".after.txt"));
      EXPECT_TRUE(std::is_sorted(before.begin(), before.end())) << stem;
      EXPECT_TRUE(std::is_sorted(after.begin(), after.end())) << stem;
      // Nothing happens between the end of one step and the start of the next.
      EXPECT_EQ(std::set<std::string>(before.begin(), before.end()), previous_after) << stem;
      EXPECT_NE(before, after) << stem;  // the step changed the world
      previous_after = std::set<std::string>(after.begin(), after.end());
    }
    EXPECT_EQ(micro_length, entry["micro_length"].get<std::size_t>());
  }
}

// An --out path that cannot be a directory (under a regular file): a system
// error before any trial runs; neither the folder nor the --json report appear.
TEST(SymbolicMode, UnwritableOutDirectoryIsASystemError) {
  const fs::path file = tmp_dir() / "a_regular_file";
  {
    std::ofstream f(file);
    f << "x";
  }
  foon_exec::SymbolicModeOptions options;
  options.recipe = "bloody_mary";
  options.data_root = FOON_SOURCE_DIR;
  options.json_path = (tmp_dir() / "unwritable.json").string();
  fs::remove(options.json_path);
  options.out_directory = (file / "out").string();
  EXPECT_EQ(foon_exec::run_symbolic_mode(options), 3);
  EXPECT_FALSE(fs::exists(options.json_path));
  EXPECT_EQ(slurp(file), "x");
}

TEST(SymbolicMode, UnknownRecipeIsBadInput) {
  foon_exec::SymbolicModeOptions options;
  options.recipe = "tiramisu";
  options.data_root = FOON_SOURCE_DIR;
  EXPECT_EQ(foon_exec::run_symbolic_mode(options), 2);
}

}  // namespace
