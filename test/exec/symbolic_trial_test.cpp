// The two recipes end to end in the symbolic world built from their scene
// files: 25 randomized scenes each, whole and partial; and symbolic_scene().
#include "foon/exec/symbolic_trial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "foon/scene/scene_loader.hpp"
#include "foon/scene/symbolic_scene.hpp"

namespace foon::sim {
namespace {

const std::string kRoot = FOON_SOURCE_DIR;

SymbolicTrialOptions options_for(const std::string& recipe, bool partial) {
  SymbolicTrialOptions options;
  options.recipe_files = {kRoot + "/data/recipes/bloody_mary.txt",
                          kRoot + "/data/recipes/greek_salad.txt"};
  options.goal_recipe = kRoot + "/data/recipes/" + recipe + ".txt";
  options.micro_domain = kRoot + "/pddl/micro_domain.pddl";
  options.partial = partial;
  options.planner.validate_plans = true;
  options.planner.timeout_s = 60.0;
  return options;
}

TEST(SymbolicScene, BloodyMaryInitialState) {
  const Scene scene = load_scene_file(kRoot + "/data/scenes/bloody_mary.yaml");
  const SymbolicScene symbolic = symbolic_scene(scene);
  const PredicateSet& s = symbolic.initial_state;
  EXPECT_TRUE(s.count({"on", {"cell_1_2", "bottle_vodka"}}));
  EXPECT_TRUE(s.count({"under", {"bottle_vodka", "cell_1_2"}}));
  EXPECT_TRUE(s.count({"in", {"bottle_vodka", "vodka"}}));
  EXPECT_TRUE(s.count({"in", {"can_tomato_juice", "tomato_juice"}}));
  EXPECT_TRUE(s.count({"in", {"drinking_glass", "air"}}));
  EXPECT_TRUE(s.count({"is-upright", {"drinking_glass"}}));
  EXPECT_TRUE(s.count({"on", {"drinking_glass", "air"}}));
  EXPECT_TRUE(s.count({"on", {"cell_0_4", "air"}}));
  EXPECT_FALSE(s.count({"on", {"cell_0_3", "air"}}));
  EXPECT_TRUE(s.count({"in", {"hand", "air"}}));
  const MicroItem* celery = symbolic.world.find_item("celery");
  ASSERT_NE(celery, nullptr);
  EXPECT_TRUE(celery->food);
  EXPECT_EQ(celery->size, SizeClass::Long);
  EXPECT_FALSE(symbolic.world.find_item("obstacle_box_1")->food);
  EXPECT_TRUE(symbolic.world.find_item("shaker_salt")->shaker);
  EXPECT_TRUE(symbolic.world.find_item("spoon")->stirrer);
}

TEST(SymbolicScene, StackedAndTippedObjects) {
  Scene scene = load_scene_file(kRoot + "/data/scenes/greek_salad.yaml");
  SceneObject* box = scene.find_object("obstacle_box_1");
  box->on_object = "tomato";
  const std::string cell = box->cell;
  box->cell.clear();
  scene.find_object("shaker_salt")->posture = Posture::Tipped;
  const SymbolicScene symbolic = symbolic_scene(scene);
  const PredicateSet& s = symbolic.initial_state;
  EXPECT_TRUE(s.count({"on", {"tomato", "obstacle_box_1"}}));
  EXPECT_FALSE(s.count({"on", {"tomato", "air"}}));
  EXPECT_TRUE(s.count({"on", {cell, "air"}}));
  EXPECT_FALSE(s.count({"is-upright", {"shaker_salt"}}));
  EXPECT_TRUE(symbolic.world.find_item("cutting_board")->board);
}

void run_recipe(const std::string& recipe, bool partial) {
  const Scene scene = load_scene_file(kRoot + "/data/scenes/" + recipe + ".yaml");
  const SymbolicTrialOptions options = options_for(recipe, partial);
  std::size_t shortest = SIZE_MAX, longest = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const SymbolicTrial trial = run_symbolic_trial(scene, options, seed);
    EXPECT_TRUE(trial.success) << recipe << " seed " << seed << ": " << trial.failure.value_or("");
    EXPECT_GT(trial.macro_length, 0u);
    EXPECT_GE(trial.micro_length, 2 * trial.macro_length) << "seed " << seed;
    shortest = std::min(shortest, trial.micro_length);
    longest = std::max(longest, trial.micro_length);
  }
  // Randomized scenes need different numbers of micro steps (rotations, obstacles).
  EXPECT_LT(shortest, longest);
}

TEST(SymbolicTrial, BloodyMaryWhole25Seeds) { run_recipe("bloody_mary", false); }
TEST(SymbolicTrial, GreekSaladWhole25Seeds) { run_recipe("greek_salad", false); }
TEST(SymbolicTrial, BloodyMaryPartial25Seeds) { run_recipe("bloody_mary", true); }
TEST(SymbolicTrial, GreekSaladPartial25Seeds) { run_recipe("greek_salad", true); }

// The same trials through Fast Downward's own translator (Pddl backend): it
// accepts the macro problem and every micro problem written from the domain.
TEST(SymbolicTrial, FastDownwardTranslatorAcceptsRecipeProblems) {
  for (const std::string recipe : {"bloody_mary", "greek_salad"}) {
    const Scene scene = load_scene_file(kRoot + "/data/scenes/" + recipe + ".yaml");
    SymbolicTrialOptions options = options_for(recipe, false);
    options.planner.backend = FastDownwardOptions::Backend::Pddl;
    const SymbolicTrial trial = run_symbolic_trial(scene, options, 3);
    EXPECT_TRUE(trial.success) << recipe << ": " << trial.failure.value_or("");
  }
}

TEST(SymbolicTrial, PartialLeavesIngredientsOutAndShortensTheMacroPlan) {
  const Scene scene = load_scene_file(kRoot + "/data/scenes/bloody_mary.yaml");
  const SymbolicTrial whole = run_symbolic_trial(scene, options_for("bloody_mary", false), 7);
  ASSERT_TRUE(whole.success) << whole.failure.value_or("");
  EXPECT_EQ(whole.macro_length, 9u);  // the nine units of the recipe
  std::size_t partial_runs = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SymbolicTrial partial = run_symbolic_trial(scene, options_for("bloody_mary", true), seed);
    ASSERT_TRUE(partial.success) << partial.failure.value_or("");
    if (partial.left_out.empty()) continue;
    ++partial_runs;
    EXPECT_LT(partial.macro_length, whole.macro_length) << "seed " << seed;
  }
  EXPECT_GT(partial_runs, 0u);
}

}  // namespace
}  // namespace foon::sim
