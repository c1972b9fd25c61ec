// Tests of FastDownwardPlanner's pddl backend (the driver fast-downward.py
// with Fast Downward's translator) and the Planner interface: outcomes with
// the real Fast Downward (solved, unsolvable, input rejected) and with fake
// drivers (test/planning/fake_planners/*.sh) for timeouts, crashes, resource
// errors, missing drivers, kept directories (keep_files, also on a full disk)
// and driver resolution. The sas backend is tested in
// fast_downward_sas_backend_test.cpp.
//
// Every test runs with a private TMPDIR and checks that the planner left
// nothing in it.
#include "foon/planning/fast_downward_planner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/planner.hpp"

#include "planner_test_support.hpp"
#include "planning/fast_downward_run.hpp"

namespace {

namespace fs = std::filesystem;
using foon::FastDownwardOptions;
using foon::FastDownwardPlanner;
using foon::PlanResult;
using foon::PlanStatus;
using foon::pddl::PlanStep;

// ---- helpers -----------------------------------------------------------------

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string pddl_data(const std::string& name) {
  const fs::path path = fs::path(FOON_TEST_DATA_DIR) / "pddl" / name;
  const std::string text = read_text(path);
  EXPECT_FALSE(text.empty()) << "missing test file " << path;
  return text;
}

fs::path fake_planner(const std::string& name) {
  return fs::path(FOON_TEST_LAYER_DIR) / "fake_planners" / name;
}

using foon::test::ScopedEnv;

/// A fresh directory, removed with its contents at the end of the test.
class ScratchDir : public foon::test::ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) : foon::test::ScratchDir("fd-test", tag) {}
};

std::size_t entry_count(const fs::path& dir) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

/// A process that exists and is not a zombie (a killed orphan stays a zombie
/// until init reaps it, which is as good as gone).
bool process_running(pid_t pid) {
  if (::kill(pid, 0) != 0) return errno != ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return true;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

std::vector<pid_t> read_pids(const fs::path& file) {
  std::vector<pid_t> pids;
  std::istringstream in(read_text(file));
  long pid = 0;
  while (in >> pid) pids.push_back(static_cast<pid_t>(pid));
  return pids;
}

/// The pddl backend (the driver); fake drivers write plans of no real task,
/// so plans are not validated unless a test says so.
FastDownwardOptions driver_options() {
  FastDownwardOptions options;
  options.backend = FastDownwardOptions::Backend::Pddl;
  options.validate_plans = false;
  return options;
}

/// The planner as configured by default (FOON_FAST_DOWNWARD, then the built-in
/// location); the real-planner tests fail with this message when it is missing.
FastDownwardOptions real_options() {
  FastDownwardOptions options = driver_options();
  options.validate_plans = true;
  options.timeout_s = 120;
  return options;
}

::testing::AssertionResult real_planner_available() {
  const fs::path driver = FastDownwardPlanner(real_options()).resolved_driver();
  std::error_code ec;
  if (!driver.empty() && fs::is_regular_file(driver, ec)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "Fast Downward is needed by this test but was not found (resolved driver: '"
         << driver.string()
         << "'). Run scripts/setup.sh and reconfigure, or `pip install up-fast-downward==1.0.0` "
            "and set FOON_FAST_DOWNWARD to its fast-downward.py.";
}

std::string describe(const PlanResult& r) {
  std::ostringstream out;
  out << "status " << foon::to_string(r.status) << ", exit code "
      << (r.statistics.exit_code ? std::to_string(*r.statistics.exit_code) : "none")
      << ", message: " << r.message << "\n---- log ----\n"
      << r.log;
  return out.str();
}

/// Every test: a private, initially empty TMPDIR that must be empty again at the end.
class FastDownwardTest : public ::testing::Test {
 protected:
  FastDownwardTest() : tmp_("tmpdir"), tmpdir_env_("TMPDIR", tmp_.path().c_str()) {}

  void TearDown() override {
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(tmp_.path())) left.push_back(e.path().string());
    EXPECT_TRUE(left.empty()) << "the planner left " << left.size() << " entries in TMPDIR, e.g. "
                              << (left.empty() ? "" : left.front());
  }

  static PlanResult solve_fake(const std::string& script,
                               FastDownwardOptions options = driver_options()) {
    options.driver = fake_planner(script);
    return FastDownwardPlanner(options).solve_text("(define (domain d))\n",
                                                   "(define (problem p))\n");
  }

  ScratchDir tmp_;
  ScopedEnv tmpdir_env_;
};

// ---- Planner interface -------------------------------------------------------

TEST(PlanStatusTest, NamesAreStable) {
  EXPECT_EQ(foon::to_string(PlanStatus::Solved), "solved");
  EXPECT_EQ(foon::to_string(PlanStatus::Unsolvable), "unsolvable");
  EXPECT_EQ(foon::to_string(PlanStatus::Timeout), "timeout");
  EXPECT_EQ(foon::to_string(PlanStatus::PlannerMissing), "planner-missing");
  EXPECT_EQ(foon::to_string(PlanStatus::InputRejected), "input-rejected");
  EXPECT_EQ(foon::to_string(PlanStatus::PlannerError), "planner-error");
  EXPECT_EQ(foon::to_string(PlanStatus::TaskTooLarge), "task-too-large");
}

class RecordingPlanner : public foon::Planner {
 public:
  PlanResult solve_text(const std::string& domain, const std::string& problem) override {
    domain_text = domain;
    problem_text = problem;
    PlanResult r;
    r.status = PlanStatus::Unsolvable;
    return r;
  }
  std::string name() const override { return "recording"; }
  std::string domain_text;
  std::string problem_text;
};

/// A domain with one predicate and a problem whose goal is it.
std::pair<foon::pddl::Domain, foon::pddl::Problem> one_atom_model() {
  foon::pddl::Domain d;
  d.name = "d";
  d.predicates.push_back({"p", {}, ""});
  foon::pddl::Problem p;
  p.name = "p";
  p.domain_name = "d";
  p.goal = foon::pddl::Condition::make_atom({"p", {}});
  return {d, p};
}

TEST(PlannerTest, SolveWritesTheModelWithThePddlWriter) {
  const auto [d, p] = one_atom_model();
  RecordingPlanner planner;
  EXPECT_EQ(planner.solve(d, p).status, PlanStatus::Unsolvable);
  EXPECT_EQ(planner.domain_text, foon::pddl::write_domain(d));
  EXPECT_EQ(planner.problem_text, foon::pddl::write_problem(p));
}

TEST(PlannerTest, SolveWithinDefaultsToSolve) {
  const auto [d, p] = one_atom_model();
  RecordingPlanner planner;
  EXPECT_EQ(planner.solve_within(d, p, 0.5).status, PlanStatus::Unsolvable);
  EXPECT_EQ(planner.domain_text, foon::pddl::write_domain(d));
  EXPECT_EQ(planner.problem_text, foon::pddl::write_problem(p));
}

TEST(FastDownwardOptionsTest, NonPositiveTimeoutIsMisuse) {
  FastDownwardOptions options;
  options.timeout_s = 0;
  EXPECT_THROW(FastDownwardPlanner{options}, foon::Error);
  options.timeout_s = -1;
  EXPECT_THROW(FastDownwardPlanner{options}, foon::Error);
  EXPECT_EQ(FastDownwardPlanner().name(), "fast-downward");
}

TEST(FastDownwardOptionsTest, PairCheckLimitsOutOfRangeAreMisuse) {
  FastDownwardOptions options;
  options.pair_check.max_atoms = 65'537;
  EXPECT_THROW(FastDownwardPlanner{options}, foon::Error);
  options.pair_check.max_atoms = 0;  // off
  options.pair_check.max_time_s = -1.0;
  EXPECT_THROW(FastDownwardPlanner{options}, foon::Error);
}

// ---- the real Fast Downward ----------------------------------------------------

TEST_F(FastDownwardTest, RealPlannerSolves) {
  ASSERT_TRUE(real_planner_available());
  FastDownwardPlanner planner(real_options());
  const PlanResult r =
      planner.solve_text(pddl_data("move_domain.pddl"), pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_TRUE(r.solved());
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}, {"move", {"b", "c"}}}));
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_EQ(r.statistics.exit_code, 0);
  EXPECT_EQ(r.statistics.expanded_states, 3);
  EXPECT_EQ(r.statistics.generated_states, 2);
  EXPECT_EQ(r.statistics.evaluated_states, 3);
  EXPECT_TRUE(r.statistics.search_time_s.has_value());
  EXPECT_TRUE(r.statistics.total_time_s.has_value());
  EXPECT_GT(r.wall_time_s, 0.0);
  EXPECT_NE(r.log.find("Solution found"), std::string::npos);
  EXPECT_FALSE(r.kept_directory.has_value());
  std::cout << "[ timing   ] tiny problem, one Fast Downward call: " << r.wall_time_s << " s\n";
  RecordProperty("wall_time_s", std::to_string(r.wall_time_s));
}

TEST_F(FastDownwardTest, RealPlannerSolvesWithAnAlias) {
  ASSERT_TRUE(real_planner_available());
  FastDownwardOptions options = real_options();
  options.alias = "lama-first";
  const PlanResult r = FastDownwardPlanner(options).solve_text(pddl_data("move_domain.pddl"),
                                                               pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps.size(), 2u);
}

TEST_F(FastDownwardTest, RealPlannerProvesUnsolvable) {
  ASSERT_TRUE(real_planner_available());
  const PlanResult r =
      FastDownwardPlanner(real_options())
          .solve_text(pddl_data("move_domain.pddl"), pddl_data("move_unsolvable_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::Unsolvable) << describe(r);
  // The translator finds no relaxed plan but leaves the proof to the search.
  EXPECT_EQ(r.statistics.exit_code, 11);
  EXPECT_NE(r.message.find("unsolvable"), std::string::npos) << r.message;
  EXPECT_TRUE(r.steps.empty());
}

TEST_F(FastDownwardTest, RealPlannerRejectsAnUndefinedObject) {
  ASSERT_TRUE(real_planner_available());
  const PlanResult r = FastDownwardPlanner(real_options())
                           .solve_text(pddl_data("move_domain.pddl"),
                                       pddl_data("move_undefined_object_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 31);
  EXPECT_NE(r.message.find("Undefined object"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Got: zz"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("init block"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("INFO"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, RealPlannerRejectsASyntaxError) {
  ASSERT_TRUE(real_planner_available());
  const PlanResult r =
      FastDownwardPlanner(real_options())
          .solve_text(pddl_data("move_domain.pddl"), pddl_data("move_syntax_error_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_NE(r.message.find("Missing ')'"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, RealPlannerRejectsAnUndefinedTypeWithATraceback) {
  ASSERT_TRUE(real_planner_available());
  const PlanResult r =
      FastDownwardPlanner(real_options())
          .solve_text(pddl_data("move_domain.pddl"), pddl_data("move_undefined_type_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 30);
  // The traceback is reduced to its exception line.
  EXPECT_NE(r.message.find("KeyError: 'room'"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("File \""), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, RealPlannerSearchThatCannotHandleTheTaskIsAPlannerError) {
  ASSERT_TRUE(real_planner_available());
  const std::string domain = pddl_data("move_domain.pddl");
  const std::string problem = pddl_data("move_disjunctive_goal_problem.pddl");
  const PlanResult r = FastDownwardPlanner(real_options()).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 34);
  EXPECT_NE(r.message.find("does not support axioms"), std::string::npos) << r.message;

  FastDownwardOptions blind = real_options();
  blind.search = "astar(blind())";
  const PlanResult b = FastDownwardPlanner(blind).solve_text(domain, problem);
  ASSERT_EQ(b.status, PlanStatus::Solved) << describe(b);
  EXPECT_EQ(b.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}}));
}

TEST_F(FastDownwardTest, RealPlannerUnknownAliasIsAPlannerError) {
  ASSERT_TRUE(real_planner_available());
  FastDownwardOptions options = real_options();
  options.alias = "no-such-alias";
  const PlanResult r = FastDownwardPlanner(options).solve_text(pddl_data("move_domain.pddl"),
                                                               pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 36);
  EXPECT_NE(r.message.find("unknown alias: 'no-such-alias'"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("usage:"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, RealPlannerKeepsItsFiles) {
  ASSERT_TRUE(real_planner_available());
  ScratchDir scratch("keep-real");
  FastDownwardOptions options = real_options();
  options.keep_directory = scratch.path() / "kept";
  const std::string domain = pddl_data("move_domain.pddl");
  const PlanResult r =
      FastDownwardPlanner(options).solve_text(domain, pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  ASSERT_EQ(r.kept_directory, options.keep_directory);
  EXPECT_EQ(read_text(*options.keep_directory / "domain.pddl"), domain);
  EXPECT_EQ(read_text(*options.keep_directory / "sas_plan"),
            "(move a b)\n(move b c)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(read_text(*options.keep_directory / "planner.log"), r.log);
}

/// Processes other than this one whose environment holds `entry` ("NAME=value").
std::vector<pid_t> processes_with_environment(const std::string& entry) {
  std::vector<pid_t> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == ::getpid() || !process_running(pid)) continue;
    const std::string env = read_text(e.path() / "environ");
    std::size_t pos = 0;
    while (pos < env.size()) {
      const std::size_t end = env.find('\0', pos);
      if (env.compare(pos, (end == std::string::npos ? env.size() : end) - pos, entry) == 0) {
        found.push_back(pid);
        break;
      }
      if (end == std::string::npos) break;
      pos = end + 1;
    }
  }
  return found;
}

TEST_F(FastDownwardTest, RealPlannerTimeoutKillsDriverTranslatorAndSearch) {
  ASSERT_TRUE(real_planner_available());
  // 24 independent switches: blind A* has to look at about 2^24 states.
  std::string domain =
      "(define (domain switches)\n  (:predicates (on ?s))\n"
      "  (:action turn-on :parameters (?s) :precondition (and) :effect (on ?s)))\n";
  std::string objects;
  std::string goal;
  for (int i = 0; i < 24; ++i) {
    objects += " s" + std::to_string(i);
    goal += " (on s" + std::to_string(i) + ")";
  }
  const std::string problem = "(define (problem many) (:domain switches) (:objects" + objects +
                              ") (:init) (:goal (and" + goal + ")))\n";
  // Every process of the call inherits this marker.
  const std::string marker_value = "fd-timeout-" + std::to_string(::getpid());
  ScopedEnv marker("FOON_TEST_MARKER", marker_value.c_str());
  FastDownwardOptions options = driver_options();
  options.search = "astar(blind())";
  options.timeout_s = 1.5;
  const PlanResult r = FastDownwardPlanner(options).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_LT(r.wall_time_s, 6.0);
  EXPECT_NE(r.log.find("Running search"), std::string::npos) << r.log;  // it got that far
  EXPECT_EQ(processes_with_environment("FOON_TEST_MARKER=" + marker_value), std::vector<pid_t>{});
}

// ---- working directories that cannot be made -----------------------------------

TEST_F(FastDownwardTest, UnusableTmpdirIsAPlannerError) {
  ScopedEnv bad_tmp("TMPDIR", "/nonexistent/tmpdir");
  const PlanResult r = solve_fake("solved.sh");
  EXPECT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("/nonexistent/tmpdir"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("TMPDIR"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, KeepDirectoryThatCannotBeMadeThrowsIoError) {
  ScratchDir scratch("keep-bad");
  write_text(scratch.path() / "file", "not a directory");
  FastDownwardOptions options = driver_options();
  options.keep_directory = scratch.path() / "file" / "kept";
  EXPECT_THROW(solve_fake("solved.sh", options), foon::IoError);
  // The temporary directory is removed all the same (checked in TearDown).
}

// ---- fake drivers: outcomes ----------------------------------------------------

TEST_F(FastDownwardTest, FakeSolvedPlanIsReadLowerCaseWithStatistics) {
  ScratchDir scratch("args");
  const fs::path args_file = scratch.path() / "args";
  ScopedEnv args_env("FOON_FAKE_ARGS_FILE", args_file.c_str());
  const PlanResult r = solve_fake("solved.sh");
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"pick", {"egg", "table"}}, {"put", {"egg", "bowl"}}}));
  EXPECT_DOUBLE_EQ(r.cost, 7.0);
  EXPECT_EQ(r.statistics.expanded_states, 12);  // not "Expanded until last jump"
  EXPECT_EQ(r.statistics.evaluated_states, 20);
  EXPECT_EQ(r.statistics.generated_states, 30);
  EXPECT_DOUBLE_EQ(r.statistics.search_time_s.value_or(-1), 0.25);
  EXPECT_DOUBLE_EQ(r.statistics.total_time_s.value_or(-1), 0.5);
  EXPECT_EQ(r.statistics.exit_code, 0);
  // stdout and stderr both land in the log.
  EXPECT_NE(r.log.find("domain has 1 lines"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("a line on stderr"), std::string::npos) << r.log;
  // <driver> domain.pddl problem.pddl --search S
  EXPECT_EQ(read_text(args_file), "domain.pddl\nproblem.pddl\n--search\nastar(lmcut())\n");
}

TEST_F(FastDownwardTest, FakeArgumentsWithAnAliasHaveNoSearch) {
  ScratchDir scratch("alias");
  const fs::path args_file = scratch.path() / "args";
  ScopedEnv args_env("FOON_FAKE_ARGS_FILE", args_file.c_str());
  FastDownwardOptions options = driver_options();
  options.alias = "lama-first";
  options.search = "ignored()";
  ASSERT_EQ(solve_fake("solved.sh", options).status, PlanStatus::Solved);
  EXPECT_EQ(read_text(args_file), "--alias\nlama-first\ndomain.pddl\nproblem.pddl\n");
}

TEST_F(FastDownwardTest, FakePlanIsValidatedWhenAsked) {
  FastDownwardOptions options = driver_options();
  options.validate_plans = true;
  options.driver = fake_planner("solved.sh");
  // A real task: the fake's plan (pick egg table) is no plan of it.
  const PlanResult r = FastDownwardPlanner(options).solve_text(pddl_data("move_domain.pddl"),
                                                               pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("not valid (unknown-action)"), std::string::npos) << r.message;
  EXPECT_TRUE(r.steps.empty());
  // Text foon's parser rejects: the plan cannot be validated, which is said.
  const PlanResult u =
      FastDownwardPlanner(options).solve_text("(define (domain d))\n", "(define (problem p))\n");
  ASSERT_EQ(u.status, PlanStatus::PlannerError) << describe(u);
  EXPECT_NE(u.message.find("cannot be validated"), std::string::npos) << u.message;
  EXPECT_NE(u.message.find("problem.pddl:"), std::string::npos) << u.message;
  EXPECT_NE(u.message.find("validate_plans = false"), std::string::npos) << u.message;
}

// Plans were checked only on request, and validation was off in release
// builds: `foon plan --backend pddl` printed a plan naming actions the domain
// does not have and exited 0. Now validation is on by default in every build.
TEST_F(FastDownwardTest, PlansAreValidatedByDefault) {
  EXPECT_TRUE(FastDownwardOptions{}.validate_plans);
  EXPECT_TRUE(foon::kValidatePlansByDefault);
  FastDownwardOptions options;
  options.backend = FastDownwardOptions::Backend::Pddl;
  options.driver = fake_planner("solved.sh");
  const foon::pddl::Domain domain =
      foon::pddl::parse_domain(pddl_data("move_domain.pddl"), "domain.pddl");
  const foon::pddl::Problem problem =
      foon::pddl::parse_problem(pddl_data("move_problem.pddl"), domain, "problem.pddl");
  const PlanResult r = FastDownwardPlanner(options).solve(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("not valid (unknown-action)"), std::string::npos) << r.message;
  EXPECT_TRUE(r.steps.empty());
}

// Without validation the steps are still checked against the model: an
// action the domain lacks, a wrong number of arguments, an unknown object.
TEST_F(FastDownwardTest, UnvalidatedPlanMustStillNameTheDomainsActions) {
  FastDownwardOptions options = driver_options();
  options.driver = fake_planner("solved.sh");  // (pick egg table) (put egg bowl)
  auto model = [](const std::string& actions, const std::string& objects) {
    const foon::pddl::Domain d = foon::pddl::parse_domain(
        "(define (domain kitchen) (:predicates (on ?x ?y) (done))\n" + actions + ")\n",
        "domain.pddl");
    const foon::pddl::Problem p =
        foon::pddl::parse_problem("(define (problem k) (:domain kitchen) (:objects " + objects +
                                      ") (:init) (:goal (done)))\n",
                                  d, "problem.pddl");
    return std::make_pair(d, p);
  };
  const std::string pick2 =
      "(:action pick :parameters (?x ?y) :precondition (and) :effect (done))\n";
  const std::string put2 = "(:action put :parameters (?x ?y) :precondition (and) :effect (done))\n";
  struct Case {
    std::string actions, objects, expected;
  };
  const std::vector<Case> cases = {
      {put2, "egg table bowl", "step 1 (pick egg table) names no action of the domain"},
      {pick2 + "(:action put :parameters (?x) :precondition (and) :effect (done))\n",
       "egg table bowl", "step 2 (put egg bowl) has 2 arguments; action 'put' takes 1"},
      {pick2 + put2, "egg table", "step 2 (put egg bowl): 'bowl' is neither an object"},
  };
  for (const Case& c : cases) {
    const auto [domain, problem] = model(c.actions, c.objects);
    const PlanResult r = FastDownwardPlanner(options).solve(domain, problem);
    ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << r.message;
    EXPECT_TRUE(r.steps.empty());
  }
  const auto [domain, problem] = model(pick2 + put2, "egg table bowl");
  const PlanResult ok = FastDownwardPlanner(options).solve(domain, problem);
  EXPECT_EQ(ok.status, PlanStatus::Solved) << describe(ok);
}

TEST_F(FastDownwardTest, FakeAnytimeSearchTakesTheLastPlan) {
  const PlanResult r = solve_fake("anytime.sh");
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"c", {}}}));  // sas_plan.10, not sas_plan.2
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  EXPECT_EQ(r.statistics.expanded_states, 9);  // the last report
}

TEST_F(FastDownwardTest, FakeExitCodesMapToOutcomes) {
  struct Case {
    int code;
    PlanStatus status;
    const char* message_part;
  };
  const std::vector<Case> cases = {
      {0, PlanStatus::PlannerError, "no sas_plan"},
      {10, PlanStatus::Unsolvable, "translator proved"},
      {11, PlanStatus::Unsolvable, "search proved"},
      {12, PlanStatus::Unsolvable, "incomplete"},
      {13, PlanStatus::Unsolvable, "cost bound"},
      {20, PlanStatus::PlannerError, "translator out of memory"},
      {21, PlanStatus::PlannerError, "translator out of time"},
      {22, PlanStatus::PlannerError, "search out of memory"},
      {23, PlanStatus::PlannerError, "search out of time"},
      {24, PlanStatus::PlannerError, "out of memory and time"},
      {32, PlanStatus::PlannerError, "search critical error"},
      {35, PlanStatus::PlannerError, "driver critical error"},
      {36, PlanStatus::PlannerError, "driver input error"},
      {77, PlanStatus::PlannerError, "unexpected exit code 77"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("exit code " + std::to_string(c.code));
    const std::string code = std::to_string(c.code);
    ScopedEnv exit_env("FOON_FAKE_EXIT", code.c_str());
    ScopedEnv output_env("FOON_FAKE_OUTPUT", "some planner output");
    const PlanResult r = solve_fake("exit_with.sh");
    EXPECT_EQ(r.status, c.status) << describe(r);
    EXPECT_EQ(r.statistics.exit_code, c.code);
    EXPECT_NE(r.message.find(c.message_part), std::string::npos) << r.message;
    EXPECT_TRUE(r.steps.empty());
  }
}

TEST_F(FastDownwardTest, FakeCriticalErrorWithTranslatorErrorsIsInputRejected) {
  ScopedEnv exit_env("FOON_FAKE_EXIT", "30");
  ScopedEnv output_env("FOON_FAKE_OUTPUT", "Parsing...\nError: Could not parse domain file");
  const PlanResult r = solve_fake("exit_with.sh");
  EXPECT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_NE(r.message.find("Error: Could not parse domain file"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, FakeSearchErrorAfterTranslationIsAPlannerError) {
  ScopedEnv exit_env("FOON_FAKE_EXIT", "33");
  ScopedEnv output_env("FOON_FAKE_OUTPUT",
                       "translate exit code: 0\nINFO     Running search (release).\n"
                       "No feature defined for FunctionCallNode 'bogus'.\nUsage error occurred.\n"
                       "search exit code: 33");
  const PlanResult r = solve_fake("exit_with.sh");
  EXPECT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("search configuration"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Usage error occurred."), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, FakeComponentCrashReportedByTheDriver) {
  // The driver exits with a component's negative return code modulo 256.
  ScopedEnv exit_env("FOON_FAKE_EXIT", "245");
  ScopedEnv output_env("FOON_FAKE_OUTPUT", "translate exit code: 0\nsearch exit code: -11");
  const PlanResult r = solve_fake("exit_with.sh");
  EXPECT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("search crashed with signal 11"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, FakeInputErrorIsRejectedWithThePlannersLines) {
  const PlanResult r = solve_fake("input_error.sh");
  ASSERT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 31);
  EXPECT_NE(r.message.find("Undefined object"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Got: zz"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("translator command line"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("Driver aborting"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, FakeOutOfMemoryIsAPlannerError) {
  const PlanResult r = solve_fake("out_of_memory.sh");
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 22);
  EXPECT_NE(r.message.find("out of memory"), std::string::npos) << r.message;
  EXPECT_EQ(r.statistics.expanded_states, 123456);
}

TEST_F(FastDownwardTest, FakeCrashIsAPlannerErrorNamingTheSignal) {
  const PlanResult r = solve_fake("crash.sh");
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("crashed with signal " + std::to_string(SIGSEGV)), std::string::npos)
      << r.message;
  EXPECT_FALSE(r.statistics.exit_code.has_value());
  EXPECT_NE(r.log.find("about to crash"), std::string::npos);
}

// ---- fake drivers: timeouts and process clean-up -------------------------------

void expect_all_gone(const std::vector<pid_t>& pids) {
  for (pid_t pid : pids) EXPECT_FALSE(process_running(pid)) << "process " << pid << " survived";
}

TEST_F(FastDownwardTest, FakeTimeoutKillsTheWholeProcessGroup) {
  ScratchDir scratch("timeout");
  const fs::path pid_file = scratch.path() / "pids";
  ScopedEnv pid_env("FOON_FAKE_PID_FILE", pid_file.c_str());
  FastDownwardOptions options = driver_options();
  options.timeout_s = 1.0;
  const auto start = std::chrono::steady_clock::now();
  const PlanResult r = solve_fake("sleep_forever.sh", options);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_NE(r.message.find("time limit"), std::string::npos) << r.message;
  EXPECT_GE(r.wall_time_s, 1.0);
  EXPECT_LT(took, 5.0);
  EXPECT_NE(r.log.find("sleeping"), std::string::npos) << r.log;
  const std::vector<pid_t> pids = read_pids(pid_file);
  ASSERT_EQ(pids.size(), 2u) << read_text(pid_file);
  expect_all_gone(pids);
}

TEST_F(FastDownwardTest, FakeTimeoutEscalatesToSigkill) {
  ScratchDir scratch("sigkill");
  const fs::path pid_file = scratch.path() / "pids";
  ScopedEnv pid_env("FOON_FAKE_PID_FILE", pid_file.c_str());
  FastDownwardOptions options = driver_options();
  options.timeout_s = 0.5;
  const PlanResult r = solve_fake("ignore_term.sh", options);
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_LT(r.wall_time_s, 5.0);
  const std::vector<pid_t> pids = read_pids(pid_file);
  ASSERT_EQ(pids.size(), 2u) << read_text(pid_file);
  expect_all_gone(pids);
}

TEST_F(FastDownwardTest, FakeChildLeftBehindDoesNotDelayTheCallAndIsKilled) {
  ScratchDir scratch("leftover");
  const fs::path pid_file = scratch.path() / "pids";
  ScopedEnv pid_env("FOON_FAKE_PID_FILE", pid_file.c_str());
  const PlanResult r = solve_fake("leaves_child.sh");
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_LT(r.wall_time_s, 5.0);
  const std::vector<pid_t> pids = read_pids(pid_file);
  ASSERT_EQ(pids.size(), 1u);
  expect_all_gone(pids);
}

// ---- driver resolution ----------------------------------------------------------

TEST_F(FastDownwardTest, MissingDriverIsPlannerMissingWithInstallHelp) {
  FastDownwardOptions options = driver_options();
  options.driver = "/nonexistent/fast-downward.py";
  const PlanResult r = FastDownwardPlanner(options).solve_text("", "");
  ASSERT_EQ(r.status, PlanStatus::PlannerMissing) << describe(r);
  EXPECT_NE(r.message.find("/nonexistent/fast-downward.py"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("scripts/setup.sh"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("pip install up-fast-downward==1.0.0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("FOON_FAST_DOWNWARD"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, NonExecutableDriverIsPlannerMissing) {
  ScratchDir scratch("noexec");
  const fs::path driver = scratch.path() / "planner";
  write_text(driver, "#!/bin/sh\nexit 0\n");
  fs::permissions(driver, fs::perms::owner_read | fs::perms::owner_write);
  FastDownwardOptions options = driver_options();
  options.driver = driver;
  const PlanResult r = FastDownwardPlanner(options).solve_text("", "");
  ASSERT_EQ(r.status, PlanStatus::PlannerMissing) << describe(r);
  EXPECT_NE(r.message.find("not executable"), std::string::npos) << r.message;
}

TEST_F(FastDownwardTest, EnvironmentVariableOverridesTheBuiltInDriver) {
  const fs::path fake = fake_planner("solved.sh");
  {
    ScopedEnv env("FOON_FAST_DOWNWARD", fake.c_str());
    FastDownwardPlanner planner(driver_options());
    EXPECT_EQ(planner.resolved_driver(), fake);
    const PlanResult r = planner.solve_text("(define (domain d))", "(define (problem p))");
    EXPECT_EQ(r.status, PlanStatus::Solved) << describe(r);

    // FastDownwardOptions::driver comes first.
    FastDownwardOptions options = driver_options();
    options.driver = fake_planner("crash.sh");
    EXPECT_EQ(FastDownwardPlanner(options).resolved_driver(), options.driver);

    // The variable is read at each call, not at construction.
    ScopedEnv env2("FOON_FAST_DOWNWARD", "/nonexistent/driver");
    EXPECT_EQ(planner.resolved_driver(), fs::path("/nonexistent/driver"));
    const PlanResult m = planner.solve_text("", "");
    EXPECT_EQ(m.status, PlanStatus::PlannerMissing);
    EXPECT_NE(m.message.find("FOON_FAST_DOWNWARD"), std::string::npos) << m.message;
  }
  ScopedEnv unset("FOON_FAST_DOWNWARD", nullptr);
  EXPECT_EQ(FastDownwardPlanner().resolved_driver(), FastDownwardPlanner::built_in_driver());
  ScopedEnv empty("FOON_FAST_DOWNWARD", "");
  EXPECT_EQ(FastDownwardPlanner().resolved_driver(), FastDownwardPlanner::built_in_driver());
}

TEST_F(FastDownwardTest, RelativeDriverPathIsResolvedAgainstTheCallersDirectory) {
  const fs::path old = fs::current_path();
  fs::current_path(FOON_TEST_LAYER_DIR);
  FastDownwardOptions options = driver_options();
  options.driver = "fake_planners/solved.sh";
  const PlanResult r = FastDownwardPlanner(options).solve_text("(define (domain d))", "");
  fs::current_path(old);
  EXPECT_EQ(r.status, PlanStatus::Solved) << describe(r);
}

// A .py driver is run with the Python of the virtual environment it lives in.
TEST_F(FastDownwardTest, PythonDriverUsesItsVirtualEnvironment) {
  ScratchDir scratch("venv");
  const fs::path venv = scratch.path() / "venv";
  const fs::path pkg = venv / "lib" / "python3" / "site-packages" / "fd";
  fs::create_directories(pkg);
  fs::create_directories(venv / "bin");
  write_text(venv / "pyvenv.cfg", "home = /usr/bin\n");
  // bin/python: marks its use, then runs the system python3.
  write_text(venv / "bin" / "python", "#!/bin/sh\necho 'venv python used'\nexec python3 \"$@\"\n");
  fs::permissions(venv / "bin" / "python", fs::perms::owner_all);
  write_text(pkg / "fast-downward.py",
             "import sys\n"
             "print('driver args:', ' '.join(sys.argv[1:]))\n"
             "open('sas_plan', 'w').write('(Noop)\\n; cost = 0 (unit cost)\\n')\n");
  FastDownwardOptions options = driver_options();
  options.driver = pkg / "fast-downward.py";
  const PlanResult r = FastDownwardPlanner(options).solve_text("", "");
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_NE(r.log.find("venv python used"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("driver args: domain.pddl problem.pddl --search astar(lmcut())"),
            std::string::npos)
      << r.log;
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"noop", {}}}));
  EXPECT_DOUBLE_EQ(r.cost, 0.0);

  // Outside a virtual environment: python3 from PATH.
  const fs::path plain = scratch.path() / "plain" / "fast-downward.py";
  fs::create_directories(plain.parent_path());
  fs::copy_file(pkg / "fast-downward.py", plain);
  options.driver = plain;
  const PlanResult p = FastDownwardPlanner(options).solve_text("", "");
  ASSERT_EQ(p.status, PlanStatus::Solved) << describe(p);
  EXPECT_EQ(p.log.find("venv python used"), std::string::npos) << p.log;
}

// ---- kept directories and temporary files --------------------------------------

TEST_F(FastDownwardTest, KeepDirectoryKeepsTheCallsFiles) {
  ScratchDir scratch("keep");
  const fs::path keep = scratch.path() / "sub" / "kept";  // created when needed
  fs::create_directories(keep);
  write_text(keep / "sas_plan.5", "(stale)\n");  // from an earlier call: removed
  FastDownwardOptions options = driver_options();
  options.keep_directory = keep;
  const std::string domain = "(define (domain kept))\n";
  const std::string problem = "(define (problem kept-problem))\n";
  options.driver = fake_planner("solved.sh");
  const PlanResult r = FastDownwardPlanner(options).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  ASSERT_TRUE(r.kept_directory.has_value());
  EXPECT_EQ(*r.kept_directory, keep);
  EXPECT_EQ(read_text(keep / "domain.pddl"), domain);
  EXPECT_EQ(read_text(keep / "problem.pddl"), problem);
  EXPECT_NE(read_text(keep / "sas_plan").find("(PICK Egg Table)"), std::string::npos);
  EXPECT_EQ(read_text(keep / "planner.log"), r.log);
  EXPECT_FALSE(fs::exists(keep / "sas_plan.5"));
  // Nothing in TMPDIR either (checked in TearDown).
}

TEST_F(FastDownwardTest, KeepDirectoryIsCreated) {
  ScratchDir scratch("keep-new");
  FastDownwardOptions options = driver_options();
  options.keep_directory = scratch.path() / "a" / "b";
  const PlanResult r = solve_fake("input_error.sh", options);
  EXPECT_EQ(r.status, PlanStatus::InputRejected);
  EXPECT_TRUE(fs::exists(*options.keep_directory / "planner.log"));
  EXPECT_TRUE(fs::exists(*options.keep_directory / "domain.pddl"));
}

TEST_F(FastDownwardTest, NoTemporaryDirectoryRemainsAfterAnyOutcome) {
  const std::size_t before = entry_count(tmp_.path());
  ASSERT_EQ(before, 0u);
  for (const char* script : {"solved.sh", "anytime.sh", "crash.sh", "input_error.sh"}) {
    SCOPED_TRACE(script);
    solve_fake(script);
    EXPECT_EQ(entry_count(tmp_.path()), before);
  }
  FastDownwardOptions options = driver_options();
  options.timeout_s = 0.3;
  EXPECT_EQ(solve_fake("sleep_forever.sh", options).status, PlanStatus::Timeout);
  EXPECT_EQ(entry_count(tmp_.path()), before);
}

TEST_F(FastDownwardTest, ConcurrentCallsAreIndependent) {
  std::vector<PlanResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&results, i] {
      FastDownwardOptions options = driver_options();
      options.driver = fake_planner(i % 2 == 0 ? "solved.sh" : "anytime.sh");
      results[i] = FastDownwardPlanner(options).solve_text("(define (domain d))", "");
    });
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_EQ(results[i].status, PlanStatus::Solved) << describe(results[i]);
    EXPECT_EQ(results[i].steps.size(), i % 2 == 0 ? 2u : 1u);
  }
}

// ---- keep_files (FastDownwardOptions::keep_directory, `foon plan --keep`) ----------
// A file is replaced whole or not at all, also when the disk is full: a child
// process with a file-size limit (RLIMIT_FSIZE; writes past it fail with
// EFBIG, as writes to a full disk fail with ENOSPC).

TEST(KeepFiles, CopiesEveryFile) {
  ScratchDir scratch("keep-copies");
  const fs::path from = scratch.path() / "run";
  const fs::path keep = scratch.path() / "kept";
  fs::create_directories(from);
  write_text(from / "domain.pddl", "(define (domain d))\n");
  write_text(from / "sas_plan", "(a)\n; cost = 1 (unit cost)\n");
  foon::detail::keep_files(from, keep);
  EXPECT_EQ(read_text(keep / "domain.pddl"), "(define (domain d))\n");
  EXPECT_EQ(read_text(keep / "sas_plan"), "(a)\n; cost = 1 (unit cost)\n");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(keep)) {
    ++entries;
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(entries, 2u);
}

// The files were copied in place (fs::copy_file): a full disk left a
// truncated domain.pddl over the earlier, complete one.
TEST(KeepFiles, AFullDiskLeavesTheEarlierFileNotATruncatedOne) {
  constexpr rlim_t kFileSizeLimit = 4096;
  ScratchDir scratch("keep-full");
  const fs::path from = scratch.path() / "run";
  const fs::path keep = scratch.path() / "kept";
  fs::create_directories(from);
  fs::create_directories(keep);
  const std::string earlier = "(define (domain earlier))\n";
  write_text(keep / "domain.pddl", earlier);
  write_text(from / "domain.pddl",
             "(define (domain d)\n" + std::string(4 * kFileSizeLimit, ';') + "\n)\n");

  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails (EFBIG) instead of killing
    const rlimit limit{kFileSizeLimit, kFileSizeLimit};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(3);
    try {
      foon::detail::keep_files(from, keep);
      ::_exit(1);
    } catch (const foon::IoError&) {
      ::_exit(0);
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no IoError, 2: another exception, 3: setrlimit failed";
  const std::string kept = read_text(keep / "domain.pddl");
  EXPECT_TRUE(kept == earlier) << "domain.pddl is not the earlier copy: " << kept.size()
                               << " bytes";
  for (const auto& e : fs::directory_iterator(keep)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos)
        << "left behind: " << e.path();
  }
}

}  // namespace
