// The bad-input catalogue (issue 8): one test per class of bad input, run
// through the command-line tool where a user meets it. Each asserts the exit
// code, that the message names the file, the line (where the input has lines)
// and the cause, and that nothing half-written is left behind. Inputs live in
// test/data/apps/bad_input/ (empty and binary files are written by the tests).
//
// Exit codes (README.md): 0 ok, 1 no plan / some trial failed / goal cannot
// be made (also a planner time-out), 2 bad input, 3 planner or system error.
//
// class                        | exit | where it is tested
// -----------------------------+------+------------------------------------------------------------
// empty file                   | 2    | here (foon plan, pddl, tree; foon_exec --recipe; scene);
//                              |      | `foon info` counts it (0 units, exit 0): counting is no
//                              error; |      | `foon lint` reports [no-units], exit 1:
//                              foon_cli_test |      | LintErrorFindingExitsOne; reader:
//                              foon_reader_test |      | EmptyInputIsAnEmptyGraph; URDF:
//                              motion/urdf_bad_input_test
// binary garbage               | 2    | here (foon plan, info, lint; scene); reader:
// foon_reader_test
//                              |      | UnknownLineStart, FoonReaderFuzz.*; URDF: motion/ and
//                              |      | sim/urdf_bad_input_test
// FOON line, wrong prefix      | 2    | here (foon plan --keep); foon info: foon_cli_test
//                              |      | MalformedFileExitsTwoAndNamesFileLineColumn; foon lint:
//                              |      | LintOfUnparsableFileExitsTwoWithTheReadersError; convert
//                              |      | writes nothing: ConvertOfMalformedInputWritesNothing
// state line before any object | 2    | here (foon plan, pddl, lint; foon_exec --recipe FILE);
//                              |      | reader: foon_reader_test StateBeforeAnyObject
// unit without a motion        | 0/2  | here: left out with a warning naming FILE:LINE:COLUMN (0),
//                              |      | an error with --strict (2), nothing left to plan (2);
//                              |      | `foon lint` [malformed-unit] (0); reader: foon_reader_test
//                              |      | MissingMotion; unit without outputs: foon_cli_test
//                              |      | MalformedUnitIsLeftOutWithAWarningUnlessStrict
// inconsistent ids             | 0    | here: ids do not count for planning (foon plan plans), so
//                              |      | `foon lint` warns [duplicate-object-id] with both lines;
//                              |      | foon_lint_test DuplicateObjectIdNamingTwoTypes
// goal cannot be made          | 1    | here (foon_exec: the report is written, the reason names
//                              |      | the goal atom); foon plan: foon_cli_test
//                              |      | PlanOfAnUnsolvableFoonExitsOne; foon tree:
//                              TreeFindsTheUnitsOrNot
// unknown --recipe             | 2    | here (message names the recipe and the file looked for, no
//                              |      | --json written); exit code alone: sim/foon_exec_test
//                              |      | SymbolicModeUsageErrors
// unreadable scene file        | 3    | here (a directory; a missing one: sim/foon_exec_test
//                              |      | UsageErrorsAndMissingFiles)
// scene YAML: wrong types,     | 2    | here (foon_exec --recipe --symbolic --scene: every problem
//   unknown keys, negative     |      | with FILE:LINE; empty and binary scene files via
//   --perceive); sizes, missing cell, two   |      | --perceive: sim/foon_exec_test
//   BadSceneIsExit2WithEveryProblemsLine; objects in one cell        |      | loader:
//   scene/scene_loader_test SceneLoaderErrors.*
// invalid URDF                 | 2    | here (foon_exec Bullet mode on a scene naming it); library:
//                              |      | motion/urdf_bad_input_test, sim/urdf_bad_input_test,
//                              |      | kinematic_model_test, urdf_multibody_test
// unreadable / missing URDF    | 3    | here (missing: foon_exec Bullet mode; unreadable, i.e. a
//                              |      | directory: motion/ and sim/urdf_bad_input_test)
// number out of range          | 2    | cli_contract_test
// NumbersOutOfRangeAreBadInputInTheOptionsTerms
//                              |      | (--seed -1, --trials 0, --timeout inf, --shard 3/2, ...)
// symbolic link loop           | 2    | cli_contract_test SymbolicLinkLoopIsBadInputNamingThePath
// output path that is a device | 2    | cli_contract_test DevicesAndFoldersAreRefusedAsOutputFiles
//   or a folder                |      | ('-' is stdout: DashIsStdoutForEveryOutputFile)
// JSON number beyond double    | 2    | cli_contract_test MergeResultsWithANumberBeyondDouble...
// Fast Downward missing,       | 3    | foon_exec: cli_contract_test
// PlannerFailureIsExitThreeNotAFailedTrial
//   crashing or garbage        |      | (also with --jobs)
// Fast Downward missing        | 3    | here (driver not executable); foon_cli_test
//                              |      | PlanWithMissingPlannerExitsThreeAndSaysHowToInstall,
//                              |      | PlanBackendErrors; planning/fast_downward_planner_test
//                              |      | MissingDriverIsPlannerMissingWithInstallHelp
// Fast Downward crashing       | 3    | here (both backends); planning/fast_downward_planner_test
//                              |      | FakeCrashIsAPlannerErrorNamingTheSignal
// Fast Downward timing out     | 1    | here (both backends, --timeout 1); killing the process
// group:
//                              |      | planning/fast_downward_planner_test FakeTimeout*,
//                              |      | fast_downward_sas_backend_test TimeoutKillsTheSearch
// unreachable object for IK    | 2    | here: a scene whose cells lie beyond the arm's reach is
//                              |      | refused before any trial, naming the robot's line; loader:
//                              |      | scene/scene_loader_test GridBeyondTheTableOrTheReach,
//                              |      | CellsInsideTheMinimumReach. Within the reach, a pose IK
//                              cannot |      | reach fails the Bullet trial (exit 1, "IK
//                              unreachable" in its |      | reason; not tested here). Solver:
//                              inverse_kinematics_test |      |
//                              RespectsLimitsAndReportsAnUnreachableTarget, |      |
//                              motion/inverse_kinematics_bad_input_test
// output that cannot be        | 3    | here (foon plan --keep, pddl -o, convert/merge/dot -o;
// foon_exec
//   written                    |      | --json, --keep-pddl, --perceive --json); library:
//                              |      | fast_downward_planner_test
//                              KeepDirectoryThatCannotBeMadeThrowsIoError
//
// Tests run as root, so a path that cannot be written is one below a regular file.
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using foon::test::RunResult;
using foon::test::slurp;

/// `path` in single quotes for the shell.
std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

fs::path input(const std::string& name) {
  return fs::path(FOON_TEST_DATA_DIR) / "apps" / "bad_input" / name;
}

fs::path source(const std::string& rel) { return fs::path(FOON_SOURCE_DIR) / rel; }

fs::path fake_planner(const std::string& name) {
  return fs::path(FOON_SOURCE_DIR) / "test" / "planning" / "fake_planners" / name;
}

/// 300 bytes that are no text: a PNG signature, then bytes of a fixed random sequence.
std::string binary_garbage() {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  std::mt19937 rng(8);
  while (bytes.size() < 300) bytes.push_back(static_cast<char>(rng() & 0xff));
  return bytes;
}

class BadInputCatalogueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_bad_input_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(out_dir());
    std::ofstream(regular_file()) << "a regular file, so nothing can be created below it\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Where the tests let the tools write; empty unless a command succeeds.
  fs::path out_dir() const { return dir_ / "out"; }
  /// A regular file: every path below it cannot be created.
  fs::path regular_file() const { return dir_ / "regular_file"; }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  RunResult foon(const std::string& args) const {
    return foon::test::run_program(FOON_CLI_PATH, args, dir_);
  }
  /// `foon ARGS` with `env` ("NAME=VALUE ...", shell-quoted) added to its environment.
  RunResult foon_with(const std::string& env, const std::string& args) const {
    return foon::test::run_program("/usr/bin/env", env + " " + quoted(FOON_CLI_PATH) + " " + args,
                                   dir_);
  }
#ifdef FOON_EXEC_PATH
  RunResult foon_exec(const std::string& args) const {
    return foon::test::run_program(FOON_EXEC_PATH, args, dir_);
  }
#endif

  /// Nothing was written where the tools may write (no file, no temporary file).
  void expect_nothing_written() const {
    for (const auto& entry : fs::directory_iterator(out_dir()))
      ADD_FAILURE() << "left behind: " << entry.path();
    EXPECT_TRUE(fs::is_regular_file(regular_file()));
  }

  fs::path dir_;
};

// ---- FOON files -------------------------------------------------------------------------------

TEST_F(BadInputCatalogueTest, EmptyFoonFileHasNothingToPlan) {
  const fs::path empty = write("empty.txt", "");
  const RunResult plan = foon("plan " + quoted(empty) + " --keep " + quoted(out_dir() / "kept"));
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(empty.string() + ": no functional unit to plan"), std::string::npos)
      << plan.err;
  EXPECT_TRUE(plan.out.empty()) << plan.out;

  const RunResult pddl = foon("pddl " + quoted(empty) + " -o " + quoted(out_dir() / "pddl"));
  EXPECT_EQ(pddl.exit_code, 2) << pddl.err;
  EXPECT_NE(pddl.err.find(empty.string() + ": no functional unit"), std::string::npos) << pddl.err;

  const RunResult tree = foon("tree " + quoted(empty) + " --goal tomato");
  EXPECT_EQ(tree.exit_code, 2) << tree.err;
  EXPECT_NE(tree.err.find(empty.string() + ": no functional unit"), std::string::npos) << tree.err;
  expect_nothing_written();

  // Counting the units of an empty file is no error.
  const RunResult info = foon("info --json " + quoted(empty));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["functional_units"], 0);
}

TEST_F(BadInputCatalogueTest, BinaryGarbageIsASyntaxErrorOnItsFirstLine) {
  const fs::path garbage = write("garbage.txt", binary_garbage());
  const std::string where =
      garbage.string() + ":1:1: expected 'O', 'S', 'M' or '//' but found '\\x89'";
  for (const std::string sub : {"plan", "info"}) {
    const RunResult r = foon(sub + " " + quoted(garbage));
    EXPECT_EQ(r.exit_code, 2) << sub << ": " << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << sub << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << sub << ": " << r.out;
  }
  const RunResult lint = foon("lint " + quoted(garbage));
  EXPECT_EQ(lint.exit_code, 2) << lint.err;
  EXPECT_NE(lint.out.find(garbage.string() + ":1:1: error: "), std::string::npos) << lint.out;
  EXPECT_NE(lint.out.find("[syntax-error]"), std::string::npos) << lint.out;
  const RunResult convert =
      foon("convert " + quoted(garbage) + " -o " + quoted(out_dir() / "x.txt"));
  EXPECT_EQ(convert.exit_code, 2) << convert.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, WrongLinePrefixStopsThePlanBeforeThePlanner) {
  const fs::path file = fs::path(FOON_TEST_DATA_DIR) / "apps" / "bad_line.txt";
  const RunResult r = foon("plan " + quoted(file) + " --keep " + quoted(out_dir() / "kept"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":4:1: expected 'O', 'S', 'M' or '//' but found 'X'"),
            std::string::npos)
      << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, StateLineBeforeAnyObject) {
  const fs::path file = input("state_before_object.txt");
  const std::string where =
      file.string() + ":2:1: expected an 'O' line before 'S' (states follow their object)";
  const RunResult plan = foon("plan " + quoted(file));
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(where), std::string::npos) << plan.err;
  const RunResult pddl = foon("pddl " + quoted(file) + " -o " + quoted(out_dir() / "pddl"));
  EXPECT_EQ(pddl.exit_code, 2) << pddl.err;
  EXPECT_NE(pddl.err.find(where), std::string::npos) << pddl.err;
  const RunResult lint = foon("lint " + quoted(file));
  EXPECT_EQ(lint.exit_code, 2) << lint.err;
  EXPECT_NE(lint.out.find(file.string() + ":2:1: error: expected an 'O' line before 'S'"),
            std::string::npos)
      << lint.out;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, UnitWithoutAMotionIsLeftOutWithAWarningOrFailsWithStrict) {
  const fs::path file = input("unit_without_motion.txt");
  const std::string where =
      file.string() +
      ":16:1: expected an 'M' line before '//' (the unit has 3 object(s) but no motion)";
  const RunResult lenient = foon("plan " + quoted(file) + " --json");
  ASSERT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_NE(lenient.err.find("warning: " + where + "; unit left out"), std::string::npos)
      << lenient.err;
  EXPECT_EQ(json::parse(lenient.out)["length"], 1);  // the first unit alone

  const RunResult strict = foon("plan --strict " + quoted(file));
  EXPECT_EQ(strict.exit_code, 2) << strict.err;
  EXPECT_NE(strict.err.find("error: " + where), std::string::npos) << strict.err;
  EXPECT_TRUE(strict.out.empty()) << strict.out;

  const RunResult lint = foon("lint " + quoted(file));
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  EXPECT_NE(lint.out.find(file.string() + ":16: warning: expected an 'M' line before '//'"),
            std::string::npos)
      << lint.out;
  EXPECT_NE(lint.out.find("[malformed-unit]"), std::string::npos) << lint.out;
}

TEST_F(BadInputCatalogueTest, OnlyUnitWithoutAMotionLeavesNothingToPlan) {
  const fs::path file = input("only_unit_without_motion.txt");
  const RunResult r = foon("plan " + quoted(file) + " --keep " + quoted(out_dir() / "kept"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":8:1: expected an 'M' line before '//'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(file.string() + ": no functional unit to plan"), std::string::npos) << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, InconsistentObjectIdsAreALintWarningAndDoNotChangeThePlan) {
  const fs::path file = input("duplicate_object_id.txt");
  const RunResult lint = foon("lint " + quoted(file));
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  EXPECT_NE(lint.out.find(file.string() +
                          ":10: warning: object id O1 names 'cucumber' here but 'tomato' on line 2 "
                          "[duplicate-object-id]"),
            std::string::npos)
      << lint.out;
  // The planner compares types and states, not ids: both slices are planned.
  const RunResult plan = foon("plan " + quoted(file) + " --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(json::parse(plan.out)["length"], 2);
}

// ---- Fast Downward ----------------------------------------------------------------------------

TEST_F(BadInputCatalogueTest, FastDownwardThatIsNotExecutableIsASystemError) {
  // Not a .py file, which would be run with a Python interpreter.
  const fs::path driver = write("fast-downward", "#!/bin/sh\nexit 0\n");
  const RunResult r = foon("plan " + quoted(source("data/recipes/greek_salad.txt")) +
                           " --backend pddl --fast-downward " + quoted(driver));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("'" + driver.string() + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not executable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("up-fast-downward"), std::string::npos) << r.err;  // how to install
}

TEST_F(BadInputCatalogueTest, FastDownwardCrashingIsAPlannerErrorNamingTheSignal) {
  const std::string recipe = quoted(source("data/recipes/greek_salad.txt"));
  const RunResult driver = foon("plan " + recipe + " --backend pddl --fast-downward " +
                                quoted(fake_planner("crash.sh")));
  EXPECT_EQ(driver.exit_code, 3) << driver.err;
  EXPECT_NE(driver.err.find("crashed with signal 11"), std::string::npos) << driver.err;

  const RunResult search =
      foon_with("FOON_DOWNWARD=" + quoted(fake_planner("crash.sh")), "plan " + recipe + " --json");
  EXPECT_EQ(search.exit_code, 3) << search.err;
  const json j = json::parse(search.out);
  EXPECT_EQ(j["found"], false);
  EXPECT_EQ(j["status"], "planner-error");
  EXPECT_NE(j["message"].get<std::string>().find("search crashed with signal 11"),
            std::string::npos)
      << j.dump();
}

TEST_F(BadInputCatalogueTest, FastDownwardTimingOutIsNoPlanWithinTheLimit) {
  const std::string recipe = quoted(source("data/recipes/greek_salad.txt"));
  const auto start = std::chrono::steady_clock::now();
  const RunResult driver = foon("plan " + recipe + " --backend pddl --timeout 1 --fast-downward " +
                                quoted(fake_planner("sleep_forever.sh")));
  EXPECT_EQ(driver.exit_code, 1) << driver.err;
  EXPECT_NE(driver.err.find("no plan (timeout)"), std::string::npos) << driver.err;
  EXPECT_NE(driver.err.find("time limit of 1 s"), std::string::npos) << driver.err;

  const RunResult search = foon_with("FOON_DOWNWARD=" + quoted(fake_planner("sleep_forever.sh")),
                                     "plan " + recipe + " --timeout 1 --json");
  EXPECT_EQ(search.exit_code, 1) << search.err;
  const json j = json::parse(search.out);
  EXPECT_EQ(j["found"], false);
  EXPECT_EQ(j["status"], "timeout");
  EXPECT_NE(j["message"].get<std::string>().find("time limit of 1 s"), std::string::npos)
      << j.dump();
  // Both runs end soon after their limit (the fake planners sleep 100 s).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
}

// ---- outputs that cannot be written -----------------------------------------------------------

TEST_F(BadInputCatalogueTest, FoonOutputBelowARegularFileIsASystemError) {
  const std::string recipe = quoted(source("data/recipes/bloody_mary.txt"));
  const fs::path keep = regular_file() / "kept";
  const RunResult plan = foon("plan " + recipe + " --keep " + quoted(keep));
  EXPECT_EQ(plan.exit_code, 3) << plan.err;
  EXPECT_NE(plan.err.find("'" + keep.string() + "': Not a directory"), std::string::npos)
      << plan.err;

  const fs::path pddl_dir = regular_file() / "pddl";
  const RunResult pddl = foon("pddl " + recipe + " -o " + quoted(pddl_dir));
  EXPECT_EQ(pddl.exit_code, 3) << pddl.err;
  EXPECT_NE(pddl.err.find("'" + pddl_dir.string() + "': Not a directory"), std::string::npos)
      << pddl.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, FoonFileOutputBelowARegularFileNamesTheFileAndTheCause) {
  const std::string recipe = quoted(source("data/recipes/bloody_mary.txt"));
  for (const std::string sub : {"convert", "merge", "dot"}) {
    const fs::path target = regular_file() / (sub == "dot" ? "graph.dot" : "recipe.txt");
    const RunResult r = foon(sub + " " + recipe + " -o " + quoted(target));
    EXPECT_EQ(r.exit_code, 3) << sub << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write '" + target.string() + "'"), std::string::npos)
        << sub << ": " << r.err;
    EXPECT_NE(r.err.find("Not a directory"), std::string::npos)
        << sub << ": the cause is missing: " << r.err;
  }
  expect_nothing_written();
}

#ifdef FOON_EXEC_PATH

// ---- foon_exec: recipes, scenes, robots, outputs ----------------------------------------------

TEST_F(BadInputCatalogueTest, UnknownRecipeNamesTheFileLookedForAndWritesNoReport) {
  const fs::path report = out_dir() / "report.json";
  const RunResult r = foon_exec("--recipe no_such_recipe --symbolic --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("recipe no_such_recipe: no file "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("data/recipes/no_such_recipe.txt"), std::string::npos) << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, RecipeFileWithASyntaxErrorNamesFileAndLine) {
  const fs::path report = out_dir() / "report.json";
  const fs::path bad = input("state_before_object.txt");
  const RunResult r =
      foon_exec("--recipe " + quoted(bad) + " --symbolic --scene " +
                quoted(source("data/scenes/greek_salad.yaml")) + " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":2:1: expected an 'O' line before 'S'"), std::string::npos)
      << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, EmptyRecipeFileNamesTheFile) {
  const fs::path report = out_dir() / "report.json";
  const std::string scene = " --scene " + quoted(source("data/scenes/greek_salad.yaml"));
  const fs::path empty = write("empty_recipe.txt", "");
  const RunResult nothing =
      foon_exec("--recipe " + quoted(empty) + " --symbolic" + scene + " --json " + quoted(report));
  EXPECT_EQ(nothing.exit_code, 2) << nothing.err;
  EXPECT_TRUE(nothing.err.find("no goal node") != std::string::npos ||
              nothing.err.find("no functional unit") != std::string::npos)
      << nothing.err;
  EXPECT_NE(nothing.err.find(empty.string()), std::string::npos)
      << "the recipe file is not named: " << nothing.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, GoalThatTheSceneCannotMakeIsAFailedTrialWithItsReason) {
  const fs::path report = out_dir() / "report.json";
  const RunResult r =
      foon_exec("--recipe " + quoted(input("goal_not_in_scene.txt")) + " --symbolic --scene " +
                quoted(source("data/scenes/greek_salad.yaml")) + " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("seed 1: failure"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mango) is not reachable"), std::string::npos) << r.out;
  // The run itself completed: its report is whole.
  const json j = json::parse(slurp(report));
  EXPECT_EQ(j["recipe"], "goal_not_in_scene");
  ASSERT_EQ(j["trials"].size(), 1u);
  EXPECT_EQ(j["trials"][0]["success"], false);
  EXPECT_NE(j["trials"][0]["failure"].get<std::string>().find("mango"), std::string::npos)
      << j.dump(2);
}

TEST_F(BadInputCatalogueTest, SceneWithWrongTypesUnknownKeysNegativeSizesMissingAndSharedCells) {
  const fs::path scene = input("scene_wrong_types.yaml");
  const fs::path report = out_dir() / "report.json";
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --scene " + quoted(scene) +
                                " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string file = scene.string();
  for (const std::string& expected : {
           file + ":7:11: table.height: expected a number (metres), got 'high'",
           file + ":21:109: object 'tomato': unknown key 'colour'",
           file + ":22:74: object 'olives' radius: must be > 0 (metres), got -0.05",
           file + ":23: object 'mango': unknown cell 'cell_7_7'",
           file + ":24: object 'feta': cell_0_3 is already taken by 'tomato'",
       })
    EXPECT_NE(r.err.find(expected), std::string::npos) << expected << "\nin:\n" << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, EmptyAndBinarySceneFilesAreBadInputNamingTheFile) {
  const fs::path empty = write("empty.yaml", "");
  const RunResult e = foon_exec("--scene " + quoted(empty) + " --perceive");
  EXPECT_EQ(e.exit_code, 2) << e.err;
  EXPECT_NE(e.err.find(empty.string() + ": scene file: expected a mapping"), std::string::npos)
      << e.err;
  EXPECT_TRUE(e.out.empty()) << e.out;

  const fs::path garbage = write("garbage.yaml", binary_garbage());
  const RunResult g = foon_exec("--scene " + quoted(garbage) + " --perceive --json " +
                                quoted(out_dir() / "atoms.json"));
  EXPECT_EQ(g.exit_code, 2) << g.err;
  // YAML reads the bytes as one text: the message shows its start, escaped.
  EXPECT_NE(
      g.err.find(garbage.string() + ":1:1: scene file: expected a mapping of keys to values, got "
                                    "'\\x89PNG"),
      std::string::npos)
      << g.err;
  EXPECT_LT(g.err.size(), 400u) << g.err;
  EXPECT_TRUE(std::all_of(g.err.begin(), g.err.end(),
                          [](char c) { return c == '\n' || (c >= 0x20 && c < 0x7f); }))
      << "raw bytes in the message: " << g.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, UnreadableSceneFileIsASystemErrorNotAnEmptyScene) {
  // Tests run as root, so permissions do not stop reading: a directory is the
  // file that cannot be read (like a missing one: exit 3, sim/foon_exec_test
  // UsageErrorsAndMissingFiles).
  const fs::path folder = dir_ / "scene.yaml";
  fs::create_directories(folder);
  const RunResult r = foon_exec("--scene " + quoted(folder) + " --perceive");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("'" + folder.string() + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

/// The Greek salad scene with its robot description replaced by `urdf`.
std::string greek_salad_scene_with_robot(const std::string& urdf) {
  std::string text = slurp(source("data/scenes/greek_salad.yaml"));
  const std::string line = "urdf: robots/iiwa7/iiwa7.urdf";
  const std::size_t at = text.find(line);
  if (at == std::string::npos) return {};
  return text.replace(at, line.size(), "urdf: " + urdf);
}

TEST_F(BadInputCatalogueTest, InvalidRobotDescriptionIsBadInputNamingTheUrdf) {
  const fs::path urdf =
      write("broken_robot.urdf", "<robot name=\"broken\">\n  <link name=\"a\"/>\n");
  const std::string scene_text = greek_salad_scene_with_robot("broken_robot.urdf");
  ASSERT_FALSE(scene_text.empty())
      << "data/scenes/greek_salad.yaml names no robots/iiwa7/iiwa7.urdf";
  const fs::path scene = write("scene.yaml", scene_text);
  const fs::path report = out_dir() / "report.json";
  const RunResult r =
      foon_exec("--recipe greek_salad --scene " + quoted(scene) + " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(urdf.string() + ": not a valid URDF robot description: "), std::string::npos)
      << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, MissingRobotDescriptionIsASystemErrorNamingWhereItWasLookedFor) {
  const fs::path scene = write("scene.yaml", greek_salad_scene_with_robot("no_such_robot.urdf"));
  const fs::path report = out_dir() / "report.json";
  const RunResult r =
      foon_exec("--recipe greek_salad --scene " + quoted(scene) + " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("'no_such_robot.urdf'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir_ / "no_such_robot.urdf").string()), std::string::npos) << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, ObjectsBeyondTheArmsReachAreRefusedBeforeAnyTrial) {
  // The robot 0.64 m further back than in the Greek salad scene: no cell is
  // within its reach, so IK could reach none of the objects.
  std::string text = slurp(source("data/scenes/greek_salad.yaml"));
  const std::string base = "base: {x: -0.56,";
  const std::size_t at = text.find(base);
  ASSERT_NE(at, std::string::npos) << "data/scenes/greek_salad.yaml has no robot base at x = -0.56";
  text.replace(at, base.size(), "base: {x: -1.2,");
  const std::size_t robot_line =
      1 + static_cast<std::size_t>(
              std::count(text.begin(), text.begin() + text.find("\nrobot:") + 1, '\n'));
  const fs::path scene = write("far_robot.yaml", text);
  const fs::path report = out_dir() / "report.json";
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --scene " + quoted(scene) +
                                " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(scene.string() + ":" + std::to_string(robot_line) +
                       ": robot: cell_1_2 has its centre 1.27 m from the robot base, beyond its "
                       "reach of 0.75 m"),
            std::string::npos)
      << r.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, FoonExecReportBelowARegularFileIsASystemError) {
  const fs::path report = regular_file() / "report.json";
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("cannot write '" + report.string() + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;

  const fs::path atoms = regular_file() / "atoms.json";
  const RunResult p = foon_exec("--scene " + quoted(source("data/scenes/greek_salad.yaml")) +
                                " --perceive --json " + quoted(atoms));
  EXPECT_EQ(p.exit_code, 3) << p.err;
  EXPECT_NE(p.err.find("cannot write '" + atoms.string() + "'"), std::string::npos) << p.err;
  expect_nothing_written();
}

TEST_F(BadInputCatalogueTest, FoonExecKeepPddlBelowARegularFileIsASystemErrorNotAnInternalOne) {
  const fs::path keep = regular_file() / "pddl";
  const fs::path report = out_dir() / "report.json";
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --keep-pddl " + quoted(keep) +
                                " --json " + quoted(report));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(keep.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos)
      << "an I/O error, not a bug: " << r.err;
  expect_nothing_written();
}

#endif  // FOON_EXEC_PATH

}  // namespace
