// Task-tree retrieval: found trees are executable, least depth wins, not found,
// goal already in the kitchen, identity levels, goals.
#include <gtest/gtest.h>

#include <set>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/task_tree.hpp"
#include "foon/graph/universal_merge.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;

std::string render(const ObjectNode& node) {
  std::string out = node.type;
  for (const auto& s : node.states) {
    out += "|" + s.name;
    if (s.relative_object) out += "[" + *s.relative_object + "]";
    if (s.ingredients) {
      out += "{";
      for (std::size_t i = 0; i < s.ingredients->size(); ++i)
        out += (i ? "," : "") + (*s.ingredients)[i];
      out += "}";
    }
  }
  return out;
}

NodeIndex node(const FoonGraph& g, const std::string& rendered) {
  for (NodeIndex i = 0; i < g.objects().size(); ++i)
    if (render(g.object(i)) == rendered) return i;
  ADD_FAILURE() << "no node " << rendered;
  return 0;
}

std::vector<ObjectNode> nodes(const FoonGraph& g, const std::vector<std::string>& rendered) {
  std::vector<ObjectNode> out;
  for (const auto& r : rendered) out.push_back(g.object(node(g, r)));
  return out;
}

/// Runs the tree: every unit's inputs must be in the kitchen (at `level`) or made
/// before; the goal node must be available at the end.
void expect_executable(const FoonGraph& g, const TaskTree& tree,
                       const std::vector<ObjectNode>& kitchen,
                       IdentityLevel level = IdentityLevel::TypeStatesIngredients) {
  std::set<std::string> available;
  for (const auto& k : kitchen) available.insert(k.identity_key(level));
  std::set<std::size_t> seen;
  for (std::size_t u : tree.units) {
    ASSERT_LT(u, g.units().size());
    EXPECT_TRUE(seen.insert(u).second) << "unit " << u << " twice";
    for (const auto& in : g.units()[u].inputs)
      EXPECT_EQ(available.count(g.object(in.node).identity_key(level)), 1u)
          << "unit " << u << " needs " << render(g.object(in.node));
    for (const auto& out : g.units()[u].outputs)
      available.insert(g.object(out.node).identity_key(level));
  }
  EXPECT_EQ(available.count(g.object(tree.goal_node).identity_key(level)), 1u);
}

class Cocktail : public ::testing::Test {
 protected:
  FoonGraph g = read_foon_file(data_path("cocktail.txt"));
  const std::string mixed = "drinking glass|contains{ice,vodka,orange juice}|mixed";
};

TEST_F(Cocktail, DefaultKitchen) {
  const auto kitchen = default_kitchen(g);
  EXPECT_EQ(kitchen.size(), g.start_nodes().size());
  const auto tree =
      retrieve_task_tree(g, ObjectGoal::parse("drinking glass:contains,mixed"), kitchen);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->goal_node, node(g, mixed));
  // Both ways to the orange juice take three steps; the juicer's pour (unit 1) has
  // the lower index. Executable order: by depth, then index.
  EXPECT_EQ(tree->units, (std::vector<std::size_t>{2, 4, 5, 6, 1, 0}));
  expect_executable(g, *tree, kitchen);
}

TEST_F(Cocktail, KitchenFile) {
  const auto kitchen = read_object_list_file(data_path("kitchen.txt"));
  const auto tree = retrieve_task_tree(g, ObjectGoal::parse("drinking glass:mixed"), kitchen);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->units, (std::vector<std::size_t>{2, 5, 3, 0}));  // juice from the carton
  expect_executable(g, *tree, kitchen);
}

TEST_F(Cocktail, LeastDepthBeatsLowerIndex) {
  const auto kitchen = nodes(
      g, {"drinking glass|contains{ice,vodka}", "carton|contains{orange juice}",
          "orange juice|in[carton]", "spoon|clean", "orange|whole", "knife|clean", "juicer|empty"});
  const auto tree = retrieve_task_tree(g, ObjectGoal::parse("drinking glass:mixed"), kitchen);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->units, (std::vector<std::size_t>{3, 0}));
  expect_executable(g, *tree, kitchen);
}

TEST_F(Cocktail, GoalAlreadyInKitchen) {
  auto kitchen = default_kitchen(g);
  kitchen.push_back(g.object(node(g, mixed)));
  const auto tree = retrieve_task_tree(g, ObjectGoal::parse("drinking glass:mixed"), kitchen);
  ASSERT_TRUE(tree);
  EXPECT_TRUE(tree->units.empty());
  EXPECT_EQ(tree->goal_node, node(g, mixed));
}

TEST_F(Cocktail, NotFound) {
  auto kitchen = read_object_list_file(data_path("kitchen.txt"));
  kitchen.pop_back();  // no spoon: nothing can stir
  EXPECT_EQ(retrieve_task_tree(g, ObjectGoal::parse("drinking glass:mixed"), kitchen),
            std::nullopt);
  const auto full = default_kitchen(g);
  EXPECT_EQ(retrieve_task_tree(g, ObjectGoal::parse("martini glass"), full), std::nullopt);
  EXPECT_EQ(retrieve_task_tree(g, ObjectGoal::parse("drinking glass:shaken"), full), std::nullopt);
  EXPECT_EQ(retrieve_task_tree(g, ObjectGoal::parse("drinking glass:mixed"), {}), std::nullopt);
  EXPECT_EQ(retrieve_task_tree(FoonGraph(), ObjectGoal::parse("drinking glass"), full),
            std::nullopt);
}

TEST_F(Cocktail, BestMatchingGoalNode) {
  const auto kitchen = default_kitchen(g);
  const auto contains =
      retrieve_task_tree(g, ObjectGoal::parse("drinking glass:contains"), kitchen);
  ASSERT_TRUE(contains);
  EXPECT_EQ(contains->goal_node, node(g, "drinking glass|contains{ice}"));
  EXPECT_EQ(contains->units, std::vector<std::size_t>{2});
  const auto any = retrieve_task_tree(g, ObjectGoal::parse("drinking glass"), kitchen);
  ASSERT_TRUE(any);
  EXPECT_EQ(any->goal_node, node(g, "drinking glass|empty"));
  EXPECT_TRUE(any->units.empty());
}

TEST_F(Cocktail, IdentityLevels) {
  auto kitchen = read_object_list_file(data_path("kitchen.txt"));
  for (auto& k : kitchen)
    if (k.type == "bottle") k.states[0].ingredients = std::vector<std::string>{"rum"};
  const ObjectGoal goal = ObjectGoal::parse("drinking glass:mixed");
  EXPECT_EQ(retrieve_task_tree(g, goal, kitchen), std::nullopt);
  const auto loose = retrieve_task_tree(g, goal, kitchen, IdentityLevel::TypeStates);
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose->units, (std::vector<std::size_t>{2, 5, 3, 0}));
  expect_executable(g, *loose, kitchen, IdentityLevel::TypeStates);
  // At the type level any drinking glass will do, the goal one included.
  const auto by_type =
      retrieve_task_tree(g, goal, {test::make_node("drinking glass")}, IdentityLevel::Type);
  ASSERT_TRUE(by_type);
  EXPECT_TRUE(by_type->units.empty());
  EXPECT_EQ(by_type->goal_node, node(g, mixed));
}

TEST(TaskTree, CyclesTerminate) {
  const FoonGraph g = read_foon_string(
      "O1\tmixer\t0\nS1\toff\nM1\tturn on\nO1\tmixer\t0\nS2\ton\n//\n"
      "O1\tmixer\t0\nS2\ton\nM2\tturn off\nO1\tmixer\t0\nS1\toff\n//\n"
      "O1\tmixer\t0\nS2\ton\nO2\tcream\t1\nS3\tliquid\nM3\twhip\nO2\tcream\t1\nS4\twhipped\n//\n");
  const auto tree =
      retrieve_task_tree(g, ObjectGoal::parse("cream:whipped"),
                         {test::make_node("mixer", {"off"}), test::make_node("cream", {"liquid"})},
                         IdentityLevel::TypeStates);
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->units, (std::vector<std::size_t>{0, 2}));
  // Nothing is a start node of the mixer cycle: the default kitchen has only the cream.
  EXPECT_EQ(retrieve_task_tree(g, ObjectGoal::parse("cream:whipped"), default_kitchen(g)),
            std::nullopt);
}

TEST(ObjectGoal, Parse) {
  const ObjectGoal goal = ObjectGoal::parse("drinking glass:contains,mixed");
  EXPECT_EQ(goal.type, "drinking glass");
  EXPECT_EQ(goal.states, (std::vector<std::string>{"contains", "mixed"}));
  const ObjectGoal spaced = ObjectGoal::parse("  bowl : a , ,b ");
  EXPECT_EQ(spaced.type, "bowl");
  EXPECT_EQ(spaced.states, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(ObjectGoal::parse("bowl").states.empty());
  EXPECT_TRUE(ObjectGoal::parse("bowl:").states.empty());
  EXPECT_THROW(ObjectGoal::parse(""), InputError);
  EXPECT_THROW(ObjectGoal::parse("  :mixed"), InputError);
}

TEST(ObjectGoal, Matches) {
  const ObjectGoal goal = ObjectGoal::parse("bowl:contains,mixed");
  EXPECT_TRUE(goal.matches(test::make_node("bowl", {"mixed", "contains", "cold"})));
  EXPECT_FALSE(goal.matches(test::make_node("bowl", {"contains"})));
  EXPECT_FALSE(goal.matches(test::make_node("bowls", {"contains", "mixed"})));
  EXPECT_TRUE(ObjectGoal::parse("bowl").matches(test::make_node("bowl")));
}

// ---- the public dataset (FOON_DATASET_DIR) -----------------------------------------

/// Naive fixpoint: can some node matching `goal` be had from `kitchen`?
bool reachable(const FoonGraph& g, const ObjectGoal& goal, const std::vector<ObjectNode>& kitchen) {
  std::set<std::string> available;
  for (const auto& k : kitchen) available.insert(k.identity_key());
  std::vector<bool> done(g.units().size(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t u = 0; u < g.units().size(); ++u) {
      if (done[u]) continue;
      bool ok = true;
      for (const auto& in : g.units()[u].inputs)
        ok = ok && available.count(g.object(in.node).identity_key()) > 0;
      if (!ok) continue;
      done[u] = changed = true;
      for (const auto& out : g.units()[u].outputs)
        available.insert(g.object(out.node).identity_key());
    }
  }
  for (const auto& n : g.objects())
    if (goal.matches(n) && available.count(n.identity_key()) > 0) return true;
  return false;
}

ObjectGoal goal_for(const ObjectNode& node) {
  ObjectGoal goal;
  goal.type = node.type;
  for (const auto& s : node.states) goal.states.push_back(s.name);
  return goal;
}

TEST(FoonDataset, TaskTreesAgreeWithReachabilityAndAreExecutable) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty());
  std::vector<FoonGraph> graphs;
  std::size_t goals = 0, found = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    graphs.push_back(test::read_dataset_file(file));
    const FoonGraph& g = graphs.back();
    const auto kitchen = default_kitchen(g);
    // Goals: each output of the recipe's last unit, with all its state names.
    for (const auto& out : g.units().back().outputs) {
      const ObjectGoal goal = goal_for(g.object(out.node));
      ++goals;
      const auto tree = retrieve_task_tree(g, goal, kitchen);
      EXPECT_EQ(tree.has_value(), reachable(g, goal, kitchen)) << goal.type;
      if (!tree) continue;
      ++found;
      EXPECT_TRUE(goal.matches(g.object(tree->goal_node)));
      expect_executable(g, *tree, kitchen);
    }
  }
  // Many recipes cannot be made from their start nodes: objects such as "oven off" or
  // "refrigerator on" are outputs of a later unit, so they are not start nodes.
  std::cout << "[ dataset  ] per recipe, default kitchen: task trees for " << found << " of "
            << goals << " last-unit outputs\n";
  EXPECT_GT(found, goals / 2);

  const FoonGraph merged = merge_universal(graphs);
  const auto kitchen = default_kitchen(merged);
  std::size_t merged_found = 0;
  for (const auto& g : graphs) {
    const ObjectGoal goal = goal_for(g.object(g.units().back().outputs.front().node));
    const auto tree = retrieve_task_tree(merged, goal, kitchen);
    EXPECT_EQ(tree.has_value(), reachable(merged, goal, kitchen)) << goal.type;
    if (!tree) continue;
    ++merged_found;
    expect_executable(merged, *tree, kitchen);
  }
  std::cout << "[ dataset  ] universal FOON, default kitchen: task trees for " << merged_found
            << " of " << graphs.size() << " recipes\n";
}

}  // namespace
}  // namespace foon
