// Task-tree retrieval (Paulius et al., 2016) as forward reachability from the
// kitchen followed by a backward extraction.
//
// Forward: kitchen nodes (graph nodes equal to a kitchen object at `level`) have
// depth 0. A unit is enabled once every input node has a depth; its depth is one
// more than the largest input depth. Units are enabled in order of depth (ties in
// unit index order), and each node records the first enabling unit that makes it:
// the one of least depth, then lowest index. Backward: from the goal node take its
// recorded unit, then the recorded units of that unit's inputs, and so on; sorted
// by (depth, index) the selected units are executable in that order.
//
// The goal node is the matching node of least depth (then lowest index). Only
// graph nodes are candidates: a kitchen object that matches the goal but is not
// a node of the graph has no index to report.
#include "foon/graph/task_tree.hpp"

#include <algorithm>
#include <limits>
#include <unordered_set>

#include "foon/error.hpp"
#include "foon/printable.hpp"

namespace foon {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n\f\v");
  return s.substr(first, last - first + 1);
}

constexpr std::size_t kUnreached = std::numeric_limits<std::size_t>::max();

}  // namespace

ObjectGoal ObjectGoal::parse(const std::string& text) {
  ObjectGoal goal;
  const auto colon = text.find(':');
  goal.type = trim(text.substr(0, colon));
  if (goal.type.empty())
    throw InputError("goal '" + printable(text) + "': expected an object type (TYPE[:STATE,...])");
  if (colon != std::string::npos) {
    std::size_t p = colon + 1;
    while (true) {
      const auto comma = text.find(',', p);
      std::string state =
          trim(text.substr(p, comma == std::string::npos ? std::string::npos : comma - p));
      if (!state.empty()) goal.states.push_back(std::move(state));
      if (comma == std::string::npos) break;
      p = comma + 1;
    }
  }
  return goal;
}

bool ObjectGoal::matches(const ObjectNode& node) const {
  if (node.type != type) return false;
  return std::all_of(states.begin(), states.end(),
                     [&](const std::string& s) { return node.has_state(s); });
}

std::optional<TaskTree> retrieve_task_tree(const FoonGraph& graph, const ObjectGoal& goal,
                                           const std::vector<ObjectNode>& kitchen,
                                           IdentityLevel level) {
  const auto& objects = graph.objects();
  const auto& units = graph.units();
  const std::size_t n = objects.size();

  std::unordered_set<std::string> kitchen_keys;
  for (const ObjectNode& k : kitchen) kitchen_keys.insert(k.identity_key(level));

  std::vector<std::size_t> node_depth(n, kUnreached);
  std::vector<std::size_t> maker(n, kUnreached);
  // Distinct input nodes per unit, and the units consuming each node.
  std::vector<std::vector<NodeIndex>> inputs_of(units.size());
  std::vector<std::vector<std::size_t>> consumers(n);
  std::vector<std::size_t> missing(units.size(), 0);
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (const UnitObject& in : units[u].inputs) inputs_of[u].push_back(in.node);
    std::sort(inputs_of[u].begin(), inputs_of[u].end());
    inputs_of[u].erase(std::unique(inputs_of[u].begin(), inputs_of[u].end()), inputs_of[u].end());
    missing[u] = inputs_of[u].size();
    for (NodeIndex node : inputs_of[u]) consumers.at(node).push_back(u);
  }

  std::vector<std::size_t> unit_depth(units.size(), kUnreached);
  std::vector<std::size_t> next_bucket;  // units enabled at the next depth
  const auto reach = [&](NodeIndex node, std::size_t depth) {
    node_depth[node] = depth;
    for (std::size_t u : consumers[node])
      if (--missing[u] == 0) {
        unit_depth[u] = depth + 1;
        next_bucket.push_back(u);
      }
  };
  for (std::size_t u = 0; u < units.size(); ++u)
    if (missing[u] == 0) {  // a unit without inputs (never read from a file) is always enabled
      unit_depth[u] = 1;
      next_bucket.push_back(u);
    }
  for (NodeIndex i = 0; i < n; ++i)
    if (kitchen_keys.count(objects[i].identity_key(level)) != 0) reach(i, 0);

  for (std::size_t depth = 1; !next_bucket.empty(); ++depth) {
    std::vector<std::size_t> bucket;
    bucket.swap(next_bucket);
    std::sort(bucket.begin(), bucket.end());
    std::vector<NodeIndex> made;
    for (std::size_t u : bucket)
      for (const UnitObject& out : units[u].outputs)
        if (node_depth[out.node] == kUnreached && maker[out.node] == kUnreached) {
          maker[out.node] = u;
          made.push_back(out.node);
        }
    for (NodeIndex node : made) reach(node, depth);
  }

  std::optional<NodeIndex> best;
  for (NodeIndex i = 0; i < n; ++i)
    if (node_depth[i] != kUnreached && goal.matches(objects[i]) &&
        (!best || node_depth[i] < node_depth[*best]))
      best = i;
  if (!best) return std::nullopt;

  TaskTree tree;
  tree.goal_node = *best;
  std::vector<bool> selected(units.size(), false);
  std::vector<NodeIndex> stack{*best};
  while (!stack.empty()) {
    const NodeIndex node = stack.back();
    stack.pop_back();
    const std::size_t u = maker[node];
    if (u == kUnreached || selected[u]) continue;  // kitchen node or already taken
    selected[u] = true;
    tree.units.push_back(u);
    for (NodeIndex in : inputs_of[u]) stack.push_back(in);
  }
  std::sort(tree.units.begin(), tree.units.end(), [&](std::size_t a, std::size_t b) {
    return unit_depth[a] != unit_depth[b] ? unit_depth[a] < unit_depth[b] : a < b;
  });
  return tree;
}

std::vector<ObjectNode> default_kitchen(const FoonGraph& graph) {
  std::vector<ObjectNode> kitchen;
  for (NodeIndex i : graph.start_nodes()) kitchen.push_back(graph.object(i));
  return kitchen;
}

}  // namespace foon
