// The pair-reachability check (foon/pddl/pair_reachability.hpp) on the
// repository's real tasks: every micro problem and the macro problem that
// symbolic trials of both recipes pose (whole and partial) are solvable, and
// the check must not call one unsolvable, nor skip one for its size.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "foon/pddl/grounder.hpp"
#include "foon/pddl/pair_reachability.hpp"
#include "foon/pddl/parser.hpp"
#include "recipe_trial_problems.hpp"

namespace foon::sim {
namespace {

namespace fs = std::filesystem;

TEST(MicroPairReachability, NoMicroOrMacroProblemOfTheRecipesIsCalledUnsolvableOrSkipped) {
  const fs::path dir =
      fs::temp_directory_path() / ("foon_micro_pairs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::size_t checked = 0;
  double slowest_s = 0.0;
  std::size_t most_atoms = 0;
  for (const test::RecipeTrial& c : test::kRecipeTrials) {
    const fs::path problems = test::trial_problems(c, dir / c.recipe);
    const auto check = [&](const pddl::Domain& domain, const fs::path& file) {
      const pddl::Problem problem = pddl::parse_problem_file(file, domain);
      const pddl::GroundTask task = pddl::ground(domain, problem);
      ASSERT_TRUE(task.solvable) << file;
      const pddl::PairReachability r = pddl::check_pair_reachability(task);
      EXPECT_EQ(r.verdict, pddl::PairReachability::Verdict::NoProof)
          << c.recipe << " " << file.filename() << ": " << r.reason;
      slowest_s = std::max(slowest_s, r.time_s);
      most_atoms = std::max(most_atoms, task.atoms.size());
      ++checked;
    };
    const pddl::Domain micro = pddl::parse_domain_file(problems / "micro_domain.pddl");
    for (const auto& entry : fs::directory_iterator(problems)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("step_", 0) == 0 && entry.path().extension() == ".pddl")
        check(micro, entry.path());
    }
    check(pddl::parse_domain_file(problems / "macro_domain.pddl"), problems / "macro_problem.pddl");
  }
  EXPECT_GE(checked, 34u);  // 9 and 12 macro steps (fewer when partial), and 4 macro problems
  std::cout << "[ pairs    ] " << checked << " tasks, up to " << most_atoms
            << " atoms, slowest check " << slowest_s * 1e3 << " ms\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace foon::sim
