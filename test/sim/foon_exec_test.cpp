// End-to-end tests of `foon_exec --perceive`: outputs, --json, --seed, exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

using foon::test::RunResult;
using foon::test::slurp;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class FoonExecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_exec_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& args) const {
    return foon::test::run_program(FOON_EXEC_PATH, args, dir_);
  }

  static std::string scene(const std::string& name) {
    return "'" + (fs::path(FOON_SOURCE_DIR) / "data/scenes" / (name + ".yaml")).string() + "'";
  }

  fs::path dir_;
};

TEST_F(FoonExecTest, PerceivePrintsOnePredicatePerLine) {
  const RunResult r = run("--scene " + scene("bloody_mary") + " --perceive");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = lines(r.out);
  EXPECT_GT(out.size(), 40u);
  for (const auto& l : out) {
    EXPECT_EQ(l.front(), '(') << l;
    EXPECT_EQ(l.back(), ')') << l;
  }
  auto has = [&](const std::string& atom) {
    return std::find(out.begin(), out.end(), atom) != out.end();
  };
  EXPECT_TRUE(has("(on cell_0_3 drinking_glass)")) << r.out;
  EXPECT_TRUE(has("(under drinking_glass cell_0_3)")) << r.out;
  EXPECT_TRUE(has("(in drinking_glass air)")) << r.out;
  EXPECT_TRUE(has("(is-upright bottle_vodka)")) << r.out;
  EXPECT_TRUE(has("(in hand air)")) << r.out;
  EXPECT_TRUE(has("(on cell_0_4 air)")) << r.out;
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end()));
}

TEST_F(FoonExecTest, JsonIsTheSameList) {
  const RunResult text = run("--scene " + scene("greek_salad") + " --perceive");
  const RunResult j = run("--scene " + scene("greek_salad") + " --perceive --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  ASSERT_TRUE(doc.is_array());
  EXPECT_EQ(doc.get<std::vector<std::string>>(), lines(text.out));
  EXPECT_NE(std::find(doc.begin(), doc.end(), "(on cell_1_2 cutting_board)"), doc.end()) << j.out;
}

TEST_F(FoonExecTest, SeedRandomizesDeterministically) {
  const RunResult plain = run("--scene " + scene("bloody_mary") + " --perceive");
  const RunResult a = run("--scene " + scene("bloody_mary") + " --perceive --seed 11");
  const RunResult b = run("--scene " + scene("bloody_mary") + " --perceive --seed 11");
  const RunResult c = run("--scene " + scene("bloody_mary") + " --perceive --seed 12");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, plain.out);
  EXPECT_NE(a.out, c.out);
}

TEST_F(FoonExecTest, BadSceneIsExit2WithEveryProblemsLine) {
  const std::string file = (fs::path(FOON_TEST_DATA_DIR) / "sim/bad_scene.yaml").string();
  const RunResult r = run("--scene '" + file + "' --perceive");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(file + ":23:"), std::string::npos) << r.err;  // negative length
  EXPECT_NE(r.err.find(file + ":26:"), std::string::npos) << r.err;  // unknown cell
  EXPECT_NE(r.err.find(file + ":41:"), std::string::npos) << r.err;  // unknown key
  EXPECT_NE(r.err.find("unknown cell 'cell_5_0'"), std::string::npos) << r.err;
}

TEST_F(FoonExecTest, UsageErrorsAndMissingFiles) {
  EXPECT_EQ(run("--scene " + scene("bloody_mary")).exit_code, 2);  // no mode
  EXPECT_EQ(run("--perceive").exit_code, 2);                       // no scene
  EXPECT_EQ(run("--scene " + scene("bloody_mary") + " --perceive --seed abc").exit_code, 2);
  EXPECT_EQ(run("--scene " + scene("bloody_mary") + " --perceive --no-such-flag").exit_code, 2);
  const RunResult missing = run("--scene /nonexistent/scene.yaml --perceive");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("/nonexistent/scene.yaml"), std::string::npos);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST_F(FoonExecTest, PerceiveJsonToAFile) {
  const fs::path out = dir_ / "atoms.json";
  const RunResult r = run("--scene " + scene("bloody_mary") + " --perceive --json '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  ASSERT_TRUE(j.is_array());
  EXPECT_FALSE(j.empty());
  for (const auto& a : j) EXPECT_EQ(a.get<std::string>().front(), '(');
}

TEST_F(FoonExecTest, SymbolicModeRunsBothRecipesAndWritesTheReport) {
  for (const std::string recipe : {"bloody_mary", "greek_salad"}) {
    const fs::path out = dir_ / (recipe + ".json");
    const RunResult r = run("--recipe " + recipe + " --symbolic --trials 3 --seed 5 --json '" +
                            out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const nlohmann::json j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["recipe"], recipe);
    EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 1.0);
    ASSERT_EQ(j["trials"].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& t = j["trials"][k];
      EXPECT_EQ(t["seed"], 5 + k);
      EXPECT_EQ(t["success"], true);
      EXPECT_TRUE(t["failure"].is_null());
      EXPECT_GE(t["macro_length"].get<int>(), recipe == "greek_salad" ? 12 : 9);
      EXPECT_GT(t["micro_length"].get<int>(), t["macro_length"].get<int>());
      EXPECT_TRUE(t["planning_s"].is_number());
    }
  }
}

TEST_F(FoonExecTest, SymbolicModeUsageErrors) {
  EXPECT_EQ(run("--symbolic").exit_code, 2);                                   // no recipe
  EXPECT_EQ(run("--recipe greek_salad --symbolic --json").exit_code, 2);       // JSON needs a file
  EXPECT_EQ(run("--recipe greek_salad --symbolic --trials 0").exit_code, 2);
  EXPECT_EQ(run("--recipe no_such_recipe --symbolic").exit_code, 2);
  EXPECT_EQ(run("--recipe greek_salad --symbolic --perceive --scene " + scene("greek_salad")).exit_code, 2);
}

}  // namespace
