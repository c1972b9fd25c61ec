// End-to-end tests of `foon coverage`: per file the units, the motions in the
// vocabulary, the catalogue, the macro level and the symbolic trials in a
// scene made for the file, and the totals.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"
#include "support/scratch_directory_test.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class FoonCoverageTest : public foon::test::ScratchDirectoryTest {
 protected:
  FoonCoverageTest() : ScratchDirectoryTest("foon_coverage_test") {}

  json coverage(const std::string& args) const {
    const foon::test::RunResult r =
        foon::test::run_program(FOON_CLI_PATH, "coverage --json --seeds 2 " + args, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
    return json::parse(r.out);
  }
  /// A file in the scratch directory, shell-quoted.
  std::string quoted_file(const std::string& name, const std::string& text) const {
    return "'" + write(name, text).string() + "'";
  }
  static std::string example(const std::string& stem) {
    return "'" + (fs::path(FOON_SOURCE_DIR) / "examples" / "recipes" / (stem + ".txt")).string() +
           "'";
  }
};

TEST_F(FoonCoverageTest, ARecipeTheRobotKnowsRunsInASceneMadeForIt) {
  const json report = coverage(example("iced_tea"));
  ASSERT_EQ(report["files"].size(), 1u);
  const json f = report["files"][0];
  EXPECT_EQ(f["units"], 3);
  EXPECT_EQ(f["vocabulary"]["units"], 3);
  EXPECT_TRUE(f["vocabulary"]["missing"].empty());
  EXPECT_TRUE(f["catalogue"]["missing"].empty()) << f.dump(2);
  EXPECT_TRUE(f["macro"]["solvable"].get<bool>());
  EXPECT_TRUE(f["symbolic"]["run"].get<bool>());
  EXPECT_EQ(f["symbolic"]["succeeded"], 2) << f.dump(2);
  EXPECT_EQ(report["totals"]["symbolic_all_succeeded"], 1);
}

TEST_F(FoonCoverageTest, AMotionTheRobotLacksIsNamedWithItsLineAndNoTrialRuns) {
  const std::string file =
      write("toast.txt",
            "O1\tbread\t1\nS1\tsliced\nO2\ttoaster\t0\nS2\toff\nM1\ttoast\tAssumed\tAssumed\n"
            "O1\tbread\t1\nS3\ttoasted\nO2\ttoaster\t0\nS2\toff\n//\n");
  const json f = coverage(file)["files"][0];
  ASSERT_EQ(f["vocabulary"]["missing"].size(), 1u) << f.dump(2);
  EXPECT_EQ(f["vocabulary"]["missing"][0]["motion"], "toast");
  EXPECT_NE(f["vocabulary"]["missing"][0]["first"].get<std::string>().find("toast.txt:5"),
            std::string::npos)
      << f.dump(2);
  EXPECT_FALSE(f["symbolic"]["run"].get<bool>());
  EXPECT_EQ(f["symbolic"]["why"], "motions not in the vocabulary");
}

TEST_F(FoonCoverageTest, AFileWithoutAPlanSaysWhichUnitStopsIt) {
  // A knife used clean twice: read as a cook it plans (used again dirty);
  // translated literally, the second slice stops it.
  const std::string file =
      "'" + (fs::path(FOON_TEST_DATA_DIR) / "apps" / "knife_used_twice.txt").string() + "'";
  EXPECT_TRUE(coverage(file)["files"][0]["macro"]["solvable"].get<bool>());
  const json f = coverage("--literal " + file)["files"][0];
  EXPECT_FALSE(f["macro"]["solvable"].get<bool>()) << f.dump(2);
  EXPECT_EQ(f["macro"]["status"], "unsolvable");
  EXPECT_EQ(f["macro"]["explanation"]["blocked_unit"]["unit"], 2) << f.dump(2);
  EXPECT_EQ(f["symbolic"]["why"], "no macro plan");
}

}  // namespace
