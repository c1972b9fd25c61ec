// The checks of the scene loader fuzz target (fuzz/scene_fuzz_checks.hpp) on
// the fuzzer's seed corpus (fuzz/corpus/scene) and on the inputs it once
// failed on (test/data/sim/fuzz), plus what those inputs taught us.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../fuzz/scene_fuzz_checks.hpp"
#include "support/fuzz_inputs.hpp"

namespace {

namespace fs = std::filesystem;

struct Counts {
  std::size_t files = 0;
  std::size_t loaded = 0;
};

Counts check_all(const fs::path& dir) {
  Counts counts;
  for (const fs::path& f : foon::test::fuzz_inputs_in(dir, ".yaml")) {
    SCOPED_TRACE(f.filename().string());
    ++counts.files;
    try {
      counts.loaded +=
          foon::fuzz::check_scene_input(foon::test::read_fuzz_input(f), 5).loaded ? 1 : 0;
    } catch (const foon::fuzz::CheckFailure& e) {
      ADD_FAILURE() << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    }
  }
  return counts;
}

TEST(SceneFuzzRegression, RegressionInputs) {
  EXPECT_GE(check_all(fs::path(FOON_TEST_DATA_DIR) / "sim" / "fuzz").files, 1u);
}

TEST(SceneFuzzRegression, SeedCorpus) {
  // The recipe scenes and the test scenes; the valid ones are randomized.
  const Counts c = check_all(fs::path(FOON_SOURCE_DIR) / "fuzz" / "corpus" / "scene");
  EXPECT_GE(c.files, 6u);
  EXPECT_GE(c.loaded, 4u);
}

// Found by the fuzzer: randomization.yaw [-1e308, 1e308] loaded, and
// randomized() drew infinite yaws (max - min overflows) and threw. The loader
// takes yaw bounds within a full turn either way and names the line.
TEST(SceneFuzzRegression, RandomizationYawBeyondAFullTurnIsAnError) {
  const fs::path file =
      fs::path(FOON_TEST_DATA_DIR) / "sim" / "fuzz" / "randomization_yaw_overflow.yaml";
  const std::string text = foon::test::read_fuzz_input(file);
  try {
    (void)foon::sim::load_scene_string(text, "overflow.yaml");
    ADD_FAILURE() << "no error";
  } catch (const foon::sim::SceneError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.file(), "overflow.yaml");
    EXPECT_EQ(e.problems()[0].line, 27u) << e.what();
    EXPECT_NE(e.problems()[0].message.find("randomization.yaw"), std::string::npos) << e.what();
    EXPECT_NE(e.problems()[0].message.find("full turn"), std::string::npos) << e.what();
  }
  // A whole turn either way still loads, and randomizes.
  std::string full_turn = text;
  full_turn.replace(full_turn.find("[-1e308, 1e308]"), 15, "[-6.283, 6.283]");
  const auto report = foon::fuzz::check_scene_input(full_turn, 5);
  EXPECT_TRUE(report.loaded && report.randomized);
}

}  // namespace
