// What users trip over in `foon` and `foon_exec` (issue 25), end to end through
// the built tools: --version; results on stdout, progress on stderr; output
// paths ('-' is stdout, devices and folders refused, every path checked before
// any trial); --timeout of foon_exec; exit code 3 for a planner that fails;
// signals (the planner's process group killed, temporary folders removed,
// exit 130/143); numbers out of range; symbolic link loops; JSON numbers
// beyond double. Inputs are made by the tests; the planner is one of the fake
// scripts of test/planning/fake_planners, named by FOON_DOWNWARD.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/process_gone.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using foon::test::lines;
using foon::test::process_gone_soon;
using foon::test::RunResult;
using foon::test::slurp;
using nlohmann::json;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path fake_planner(const std::string& name) {
  return fs::path(FOON_SOURCE_DIR) / "test" / "planning" / "fake_planners" / name;
}

std::string recipe_file(const std::string& name) {
  return quoted(fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / (name + ".txt"));
}

class CliContractTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_cli_contract_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(tmp());
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The TMPDIR the tools get: the planner's and the workers' temporary folders go here.
  fs::path tmp() const { return dir_ / "tmp"; }

  RunResult foon(const std::string& args, const std::string& env = "") const {
    return foon::test::run_program(
        "/usr/bin/env",
        "TMPDIR=" + quoted(tmp()) + " " + env + " " + quoted(FOON_CLI_PATH) + " " + args, dir_);
  }
  RunResult foon_exec(const std::string& args, const std::string& env = "") const {
    return foon::test::run_program(
        "/usr/bin/env",
        "TMPDIR=" + quoted(tmp()) + " " + env + " " + quoted(FOON_EXEC_PATH) + " " + args, dir_);
  }
  std::string downward(const std::string& fake) const {
    return "FOON_DOWNWARD=" + quoted(fake_planner(fake));
  }

  /// What is left in the tools' TMPDIR.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(tmp()))
      left.push_back(e.path().filename().string());
    return left;
  }

  fs::path dir_;
};

// ---- 2. --version -----------------------------------------------------------------

TEST_F(CliContractTest, VersionNamesTheVersionTheCommitAndTheFastDownwardItWillCall) {
  const fs::path fake = fake_planner("solved.sh");
  for (const bool exec : {false, true}) {
    const std::string env =
        "FOON_FAST_DOWNWARD=" + quoted(fake) + " FOON_DOWNWARD=/nonexistent/downward";
    const RunResult r = exec ? foon_exec("--version", env) : foon("--version", env);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> out = lines(r.out);
    ASSERT_GE(out.size(), 4u) << r.out;
    EXPECT_TRUE(std::regex_match(out[0], std::regex(exec ? "foon_exec [0-9]+\\.[0-9]+\\.[0-9]+"
                                                         : "foon [0-9]+\\.[0-9]+\\.[0-9]+")))
        << out[0];
    EXPECT_EQ(out[1].rfind("commit ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(fake.string() + ", from FOON_FAST_DOWNWARD"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("/nonexistent/downward (missing), from FOON_DOWNWARD"), std::string::npos)
        << r.out;
  }
}

// ---- 3. results on stdout, progress and notes on stderr --------------------------

TEST_F(CliContractTest, FoonExecPrintsResultsOnStdoutAndProgressOnStderr) {
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --trials 2 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("trial 1/2 (seed 1): started"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trial 2/2 (seed 2): step 1/"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("trial "), std::string::npos) << r.out;  // no progress line on stdout
  const std::vector<std::string> out = lines(r.out);
  ASSERT_GE(out.size(), 5u) << r.out;
  EXPECT_EQ(out[0].rfind("seed 1: success", 0), 0u) << r.out;
  EXPECT_EQ(out[1].rfind("seed 2: success", 0), 0u) << r.out;
  EXPECT_EQ(out[2], "greek_salad: 2/2 trials succeeded");
  EXPECT_EQ(out[3].rfind("task ", 0), 0u) << r.out;  // the summary table
}

TEST_F(CliContractTest, FoonPrintsWroteNotesOnStderr) {
  const fs::path converted = dir_ / "converted.txt";
  const RunResult r = foon("convert " + recipe_file("greek_salad") + " -o " + quoted(converted));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("wrote " + converted.string()), std::string::npos) << r.err;
  const RunResult pddl =
      foon("pddl " + recipe_file("greek_salad") + " -o " + quoted(dir_ / "pddl"));
  ASSERT_EQ(pddl.exit_code, 0) << pddl.err;
  EXPECT_TRUE(pddl.out.empty()) << pddl.out;
}

// ---- 4. output paths --------------------------------------------------------------

TEST_F(CliContractTest, DashIsStdoutForEveryOutputFile) {
  const RunResult r = foon_exec("--recipe greek_salad --symbolic --trials 2 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);  // stdout is the JSON alone
  EXPECT_EQ(report["trials"].size(), 2u);
  EXPECT_NE(r.err.find("greek_salad: 2/2 trials succeeded"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "-"));
  // A link to stdout (as /dev/stdout is; a link of the test's own, so that a
  // tool that replaced it would not break the machine) is stdout too.
  const fs::path link = dir_ / "stdout_link";
  fs::create_symlink("/proc/self/fd/1", link);
  const RunResult dev = foon_exec("--recipe greek_salad --symbolic --json " + quoted(link));
  ASSERT_EQ(dev.exit_code, 0) << dev.err;
  EXPECT_EQ(json::parse(dev.out)["trials"].size(), 1u);
  EXPECT_TRUE(fs::is_symlink(link));

  const RunResult perceive =
      foon_exec("--scene " + quoted(fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml") +
                " --perceive --json -");
  ASSERT_EQ(perceive.exit_code, 0) << perceive.err;
  EXPECT_TRUE(json::parse(perceive.out).is_array());
  EXPECT_FALSE(fs::exists(dir_ / "-"));

  const RunResult convert = foon("convert " + recipe_file("greek_salad") + " -o -");
  ASSERT_EQ(convert.exit_code, 0) << convert.err;
  EXPECT_NE(convert.out.find("//"), std::string::npos) << convert.out;  // FOON units end with "//"
  const RunResult merge_foon =
      foon("merge " + recipe_file("greek_salad") + " " + recipe_file("bloody_mary") + " -o -");
  ASSERT_EQ(merge_foon.exit_code, 0) << merge_foon.err;
  EXPECT_NE(merge_foon.out.find("//"), std::string::npos) << merge_foon.out;
  const fs::path data = fs::path(FOON_TEST_DATA_DIR) / "planning";
  const RunResult sas = foon("ground " + quoted(data / "micro_pick_place_domain.pddl") + " " +
                             quoted(data / "micro_pick_place_problem.pddl") + " --sas -");
  ASSERT_EQ(sas.exit_code, 0) << sas.err;
  EXPECT_EQ(sas.out.rfind("begin_version", 0), 0u) << sas.out;  // the SAS task alone
  const RunResult dot = foon("dot " + recipe_file("greek_salad") + " -o -");
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  EXPECT_EQ(dot.out.rfind("digraph", 0), 0u) << dot.out;
  EXPECT_FALSE(fs::exists(dir_ / "-"));

  const fs::path merged = dir_ / "r.json";
  ASSERT_EQ(foon_exec("--recipe greek_salad --symbolic --quiet --json " + quoted(merged)).exit_code,
            0);
  const RunResult merge = foon_exec("merge-results " + quoted(merged) + " --json -");
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(json::parse(merge.out)["trials"].size(), 1u);
}

// The devices are the test's own (never /dev/null: a tool that replaced it
// would break the machine): a character device like /dev/null made with
// mknod, where the test may (root), and a FIFO, with a symbolic link to each.
TEST_F(CliContractTest, DevicesAndFoldersAreRefusedAsOutputFiles) {
  std::vector<fs::path> devices;
  const fs::path fifo = dir_ / "a_fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  devices.push_back(fifo);
  const fs::path null_device = dir_ / "a_null_device";
  if (::mknod(null_device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
    devices.push_back(null_device);
  for (std::size_t i = 0, n = devices.size(); i < n; ++i) {
    const fs::path link = dir_ / ("link_to_" + devices[i].filename().string());
    fs::create_symlink(devices[i], link);
    devices.push_back(link);
  }
  fs::create_directories(dir_ / "a_folder");
  std::ofstream(dir_ / "a_file") << "text\n";
  const std::string recipe = "--recipe greek_salad --symbolic ";
  std::vector<std::string> exec_cases = {
      recipe + "--json " + quoted(dir_ / "a_folder"), recipe + "--out " + quoted(dir_ / "a_file"),
      recipe + "--out -", recipe + "--contexts " + quoted(dir_ / "a_folder")};
  std::vector<std::string> foon_cases = {
      "merge " + recipe_file("greek_salad") + " -o " + quoted(dir_ / "a_folder"),
      "pddl " + recipe_file("greek_salad") + " -o -"};
  for (const fs::path& device : devices) {
    for (const std::string option : {"--json ", "--out ", "--keep-pddl "})
      exec_cases.push_back(recipe + option + quoted(device));
    exec_cases.push_back("merge-results " + quoted(dir_ / "a_file") + " --json " + quoted(device));
    exec_cases.push_back("--scene " +
                         quoted(fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml") +
                         " --perceive --json " + quoted(device));
    foon_cases.push_back("convert " + recipe_file("greek_salad") + " -o " + quoted(device));
    foon_cases.push_back("plan " + recipe_file("greek_salad") + " --keep " + quoted(device));
    foon_cases.push_back("dot " + recipe_file("greek_salad") + " -o " + quoted(device));
  }
  for (const std::string& args : exec_cases) {
    const RunResult r = foon_exec(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.out.find("seed "), std::string::npos) << args << ": a trial ran\n" << r.out;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  for (const std::string& args : foon_cases) {
    const RunResult r = foon(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  if (fs::exists(fs::symlink_status(null_device))) {
    EXPECT_TRUE(fs::is_character_file(null_device));
  }
  for (const fs::path& device : devices)
    EXPECT_FALSE(fs::is_regular_file(fs::symlink_status(device))) << device;
  EXPECT_EQ(slurp(dir_ / "a_file"), "text\n");
}

TEST_F(CliContractTest, EveryOutputPathIsCheckedBeforeAnyTrialRuns) {
  const fs::path out = dir_ / "run";
  for (const std::string bad : {"--json /proc/foon_x.json", "--keep-pddl /proc/foon_x"}) {
    const RunResult r =
        foon_exec("--recipe greek_salad --symbolic --trials 2 --out " + quoted(out) + " " + bad);
    EXPECT_EQ(r.exit_code, 3) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find("/proc/"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("trial 1/2"), std::string::npos) << bad << ": a trial ran\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

TEST_F(CliContractTest, StepsMeansTheListOfStepsInPlanAndValidate) {
  const fs::path keep = dir_ / "keep";
  const RunResult plan =
      foon("plan " + recipe_file("greek_salad") + " --json --keep " + quoted(keep));
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const json p = json::parse(plan.out);
  const RunResult validate = foon("validate --json " + quoted(keep / "domain.pddl") + " " +
                                  quoted(keep / "problem.pddl") + " " + quoted(keep / "sas_plan"));
  ASSERT_EQ(validate.exit_code, 0) << validate.err;
  const json v = json::parse(validate.out);
  ASSERT_TRUE(v["steps"].is_array()) << v;
  ASSERT_TRUE(p["steps"].is_array()) << p;
  EXPECT_EQ(v["length"], p["length"]);
  EXPECT_EQ(v["steps"].size(), v["length"].get<std::size_t>());
}

// ---- 7. and 8. the planner of foon_exec ----------------------------------------------

TEST_F(CliContractTest, PlannerFailureIsExitThreeNotAFailedTrial) {
  const fs::path report = dir_ / "r.json";
  struct Case {
    std::string env;
    std::string status;
  };
  for (const Case& c :
       {Case{"FOON_DOWNWARD=/nonexistent/downward", "planner-missing"},
        Case{downward("crash.sh"), "planner-error"},
        Case{downward("fake_downward.sh") + " FOON_FAKE_OUTPUT=garbage FOON_FAKE_PLAN='(no such'",
             "planner-error"}}) {
    for (const std::string jobs : {"", " --trials 2 --jobs 2"}) {
      const fs::path out = dir_ / "run";
      fs::remove_all(out);
      const RunResult r = foon_exec("--recipe greek_salad --symbolic --json " + quoted(report) +
                                        " --out " + quoted(out) + jobs,
                                    c.env);
      EXPECT_FALSE(fs::exists(out / "results.json")) << c.env << jobs;
      EXPECT_EQ(r.exit_code, 3) << c.env << jobs << "\n" << r.out << r.err;
      EXPECT_NE(r.err.find("the planner failed (" + c.status + ")"), std::string::npos)
          << c.env << "\n"
          << r.err;
      EXPECT_FALSE(fs::exists(report)) << c.env;
      EXPECT_EQ(r.out.find("seed 1: failure"), std::string::npos) << r.out;
    }
  }
  // `foon plan` says the same with the same exit code.
  EXPECT_EQ(foon("plan " + recipe_file("greek_salad"), downward("crash.sh")).exit_code, 3);
}

TEST_F(CliContractTest, FoonExecTimeoutLimitsEachPlannerCall) {
  const RunResult r =
      foon_exec("--recipe greek_salad --symbolic --timeout 0.5 --json " + quoted(dir_ / "r.json"),
                downward("sleep_forever.sh"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // a time-out is "no plan", as in `foon plan`
  const json report = json::parse(slurp(dir_ / "r.json"));
  EXPECT_FALSE(report["trials"][0]["success"].get<bool>());
  EXPECT_NE(report["trials"][0]["failure"].get<std::string>().find("timeout"), std::string::npos)
      << report;
  EXPECT_TRUE(temporaries().empty());
  for (const std::string bad : {"0", "-1", "inf", "nan", "1e999", "2s"}) {
    const RunResult b = foon_exec("--recipe greek_salad --symbolic --timeout " + bad);
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_NE(b.err.find("--timeout takes a positive number of seconds, not '" + bad + "'"),
              std::string::npos)
        << b.err;
  }
}

TEST_F(CliContractTest, FoonExecMicroTimeoutTakesAPositiveNumberOfSeconds) {
  for (const std::string bad : {"0", "-1", "inf", "nan", "2s"}) {
    const RunResult b = foon_exec("--recipe greek_salad --symbolic --micro-timeout " + bad);
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_NE(b.err.find("--micro-timeout takes a positive number of seconds, not '" + bad + "'"),
              std::string::npos)
        << b.err;
  }
}

// ---- 15. numbers -----------------------------------------------------------------------

TEST_F(CliContractTest, NumbersOutOfRangeAreBadInputInTheOptionsTerms) {
  struct Case {
    std::string args;
    std::string message;
  };
  const std::string run = "--recipe greek_salad --symbolic ";
  for (const Case& c : {
           Case{run + "--seed -1",
                "--seed takes a whole number from 0 to 18446744073709551615, not '-1'"},
           Case{run + "--seed 99999999999999999999999",
                "--seed takes a whole number from 0 to 18446744073709551615"},
           Case{run + "--seed 18446744073709551615 --trials 2",
                "the last one would be past 18446744073709551615"},
           Case{run + "--trials 0", "--trials takes a whole number from 1 to 2147483647, not '0'"},
           Case{run + "--trials 2147483648", "--trials takes a whole number from 1 to 2147483647"},
           Case{run + "--jobs 0", "--jobs takes a whole number from 1 to 2147483647, not '0'"},
           Case{run + "--settle-s inf", "--settle-s takes a positive number of seconds, not 'inf'"},
           Case{run + "--shard 3/2",
                "--shard takes I/N, whole numbers with 1 <= I <= N <= 2147483647"},
           Case{run + "--shard 1/2147483648", "--shard takes I/N"},
       }) {
    const RunResult r = foon_exec(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  for (const std::string t : {"inf", "nan", "0", "-3", "1e999"}) {
    const RunResult r = foon("plan " + recipe_file("greek_salad") + " --timeout " + t);
    EXPECT_EQ(r.exit_code, 2) << t << "\n" << r.err;
    EXPECT_NE(r.err.find("--timeout takes a positive number of seconds, not '" + t + "'"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("FastDownwardOptions"), std::string::npos) << r.err;
  }
}

TEST_F(CliContractTest, LargeShardsAreArithmeticNotAllocation) {
  // Trials 0, 999999999 and 1999999998 of 2^31 - 1: three trials, no overflow.
  const RunResult r = foon_exec(
      "--recipe greek_salad --symbolic --quiet --trials 2147483647 --shard 1/999999999 "
      "--json " +
      quoted(dir_ / "r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(slurp(dir_ / "r.json"));
  ASSERT_EQ(report["trials"].size(), 3u);
  EXPECT_EQ(report["trials"][1]["seed"], 1000000000u);
  EXPECT_EQ(report["trials"][2]["seed"], 1999999999u);
  // A shard with the largest I and N is accepted (it holds no trial of these).
  const RunResult last =
      foon_exec("--recipe greek_salad --symbolic --quiet --shard 2147483647/2147483647");
  EXPECT_EQ(last.exit_code, 0) << last.err;
  EXPECT_EQ(last.err.find("--shard"), std::string::npos) << last.err;
}

// ---- 16. path loops, numbers beyond double ------------------------------------------

TEST_F(CliContractTest, SymbolicLinkLoopIsBadInputNamingThePath) {
  const fs::path loop = dir_ / "loop.txt";
  fs::create_symlink(dir_ / "loop_back.txt", loop);
  fs::create_symlink(loop, dir_ / "loop_back.txt");
  // A scene whose robot's urdf: is the loop (the Bullet mode loads it before any trial).
  std::string scene = slurp(fs::path(FOON_SOURCE_DIR) / "data/scenes/greek_salad.yaml");
  const std::string urdf = "urdf: robots/iiwa7/iiwa7.urdf";
  ASSERT_NE(scene.find(urdf), std::string::npos);
  scene.replace(scene.find(urdf), urdf.size(), "urdf: " + loop.string());
  const fs::path scene_file = dir_ / "urdf_loop.yaml";
  std::ofstream(scene_file) << scene;
  for (const std::string& args : {"--recipe " + quoted(loop) + " --symbolic",
                                  "--recipe greek_salad --symbolic --scene " + quoted(loop),
                                  "--scene " + quoted(loop) + " --perceive",
                                  "--recipe greek_salad --quiet --scene " + quoted(scene_file)}) {
    const RunResult r = foon_exec(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(loop.string()), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  const RunResult plan = foon("plan " + quoted(loop));
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find(loop.string()), std::string::npos) << plan.err;
}

TEST_F(CliContractTest, MergeResultsWithANumberBeyondDoubleIsBadInputNamingTheFile) {
  const fs::path good = dir_ / "good.json";
  ASSERT_EQ(foon_exec("--recipe greek_salad --symbolic --quiet --json " + quoted(good)).exit_code,
            0);
  std::string text = slurp(good);
  const std::size_t at = text.find("\"planning_s\": ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t value = at + std::string("\"planning_s\": ").size();
  text.replace(value, text.find_first_of(",\n", value) - value, "1e400");
  const fs::path huge = dir_ / "huge.json";
  std::ofstream(huge) << text;
  const RunResult r = foon_exec("merge-results " + quoted(huge));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(huge.string() + ": "), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// ---- 11. signals ---------------------------------------------------------------------------

/// Starts `program args...` with `env` added, its output to files in `dir`.
pid_t start(const std::string& program, const std::vector<std::string>& args,
            const std::vector<std::string>& env, const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
    ::_exit(126);
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(program.c_str(), argv.data());
  ::_exit(127);
}

/// The pids the fake planner wrote ("SELF CHILD"), once it has (up to a generous bound).
std::vector<pid_t> wait_for_pids(const fs::path& pid_file) {
  constexpr int kPolls = 6000;  // 60 s: a bound for a loaded machine, not a speed target
  for (int i = 0; i < kPolls; ++i) {
    std::ifstream in(pid_file);
    std::vector<pid_t> pids;
    for (pid_t p = 0; in >> p;) pids.push_back(p);
    if (pids.size() == 2) return pids;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {};
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST_F(CliContractTest, SignalKillsThePlannerGroupRemovesTemporariesAndExits128PlusSignal) {
  struct Case {
    std::string program;
    std::vector<std::string> args;
    int signal;
  };
  const std::string salad = (fs::path(FOON_SOURCE_DIR) / "data/recipes/greek_salad.txt").string();
  for (const Case& c :
       {Case{FOON_EXEC_PATH, {"--recipe", "greek_salad", "--symbolic"}, SIGTERM},
        Case{FOON_EXEC_PATH,
             {"--recipe", "greek_salad", "--symbolic", "--trials", "2", "--jobs", "2"},
             SIGTERM},
        Case{FOON_EXEC_PATH, {"--recipe", "greek_salad", "--symbolic"}, SIGINT},
        Case{FOON_CLI_PATH, {"plan", salad}, SIGINT}}) {
    const fs::path pid_file = dir_ / "planner.pids";
    fs::remove(pid_file);
    const pid_t tool = start(
        c.program, c.args,
        {"TMPDIR=" + tmp().string(), "FOON_DOWNWARD=" + fake_planner("sleep_forever.sh").string(),
         "FOON_FAKE_PID_FILE=" + pid_file.string()},
        dir_);
    ASSERT_GT(tool, 0);
    const std::vector<pid_t> planner = wait_for_pids(pid_file);
    ASSERT_EQ(planner.size(), 2u) << "the fake planner did not start; "
                                  << slurp(dir_ / "stderr.txt");
    EXPECT_FALSE(temporaries().empty());  // the planner's folder exists while it runs
    ASSERT_EQ(::kill(tool, c.signal), 0);
    EXPECT_EQ(wait_exit_code(tool), 128 + c.signal) << c.program << " " << c.args.size();
    for (pid_t p : planner)
      EXPECT_TRUE(process_gone_soon(p)) << "planner process " << p << " is still running";
    EXPECT_TRUE(temporaries().empty()) << "left behind: " << temporaries().front();
    for (pid_t p : planner) ::kill(p, SIGKILL);  // in case the test failed: leave nothing running
  }
}

}  // namespace
