// The team's recipes (data/recipes/*.txt): they read, survive a round trip
// through the FOON writer, translate to macro PDDL and plan with Fast Downward
// (astar(lmcut())) into plans that follow the recipe's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"

namespace {

namespace fs = std::filesystem;
using foon::pddl::Atom;

fs::path recipe(const std::string& name) {
  return fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / (name + ".txt");
}

std::vector<Atom> precondition_atoms(const foon::pddl::Condition& c) {
  if (c.kind == foon::pddl::Condition::Kind::Atom) return {c.atom};
  std::vector<Atom> out;
  for (const auto& child : c.children) out.push_back(child.atom);
  return out;
}

// Applies the plan's steps to :init and checks each precondition and the goal.
void expect_plan_valid(const foon::MacroTranslation& t,
                       const std::vector<foon::pddl::PlanStep>& steps) {
  std::map<std::string, const foon::pddl::Action*> actions;
  for (const auto& a : t.domain.actions) actions[a.name] = &a;
  std::set<Atom> state(t.problem.init.begin(), t.problem.init.end());
  for (const auto& step : steps) {
    ASSERT_TRUE(actions.count(step.action)) << step.text();
    const auto& action = *actions[step.action];
    for (const auto& p : precondition_atoms(action.precondition))
      ASSERT_TRUE(state.count(p)) << step.text() << " needs " << foon::pddl::write_atom(p);
    for (const auto& d : action.del) state.erase(d);
    for (const auto& a : action.add) state.insert(a);
  }
  for (const auto& g : precondition_atoms(t.problem.goal))
    EXPECT_TRUE(state.count(g)) << "goal " << foon::pddl::write_atom(g) << " not reached";
}

std::vector<std::string> step_names(const foon::PlanResult& result) {
  std::vector<std::string> names;
  for (const auto& s : result.steps) names.push_back(s.action);
  return names;
}

struct Planned {
  foon::FoonGraph graph;
  foon::MacroTranslation translation;
  foon::PlanResult result;
};

Planned plan_recipe(const std::string& name) {
  Planned p;
  p.graph = foon::read_foon_file(recipe(name));
  p.translation = foon::MacroTranslator().translate(p.graph);
  foon::FastDownwardOptions options;
  options.search = "astar(lmcut())";
  options.timeout_s = 120;
  options.validate_plans = true;
  foon::FastDownwardPlanner planner(options);
  p.result = planner.solve(p.translation.domain, p.translation.problem);
  std::cout << "[ recipe   ] " << name << ": " << foon::to_string(p.result.status) << ", "
            << p.result.steps.size() << " steps, " << p.result.wall_time_s << " s\n";
  for (const auto& s : p.result.steps) std::cout << "               " << s.text() << "\n";
  return p;
}

std::size_t position(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name << " not in plan";
  return static_cast<std::size_t>(it - names.begin());
}

TEST(Recipes, RoundTripThroughWriterIsExact) {
  for (const std::string name : {"bloody_mary", "greek_salad"}) {
    SCOPED_TRACE(name);
    const auto graph = foon::read_foon_file(recipe(name));
    const std::string text = foon::write_foon_string(graph);
    const auto again = foon::read_foon_string(text, name + " (written)");
    EXPECT_EQ(again, graph);
    EXPECT_EQ(foon::write_foon_string(again), text);
    ASSERT_EQ(graph.sources().size(), 1u);
    EXPECT_NE(graph.sources()[0].find("libfoon"), std::string::npos);
    // Exactly one final product, marked '!' on the last unit's main output.
    const auto goals = graph.goal_nodes();
    ASSERT_EQ(goals.size(), 1u);
    const auto& last = graph.units().back();
    EXPECT_EQ(last.outputs.front().node, goals[0]);
  }
}

TEST(Recipes, BloodyMaryPlansInRecipeOrder) {
  const auto p = plan_recipe("bloody_mary");
  EXPECT_EQ(p.graph.units().size(), 9u);
  ASSERT_EQ(p.result.status, foon::PlanStatus::Solved) << p.result.message << "\n" << p.result.log;
  // Every step of the cocktail adds to the same glass, so the FOON forces the whole order.
  const std::vector<std::string> expected = {"pour_vodka_0",
                                             "pour_ice_1",
                                             "pour_tomato_juice_2",
                                             "pour_worcestershire_sauce_3",
                                             "pour_lemon_juice_4",
                                             "sprinkle_salt_5",
                                             "sprinkle_black_pepper_6",
                                             "stir_spoon_7",
                                             "insert_celery_8"};
  EXPECT_EQ(step_names(p.result), expected);
  EXPECT_EQ(p.result.cost, 9.0);
  expect_plan_valid(p.translation, p.result.steps);
}

TEST(Recipes, GreekSaladPlansInRecipeOrder) {
  const auto p = plan_recipe("greek_salad");
  EXPECT_EQ(p.graph.units().size(), 12u);
  ASSERT_EQ(p.result.status, foon::PlanStatus::Solved) << p.result.message << "\n" << p.result.log;
  const auto names = step_names(p.result);
  EXPECT_GE(names.size(), 12u);
  EXPECT_EQ(names.size(), 12u);
  expect_plan_valid(p.translation, p.result.steps);

  // Each unit used once.
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // Orders the FOON forces: both vegetables onto the board (tomato first), each
  // cut after it is on the board, each moved after it is cut (tomato first),
  // then olives, feta, salt, pepper, olive oil and mixing, in that order.
  const auto at = [&](const std::string& n) { return position(names, n); };
  EXPECT_LT(at("pick-and-place_tomato_0"), at("pick-and-place_cucumber_1"));
  EXPECT_LT(at("pick-and-place_tomato_0"), at("dice_knife_2"));
  EXPECT_LT(at("pick-and-place_cucumber_1"), at("slice_knife_3"));
  EXPECT_LT(at("dice_knife_2"), at("pick-and-place_tomato_4"));
  EXPECT_LT(at("slice_knife_3"), at("pick-and-place_cucumber_5"));
  EXPECT_LT(at("pick-and-place_tomato_4"), at("pick-and-place_cucumber_5"));
  const std::vector<std::string> tail = {
      "pick-and-place_cucumber_5", "pour_black_olive_6", "pour_feta_cheese_7", "sprinkle_salt_8",
      "sprinkle_black_pepper_9",   "pour_olive_oil_10",  "mix_spoon_11"};
  for (std::size_t i = 0; i < tail.size(); ++i)
    EXPECT_EQ(names.at(names.size() - tail.size() + i), tail[i]);
}

TEST(Recipes, TranslationMentionsEveryRecipeObject) {
  const auto t = foon::MacroTranslator().translate(foon::read_foon_file(recipe("bloody_mary")));
  std::set<std::string> constants;
  for (const auto& c : t.domain.constants) constants.insert(c.name);
  for (const std::string name :
       {"bottle", "vodka", "cup", "worcestershire_sauce", "pepper_shaker", "black_pepper",
        "lemon_juice", "drinking_glass", "celery", "spoon", "salt_shaker", "salt", "can",
        "tomato_juice", "ice", "bloody_mary", "table", "air"})
    EXPECT_TRUE(constants.count(name)) << name;
  const auto s = foon::MacroTranslator().translate(foon::read_foon_file(recipe("greek_salad")));
  constants.clear();
  for (const auto& c : s.domain.constants) constants.insert(c.name);
  for (const std::string name : {"bottle", "olive_oil", "cutting_board", "mixing_bowl", "cucumber",
                                 "tomato", "bowl", "feta_cheese", "black_olive", "knife",
                                 "salt_shaker", "pepper_shaker", "spoon", "greek_salad"})
    EXPECT_TRUE(constants.count(name)) << name;
}

}  // namespace
