// SymbolicWorld: applies micro actions from the parsed domain, refuses an
// action whose precondition fails and names the failing atom.
#include "foon/exec/symbolic_world.hpp"

#include <gtest/gtest.h>

#include "micro_test_support.hpp"

namespace foon {
namespace {

SymbolicWorld small_world() {
  MicroWorld world;
  world.cells = {{"cell_0_0", SizeClass::Small},
                 {"cell_0_1", SizeClass::Small},
                 {"cell_0_2", SizeClass::Long}};
  world.items = {test::item("cup_ice", "cup", SizeClass::Small, {"ice"}),
                 test::item("obstacle_box_1", "box", SizeClass::Small)};
  PredicateSet state{{"in", {"hand", "air"}},     {"on", {"cell_0_1", "air"}},
                     {"on", {"cell_0_2", "air"}}, {"on", {"obstacle_box_1", "air"}},
                     {"in", {"cup_ice", "air"}},  {"in", {"cup_ice", "ice"}},
                     {"is-upright", {"cup_ice"}}};
  test::rest(state, "cell_0_0", "cup_ice");
  test::rest(state, "cup_ice", "obstacle_box_1");
  return SymbolicWorld(test::micro_domain(), world, state);
}

TEST(SymbolicWorld, AddsStaticAndHelperFacts) {
  SymbolicWorld world = small_world();
  const PredicateSet state = world.perceive();
  EXPECT_TRUE(state.count({"container", {"cup_ice"}}));
  EXPECT_TRUE(state.count({"on-table", {"cup_ice"}}));
  EXPECT_FALSE(state.count({"on-table", {"obstacle_box_1"}}));
  EXPECT_FALSE(state.count({"food", {"obstacle_box_1"}}));
}

TEST(SymbolicWorld, RefusesActionWithFailingPreconditionAndKeepsState) {
  SymbolicWorld world = small_world();
  const PredicateSet before = world.state();
  const SkillResult result = world.execute({"pick-from-cell", {"cup_ice", "cell_0_0"}});
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.reason.find("(on cup_ice air)"), std::string::npos) << result.reason;
  EXPECT_EQ(result.failure, SkillFailure::PreconditionFalse);
  EXPECT_EQ(result.missing_atom, "(on cup_ice air)");
  EXPECT_EQ(world.state(), before);
  EXPECT_TRUE(world.history().empty());
}

TEST(SymbolicWorld, AppliesEffectsOfTheDomain) {
  SymbolicWorld world = small_world();
  ASSERT_TRUE(world.execute({"pick-from-object", {"obstacle_box_1", "cup_ice"}}).success);
  EXPECT_TRUE(world.state().count({"in", {"hand", "obstacle_box_1"}}));
  EXPECT_TRUE(world.state().count({"on", {"cup_ice", "air"}}));
  EXPECT_FALSE(world.state().count({"in", {"hand", "air"}}));
  // A long cell does not take a small item.
  EXPECT_FALSE(world.execute({"place-small", {"obstacle_box_1", "cell_0_2"}}).success);
  ASSERT_TRUE(world.execute({"place-small", {"obstacle_box_1", "cell_0_1"}}).success);
  EXPECT_TRUE(world.state().count({"on-table", {"obstacle_box_1"}}));
  EXPECT_TRUE(world.state().count({"in", {"hand", "air"}}));
  EXPECT_EQ(world.history().size(), 2u);
}

TEST(SymbolicWorld, UnknownActionIsRefused) {
  SymbolicWorld world = small_world();
  const SkillResult result = world.execute({"teleport", {"cup_ice"}});
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.reason.find("teleport"), std::string::npos) << result.reason;
  EXPECT_EQ(result.failure, SkillFailure::UnknownAction);
  EXPECT_TRUE(result.missing_atom.empty());
}

}  // namespace
}  // namespace foon
