// foon_exec on recipes of one's own (examples/recipes/*.txt with their scenes
// <stem>.yaml beside them): each runs whole in the symbolic world, planned
// alone; a recipe without '!' is planned for its last unit's outputs (said on
// stderr); a motion not in data/vocabulary/motions.yaml is bad input naming
// the unit's line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"
#include "support/scratch_directory_test.hpp"

#ifdef FOON_EXEC_PATH
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

fs::path example(const std::string& file) {
  return fs::path(FOON_SOURCE_DIR) / "examples" / "recipes" / file;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class ExampleRecipesTest : public foon::test::ScratchDirectoryTest {
 protected:
  ExampleRecipesTest() : ScratchDirectoryTest("foon_example_recipes") {}
  foon::test::RunResult foon_exec(const std::string& args) const {
    return foon::test::run_program(FOON_EXEC_PATH, args, dir_);
  }
  /// Ten symbolic trials of examples/recipes/<stem>.txt without --scene: in
  /// the scene beside it, else in one made for it.
  json run_example(const std::string& stem, const std::string& more = "") const {
    const fs::path report = dir_ / (stem + ".json");
    const foon::test::RunResult r =
        foon_exec("--recipe " + quoted(example(stem + ".txt")) +
                  " --symbolic --trials 10 --seed 1 --quiet --json " + quoted(report) + more);
    EXPECT_EQ(r.exit_code, 0) << stem << ":\n" << r.err << r.out;
    return json::parse(foon::test::slurp(report));
  }
};

TEST_F(ExampleRecipesTest, EveryExampleRunsWholeInTheSymbolicWorld) {
  std::size_t examples = 0;
  for (const auto& entry : fs::directory_iterator(example(""))) {
    if (entry.path().extension() != ".txt") continue;
    const std::string stem = entry.path().stem().string();
    const json report = run_example(stem);
    ASSERT_EQ(report["trials"].size(), 10u) << stem;
    for (const json& trial : report["trials"])
      EXPECT_TRUE(trial["success"].get<bool>()) << stem << ": " << trial.dump();
    ++examples;
  }
  EXPECT_GE(examples, 3u);
}

// The five-unit salad: its product (a new object made by the last unit, in
// the bowl) is the bowl's contents; planned alone, the macro plan is its own
// five units.
TEST_F(ExampleRecipesTest, TheFiveUnitSaladMakesItsProductInTheBowl) {
  const json report = run_example("cucumber_tomato_salad");
  for (const json& trial : report["trials"]) {
    EXPECT_TRUE(trial["success"].get<bool>()) << trial.dump();
    EXPECT_EQ(trial["macro_length"], 5) << trial.dump();
  }
}

TEST_F(ExampleRecipesTest, WithoutAGoalMarkTheLastUnitsOutputsAreTheGoalSaidInOneLine) {
  const foon::test::RunResult r =
      foon_exec("--recipe " + quoted(example("cucumber_tomato_salad.txt")) + " --scene " +
                quoted(example("cucumber_tomato_salad.yaml")) + " --symbolic --trials 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::size_t said = 0;
  for (const std::string& line : foon::test::lines(r.err))
    if (line.find("no goal node ('!')") != std::string::npos) {
      ++said;
      EXPECT_NE(line.find("bowl, cucumber tomato salad"), std::string::npos) << line;
    }
  EXPECT_EQ(said, 1u) << r.err;
  // A recipe with '!' is not told about.
  const foon::test::RunResult marked =
      foon_exec("--recipe " + quoted(example("lemonade.txt")) + " --scene " +
                quoted(example("lemonade.yaml")) + " --symbolic --trials 1");
  EXPECT_EQ(marked.exit_code, 0) << marked.err;
  EXPECT_EQ(marked.err.find("no goal node"), std::string::npos) << marked.err;
}

TEST_F(ExampleRecipesTest, UniversalMergesTheRecipeWithTheBundledOnes) {
  const json report = run_example("pour_water", " --universal --jobs 2");
  for (const json& trial : report["trials"])
    EXPECT_TRUE(trial["success"].get<bool>()) << trial.dump();
}

TEST_F(ExampleRecipesTest, AMotionNotInTheVocabularyIsBadInputNamingItsLine) {
  const fs::path recipe =
      write("baked.txt",
            "O1\tbowl\t0\nS1\tempty\nO2\twater\t1\nS2\tin\t[cup]\nM1\tpour\n"
            "O1\tbowl\t0\nS3\tcontains\t{water}\nO2\twater\t1\nS4\tin\t[bowl]\n//\n"
            "O1\tbowl\t0\nS3\tcontains\t{water}\nM2\tbake\tAssumed\tAssumed\n"
            "O1\tbowl\t0\nS5\tbaked\n//\n");
  const fs::path report = dir_ / "report.json";
  const foon::test::RunResult r =
      foon_exec("--recipe " + quoted(recipe) + " --scene " + quoted(example("pour_water.yaml")) +
                " --symbolic --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(recipe.string() + ":13: motion 'bake' is not in the motion vocabulary"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("supported motions ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pick-and-place, pick-and-drop"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("trial 1"), std::string::npos) << "no trial runs: " << r.err;
  EXPECT_FALSE(fs::exists(report));
}

// Every example also runs in the scene `foon scene` makes for it (a recipe
// file of one's own needs no scene written by hand).
TEST_F(ExampleRecipesTest, EveryExampleRunsWholeInASceneMadeForIt) {
  std::size_t examples = 0;
  for (const auto& entry : fs::directory_iterator(example(""))) {
    if (entry.path().extension() != ".txt") continue;
    const std::string stem = entry.path().stem().string();
    const fs::path scene = dir_ / (stem + "_made.yaml");
    const foon::test::RunResult made = foon::test::run_program(
        FOON_CLI_PATH, "scene " + quoted(entry.path()) + " -o " + quoted(scene), dir_);
    ASSERT_EQ(made.exit_code, 0) << stem << ": " << made.err;
    const fs::path report = dir_ / (stem + "_made.json");
    const foon::test::RunResult r =
        foon_exec("--recipe " + quoted(entry.path()) + " --scene " + quoted(scene) +
                  " --symbolic --trials 10 --seed 1 --quiet --json " + quoted(report));
    ASSERT_EQ(r.exit_code, 0) << stem << ":\n" << r.err << r.out;
    const json j = json::parse(foon::test::slurp(report));
    for (const json& trial : j["trials"])
      EXPECT_TRUE(trial["success"].get<bool>()) << stem << ": " << trial.dump();
    ++examples;
  }
  EXPECT_GE(examples, 5u);
}

// Without --scene: the scene beside the recipe when there is one, else one
// made for it; foon_exec says which.
TEST_F(ExampleRecipesTest, WithoutSceneTheSceneBesideTheRecipeOrAMadeOneIsTaken) {
  const foon::test::RunResult beside =
      foon_exec("--recipe " + quoted(example("pour_water.txt")) + " --symbolic --trials 1");
  EXPECT_EQ(beside.exit_code, 0) << beside.err;
  EXPECT_NE(beside.err.find("pour_water.yaml (beside the recipe)"), std::string::npos)
      << beside.err;
  const foon::test::RunResult made =
      foon_exec("--recipe " + quoted(example("iced_tea.txt")) + " --symbolic --trials 1");
  EXPECT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(made.err.find("made for "), std::string::npos) << made.err;
  EXPECT_NE(made.err.find("from data/objects.yaml"), std::string::npos) << made.err;
}

// On the simulated robot (Bullet): one trial each of the one-unit pour, of
// the drink, whose glass the randomization may tip, and of the sliced tomato
// in the scene made for it.
TEST_F(ExampleRecipesTest, ThreeExamplesRunWholeOnTheSimulatedRobot) {
  for (const std::string stem : {"pour_water", "lemonade", "tomato_slices"}) {
    const fs::path report = dir_ / (stem + "_bullet.json");
    const foon::test::RunResult r =
        foon_exec("--recipe " + quoted(example(stem + ".txt")) +
                  " --trials 1 --seed 1 --quiet --json " + quoted(report));
    EXPECT_EQ(r.exit_code, 0) << stem << ":\n" << r.err << r.out;
    const json j = json::parse(foon::test::slurp(report));
    EXPECT_EQ(j["mode"], "bullet") << j.dump(2);
    ASSERT_EQ(j["trials"].size(), 1u);
    EXPECT_TRUE(j["trials"][0]["success"].get<bool>()) << j["trials"][0].dump(2);
  }
}

}  // namespace
#endif
