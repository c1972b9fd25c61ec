// Object nodes, motion nodes and FoonGraph: identity levels, deduplication,
// unit keys, equality.
#include <gtest/gtest.h>

#include "foon/error.hpp"
#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_reader.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::make_node;

ObjectState state(const std::string& id, const std::string& name,
                  std::optional<std::string> relative = std::nullopt,
                  std::optional<std::vector<std::string>> ingredients = std::nullopt) {
  ObjectState s;
  s.id = id;
  s.name = name;
  s.relative_object = std::move(relative);
  s.ingredients = std::move(ingredients);
  return s;
}

ObjectNode glass(std::vector<ObjectState> states, const std::string& type_id = "20") {
  ObjectNode node;
  node.type_id = type_id;
  node.type = "drinking glass";
  node.states = std::move(states);
  return node;
}

TEST(ObjectNode, IdentityIgnoresStateAndIngredientOrder) {
  const ObjectNode a =
      glass({state("4", "contains", std::nullopt, {{"ice", "vodka"}}), state("5", "mixed")});
  const ObjectNode b =
      glass({state("5", "mixed"), state("4", "contains", std::nullopt, {{"vodka", "ice"}})});
  EXPECT_NE(a, b);  // exact equality keeps the written order
  EXPECT_EQ(a.identity_key(), b.identity_key());
  EXPECT_TRUE(same_object(a, b));
}

TEST(ObjectNode, IngredientsAreASet) {
  const ObjectNode a = glass({state("4", "contains", std::nullopt, {{"salt", "garlic", "salt"}})});
  const ObjectNode b = glass({state("4", "contains", std::nullopt, {{"garlic", "salt"}})});
  EXPECT_TRUE(same_object(a, b));
}

TEST(ObjectNode, TheThreeLevels) {
  const ObjectNode ice_vodka = glass({state("4", "contains", std::nullopt, {{"ice", "vodka"}})});
  const ObjectNode ice = glass({state("4", "contains", std::nullopt, {{"ice"}})});
  const ObjectNode empty = glass({state("3", "empty")});
  const ObjectNode other_id = glass({state("4", "contains", std::nullopt, {{"ice"}})}, "99");
  const ObjectNode in_bottle = glass({state("6", "in", std::string("bottle"))});
  const ObjectNode in_box = glass({state("6", "in", std::string("box"))});

  EXPECT_FALSE(same_object(ice_vodka, ice, IdentityLevel::TypeStatesIngredients));
  EXPECT_TRUE(same_object(ice_vodka, ice, IdentityLevel::TypeStates));
  EXPECT_TRUE(same_object(ice_vodka, ice, IdentityLevel::Type));
  EXPECT_FALSE(same_object(ice, empty, IdentityLevel::TypeStates));
  EXPECT_TRUE(same_object(ice, empty, IdentityLevel::Type));
  // The type id counts only at the full level.
  EXPECT_FALSE(same_object(ice, other_id, IdentityLevel::TypeStatesIngredients));
  EXPECT_TRUE(same_object(ice, other_id, IdentityLevel::TypeStates));
  // Relative objects count from TypeStates on.
  EXPECT_FALSE(same_object(in_bottle, in_box, IdentityLevel::TypeStates));
  EXPECT_TRUE(same_object(in_bottle, in_box, IdentityLevel::Type));
  EXPECT_FALSE(same_object(ice, make_node("bowl", {}, "20"), IdentityLevel::Type));
}

TEST(ObjectNode, StateIdsAndGoalMarkAreNotIdentity) {
  ObjectNode a = glass({state("3", "empty")});
  ObjectNode b = glass({state("77", "empty")});
  b.is_goal = true;
  EXPECT_TRUE(same_object(a, b));
  EXPECT_NE(a, b);
}

TEST(ObjectNode, KeysAreUnambiguous) {
  // Components are length-prefixed: no concatenation of names can collide.
  const ObjectNode a = make_node("a", {"bc"});
  const ObjectNode b = make_node("ab", {"c"});
  EXPECT_NE(a.identity_key(), b.identity_key());
  const ObjectNode c = glass({state("1", "in", std::string(""))});
  const ObjectNode d = glass({state("1", "in")});
  EXPECT_NE(c.identity_key(), d.identity_key());  // "in []" is not "in"
  const ObjectNode e = glass({state("1", "contains", std::nullopt, std::vector<std::string>{})});
  const ObjectNode f = glass({state("1", "contains")});
  EXPECT_NE(e.identity_key(), f.identity_key());
}

TEST(ObjectNode, HasState) {
  const ObjectNode node =
      glass({state("4", "contains", std::nullopt, {{"ice"}}), state("5", "mixed")});
  EXPECT_TRUE(node.has_state("mixed"));
  EXPECT_TRUE(node.has_state("contains"));
  EXPECT_FALSE(node.has_state("ice"));
}

TEST(MotionNode, StartAndEndTime) {
  MotionNode m;
  EXPECT_EQ(m.start_time(), "");
  EXPECT_EQ(m.end_time(), "");
  m.time = {"<1:06-1:10>"};
  EXPECT_EQ(m.start_time(), "1:06");
  EXPECT_EQ(m.end_time(), "1:10");
  m.time = {"<Assumed>"};
  EXPECT_EQ(m.start_time(), "Assumed");
  EXPECT_EQ(m.end_time(), "Assumed");
  m.time = {"1:07", "1:14"};
  EXPECT_EQ(m.start_time(), "1:07");
  EXPECT_EQ(m.end_time(), "1:14");
  m.time = {"Assumed", "Assumed"};
  EXPECT_EQ(m.start_time(), "Assumed");
  EXPECT_EQ(m.end_time(), "Assumed");
  m.time = {"0:4s5"};
  EXPECT_EQ(m.start_time(), "0:4s5");
  EXPECT_EQ(m.end_time(), "");
}

TEST(FoonGraph, AddObjectDeduplicatesAndOrsGoal) {
  FoonGraph g;
  const ObjectNode a = glass({state("4", "contains", std::nullopt, {{"ice", "vodka"}})});
  ObjectNode b = glass({state("9", "contains", std::nullopt, {{"vodka", "ice"}})});
  b.is_goal = true;
  const NodeIndex ia = g.add_object(a);
  const NodeIndex ib = g.add_object(b);
  EXPECT_EQ(ia, ib);
  ASSERT_EQ(g.objects().size(), 1u);
  EXPECT_TRUE(g.object(ia).is_goal);
  EXPECT_EQ(g.object(ia).states[0].id, "4");  // first appearance kept as written
  EXPECT_EQ(g.add_object(glass({state("3", "empty")})), 1u);
  EXPECT_EQ(g.find_object(b), std::optional<NodeIndex>(0));
  EXPECT_EQ(g.find_object(make_node("bowl")), std::nullopt);
  EXPECT_EQ(g.goal_node_count(), 1u);
  g.set_goal(0, false);
  EXPECT_EQ(g.goal_node_count(), 0u);
  EXPECT_THROW(g.set_goal(5, true), Error);
}

TEST(FoonGraph, AddUnitChecksIndices) {
  FoonGraph g;
  g.add_object(make_node("knife"));
  FunctionalUnit unit;
  unit.motion.type = "slice";
  unit.inputs = {UnitObject{0, true, ""}};
  unit.outputs = {UnitObject{1, false, ""}};
  EXPECT_THROW(g.add_unit(unit), Error);
  EXPECT_TRUE(g.units().empty());
  g.add_object(make_node("apple", {"sliced"}));
  g.add_unit(unit);
  EXPECT_EQ(g.motion_node_count(), 1u);
}

TEST(FoonGraph, Sources) {
  FoonGraph g;
  g.add_source("  https://a  ");
  g.add_source("https://a");
  g.add_source("");
  g.add_source("https://b");
  EXPECT_EQ(g.sources(), (std::vector<std::string>{"https://a", "https://b"}));
}

TEST(FoonGraph, StartAndGoalNodes) {
  const FoonGraph g = read_foon_file(test::data_path("cocktail.txt"));
  std::vector<std::string> start;
  for (NodeIndex i : g.start_nodes()) {
    start.push_back(g.object(i).type + ":" + g.object(i).states.at(0).name);
    for (const auto& unit : g.units())
      for (const auto& o : unit.outputs) EXPECT_NE(o.node, i);
  }
  EXPECT_EQ(start, (std::vector<std::string>{"spoon:clean", "ice:in", "drinking glass:empty",
                                             "carton:contains", "orange juice:in", "knife:clean",
                                             "orange:whole", "bottle:contains", "vodka:in",
                                             "juicer:empty"}));
  ASSERT_EQ(g.goal_nodes().size(), 1u);
  EXPECT_TRUE(g.object(g.goal_nodes()[0]).has_state("mixed"));
}

FoonGraph two_unit_graph(const std::string& second_unit) {
  return read_foon_string(
      "O1\tapple\t0\nS1\twhole\nO2\tknife\t1\nS2\tclean\nM1\tslice\t0:01\t0:05\n"
      "O1\tapple\t0\nS3\tsliced\nO2\tknife\t1\nS4\tdirty\n//\n" +
      second_unit);
}

TEST(FoonGraph, UnitKeyIgnoresOrderTimeFlagsAndAnnotations) {
  const FoonGraph g = two_unit_graph(
      "O2\tknife\t0\t7\nS2\tclean\nO1\tapple\t1\nS1\twhole\nM9\tslice\tAssumed\tAssumed\n"
      "O2\tknife\t0\nS4\tdirty\nO1\tapple\t1\t!\nS3\tsliced\n//\n");
  ASSERT_EQ(g.units().size(), 2u);
  EXPECT_NE(g.units()[0], g.units()[1]);
  EXPECT_EQ(g.unit_key(g.units()[0]), g.unit_key(g.units()[1]));
  EXPECT_TRUE(same_unit(g, g.units()[0], g, g.units()[1]));
}

TEST(FoonGraph, UnitKeyDistinguishesMotionAndNodes) {
  const FoonGraph other_motion = two_unit_graph(
      "O1\tapple\t0\nS1\twhole\nO2\tknife\t1\nS2\tclean\nM1\tdice\t0:01\t0:05\n"
      "O1\tapple\t0\nS3\tsliced\nO2\tknife\t1\nS4\tdirty\n//\n");
  EXPECT_NE(other_motion.unit_key(other_motion.units()[0]),
            other_motion.unit_key(other_motion.units()[1]));
  // An input moved to the outputs is another unit.
  const FoonGraph moved = two_unit_graph(
      "O1\tapple\t0\nS1\twhole\nM1\tslice\t0:01\t0:05\n"
      "O1\tapple\t0\nS3\tsliced\nO2\tknife\t1\nS4\tdirty\nO2\tknife\t1\nS2\tclean\n//\n");
  EXPECT_NE(moved.unit_key(moved.units()[0]), moved.unit_key(moved.units()[1]));
  // Ingredients matter at the full level only.
  const FoonGraph ingredients = read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nM1\tpour\nO1\tbowl\t0\nS2\tcontains\t{salt}\n//\n"
      "O1\tbowl\t0\nS1\tempty\nM1\tpour\nO1\tbowl\t0\nS2\tcontains\t{sugar}\n//\n");
  const auto& u = ingredients.units();
  EXPECT_NE(ingredients.unit_key(u[0]), ingredients.unit_key(u[1]));
  EXPECT_EQ(ingredients.unit_key(u[0], IdentityLevel::TypeStates),
            ingredients.unit_key(u[1], IdentityLevel::TypeStates));
  EXPECT_TRUE(same_unit(ingredients, u[0], ingredients, u[1], IdentityLevel::Type));
}

TEST(FoonGraph, EqualityComparesUnitsNodesAndSources) {
  const FoonGraph a = read_foon_file(test::data_path("cocktail.txt"));
  FoonGraph b = read_foon_file(test::data_path("cocktail.txt"));
  EXPECT_EQ(a, b);
  b.set_goal(b.goal_nodes()[0], false);
  EXPECT_NE(a, b);
  EXPECT_FALSE(equivalent(a, b));  // goal nodes differ
  FoonGraph c = read_foon_file(test::data_path("cocktail.txt"));
  c.add_source("https://example.org/other");
  EXPECT_NE(a, c);
  EXPECT_TRUE(equivalent(a, c));
}

TEST(FoonGraph, EquivalentIgnoresOrder) {
  const FoonGraph a = read_foon_string(
      "O1\tapple\t0\nM1\tslice\nO1\tapple\t0\nS1\tsliced\n//\n"
      "O2\tpear\t0\nM1\tslice\nO2\tpear\t0\nS1\tsliced\n//\n");
  const FoonGraph b = read_foon_string(
      "O2\tpear\t1\nM7\tslice\t1:00\t1:02\nO2\tpear\t0\nS1\tsliced\n//\n"
      "O1\tapple\t0\nM1\tslice\nO1\tapple\t0\nS1\tsliced\n//\n");
  EXPECT_NE(a, b);
  EXPECT_TRUE(equivalent(a, b));
  EXPECT_TRUE(same_unit(a, a.units()[0], b, b.units()[1]));
  EXPECT_FALSE(same_unit(a, a.units()[0], b, b.units()[0]));
}

}  // namespace
}  // namespace foon
