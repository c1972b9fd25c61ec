// Products by rule: what a macro step makes (a name its effects use and its
// preconditions do not, no scene instance, no ingredient) is grounded as the
// contents of its container, whatever its name; and a recipe's default goal.
#include <gtest/gtest.h>

#include <algorithm>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/planning/micro_problem_builder.hpp"
#include "micro_test_support.hpp"

namespace foon {
namespace {

MicroWorld salad_kitchen() {
  MicroWorld world;
  world.cells = {{"cell_0_0", SizeClass::Long}, {"cell_1_0", SizeClass::Wide}};
  world.items = {test::item("bowl", "bowl", SizeClass::Wide, {}, true),
                 test::item("spoon", "spoon", SizeClass::Long),
                 test::item("cucumber", "cucumber", SizeClass::Long),
                 test::item("cup_water", "cup", SizeClass::Small, {"water"})};
  return world;
}

/// The mix step of a salad: the bowl with the cucumber and the spoon in,
/// the bowl holding `product` and the spoon out.
pddl::Action mix_step(std::vector<pddl::Atom> product_atoms) {
  pddl::Action step;
  step.name = "mix_spoon_4";
  step.precondition =
      pddl::Condition::make_and({pddl::Condition::make_atom({"in", {"bowl", "cucumber"}}),
                                 pddl::Condition::make_atom({"on", {"table", "bowl"}}),
                                 pddl::Condition::make_atom({"on", {"table", "spoon"}})});
  step.add = {{"on", {"table", "bowl"}}, {"on", {"table", "spoon"}}};
  step.add.insert(step.add.end(), product_atoms.begin(), product_atoms.end());
  return step;
}

std::vector<pddl::Atom> sorted(std::vector<pddl::Atom> atoms) {
  std::sort(atoms.begin(), atoms.end());
  return atoms;
}

const std::vector<pddl::Atom> kMixedInBowl =
    sorted({{"is-mixed", {"bowl"}}, {"on-table", {"bowl"}}, {"on-table", {"spoon"}}});

TEST(MicroProducts, AProductInItsContainerIsTheContainerMixedForAnyName) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  for (const char* name : {"cucumber_tomato_salad", "batter", "dough", "my_cocktail"}) {
    const pddl::Action step = mix_step({{"in", {"bowl", name}}, {"under", {name, "bowl"}}});
    EXPECT_EQ(builder.products(step), (std::set<std::string>{name}));
    EXPECT_EQ(builder.product_container(step, name), std::optional<std::string>("bowl"));
    EXPECT_EQ(sorted(builder.micro_goal(step)), kMixedInBowl) << name;
  }
}

// The product's own states and a product node without `in` (on the table, in
// the translator's terms) are not about a scene instance: left out.
TEST(MicroProducts, StatesOfTheProductAndItsTablePlaceAreLeftOut) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  const pddl::Action step = mix_step({{"in", {"bowl", "cucumber_tomato_salad"}},
                                      {"is-mixed", {"cucumber_tomato_salad"}},
                                      {"on", {"table", "cucumber_tomato_salad"}},
                                      {"under", {"cucumber_tomato_salad", "table"}}});
  EXPECT_EQ(sorted(builder.micro_goal(step)), kMixedInBowl);
}

// No `in` of the product and no `contains` naming it: the one container
// among the unit's outputs holds it.
TEST(MicroProducts, AProductThatStatesNoContainerIsInTheOnlyContainerOutput) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  const pddl::Action step = mix_step({{"on", {"table", "salad"}}, {"is-liquid", {"salad"}}});
  EXPECT_EQ(builder.product_container(step, "salad"), std::optional<std::string>("bowl"));
  EXPECT_EQ(sorted(builder.micro_goal(step)), kMixedInBowl);
}

TEST(MicroProducts, AProductInNoContainerIsAnInputErrorNamingIt) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  pddl::Action step;
  step.name = "mix_spoon_4";
  step.precondition = pddl::Condition::make_atom({"on", {"table", "spoon"}});
  step.add = {{"on", {"table", "spoon"}}, {"on", {"table", "salad"}}};
  EXPECT_FALSE(builder.product_container(step, "salad"));
  try {
    (void)builder.micro_goal(step);
    FAIL() << "the salad is in no container";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'salad', made by mix_spoon_4, is in no container"),
              std::string::npos)
        << e.what();
  }
}

// A name the step's preconditions use is no product: an object the scene
// lacks is still reported as such.
TEST(MicroProducts, AnUnknownObjectTheStepUsesIsNoProduct) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  pddl::Action step;
  step.name = "pick-and-place_plate_1";
  step.precondition = pddl::Condition::make_atom({"on", {"table", "plate"}});
  step.add = {{"on", {"table", "plate"}}, {"is-clean", {"plate"}}};
  EXPECT_TRUE(builder.products(step).empty());
  EXPECT_THROW((void)builder.micro_goal(step), InputError);
}

TEST(MicroProducts, IngredientsAndInstancesAreNoProducts) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(salad_kitchen()));
  pddl::Action step;
  step.name = "pour_water_0";
  step.add = {{"in", {"bowl", "water"}}, {"in", {"bowl", "cucumber"}}, {"in", {"bowl", "air"}}};
  EXPECT_TRUE(builder.products(step).empty());
  EXPECT_EQ(sorted(builder.micro_goal(step)),
            sorted({{"in", {"bowl", "water"}}, {"in", {"bowl", "cucumber"}}}));
}

/// The atoms of a conjunction, as text, sorted and unique.
std::set<std::string> goal_atoms(const pddl::Condition& goal) {
  std::set<std::string> atoms;
  if (goal.kind == pddl::Condition::Kind::Atom) atoms.insert(to_string(goal.atom));
  for (const pddl::Condition& child : goal.children)
    if (child.kind == pddl::Condition::Kind::Atom) atoms.insert(to_string(child.atom));
  return atoms;
}

TEST(RecipeGoalNodes, WithoutAMarkTheOutputsOfTheLastUnitWithOutputs) {
  const FoonGraph marked = read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\twater\t1\nS2\tin\t[cup]\nM1\tpour\n"
      "O1\tbowl\t0\t!\nS3\tcontains\t{water}\nO2\twater\t1\nS4\tin\t[bowl]\n//\n");
  ASSERT_EQ(recipe_goal_nodes(marked).size(), 1u);
  EXPECT_EQ(marked.object(recipe_goal_nodes(marked)[0]).type, "bowl");
  const FoonGraph unmarked = read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\twater\t1\nS2\tin\t[cup]\nM1\tpour\n"
      "O1\tbowl\t0\nS3\tcontains\t{water}\nO2\twater\t1\nS4\tin\t[bowl]\n//\n");
  std::vector<std::string> types;
  for (NodeIndex n : recipe_goal_nodes(unmarked)) types.push_back(unmarked.object(n).type);
  EXPECT_EQ(types, (std::vector<std::string>{"bowl", "water"}));
}

// The macro problem of a recipe with no '!' has the goal `foon plan` gives it.
TEST(RecipeGoalNodes, SceneMacroProblemTakesTheDefaultGoal) {
  const FoonGraph recipe = read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nO2\twater\t1\nS2\tin\t[cup]\nM1\tpour\n"
      "O1\tbowl\t0\nS3\tcontains\t{water}\nO2\twater\t1\nS4\tin\t[bowl]\n//\n");
  const MacroTranslation macro =
      scene_macro_problem({recipe}, recipe, InstanceMap(salad_kitchen()));
  const MacroTranslation plan_default = MacroTranslator().translate(recipe);
  EXPECT_EQ(goal_atoms(macro.problem.goal), goal_atoms(plan_default.problem.goal));
  EXPECT_FALSE(goal_atoms(macro.problem.goal).empty());
  EXPECT_THROW((void)scene_macro_problem({recipe}, FoonGraph(), InstanceMap(salad_kitchen())),
               InputError);
}

}  // namespace
}  // namespace foon
