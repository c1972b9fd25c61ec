// Tests of FastDownwardPlanner's sas backend (foon's grounder and SAS writer,
// then the search binary `downward`): outcomes with the real search binary,
// aliases, kept files, timeouts, search-binary resolution, and, with a fake
// search binary (fake_planners/fake_downward.sh), what it is given, exit
// codes and plans that do not fit or do not validate.
//
// Every test runs with a private TMPDIR and checks that the planner left
// nothing in it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"

#include "planner_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using foon::FastDownwardOptions;
using foon::FastDownwardPlanner;
using foon::PlanResult;
using foon::PlanStatus;
using foon::pddl::PlanStep;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const fs::path kData = fs::path(FOON_TEST_DATA_DIR);

std::string pddl_data(const std::string& name) {
  const std::string text = read_text(kData / "pddl" / name);
  EXPECT_FALSE(text.empty()) << "missing test file " << name;
  return text;
}

struct Task {
  foon::pddl::Domain domain;
  foon::pddl::Problem problem;
};

Task load(const fs::path& domain, const fs::path& problem) {
  Task t;
  t.domain = foon::pddl::parse_domain_file(domain);
  t.problem = foon::pddl::parse_problem_file(problem, t.domain);
  return t;
}

Task move_task(const std::string& problem = "move_problem.pddl") {
  return load(kData / "pddl" / "move_domain.pddl", kData / "pddl" / problem);
}

Task equivalence_task(const std::string& domain, const std::string& problem) {
  return load(domain, kData / "planning" / "equivalence" / (problem + ".pddl"));
}

const fs::path kBlocksworld = kData / "pddl" / "parser" / "blocksworld_typed_domain.pddl";

fs::path fake_downward() {
  return fs::path(FOON_TEST_LAYER_DIR) / "fake_planners" / "fake_downward.sh";
}

using foon::test::ScopedEnv;

/// A fresh directory, removed with its contents at the end of the test.
class ScratchDir : public foon::test::ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) : foon::test::ScratchDir("sas-test", tag) {}
};

std::string describe(const PlanResult& r) {
  std::ostringstream out;
  out << "status " << foon::to_string(r.status) << ", exit code "
      << (r.statistics.exit_code ? std::to_string(*r.statistics.exit_code) : "none")
      << ", message: " << r.message << "\n---- log ----\n"
      << r.log;
  return out.str();
}

FastDownwardOptions sas_options() {
  FastDownwardOptions options;
  options.backend = FastDownwardOptions::Backend::Sas;
  options.validate_plans = true;
  options.timeout_s = 120;
  return options;
}

::testing::AssertionResult search_binary_available() {
  const fs::path binary = FastDownwardPlanner(sas_options()).resolved_search_binary();
  std::error_code ec;
  if (!binary.empty() && fs::is_regular_file(binary, ec)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "Fast Downward's search binary is needed by this test but was not found (resolved: '"
         << binary.string() << "'). Run scripts/setup.sh and reconfigure, or set FOON_DOWNWARD.";
}

/// Processes other than this one whose environment holds `entry` ("NAME=value").
std::vector<pid_t> processes_with_environment(const std::string& entry) {
  std::vector<pid_t> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == ::getpid()) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos || close + 2 >= line.size() || line[close + 2] == 'Z') continue;
    const std::string env = read_text(e.path() / "environ");
    if (env.find(entry + '\0') != std::string::npos || env.find(entry) == 0) found.push_back(pid);
  }
  return found;
}

/// Of processes_with_environment(entry), the process-group leaders (a
/// search the planner started, not what that search started itself).
std::vector<pid_t> group_leaders_with_environment(const std::string& entry) {
  std::vector<pid_t> leaders;
  for (pid_t pid : processes_with_environment(entry)) {
    std::string line;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(line.substr(close + 1));
    char state = '?';
    long ppid = 0;
    long pgrp = 0;
    if (fields >> state >> ppid >> pgrp && pgrp == static_cast<long>(pid)) leaders.push_back(pid);
  }
  return leaders;
}

class SasBackendTest : public ::testing::Test {
 protected:
  SasBackendTest() : tmp_("tmpdir"), tmpdir_env_("TMPDIR", tmp_.path().c_str()) {}

  void TearDown() override {
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(tmp_.path())) left.push_back(e.path().string());
    EXPECT_TRUE(left.empty()) << "the planner left " << left.size() << " entries in TMPDIR, e.g. "
                              << (left.empty() ? "" : left.front());
  }

  /// The move task with the fake search binary.
  static PlanResult solve_fake(FastDownwardOptions options = sas_options()) {
    options.search_binary = fake_downward();
    const Task t = move_task();
    return FastDownwardPlanner(options).solve(t.domain, t.problem);
  }

  ScratchDir tmp_;
  ScopedEnv tmpdir_env_;
};

// ---- the search started ahead -------------------------------------------------------

TEST_F(SasBackendTest, TheSearchStartedAheadDoesTheNextCallInTheSameEnvironmentOnly) {
  ScratchDir scratch("ahead");
  const std::string marker_value = "sas-ahead-" + std::to_string(::getpid());
  const std::string marker_entry = "FOON_TEST_MARKER=" + marker_value;
  ScopedEnv marker("FOON_TEST_MARKER", marker_value.c_str());
  ScopedEnv stdin_env("FOON_FAKE_STDIN_DIR", scratch.path().c_str());  // it waits for its task
  ScopedEnv plan_env("FOON_FAKE_PLAN", "(move a b)\n(move b c)\n; cost = 2 (unit cost)");
  ScopedEnv pid_env("FOON_FAKE_PRINT_PID", "1");
  FastDownwardOptions options = sas_options();
  options.search_binary = fake_downward();
  options.start_search_ahead = true;
  const Task t = move_task();
  {
    FastDownwardPlanner planner(options);
    const PlanResult first = planner.solve(t.domain, t.problem);
    ASSERT_EQ(first.status, PlanStatus::Solved) << describe(first);
    const std::vector<pid_t> waiting = group_leaders_with_environment(marker_entry);
    ASSERT_EQ(waiting.size(), 1u) << "one search waits for the next call";

    const PlanResult second = planner.solve(t.domain, t.problem);
    ASSERT_EQ(second.status, PlanStatus::Solved) << describe(second);
    EXPECT_NE(second.log.find("fake pid " + std::to_string(waiting.front()) + "\n"),
              std::string::npos)
        << "the search started ahead did not do the call: " << second.log;
    EXPECT_EQ(read_text(scratch.path() / ("stdin." + std::to_string(waiting.front()))),
              foon::pddl::write_sas(foon::pddl::ground(t.domain, t.problem)));
    const std::vector<pid_t> waiting_again = group_leaders_with_environment(marker_entry);
    ASSERT_EQ(waiting_again.size(), 1u);

    // A search started in another environment does not do a call.
    ScopedEnv changed("FOON_FAKE_OUTPUT", "the environment changed");
    const PlanResult third = planner.solve(t.domain, t.problem);
    ASSERT_EQ(third.status, PlanStatus::Solved) << describe(third);
    EXPECT_NE(third.log.find("the environment changed"), std::string::npos) << third.log;
    EXPECT_EQ(third.log.find("fake pid " + std::to_string(waiting_again.front()) + "\n"),
              std::string::npos)
        << third.log;
  }
  EXPECT_EQ(processes_with_environment(marker_entry), std::vector<pid_t>{})
      << "the planner's destructor leaves no search waiting";
}

TEST_F(SasBackendTest, NoSearchIsStartedAheadAfterOneThatFailedOrWhenOff) {
  ScratchDir scratch("ahead-off");
  const std::string marker_value = "sas-ahead-off-" + std::to_string(::getpid());
  const std::string marker_entry = "FOON_TEST_MARKER=" + marker_value;
  ScopedEnv marker("FOON_TEST_MARKER", marker_value.c_str());
  ScopedEnv stdin_env("FOON_FAKE_STDIN_FILE", (scratch.path() / "stdin").c_str());
  ScopedEnv plan_env("FOON_FAKE_PLAN", "(move a b)\n(move b c)\n; cost = 2 (unit cost)");
  FastDownwardOptions options = sas_options();
  options.search_binary = fake_downward();
  const Task t = move_task();
  {
    FastDownwardPlanner off(options);
    ASSERT_EQ(off.solve(t.domain, t.problem).status, PlanStatus::Solved);
    EXPECT_EQ(processes_with_environment(marker_entry), std::vector<pid_t>{});
  }
  options.start_search_ahead = true;
  ScopedEnv crash("FOON_FAKE_EXIT", "32");
  FastDownwardPlanner planner(options);
  ASSERT_EQ(planner.solve(t.domain, t.problem).status, PlanStatus::PlannerError);
  EXPECT_EQ(processes_with_environment(marker_entry), std::vector<pid_t>{});
}

TEST_F(SasBackendTest, PlansAndKeptFilesAreTheSameWithTheSearchStartedAhead) {
  ASSERT_TRUE(search_binary_available());
  ScratchDir scratch("ahead-real");
  const fs::path gripper = kData / "pddl" / "parser" / "gripper_domain.pddl";
  const std::vector<Task> tasks = {
      equivalence_task(kBlocksworld.string(), "blocksworld_sussman"),
      equivalence_task(gripper.string(), "gripper_2"),
      equivalence_task(kBlocksworld.string(), "blocksworld_reverse5"),
      equivalence_task(gripper.string(), "gripper_one_hand_unsolvable"),
      equivalence_task(kBlocksworld.string(), "blocksworld_mixed6")};
  FastDownwardOptions ahead_options = sas_options();
  ahead_options.start_search_ahead = true;
  ahead_options.keep_directory = scratch.path() / "kept";
  FastDownwardPlanner ahead(ahead_options);
  for (const Task& t : tasks) {
    const PlanResult alone = FastDownwardPlanner(sas_options()).solve(t.domain, t.problem);
    const PlanResult r = ahead.solve(t.domain, t.problem);
    EXPECT_EQ(r.status, alone.status) << describe(r);
    EXPECT_EQ(r.steps, alone.steps);
    EXPECT_TRUE(fs::exists(scratch.path() / "kept" / "output.sas"));
    EXPECT_TRUE(fs::exists(scratch.path() / "kept" / "planner.log"));
  }
}

// ---- the real search binary ---------------------------------------------------------

TEST_F(SasBackendTest, Solves) {
  ASSERT_TRUE(search_binary_available());
  const Task t = move_task();
  const PlanResult r = FastDownwardPlanner(sas_options()).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}, {"move", {"b", "c"}}}));
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_EQ(r.statistics.exit_code, 0);
  EXPECT_EQ(r.statistics.expanded_states, 3);
  EXPECT_TRUE(r.statistics.search_time_s.has_value());
  ASSERT_TRUE(r.statistics.translate_time_s.has_value());
  EXPECT_GT(*r.statistics.translate_time_s, 0.0);
  EXPECT_LT(*r.statistics.translate_time_s, r.wall_time_s);
  EXPECT_EQ(r.statistics.ground_atoms, 3);    // (at a) (at b) (at c)
  EXPECT_EQ(r.statistics.ground_actions, 2);  // (move a b) (move b c)
  EXPECT_NE(r.log.find("Solution found"), std::string::npos);
  EXPECT_FALSE(r.kept_directory.has_value());
}

TEST_F(SasBackendTest, SolvesText) {
  ASSERT_TRUE(search_binary_available());
  const PlanResult r =
      FastDownwardPlanner(sas_options())
          .solve_text(pddl_data("move_domain.pddl"), pddl_data("move_problem.pddl"));
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps.size(), 2u);
}

TEST_F(SasBackendTest, TextTheParserRejectsIsInputRejectedWithFileLineColumn) {
  ASSERT_TRUE(search_binary_available());
  FastDownwardPlanner planner(sas_options());
  const PlanResult syntax = planner.solve_text(pddl_data("move_domain.pddl"),
                                               pddl_data("move_syntax_error_problem.pddl"));
  ASSERT_EQ(syntax.status, PlanStatus::InputRejected) << describe(syntax);
  EXPECT_NE(syntax.message.find("foon's PDDL parser rejected the input: problem.pddl:"),
            std::string::npos)
      << syntax.message;
  const PlanResult object = planner.solve_text(pddl_data("move_domain.pddl"),
                                               pddl_data("move_undefined_object_problem.pddl"));
  ASSERT_EQ(object.status, PlanStatus::InputRejected) << describe(object);
  EXPECT_NE(object.message.find("undefined object 'zz'"), std::string::npos) << object.message;
  EXPECT_FALSE(object.statistics.exit_code.has_value());  // nothing was run
}

TEST_F(SasBackendTest, ModelTheGrounderRejectsIsInputRejected) {
  ASSERT_TRUE(search_binary_available());
  Task t = move_task();
  t.domain.actions[0].precondition = foon::pddl::Condition::make_atom({"nowhere", {"?a"}});
  const PlanResult r = FastDownwardPlanner(sas_options()).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::InputRejected) << describe(r);
  EXPECT_EQ(r.message,
            "foon's grounder rejected the task: action 'move': undefined predicate 'nowhere'");
}

// A task over a documented limit is the user's input being too large (exit 2
// in the tools), not the planner rejecting foon's PDDL (exit 3).
TEST_F(SasBackendTest, TaskOverAGrounderLimitIsTaskTooLargeNamingTheLimit) {
  ASSERT_TRUE(search_binary_available());
  const Task t = move_task();
  FastDownwardOptions options = sas_options();
  options.grounder.max_ground_atoms = 1;
  const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::TaskTooLarge) << describe(r);
  EXPECT_NE(r.message.find("the task is too large for foon's grounder"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("GrounderOptions::max_ground_atoms"), std::string::npos) << r.message;
  EXPECT_FALSE(r.statistics.exit_code.has_value());  // nothing was run
}

TEST_F(SasBackendTest, UnsolvableProvedByTheGrounderThePairCheckOrTheSearch) {
  ASSERT_TRUE(search_binary_available());
  FastDownwardPlanner planner(sas_options());
  const Task painted = move_task("move_unsolvable_problem.pddl");
  const PlanResult g = planner.solve(painted.domain, painted.problem);
  ASSERT_EQ(g.status, PlanStatus::Unsolvable) << describe(g);
  EXPECT_NE(g.message.find("foon's grounder proved the task unsolvable"), std::string::npos)
      << g.message;
  EXPECT_FALSE(g.statistics.exit_code.has_value());  // no search needed
  EXPECT_TRUE(g.steps.empty());

  // (on a b) and (on b a): relaxed-reachable, but never together.
  const Task cycle = equivalence_task(kBlocksworld, "blocksworld_cycle_unsolvable");
  const PlanResult p = planner.solve(cycle.domain, cycle.problem);
  ASSERT_EQ(p.status, PlanStatus::Unsolvable) << describe(p);
  EXPECT_NE(p.message.find("foon's pair-reachability check proved the task unsolvable: the goal "
                           "atoms (on a b) and (on b a) never hold together"),
            std::string::npos)
      << p.message;
  EXPECT_FALSE(p.statistics.exit_code.has_value());  // no search needed

  FastDownwardOptions unchecked = sas_options();
  unchecked.pair_check.max_atoms = 0;
  const PlanResult s = FastDownwardPlanner(unchecked).solve(cycle.domain, cycle.problem);
  ASSERT_EQ(s.status, PlanStatus::Unsolvable) << describe(s);
  EXPECT_EQ(s.statistics.exit_code, 11);
  EXPECT_NE(s.message.find("search proved"), std::string::npos) << s.message;
}

TEST_F(SasBackendTest, LmcutSolvesADisjunctiveGoalThatThePddlBackendCannot) {
  ASSERT_TRUE(search_binary_available());
  const Task t = move_task("move_disjunctive_goal_problem.pddl");
  const PlanResult r = FastDownwardPlanner(sas_options()).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  // (at b) after one step; the goal action is no PDDL step.
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}}));
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
}

TEST_F(SasBackendTest, AliasesBecomeSearchArguments) {
  ASSERT_TRUE(search_binary_available());
  const Task t = equivalence_task(kBlocksworld, "blocksworld_sussman");
  for (const char* alias : {"lama-first", "seq-opt-lmcut", "seq-opt-bjolp", "lama"}) {
    SCOPED_TRACE(alias);
    FastDownwardOptions options = sas_options();
    options.alias = alias;
    options.search = "ignored()";
    if (std::string(alias) == "lama") options.timeout_s = 5;  // anytime: runs until its time is up
    const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
    if (std::string(alias) == "lama") {
      // Iterated search: each better plan is written; the last one is taken
      // (a timeout with plans is still a timeout).
      EXPECT_TRUE(r.status == PlanStatus::Solved || r.status == PlanStatus::Timeout) << describe(r);
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
    EXPECT_GE(r.steps.size(), 6u);
  }
}

TEST_F(SasBackendTest, PortfolioAndUnknownAliasesArePlannerErrors) {
  ASSERT_TRUE(search_binary_available());
  const Task t = move_task();
  FastDownwardOptions options = sas_options();
  options.alias = "seq-opt-fdss-1";
  const PlanResult p = FastDownwardPlanner(options).solve(t.domain, t.problem);
  ASSERT_EQ(p.status, PlanStatus::PlannerError) << describe(p);
  EXPECT_NE(p.message.find("is a portfolio"), std::string::npos) << p.message;
  EXPECT_NE(p.message.find("--backend pddl"), std::string::npos) << p.message;
  options.alias = "no-such-alias";
  const PlanResult u = FastDownwardPlanner(options).solve(t.domain, t.problem);
  ASSERT_EQ(u.status, PlanStatus::PlannerError) << describe(u);
  EXPECT_NE(u.message.find("unknown alias: 'no-such-alias'"), std::string::npos) << u.message;
  EXPECT_NE(u.message.find("lama-first"), std::string::npos) << u.message;
}

TEST_F(SasBackendTest, BadSearchStringIsAPlannerError) {
  ASSERT_TRUE(search_binary_available());
  FastDownwardOptions options = sas_options();
  options.search = "astar(bogus())";
  const Task t = move_task();
  const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_EQ(r.statistics.exit_code, 33);
  EXPECT_NE(r.message.find("check the search configuration"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("bogus"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("[t="), std::string::npos) << r.message;
}

TEST_F(SasBackendTest, KeepsItsFilesWithAPddlPlan) {
  ASSERT_TRUE(search_binary_available());
  ScratchDir scratch("keep");
  const fs::path keep = scratch.path() / "kept";
  fs::create_directories(keep);
  std::ofstream(keep / "sas_plan.3") << "(stale)\n";
  FastDownwardOptions options = sas_options();
  options.keep_directory = keep;
  const std::string domain = pddl_data("move_domain.pddl");
  const std::string problem = pddl_data("move_disjunctive_goal_problem.pddl");
  const PlanResult r = FastDownwardPlanner(options).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  ASSERT_EQ(r.kept_directory, keep);
  EXPECT_EQ(read_text(keep / "domain.pddl"), domain);
  EXPECT_EQ(read_text(keep / "problem.pddl"), problem);
  EXPECT_EQ(read_text(keep / "planner.log"), r.log);
  EXPECT_FALSE(fs::exists(keep / "sas_plan.3"));
  // The goal action is dropped from the kept plan: it is a plan of the PDDL task.
  EXPECT_EQ(read_text(keep / "sas_plan"), "(move a b)\n; cost = 1 (unit cost)\n");
  const Task t = move_task("move_disjunctive_goal_problem.pddl");
  EXPECT_EQ(read_text(keep / "output.sas"),
            foon::pddl::write_sas(foon::pddl::ground(t.domain, t.problem)));
}

/// 24 independent switches to turn on: blind A* has to look at about 2^24 states.
std::pair<std::string, std::string> switches_task() {
  const std::string domain =
      "(define (domain switches)\n  (:predicates (on ?s))\n"
      "  (:action turn-on :parameters (?s) :precondition (and) :effect (on ?s)))\n";
  std::string objects, goal;
  for (int i = 0; i < 24; ++i) {
    objects += " s" + std::to_string(i);
    goal += " (on s" + std::to_string(i) + ")";
  }
  const std::string problem = "(define (problem many) (:domain switches) (:objects" + objects +
                              ") (:init) (:goal (and" + goal + ")))\n";
  return {domain, problem};
}

TEST_F(SasBackendTest, TimeoutKillsTheSearch) {
  ASSERT_TRUE(search_binary_available());
  const auto [domain, problem] = switches_task();
  const std::string marker_value = "sas-timeout-" + std::to_string(::getpid());
  ScopedEnv marker("FOON_TEST_MARKER", marker_value.c_str());
  FastDownwardOptions options = sas_options();
  options.search = "astar(blind())";
  options.timeout_s = 1.0;
  const PlanResult r = FastDownwardPlanner(options).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_GE(r.wall_time_s, 1.0);
  EXPECT_LT(r.wall_time_s, 5.0);
  EXPECT_NE(r.message.find("time limit of 1 s"), std::string::npos) << r.message;
  EXPECT_EQ(processes_with_environment("FOON_TEST_MARKER=" + marker_value), std::vector<pid_t>{});
}

TEST_F(SasBackendTest, GroundingCountsTowardsTheTimeLimit) {
  ASSERT_TRUE(search_binary_available());
  // 24 million bindings to look at (5 parameters, 30 objects), none applicable.
  std::string objects, init;
  for (int i = 0; i < 30; ++i) {
    objects += " o" + std::to_string(i);
    init += " (blocked o" + std::to_string(i) + ")";
  }
  const std::string domain =
      "(define (domain slow) (:requirements :strips :negative-preconditions) (:predicates (blocked "
      "?a) "
      "(p ?a ?b ?c ?d ?e)) (:action a :parameters (?a ?b ?c ?d ?e) :precondition (not (blocked "
      "?e)) "
      ":effect (p ?a ?b ?c ?d ?e)))";
  const std::string problem = "(define (problem x) (:domain slow) (:objects" + objects +
                              ") (:init" + init + ") (:goal (p o1 o2 o3 o4 o5)))";
  FastDownwardOptions options = sas_options();
  options.timeout_s = 0.05;
  const PlanResult r = FastDownwardPlanner(options).solve_text(domain, problem);
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_NE(r.message.find("foon's grounder did not finish within the time limit of 0.05 s"),
            std::string::npos)
      << r.message;
  EXPECT_LT(r.wall_time_s, 2.0);
}

TEST_F(SasBackendTest, SolveWithinAShorterLimitStopsTheSearchAtIt) {
  ASSERT_TRUE(search_binary_available());
  const auto [domain_text, problem_text] = switches_task();
  const foon::pddl::Domain domain = foon::pddl::parse_domain(domain_text, "domain.pddl");
  const foon::pddl::Problem problem =
      foon::pddl::parse_problem(problem_text, domain, "problem.pddl");
  FastDownwardOptions options = sas_options();
  options.search = "astar(blind())";
  options.timeout_s = 120.0;
  FastDownwardPlanner planner(options);
  const PlanResult r = planner.solve_within(domain, problem, 1.0);
  ASSERT_EQ(r.status, PlanStatus::Timeout) << describe(r);
  EXPECT_NE(r.message.find("time limit of 1 s"), std::string::npos) << r.message;
  // A longer limit than the planner's own: the planner's applies.
  options.timeout_s = 1.0;
  const PlanResult own = FastDownwardPlanner(options).solve_within(domain, problem, 1000.0);
  ASSERT_EQ(own.status, PlanStatus::Timeout) << describe(own);
  EXPECT_NE(own.message.find("time limit of 1 s"), std::string::npos) << own.message;
  // A limit that is not a positive number of seconds is misuse.
  EXPECT_THROW(planner.solve_within(domain, problem, 0.0), foon::Error);
  EXPECT_THROW(planner.solve_within(domain, problem, -1.0), foon::Error);
  EXPECT_THROW(planner.solve_within(domain, problem, std::nan("")), foon::Error);
}

/// One hand that must hold a cup and a spoon at once: relaxed-reachable, unsolvable.
Task two_items_in_one_hand() {
  const std::string domain =
      "(define (domain one-hand) (:requirements :strips)"
      " (:predicates (hand-empty) (holding ?x) (on-table ?x))"
      " (:action pick :parameters (?x) :precondition (and (hand-empty) (on-table ?x))"
      "  :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))"
      " (:action put :parameters (?x) :precondition (holding ?x)"
      "  :effect (and (on-table ?x) (hand-empty) (not (holding ?x)))))";
  const std::string problem =
      "(define (problem p) (:domain one-hand) (:objects cup spoon)"
      " (:init (hand-empty) (on-table cup) (on-table spoon))"
      " (:goal (and (holding cup) (holding spoon))))";
  Task t;
  t.domain = foon::pddl::parse_domain(domain, "domain.pddl");
  t.problem = foon::pddl::parse_problem(problem, t.domain, "problem.pddl");
  return t;
}

TEST_F(SasBackendTest, PairCheckProvesUnsolvableWithoutRunningTheSearch) {
  ScratchDir scratch("pairs");
  const fs::path args = scratch.path() / "args";
  ScopedEnv args_env("FOON_FAKE_ARGS_FILE", args.c_str());
  const Task t = two_items_in_one_hand();
  ASSERT_TRUE(foon::pddl::ground(t.domain, t.problem).solvable);
  FastDownwardOptions options = sas_options();
  options.search_binary = fake_downward();
  const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
  ASSERT_EQ(r.status, PlanStatus::Unsolvable) << describe(r);
  EXPECT_EQ(
      r.message,
      "foon's pair-reachability check proved the task unsolvable: the goal atoms (holding "
      "cup) and (holding spoon) never hold together (pairs of atoms reachable together, h^2)");
  EXPECT_FALSE(r.statistics.exit_code.has_value());
  EXPECT_FALSE(fs::exists(args)) << "the search ran";

  // With the check turned off the search is run (the fake says: no plan).
  options.pair_check.max_atoms = 0;
  ScopedEnv exit_env("FOON_FAKE_EXIT", "12");
  const PlanResult searched = FastDownwardPlanner(options).solve(t.domain, t.problem);
  EXPECT_EQ(searched.status, PlanStatus::Unsolvable) << describe(searched);
  EXPECT_TRUE(fs::exists(args));
  EXPECT_EQ(searched.message.find("pair-reachability"), std::string::npos) << searched.message;
}

TEST_F(SasBackendTest, ConcurrentCallsAreIndependent) {
  ASSERT_TRUE(search_binary_available());
  const Task bw = equivalence_task(kBlocksworld, "blocksworld_sussman");
  const Task mv = move_task();
  std::vector<PlanResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&, i] {
      const Task& t = i % 2 == 0 ? bw : mv;
      results[i] = FastDownwardPlanner(sas_options()).solve(t.domain, t.problem);
    });
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_EQ(results[i].status, PlanStatus::Solved) << describe(results[i]);
    EXPECT_EQ(results[i].steps.size(), i % 2 == 0 ? 6u : 2u);
  }
}

// ---- where the search binary is --------------------------------------------------------

TEST_F(SasBackendTest, SearchBinaryResolution) {
  const fs::path fake = fake_downward();
  EXPECT_EQ(FastDownwardPlanner::search_binary_for_driver("/x/downward/fast-downward.py"),
            fs::path("/x/downward/builds/release/bin/downward"));
  EXPECT_TRUE(FastDownwardPlanner::search_binary_for_driver("").empty());
  {
    ScopedEnv unset("FOON_DOWNWARD", nullptr);
    ScopedEnv unset_driver("FOON_FAST_DOWNWARD", nullptr);
    EXPECT_EQ(
        FastDownwardPlanner().resolved_search_binary(),
        FastDownwardPlanner::search_binary_for_driver(FastDownwardPlanner::built_in_driver()));
    // Next to FOON_FAST_DOWNWARD's driver.
    ScopedEnv driver_env("FOON_FAST_DOWNWARD", "/opt/fd/fast-downward.py");
    EXPECT_EQ(FastDownwardPlanner().resolved_search_binary(),
              fs::path("/opt/fd/builds/release/bin/downward"));
  }
  ScopedEnv env("FOON_DOWNWARD", fake.c_str());
  // FOON_DOWNWARD comes before the driver found in the environment ...
  ScopedEnv driver_env("FOON_FAST_DOWNWARD", "/opt/fd/fast-downward.py");
  EXPECT_EQ(FastDownwardPlanner().resolved_search_binary(), fake);
  // ... but after a driver given in the options and the option itself.
  FastDownwardOptions options;
  options.driver = "/elsewhere/fast-downward.py";
  EXPECT_EQ(FastDownwardPlanner(options).resolved_search_binary(),
            fs::path("/elsewhere/builds/release/bin/downward"));
  options.search_binary = "/my/downward";
  EXPECT_EQ(FastDownwardPlanner(options).resolved_search_binary(), fs::path("/my/downward"));
  // Read at each call.
  FastDownwardPlanner planner;
  ScopedEnv env2("FOON_DOWNWARD", "/nonexistent/downward");
  EXPECT_EQ(planner.resolved_search_binary(), fs::path("/nonexistent/downward"));
}

TEST_F(SasBackendTest, MissingSearchBinaryIsPlannerMissingWithHelp) {
  const Task t = move_task();
  {
    FastDownwardOptions options = sas_options();
    options.search_binary = "/nonexistent/downward";
    const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
    ASSERT_EQ(r.status, PlanStatus::PlannerMissing) << describe(r);
    EXPECT_NE(r.message.find(
                  "'/nonexistent/downward' (FastDownwardOptions::search_binary) does not exist"),
              std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("FOON_DOWNWARD"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("pip install up-fast-downward==1.0.0"), std::string::npos)
        << r.message;
  }
  {
    // A driver without the search binary next to it.
    FastDownwardOptions options = sas_options();
    options.driver = "/nonexistent/fast-downward.py";
    const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
    ASSERT_EQ(r.status, PlanStatus::PlannerMissing) << describe(r);
    EXPECT_NE(r.message.find("/nonexistent/builds/release/bin/downward"), std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("next to the driver given in FastDownwardOptions::driver"),
              std::string::npos)
        << r.message;
  }
  {
    ScratchDir scratch("noexec");
    const fs::path binary = scratch.path() / "downward";
    std::ofstream(binary) << "#!/bin/sh\nexit 0\n";
    fs::permissions(binary, fs::perms::owner_read | fs::perms::owner_write);
    FastDownwardOptions options = sas_options();
    options.search_binary = binary;
    const PlanResult r = FastDownwardPlanner(options).solve(t.domain, t.problem);
    ASSERT_EQ(r.status, PlanStatus::PlannerMissing) << describe(r);
    EXPECT_NE(r.message.find("not executable"), std::string::npos) << r.message;
  }
}

// ---- a fake search binary ---------------------------------------------------------------

TEST_F(SasBackendTest, FakeGetsTheTaskOnStdinAndTheSearchArguments) {
  ScratchDir scratch("args");
  const fs::path args = scratch.path() / "args";
  const fs::path stdin_copy = scratch.path() / "stdin";
  ScopedEnv args_env("FOON_FAKE_ARGS_FILE", args.c_str());
  ScopedEnv stdin_env("FOON_FAKE_STDIN_FILE", stdin_copy.c_str());
  ScopedEnv plan_env("FOON_FAKE_PLAN", "(move a b)\n(move b c)\n; cost = 2 (unit cost)");
  const PlanResult r = solve_fake();
  ASSERT_EQ(r.status, PlanStatus::Solved) << describe(r);
  EXPECT_EQ(r.steps, (std::vector<PlanStep>{{"move", {"a", "b"}}, {"move", {"b", "c"}}}));
  EXPECT_EQ(read_text(args), "--search\nastar(lmcut())\n--internal-plan-file\nsas_plan\n");
  const Task t = move_task();
  EXPECT_EQ(read_text(stdin_copy), foon::pddl::write_sas(foon::pddl::ground(t.domain, t.problem)));

  FastDownwardOptions alias = sas_options();
  alias.alias = "seq-opt-lmcut";
  alias.search = "ignored()";
  ASSERT_EQ(solve_fake(alias).status, PlanStatus::Solved);
  EXPECT_EQ(read_text(args), "--search\nastar(lmcut())\n--internal-plan-file\nsas_plan\n");
}

TEST_F(SasBackendTest, FakeInvalidPlanIsAPlannerErrorWhenValidated) {
  // (move b c) first: the robot is at a.
  ScopedEnv plan_env("FOON_FAKE_PLAN", "(move b c)\n(move a b)\n; cost = 2 (unit cost)");
  const PlanResult r = solve_fake();
  ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("not valid (precondition-failed)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step 1 (move b c)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("(at b)"), std::string::npos) << r.message;
  EXPECT_TRUE(r.steps.empty());

  FastDownwardOptions unchecked = sas_options();
  unchecked.validate_plans = false;
  const PlanResult u = solve_fake(unchecked);
  ASSERT_EQ(u.status, PlanStatus::Solved) << describe(u);
  EXPECT_EQ(u.steps.size(), 2u);
}

TEST_F(SasBackendTest, FakePlanWithAStepThatIsNoOperatorIsAPlannerError) {
  FastDownwardOptions unchecked = sas_options();
  unchecked.validate_plans = false;
  {
    ScopedEnv plan_env("FOON_FAKE_PLAN", "(move a b)\n(move c a)\n; cost = 2 (unit cost)");
    const PlanResult r = solve_fake(unchecked);
    ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
    EXPECT_NE(r.message.find("sas_plan: step 2 (move c a) is no operator of the task"),
              std::string::npos)
        << r.message;
  }
  {
    ScopedEnv plan_env("FOON_FAKE_PLAN", "(@reach-goal)\n(move a b)");
    const PlanResult r = solve_fake(unchecked);
    ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
    EXPECT_NE(r.message.find("goal action is step 1 of 2"), std::string::npos) << r.message;
  }
  {
    ScopedEnv plan_env("FOON_FAKE_PLAN", "(move a b) junk");
    const PlanResult r = solve_fake(unchecked);
    ASSERT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
    EXPECT_NE(r.message.find("cannot be read: sas_plan:1:"), std::string::npos) << r.message;
  }
}

TEST_F(SasBackendTest, FakeExitCodesMapToOutcomes) {
  struct Case {
    int code;
    PlanStatus status;
    const char* message_part;
  };
  const std::vector<Case> cases = {
      {0, PlanStatus::PlannerError, "no sas_plan"},
      {11, PlanStatus::Unsolvable, "search proved"},
      {12, PlanStatus::Unsolvable, "incomplete"},
      {22, PlanStatus::PlannerError, "search out of memory"},
      {23, PlanStatus::PlannerError, "search out of time"},
      {24, PlanStatus::PlannerError, "out of memory and time"},
      {32, PlanStatus::PlannerError, "search critical error"},
      {33, PlanStatus::PlannerError, "check the search configuration"},
      {34, PlanStatus::PlannerError, "does not support a feature of the task"},
      {77, PlanStatus::PlannerError, "unexpected exit code 77"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("exit code " + std::to_string(c.code));
    const std::string code = std::to_string(c.code);
    ScopedEnv exit_env("FOON_FAKE_EXIT", code.c_str());
    ScopedEnv output_env("FOON_FAKE_OUTPUT", "[t=0.1s, 1 KB] some search output");
    const PlanResult r = solve_fake();
    EXPECT_EQ(r.status, c.status) << describe(r);
    EXPECT_EQ(r.statistics.exit_code, c.code);
    EXPECT_NE(r.message.find(c.message_part), std::string::npos) << r.message;
    EXPECT_TRUE(r.steps.empty());
  }
  // The search refusing foon's task would be a bug of the SAS writer: said so.
  ScopedEnv exit_env("FOON_FAKE_EXIT", "33");
  ScopedEnv output_env("FOON_FAKE_OUTPUT",
                       "Error reading task\nExpected magic line 'begin_version'.");
  const PlanResult r = solve_fake();
  EXPECT_EQ(r.status, PlanStatus::PlannerError) << describe(r);
  EXPECT_NE(r.message.find("bug in foon's SAS writer"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Expected magic line"), std::string::npos) << r.message;
}

}  // namespace
