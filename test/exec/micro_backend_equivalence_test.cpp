// Backend equivalence on the micro tasks of the hierarchical planner: every
// micro problem that symbolic trials of both recipes pose (randomized scenes,
// whole and partial) is solved with the direct SAS backend and with Fast
// Downward's driver and translator under astar(lmcut()); the optimal costs must
// be equal and both plans must validate.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "recipe_trial_problems.hpp"

namespace foon::sim {
namespace {

namespace fs = std::filesystem;
PlanResult solve(const pddl::Domain& d, const pddl::Problem& p, FastDownwardOptions::Backend b) {
  FastDownwardOptions options;
  options.backend = b;
  options.search = "astar(lmcut())";
  options.validate_plans = true;
  options.timeout_s = 120.0;
  return FastDownwardPlanner(options).solve(d, p);
}

TEST(MicroBackendEquivalence, EveryMicroProblemOfBothRecipesAgrees) {
  const fs::path dir =
      fs::temp_directory_path() / ("foon_micro_equivalence_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::size_t compared = 0;
  for (const test::RecipeTrial& c : test::kRecipeTrials) {
    const fs::path problems = test::trial_problems(c, dir / c.recipe);
    const pddl::Domain domain = pddl::parse_domain_file(problems / "micro_domain.pddl");
    for (const auto& entry : fs::directory_iterator(problems)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("step_", 0) != 0 || entry.path().extension() != ".pddl") continue;
      const pddl::Problem problem = pddl::parse_problem_file(entry.path(), domain);
      const PlanResult sas = solve(domain, problem, FastDownwardOptions::Backend::Sas);
      const PlanResult reference = solve(domain, problem, FastDownwardOptions::Backend::Pddl);
      ASSERT_TRUE(sas.solved()) << name << ": " << sas.message;
      ASSERT_TRUE(reference.solved()) << name << ": " << reference.message;
      EXPECT_DOUBLE_EQ(sas.cost, reference.cost) << c.recipe << " " << name;
      EXPECT_TRUE(pddl::validate_plan(domain, problem, sas.steps).valid) << name;
      EXPECT_TRUE(pddl::validate_plan(domain, problem, reference.steps).valid) << name;
      ++compared;
    }
  }
  // Both recipes' macro plans have 9 and 12 steps (fewer when partial).
  EXPECT_GE(compared, 30u);
  std::cout << "[ micro    ] " << compared << " micro problems agree on both backends\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace foon::sim
