// Shared by the exec tests that look at the PDDL the bundled recipes pose:
// one symbolic trial of a recipe whose macro and micro problems are kept.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "foon/exec/symbolic_trial.hpp"
#include "foon/scene/scene_loader.hpp"

namespace foon::test {

/// A recipe, a seed and whole or partial: one symbolic trial.
struct RecipeTrial {
  const char* recipe;
  std::uint64_t seed;
  bool partial;
};

/// Both recipes, whole and partial.
inline constexpr RecipeTrial kRecipeTrials[] = {{"bloody_mary", 3, false},
                                                {"bloody_mary", 4, true},
                                                {"greek_salad", 3, false},
                                                {"greek_salad", 4, true}};

/// Runs the trial (plans validated) keeping its PDDL under `dir`; the
/// folder with it (micro_domain.pddl, macro_domain.pddl,
/// macro_problem.pddl, step_*.pddl). A failed trial is a test failure.
inline std::filesystem::path trial_problems(const RecipeTrial& c,
                                            const std::filesystem::path& dir) {
  const std::string root = FOON_SOURCE_DIR;
  sim::SymbolicTrialOptions options;
  options.recipe_files = {root + "/data/recipes/bloody_mary.txt",
                          root + "/data/recipes/greek_salad.txt"};
  options.goal_recipe = root + "/data/recipes/" + c.recipe + ".txt";
  options.micro_domain = root + "/pddl/micro_domain.pddl";
  options.partial = c.partial;
  options.planner.validate_plans = true;
  options.problem_directory = dir;
  const sim::Scene scene = sim::load_scene_file(root + "/data/scenes/" + c.recipe + ".yaml");
  const sim::SymbolicTrial trial = sim::run_symbolic_trial(scene, options, c.seed);
  EXPECT_TRUE(trial.success) << c.recipe << " seed " << c.seed << ": "
                             << trial.failure.value_or("");
  return dir / ("seed_" + std::to_string(c.seed));
}

}  // namespace foon::test
