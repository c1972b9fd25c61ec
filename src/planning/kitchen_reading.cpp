// KitchenReading: a FOON read as a cook reads it (see the header for the rules).
#include "foon/planning/kitchen_reading.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "foon/planning/in_order_run.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/plan_explanation.hpp"

namespace foon {

namespace {

constexpr char kInstanceMark = '#';

std::string lower(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.erase(0, 1);
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// The units' outputs per node: which units make each node.
std::vector<std::vector<std::size_t>> makers_of(const FoonGraph& graph) {
  std::vector<std::vector<std::size_t>> makers(graph.objects().size());
  for (std::size_t u = 0; u < graph.units().size(); ++u)
    for (const UnitObject& output : graph.units()[u].outputs) makers[output.node].push_back(u);
  return makers;
}

/// The reading in progress: the instances made so far, the state of the
/// world after the units read, and the graph being written.
class CookReader {
 public:
  CookReader(const FoonGraph& graph, const KitchenRuleOptions& options)
      : graph_(graph), options_(options), makers_(makers_of(graph)) {
    for (const std::string& source : graph.sources()) out_.add_source(source);
  }

  void read_unit(std::size_t u);

  KitchenReading result() && {
    KitchenReading reading;
    reading.graph = std::move(out_);
    reading.start_nodes = std::move(start_);
    reading.applied = std::move(applied_);
    reading.literal = false;
    return reading;
  }

 private:
  using Binding = std::map<std::string, std::vector<std::string>>;  // type key -> instances

  static std::string key_of(const std::string& name) { return MacroTranslator::sanitize(name); }

  /// The instance a name in a relation of `self` stands for: among the
  /// instances the unit binds, then the type's others (most recently used
  /// first), the one the state already relates to `self` that way (`self`
  /// inside it for in/on/under, inside `self` for contains); else the first
  /// the unit binds, else the most recently used, else the name itself.
  std::string instance_for(const std::string& name, const std::string& self, bool self_inside,
                           const Binding& binding) const {
    const std::string key = key_of(name);
    std::vector<std::string> candidates;
    if (auto it = binding.find(key); it != binding.end()) candidates = it->second;
    for (const std::string& other : choices(key, {}))
      if (std::find(candidates.begin(), candidates.end(), other) == candidates.end())
        candidates.push_back(other);
    const std::string self_name = MacroTranslator::sanitize(self);
    for (const std::string& c : candidates) {
      const std::string c_name = MacroTranslator::sanitize(c);
      const std::string& outer = self_inside ? c_name : self_name;
      const std::string& inner = self_inside ? self_name : c_name;
      if (state_.count({"in", {outer, inner}}) || state_.count({"on", {outer, inner}})) return c;
    }
    if (auto it = binding.find(key); it != binding.end() && !it->second.empty())
      return it->second.front();
    if (auto it = latest_.find(key); it != latest_.end()) return it->second;
    return name;
  }

  ObjectNode renamed(const ObjectNode& node, const std::string& instance,
                     const Binding& binding) const {
    ObjectNode out = node;
    out.type = instance;
    for (ObjectState& state : out.states) {
      const std::string name = lower(state.name);
      const bool self_inside = name != "contains";
      if (state.relative_object)
        state.relative_object =
            instance_for(*state.relative_object, instance, self_inside, binding);
      if (state.ingredients)
        for (std::string& ingredient : *state.ingredients)
          ingredient = instance_for(ingredient, instance, self_inside, binding);
    }
    return out;
  }

  bool holds(const ObjectNode& node) const {
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(node))
      if (!state_.count(atom)) return false;
    return true;
  }

  /// The type's instances, most recently used first, without those in `taken`.
  std::vector<std::string> choices(const std::string& key,
                                   const std::set<std::string>& taken) const {
    std::vector<std::string> out;
    auto it = instances_.find(key);
    if (it == instances_.end()) return out;
    for (const std::string& name : it->second)
      if (!taken.count(name)) out.push_back(name);
    std::stable_sort(out.begin(), out.end(), [this](const std::string& a, const std::string& b) {
      return used_at(a) > used_at(b);
    });
    return out;
  }

  std::size_t used_at(const std::string& instance) const {
    auto it = used_.find(instance);
    return it == used_.end() ? 0 : it->second;
  }

  std::string new_instance_name(const ObjectNode& node) const {
    auto it = instances_.find(key_of(node.type));
    const std::size_t existing = it == instances_.end() ? 0 : it->second.size();
    return existing == 0 ? node.type : node.type + kInstanceMark + std::to_string(existing + 1);
  }

  void use(const std::string& key, const std::string& instance) {
    auto& list = instances_[key];
    if (std::find(list.begin(), list.end(), instance) == list.end()) list.push_back(instance);
    latest_[key] = instance;
    used_[instance] = ++clock_;
  }

  /// What the state says about the type's latest instance, for evidence.
  std::string latest_state_text(const std::string& key) const {
    auto it = latest_.find(key);
    if (it == latest_.end()) return "not there";
    const std::string name = MacroTranslator::sanitize(it->second);
    std::vector<pddl::Atom> about;
    for (const pddl::Atom& atom : state_)
      if (std::find(atom.args.begin(), atom.args.end(), name) != atom.args.end())
        about.push_back(atom);
    return atoms_text(about);
  }

  struct InputChoice {
    ObjectNode node;       // the input as read (cleanliness left out, when so)
    std::string instance;  // the instance it is read as
    bool fresh = false;    // materialized here: its predicates join :init
  };

  InputChoice choose_input(std::size_t u, std::size_t i, const Binding& binding,
                           const std::set<std::string>& taken);

  const FoonGraph& graph_;
  KitchenRuleOptions options_;
  std::vector<std::vector<std::size_t>> makers_;
  FoonGraph out_;
  std::vector<NodeIndex> start_;
  std::vector<KitchenEvidence> applied_;
  std::set<pddl::Atom> state_;
  std::map<std::string, std::vector<std::string>> instances_;  // key -> instances, made order
  std::map<std::string, std::string> latest_;                  // key -> most recently used
  std::map<std::string, std::size_t> used_;                    // instance -> clock
  std::size_t clock_ = 0;
};

CookReader::InputChoice CookReader::choose_input(std::size_t u, std::size_t i,
                                                 const Binding& binding,
                                                 const std::set<std::string>& taken) {
  const ObjectNode& node = graph_.object(graph_.units()[u].inputs[i].node);
  const std::string key = key_of(node.type);
  const std::vector<std::string> existing = choices(key, taken);
  for (const std::string& c : existing)
    if (holds(renamed(node, c, binding))) return {node, c, false};
  if (options_.ignore_cleanliness) {
    ObjectNode without = node;
    without.states.erase(
        std::remove_if(without.states.begin(), without.states.end(),
                       [](const ObjectState& s) { return is_cleanliness_state(s.name); }),
        without.states.end());
    if (without.states.size() != node.states.size())
      for (const std::string& c : existing)
        if (holds(renamed(without, c, binding))) {
          applied_.push_back({KitchenRule::IgnoreCleanliness, u, i, node.type, c,
                              "its latest state is " + latest_state_text(key) +
                                  "; the input is read without its cleanliness"});
          return {without, c, false};
        }
  }
  const NodeIndex original = graph_.units()[u].inputs[i].node;
  const auto& makers = makers_[original];
  const bool made_earlier =
      std::any_of(makers.begin(), makers.end(), [u](std::size_t m) { return m < u; });
  const std::string fresh = new_instance_name(node);
  if (instances_.count(key) == 0 || instances_.at(key).empty()) {
    if (makers.empty() || made_earlier) return {node, fresh, true};  // a start node as written
    if (!options_.later_input_as_start) return {node, fresh, false};
    applied_.push_back({KitchenRule::LaterInputAsStart, u, i, node.type, fresh,
                        "no earlier unit makes it; unit " + std::to_string(makers.front() + 1) +
                            " does, later: it is there at the start in this state"});
    return {node, fresh, true};
  }
  if (!options_.second_instance) return {node, existing.empty() ? fresh : existing.front(), false};
  applied_.push_back({KitchenRule::SecondInstance, u, i, node.type, fresh,
                      "the " + node.type + " is " + latest_state_text(key) + " by then; another " +
                          node.type + " starts in the input's state"});
  return {node, fresh, true};
}

void CookReader::read_unit(std::size_t u) {
  const FunctionalUnit& unit = graph_.units()[u];
  Binding binding;
  std::set<std::string> taken;
  std::vector<InputChoice> inputs;
  for (std::size_t i = 0; i < unit.inputs.size(); ++i) {
    InputChoice choice = choose_input(u, i, binding, taken);
    const std::string key = key_of(choice.node.type);
    binding[key].push_back(choice.instance);
    taken.insert(choice.instance);
    use(key, choice.instance);  // a second fresh input of the type gets the next name
    inputs.push_back(std::move(choice));
  }
  // Outputs: the k-th output of a type is the k-th input of that type; an
  // output of a type no input has (a product) is that type's latest
  // instance, or its first.
  std::map<std::string, std::vector<std::string>> input_instances;
  for (const InputChoice& c : inputs) input_instances[key_of(c.node.type)].push_back(c.instance);
  std::map<std::string, std::size_t> outputs_seen;
  std::vector<std::string> output_instance;
  for (const UnitObject& output : unit.outputs) {
    const ObjectNode& node = graph_.object(output.node);
    const std::string key = key_of(node.type);
    const std::size_t k = outputs_seen[key]++;
    const auto& same = input_instances[key];
    std::string instance;
    if (k < same.size())
      instance = same[k];
    else if (!same.empty())
      instance = same.back();
    else if (auto it = latest_.find(key); it != latest_.end())
      instance = it->second;
    else
      instance = node.type;
    auto& bound = binding[key];
    if (std::find(bound.begin(), bound.end(), instance) == bound.end()) bound.push_back(instance);
    output_instance.push_back(instance);
  }

  FunctionalUnit written;
  written.motion = unit.motion;
  std::vector<ObjectNode> input_nodes;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    input_nodes.push_back(renamed(inputs[i].node, inputs[i].instance, binding));
    const NodeIndex index = out_.add_object(input_nodes.back());
    if (inputs[i].fresh) {
      start_.push_back(index);
      for (const pddl::Atom& atom : MacroTranslator::node_predicates(input_nodes.back()))
        state_.insert(atom);
    }
    written.inputs.push_back({index, unit.inputs[i].in_motion, unit.inputs[i].annotation});
  }
  std::vector<ObjectNode> output_nodes;
  for (std::size_t o = 0; o < unit.outputs.size(); ++o) {
    const UnitObject& output = unit.outputs[o];
    output_nodes.push_back(renamed(graph_.object(output.node), output_instance[o], binding));
    written.outputs.push_back(
        {out_.add_object(output_nodes.back()), output.in_motion, output.annotation});
    use(key_of(graph_.object(output.node).type), output_instance[o]);
  }
  out_.add_unit(written);

  // The unit's effects, as the macro translator writes them (an input loses
  // what the output of its instance no longer has; outputs add theirs).
  std::set<pddl::Atom> add;
  for (const ObjectNode& node : output_nodes)
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(node)) add.insert(atom);
  std::map<std::string, std::size_t> matched;
  for (const ObjectNode& input : input_nodes) {
    std::size_t skip = matched[input.type]++;
    const ObjectNode* after = nullptr;
    for (const ObjectNode& output : output_nodes)
      if (output.type == input.type && skip-- == 0) {
        after = &output;
        break;
      }
    if (!after) continue;
    const auto kept = MacroTranslator::node_predicates(*after);
    for (const pddl::Atom& atom : MacroTranslator::node_predicates(input))
      if (std::find(kept.begin(), kept.end(), atom) == kept.end() && !add.count(atom))
        state_.erase(atom);
  }
  state_.insert(add.begin(), add.end());
}

}  // namespace

const char* to_string(KitchenRule rule) {
  switch (rule) {
    case KitchenRule::SecondInstance:
      return "second-instance";
    case KitchenRule::IgnoreCleanliness:
      return "ignore-cleanliness";
    case KitchenRule::LaterInputAsStart:
      return "later-input-as-start";
  }
  return "unknown";
}

std::string instance_type(const std::string& instance_name) {
  const std::size_t mark = instance_name.rfind(kInstanceMark);
  if (mark == std::string::npos || mark + 1 == instance_name.size()) return instance_name;
  for (std::size_t i = mark + 1; i < instance_name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(instance_name[i]))) return instance_name;
  return instance_name.substr(0, mark);
}

bool is_cleanliness_state(const std::string& state_name) {
  static const std::set<std::string> names = {"clean", "dirty", "washed", "unwashed", "rinsed"};
  return names.count(lower(state_name)) > 0;
}

KitchenReading read_as_cook(const FoonGraph& graph, const KitchenRuleOptions& options) {
  KitchenReading literal;
  literal.graph = graph;
  literal.start_nodes = graph.start_nodes();
  if (!options.enabled() || graph.units().empty()) return literal;
  if (!run_in_order(MacroTranslator().translate(graph)).first_blocked) return literal;
  CookReader reader(graph, options);
  for (std::size_t u = 0; u < graph.units().size(); ++u) reader.read_unit(u);
  return std::move(reader).result();
}

}  // namespace foon
