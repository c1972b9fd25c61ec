// Universal FOON: merge of many graphs, independent of their order.
//
//  1. Object nodes are grouped by identity (TypeStatesIngredients). Of each group
//     the node with the smallest canonical encoding (ids, type, states in written
//     order) is the representative; the goal mark is or-ed over the group.
//  2. Every unit is rewritten onto the representatives and written as FOON text.
//     Units are grouped by unit_key; of each group the unit whose written text is
//     smallest is kept (so its time, motion id, 0/1 flags and annotations are a
//     function of the set of inputs only).
//  3. The kept units are sorted by written text; node indices of the result are
//     assigned in order of first appearance in those units (inputs, then outputs).
//  4. Sources are the sorted union.
// Each step depends only on the multiset of input nodes, units and sources, so
// any permutation of `graphs` gives the same graph and byte-identical output.
// Nodes that belong to no unit are not carried over (they cannot be written).
// Throws foon::InputError if a graph holds values the FOON format cannot write,
// or, when the caller collects them, leaves out each unit that cannot be written
// (the writer's check is per unit, so whether a unit is written does not depend
// on the other units or on the order of the graphs).
#include "foon/graph/universal_merge.hpp"

#include <algorithm>
#include <set>
#include <string_view>
#include <unordered_map>

#include "foon/error.hpp"
#include "foon/graph/foon_writer.hpp"

#include "graph/key_builder.hpp"

namespace foon {
namespace {

using detail::append_component;

/// Injective encoding of a node's exact content except its goal mark.
std::string exact_encoding(const ObjectNode& node) {
  std::string out;
  append_component(out, node.type_id);
  append_component(out, node.type);
  out += std::to_string(node.states.size());
  for (const ObjectState& s : node.states) {
    out += '|';
    append_component(out, s.id);
    append_component(out, s.name);
    if (s.relative_object) {
      out += 'r';
      append_component(out, *s.relative_object);
    }
    if (s.ingredients) {
      out += 'i';
      out += std::to_string(s.ingredients->size());
      for (const auto& ingredient : *s.ingredients) append_component(out, ingredient);
    }
  }
  return out;
}

struct Representative {
  ObjectNode node;
  std::string encoding;
  NodeIndex scratch_index = 0;
};

struct KeptUnit {
  std::string text;
  FunctionalUnit unit;  // indices into the scratch graph
};

}  // namespace

FoonGraph merge_universal(const std::vector<FoonGraph>& graphs) {
  return merge_universal(graphs, nullptr);
}

FoonGraph merge_universal(const std::vector<FoonGraph>& graphs,
                          std::vector<MergeUnitLeftOut>* left_out) {
  // 1. Representatives of the object nodes.
  std::unordered_map<std::string, Representative> representatives;
  std::vector<std::vector<const std::string*>> key_of(graphs.size());
  for (std::size_t g = 0; g < graphs.size(); ++g) {
    const auto& objects = graphs[g].objects();
    key_of[g].reserve(objects.size());
    for (const ObjectNode& node : objects) {
      std::string encoding = exact_encoding(node);
      auto [it, inserted] = representatives.try_emplace(node.identity_key());
      Representative& rep = it->second;
      if (inserted || encoding < rep.encoding) {
        const bool goal = rep.node.is_goal;
        rep.node = node;
        rep.node.is_goal = goal;
        rep.encoding = std::move(encoding);
      }
      rep.node.is_goal = rep.node.is_goal || node.is_goal;
      key_of[g].push_back(&it->first);
    }
  }
  FoonGraph scratch;
  for (auto& [key, rep] : representatives) rep.scratch_index = scratch.add_object(rep.node);

  // 2. Units onto the representatives; of equal unit keys keep the smallest text.
  std::unordered_map<std::string, KeptUnit> kept;
  for (std::size_t g = 0; g < graphs.size(); ++g) {
    const auto& units = graphs[g].units();
    for (std::size_t u = 0; u < units.size(); ++u) {
      FunctionalUnit unit = units[u];
      for (auto* side : {&unit.inputs, &unit.outputs})
        for (UnitObject& object : *side)
          object.node = representatives.at(*key_of[g].at(object.node)).scratch_index;
      std::string text;
      try {
        text = write_foon_unit(scratch, unit);
      } catch (const InputError& e) {
        if (left_out == nullptr) throw;
        left_out->push_back(MergeUnitLeftOut{g, u, e.what()});
        continue;
      }
      auto [it, inserted] = kept.try_emplace(scratch.unit_key(unit));
      if (inserted || text < it->second.text)
        it->second = KeptUnit{std::move(text), std::move(unit)};
    }
  }

  // 3. Canonical order, node indices by first appearance.
  std::vector<KeptUnit*> order;
  order.reserve(kept.size());
  for (auto& entry : kept) order.push_back(&entry.second);
  std::sort(order.begin(), order.end(),
            [](const KeptUnit* a, const KeptUnit* b) { return a->text < b->text; });

  FoonGraph merged;
  std::set<std::string> sources;
  for (const FoonGraph& graph : graphs)
    sources.insert(graph.sources().begin(), graph.sources().end());
  for (const std::string& source : sources) merged.add_source(source);
  for (KeptUnit* entry : order) {
    FunctionalUnit unit = std::move(entry->unit);
    for (auto* side : {&unit.inputs, &unit.outputs})
      for (UnitObject& object : *side) object.node = merged.add_object(scratch.object(object.node));
    merged.add_unit(std::move(unit));
  }
  return merged;
}

}  // namespace foon
