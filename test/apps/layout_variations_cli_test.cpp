// foon_exec --layout-variations in the symbolic world: the micro problems name
// the extra obstacles the switch adds (and only with it), also when the
// trials run in --jobs workers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

/// Whether some file under `dir` contains `text`.
bool some_file_contains(const fs::path& dir, const std::string& text) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && foon::test::slurp(entry.path()).find(text) != std::string::npos)
      return true;
  return false;
}

// The micro problems are written before the planner runs, so what they name
// does not depend on how a trial ends (some trials with the variations on
// run out of planner time: hence the short --timeout, and exit 0 or 1).
TEST(LayoutVariationsSwitch, MicroProblemsNameTheExtraObstaclesOnlyWithIt) {
  const fs::path dir = fs::temp_directory_path() / ("layout_switch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto run = [&](const std::string& args, const fs::path& kept) {
    const foon::test::RunResult r = foon::test::run_program(
        FOON_EXEC_PATH,
        "--recipe bloody_mary --symbolic --seed 21 --timeout 5 --quiet --keep-pddl '" +
            kept.string() + "' " + args,
        dir);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << args << ": " << r.err;
  };
  run("--trials 1 --layout-variations", dir / "varied");
  run("--trials 2 --jobs 2 --layout-variations", dir / "workers");
  run("--trials 1", dir / "plain");
  EXPECT_TRUE(some_file_contains(dir / "varied", "extra_obstacle_1"));
  EXPECT_TRUE(some_file_contains(dir / "workers", "extra_obstacle_1"));
  EXPECT_FALSE(some_file_contains(dir / "plain", "extra_obstacle_"));
  fs::remove_all(dir);
}

}  // namespace
