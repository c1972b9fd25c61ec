// foon_exec's symbolic mode (apps/foon_exec/symbolic_mode.cpp): trials, the
// JSON report, bad input.
#include "symbolic_mode.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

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
  for (const auto& trial : report["trials"]) {
    EXPECT_TRUE(trial["success"].get<bool>());
    EXPECT_GT(trial["macro_length"].get<int>(), 0);
    EXPECT_GT(trial["micro_length"].get<int>(), trial["macro_length"].get<int>());
    EXPECT_GT(trial["planning_s"].get<double>(), 0.0);
    EXPECT_TRUE(trial["failure"].is_null());
  }
  EXPECT_DOUBLE_EQ(report["success_rate"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(tmp_dir() / "pddl" / "seed_11" / "micro_domain.pddl"));
}

// The whole recipe on the simulated iiwa: two-level planning with real Fast
// Downward, every skill demonstrated, learned as DMPs and played at 1 kHz in
// Bullet, every macro step's effects perceived. Seed 1 is one of the scenes the
// skills handle today (see docs/benchmarks.md for the success rate over seeds).
TEST(BulletMode, WholeBloodyMaryOnTheSimulatedRobot) {
  foon_exec::SymbolicModeOptions options;
  options.recipe = "bloody_mary";
  options.trials = 1;
  options.seed = 1;
  options.physics = true;
  options.data_root = FOON_SOURCE_DIR;
  options.contexts_path = (tmp_dir() / "no_contexts.yaml").string();
  std::filesystem::remove(options.contexts_path);
  options.json_path = (tmp_dir() / "bullet_bloody_mary.json").string();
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
  EXPECT_GT(trial["sim_s"].get<double>(), 60.0);
}

TEST(SymbolicMode, UnknownRecipeIsBadInput) {
  foon_exec::SymbolicModeOptions options;
  options.recipe = "tiramisu";
  options.data_root = FOON_SOURCE_DIR;
  EXPECT_EQ(foon_exec::run_symbolic_mode(options), 2);
}

}  // namespace
