// FoonGraph: shared object nodes, functional units, sources, unit keys.
#include "foon/graph/foon_graph.hpp"

#include <algorithm>
#include <set>
#include <string_view>

#include "foon/error.hpp"

#include "graph/key_builder.hpp"

namespace foon {
namespace {

using detail::append_component;

bool same_side(const FoonGraph& graph_a, const std::vector<UnitObject>& a, const FoonGraph& graph_b,
               const std::vector<UnitObject>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].in_motion != b[i].in_motion || a[i].annotation != b[i].annotation) return false;
    if (graph_a.object(a[i].node) != graph_b.object(b[i].node)) return false;
  }
  return true;
}

}  // namespace

NodeIndex FoonGraph::add_object(const ObjectNode& node) {
  std::string key = node.identity_key();
  const auto found = index_by_key_.find(key);
  if (found != index_by_key_.end()) {
    if (node.is_goal) objects_[found->second].is_goal = true;
    return found->second;
  }
  const NodeIndex index = objects_.size();
  objects_.push_back(node);
  index_by_key_.emplace(std::move(key), index);
  return index;
}

void FoonGraph::add_unit(FunctionalUnit unit) {
  for (const auto* side : {&unit.inputs, &unit.outputs})
    for (const auto& object : *side)
      if (object.node >= objects_.size())
        throw Error("FoonGraph::add_unit: node index " + std::to_string(object.node) +
                    " out of range (the graph has " + std::to_string(objects_.size()) +
                    " object nodes)");
  units_.push_back(std::move(unit));
}

void FoonGraph::add_source(const std::string& source) {
  const auto first = source.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos) return;
  const auto last = source.find_last_not_of(" \t\r\n\f\v");
  std::string trimmed = source.substr(first, last - first + 1);
  if (std::find(sources_.begin(), sources_.end(), trimmed) == sources_.end())
    sources_.push_back(std::move(trimmed));
}

void FoonGraph::set_goal(NodeIndex index, bool is_goal) {
  if (index >= objects_.size())
    throw Error("FoonGraph::set_goal: node index " + std::to_string(index) + " out of range");
  objects_[index].is_goal = is_goal;
}

std::size_t FoonGraph::goal_node_count() const {
  return static_cast<std::size_t>(std::count_if(objects_.begin(), objects_.end(),
                                                [](const ObjectNode& n) { return n.is_goal; }));
}

std::optional<NodeIndex> FoonGraph::find_object(const ObjectNode& node) const {
  const auto found = index_by_key_.find(node.identity_key());
  if (found == index_by_key_.end()) return std::nullopt;
  return found->second;
}

std::vector<NodeIndex> FoonGraph::start_nodes() const {
  std::vector<bool> is_output(objects_.size(), false);
  for (const auto& unit : units_)
    for (const auto& object : unit.outputs) is_output[object.node] = true;
  std::vector<NodeIndex> result;
  for (NodeIndex i = 0; i < objects_.size(); ++i)
    if (!is_output[i]) result.push_back(i);
  return result;
}

std::vector<NodeIndex> FoonGraph::goal_nodes() const {
  std::vector<NodeIndex> result;
  for (NodeIndex i = 0; i < objects_.size(); ++i)
    if (objects_[i].is_goal) result.push_back(i);
  return result;
}

std::string FoonGraph::unit_key(const FunctionalUnit& unit, IdentityLevel level) const {
  std::string key = "U";
  append_component(key, unit.motion.type);
  for (const auto* side : {&unit.inputs, &unit.outputs}) {
    std::vector<std::string> keys;
    keys.reserve(side->size());
    for (const auto& object : *side) {
      if (object.node >= objects_.size())
        throw Error("FoonGraph::unit_key: node index " + std::to_string(object.node) +
                    " out of range");
      keys.push_back(objects_[object.node].identity_key(level));
    }
    std::sort(keys.begin(), keys.end());
    key += side == &unit.inputs ? 'I' : 'O';
    key += std::to_string(keys.size());
    key += '#';
    for (const auto& k : keys) append_component(key, k);
  }
  return key;
}

bool FoonGraph::operator==(const FoonGraph& other) const {
  if (sources_ != other.sources_ || units_.size() != other.units_.size()) return false;
  for (std::size_t u = 0; u < units_.size(); ++u) {
    const FunctionalUnit& a = units_[u];
    const FunctionalUnit& b = other.units_[u];
    if (a.motion != b.motion) return false;
    if (!same_side(*this, a.inputs, other, b.inputs)) return false;
    if (!same_side(*this, a.outputs, other, b.outputs)) return false;
  }
  return true;
}

bool same_unit(const FoonGraph& graph_a, const FunctionalUnit& a, const FoonGraph& graph_b,
               const FunctionalUnit& b, IdentityLevel level) {
  return graph_a.unit_key(a, level) == graph_b.unit_key(b, level);
}

bool equivalent(const FoonGraph& a, const FoonGraph& b) {
  const auto unit_keys = [](const FoonGraph& g) {
    std::set<std::string> keys;
    for (const auto& unit : g.units()) keys.insert(g.unit_key(unit));
    return keys;
  };
  const auto goal_keys = [](const FoonGraph& g) {
    std::set<std::string> keys;
    for (NodeIndex i : g.goal_nodes()) keys.insert(g.object(i).identity_key());
    return keys;
  };
  return unit_keys(a) == unit_keys(b) && goal_keys(a) == goal_keys(b);
}

}  // namespace foon
