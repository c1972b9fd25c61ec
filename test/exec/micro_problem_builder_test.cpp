// MicroProblemBuilder: macro effects grounded to instances; :init filtered.
#include "foon/planning/micro_problem_builder.hpp"

#include <gtest/gtest.h>

#include "foon/pddl/parser.hpp"
#include "foon/pddl/writer.hpp"
#include "micro_test_support.hpp"

namespace foon {
namespace {

MicroWorld kitchen() {
  MicroWorld world;
  world.cells = {{"cell_0_0", SizeClass::Small}, {"cell_1_0", SizeClass::Wide}};
  world.items = {test::item("cutting_board", "cutting board", SizeClass::Wide),
                 test::item("tomato", "tomato", SizeClass::Small),
                 test::item("mixing_bowl", "mixing bowl", SizeClass::Wide, {}, true),
                 test::item("cup_ice", "cup", SizeClass::Small, {"ice"})};
  return world;
}

TEST(MicroProblemBuilder, GroundsMacroEffects) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(kitchen()));
  pddl::Action step;
  step.name = "step";
  step.add = {{"on", {"table", "mixing_bowl"}},
              {"under", {"mixing_bowl", "table"}},
              {"in", {"cutting_board", "tomato"}},
              {"is-diced", {"tomato"}},
              {"is-whole", {"tomato"}},
              {"in", {"mixing_bowl", "ice"}},
              {"in", {"mixing_bowl", "greek_salad"}},
              {"in", {"mixing_bowl", "air"}}};
  const std::vector<pddl::Atom> expected{{"is-diced", {"tomato"}},
                                         {"is-mixed", {"mixing_bowl"}},
                                         {"in", {"mixing_bowl", "ice"}},
                                         {"on", {"cutting_board", "tomato"}},
                                         {"on-table", {"mixing_bowl"}}};
  std::vector<pddl::Atom> got = builder.micro_goal(step);
  std::sort(got.begin(), got.end());
  std::vector<pddl::Atom> sorted = expected;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(got, sorted);
}

TEST(MicroProblemBuilder, ProblemParsesAgainstDomainAndDropsUnknownAtoms) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(kitchen()));
  pddl::Action step;
  step.name = "step";
  step.add = {{"on", {"table", "tomato"}}};
  PredicateSet perceived{{"in", {"hand", "air"}},
                         {"on", {"cell_0_0", "tomato"}},
                         {"on", {"floor", "cup_ice"}},
                         {"glowing", {"tomato"}},
                         {"on", {"cell_1_0", "cutting_board"}}};
  const pddl::Problem problem = builder.build(step, perceived, "p");
  const std::string text = pddl::write_problem(problem);
  const pddl::Problem parsed = pddl::parse_problem(text, test::micro_domain(), "p.pddl");
  const PredicateSet init(parsed.init.begin(), parsed.init.end());
  EXPECT_FALSE(init.count({"on", {"floor", "cup_ice"}}));
  EXPECT_FALSE(init.count({"glowing", {"tomato"}}));
  EXPECT_TRUE(init.count({"on-table", {"tomato"}}));
  EXPECT_TRUE(init.count({"clutter-free", {"cutting_board"}}));
  EXPECT_TRUE(init.count({"board", {"cutting_board"}}));
  EXPECT_TRUE(init.count({"food", {"tomato"}}));
  EXPECT_NE(text.find("(in hand air)"), std::string::npos);
}

// Bloody Mary: the vodka bottle put down on the free cell next to the glass
// blocked every way of pouring the ice; a step now puts back what it only uses.
TEST(MicroProblemBuilder, WhatTheStepOnlyUsesGoesBackToItsCell) {
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(kitchen()));
  pddl::Action pour;
  pour.name = "pour_ice";
  pour.add = {{"in", {"mixing_bowl", "ice"}}};
  const PredicateSet perceived{{"in", {"hand", "air"}},
                               {"on", {"cell_0_0", "cup_ice"}},
                               {"on", {"cell_1_0", "mixing_bowl"}},
                               {"in", {"cup_ice", "ice"}}};
  const pddl::Problem problem = builder.build(pour, perceived, "p");
  std::vector<pddl::Atom> goal;
  for (const pddl::Condition& c : problem.goal.children) goal.push_back(c.atom);
  const auto has = [&](const pddl::Atom& a) {
    return std::find(goal.begin(), goal.end(), a) != goal.end();
  };
  EXPECT_TRUE(has({"in", {"mixing_bowl", "ice"}}));
  EXPECT_TRUE(has({"in", {"hand", "air"}}));
  EXPECT_TRUE(has({"on", {"cell_0_0", "cup_ice"}}));       // the cup only pours: back to its cell
  EXPECT_FALSE(has({"on", {"cell_1_0", "mixing_bowl"}}));  // the goal names the bowl

  // A tomato knocked onto the cup's cell: neither can be asked to be put back
  // there (the step would have no plan).
  PredicateSet knocked = perceived;
  knocked.insert({"on", {"cell_0_0", "tomato"}});
  const pddl::Problem crowded = builder.build(pour, knocked, "p");
  for (const pddl::Condition& c : crowded.goal.children)
    EXPECT_FALSE(c.atom.predicate == "on" && c.atom.args.size() == 2 &&
                 c.atom.args[0] == "cell_0_0")
        << to_string(c.atom);
}

// A repair re-plans a step mid-way: the put-back goals come from the layout
// when the step began, not from where things are now.
TEST(MicroProblemBuilder, ARepairPutsBackFromTheStepsFirstLayout) {
  MicroWorld world = kitchen();
  world.cells.push_back({"cell_0_1", SizeClass::Small});
  const MicroProblemBuilder builder(test::micro_domain(), InstanceMap(world));
  pddl::Action pour;
  pour.name = "pour_ice";
  pour.add = {{"in", {"mixing_bowl", "ice"}}};
  const PredicateSet layout{{"in", {"hand", "air"}},
                            {"on", {"cell_0_0", "cup_ice"}},
                            {"on", {"cell_1_0", "mixing_bowl"}},
                            {"in", {"cup_ice", "ice"}}};
  const auto goal_of = [&](const PredicateSet& now) {
    std::vector<pddl::Atom> goal;
    for (const pddl::Condition& c : builder.build(pour, now, "p", &layout).goal.children)
      goal.push_back(c.atom);
    return goal;
  };
  const auto has = [](const std::vector<pddl::Atom>& goal, const pddl::Atom& a) {
    return std::find(goal.begin(), goal.end(), a) != goal.end();
  };
  // The cup is in the hand now: it still goes back to cell_0_0.
  const PredicateSet holding{{"in", {"hand", "cup_ice"}},
                             {"on", {"cell_1_0", "mixing_bowl"}},
                             {"in", {"cup_ice", "ice"}},
                             {"on", {"cell_0_0", "air"}},
                             {"on", {"cell_0_1", "air"}}};
  EXPECT_TRUE(has(goal_of(holding), {"on", {"cell_0_0", "cup_ice"}}));
  // Without the layout, a held cup has no cell to go back to.
  for (const pddl::Condition& c : builder.build(pour, holding, "p").goal.children)
    EXPECT_FALSE(c.atom.predicate == "on" && c.atom.args[1] == "cup_ice") << to_string(c.atom);
  // The cup was knocked onto cell_0_1: it is left there.
  const PredicateSet knocked{{"in", {"hand", "air"}},
                             {"on", {"cell_0_1", "cup_ice"}},
                             {"on", {"cell_1_0", "mixing_bowl"}},
                             {"in", {"cup_ice", "ice"}}};
  for (const pddl::Atom& atom : goal_of(knocked))
    EXPECT_NE(atom.predicate == "on" ? atom.args[1] : "", "cup_ice");
  // The cup lies on nothing perception names (leaning on the bowl): no pick
  // applies, so no plan could put it back; it is left where it lies and the
  // step keeps its plan (Greek salad seeds 21, 23, 26, 27, 29).
  const PredicateSet leaning{{"in", {"hand", "air"}},
                             {"on", {"cell_1_0", "mixing_bowl"}},
                             {"in", {"cup_ice", "ice"}},
                             {"on", {"cell_0_0", "air"}},
                             {"on", {"cell_0_1", "air"}}};
  for (const pddl::Atom& atom : goal_of(leaning))
    EXPECT_NE(atom.predicate == "on" ? atom.args[1] : "", "cup_ice");
}

// pick-from-object adds (clutter-free B) for whatever B it unstacks from, so
// perception must derive it for every item, not only boards (else a Bullet
// trial's effect check fails right after unstacking an obstacle from a glass).
TEST(MicroWorld, ClutterFreeHoldsForEveryItemWithNothingButFoodOnIt) {
  const MicroWorld world = kitchen();
  const PredicateSet helpers = world.helper_facts({{"on", {"cup_ice", "air"}},
                                                   {"on", {"mixing_bowl", "cup_ice"}},
                                                   {"on", {"cutting_board", "tomato"}}});
  EXPECT_TRUE(helpers.count({"clutter-free", {"cup_ice"}}));
  EXPECT_TRUE(helpers.count({"clutter-free", {"cutting_board"}}));  // food only
  EXPECT_FALSE(helpers.count({"clutter-free", {"mixing_bowl"}}));   // the cup rests on it
}

}  // namespace
}  // namespace foon
