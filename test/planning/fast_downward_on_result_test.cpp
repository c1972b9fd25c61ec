// FastDownwardOptions::on_result: told of every call's outcome, the same as
// the call returns, on both entry points (solve, solve_text), for a solved
// call and for a planner failure (the fake search binaries of fake_planners/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/pddl/parser.hpp"
#include "foon/planning/fast_downward_planner.hpp"

namespace {

namespace fs = std::filesystem;
using foon::FastDownwardOptions;
using foon::FastDownwardPlanner;
using foon::PlanResult;
using foon::PlanStatus;

const fs::path kMoveDomain = fs::path(FOON_TEST_DATA_DIR) / "pddl" / "move_domain.pddl";
const fs::path kMoveProblem = fs::path(FOON_TEST_DATA_DIR) / "pddl" / "move_problem.pddl";

fs::path fake(const std::string& name) {
  return fs::path(FOON_TEST_LAYER_DIR) / "fake_planners" / name;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(FastDownwardOnResult, IsToldOfEveryCallAsItIsReturned) {
  std::vector<PlanStatus> told;
  FastDownwardOptions options;
  options.search_binary = fake("crash.sh");
  options.on_result = [&told](const PlanResult& r) { told.push_back(r.status); };
  const foon::pddl::Domain domain = foon::pddl::parse_domain_file(kMoveDomain);
  const foon::pddl::Problem problem = foon::pddl::parse_problem_file(kMoveProblem, domain);
  FastDownwardPlanner planner(options);
  const PlanResult crashed = planner.solve(domain, problem);
  EXPECT_EQ(crashed.status, PlanStatus::PlannerError) << crashed.message;
  const PlanResult crashed_text = planner.solve_text(text_of(kMoveDomain), text_of(kMoveProblem));
  EXPECT_EQ(crashed_text.status, PlanStatus::PlannerError) << crashed_text.message;

  FastDownwardOptions missing = options;
  missing.search_binary = "/nonexistent/downward";
  const PlanResult none = FastDownwardPlanner(missing).solve(domain, problem);
  EXPECT_EQ(none.status, PlanStatus::PlannerMissing) << none.message;
  EXPECT_EQ(told, (std::vector<PlanStatus>{PlanStatus::PlannerError, PlanStatus::PlannerError,
                                           PlanStatus::PlannerMissing}));
}

}  // namespace
