// foon_exec --layout-variations in the symbolic world: the switch changes the
// layout the micro problems are made from (and only with it the layout
// differs from the scene's own randomization), and --jobs workers make the
// same trials as one process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

/// The first micro problem of trial 21 kept under `dir`.
std::string first_micro_problem(const fs::path& dir) {
  return foon::test::slurp(dir / "seed_21" / "step_1_pour_vodka_10.pddl");
}

// The micro problems are written before the planner runs, so what they name
// does not depend on how a trial ends (some trials with the variations on
// run out of planner time: hence the short --timeout, and exit 0 or 1).
TEST(LayoutVariationsSwitch, ChangesTheLayoutTheMicroProblemsAreMadeFrom) {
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
  const std::string varied = first_micro_problem(dir / "varied");
  ASSERT_FALSE(varied.empty());
  EXPECT_NE(varied, first_micro_problem(dir / "plain"));
  EXPECT_EQ(varied, first_micro_problem(dir / "workers"));
  fs::remove_all(dir);
}

}  // namespace
