// MacroTranslator: a FOON as a macro-level PDDL domain and problem (see the
// header for the translation rules).
#include "foon/planning/macro_translator.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "foon/error.hpp"

namespace foon {

namespace {

// Names that must not be used as PDDL object names: the language's keywords
// and the built-in type `object`.
const std::set<std::string>& reserved_words() {
  static const std::set<std::string> words = {
      "all",    "always",     "and",        "assign",     "at",       "decrease",
      "define", "domain",     "either",     "end",        "exists",   "forall",
      "imply",  "increase",   "not",        "number",     "object",   "or",
      "over",   "preference", "problem",    "scale-down", "scale-up", "sometime",
      "start",  "total-cost", "total-time", "when",       "within",
  };
  return words;
}

constexpr const char* kReservedSuffix = "_obj";
constexpr const char* kTable = "table";
constexpr const char* kAir = "air";

std::string to_lower_trimmed(const std::string& text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  std::string out = text.substr(begin, end - begin);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Lower case; runs of characters outside [a-z0-9-] become one '_'; leading and
// trailing '_' removed. May return "" or text not starting with a letter.
std::string sanitize_core(const std::string& name) {
  std::string out;
  bool pending_underscore = false;
  for (const char raw : name) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(raw)));
    const bool keep = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    if (keep) {
      if (pending_underscore && !out.empty()) out += '_';
      pending_underscore = false;
      out += c;
    } else {
      pending_underscore = true;
    }
  }
  return out;
}

// The predicate of a unary state: "is-" followed by the sanitized state name.
std::string state_predicate_base(const std::string& state_name) {
  const std::string core = sanitize_core(state_name);
  return "is-" + (core.empty() ? std::string("unnamed") : core);
}

enum class StateKind { In, On, Under, Contains, Empty, Unary };

// The names a state refers to: its relative object, else its ingredient set.
std::vector<std::string> state_targets(const ObjectState& state) {
  if (state.relative_object && !to_lower_trimmed(*state.relative_object).empty())
    return {*state.relative_object};
  if (state.ingredients) {
    std::vector<std::string> out;
    for (const auto& ingredient : *state.ingredients)
      if (!to_lower_trimmed(ingredient).empty()) out.push_back(ingredient);
    return out;
  }
  return {};
}

StateKind classify(const ObjectState& state) {
  const std::string name = to_lower_trimmed(state.name);
  if (name == "empty") return StateKind::Empty;
  const bool has_targets = !state_targets(state).empty();
  if (!has_targets) return StateKind::Unary;  // e.g. a faucet that is `on`
  if (name == "in") return StateKind::In;
  if (name == "on") return StateKind::On;
  if (name == "under") return StateKind::Under;
  if (name == "contains") return StateKind::Contains;
  return StateKind::Unary;
}

using NameFn = std::function<std::string(const std::string&)>;

// The predicates of one node; `object_name` maps FOON object names to PDDL
// constants, `state_name` FOON state names to unary predicate names.
std::vector<pddl::Atom> predicates_of(const ObjectNode& node, const NameFn& object_name,
                                      const NameFn& state_name) {
  std::set<pddl::Atom> atoms;
  const std::string self = object_name(node.type);
  bool placed = false;  // has an on/under relation or is inside something
  for (const auto& state : node.states) {
    const auto targets = state_targets(state);
    switch (classify(state)) {
      case StateKind::In:
        for (const auto& t : targets) {
          atoms.insert({"in", {object_name(t), self}});
          atoms.insert({"under", {self, object_name(t)}});
        }
        placed = true;
        break;
      case StateKind::On:
      case StateKind::Under:
        for (const auto& t : targets) {
          atoms.insert({"on", {object_name(t), self}});
          atoms.insert({"under", {self, object_name(t)}});
        }
        placed = true;
        break;
      case StateKind::Contains:
        for (const auto& t : targets) {
          atoms.insert({"in", {self, object_name(t)}});
          atoms.insert({"under", {object_name(t), self}});
        }
        break;
      case StateKind::Empty:
        atoms.insert({"in", {self, object_name(kAir)}});
        break;
      case StateKind::Unary:
        atoms.insert({state_name(state.name), {self}});
        break;
    }
  }
  const std::string table = object_name(kTable);
  if (!placed && self != table) {
    atoms.insert({"on", {table, self}});
    atoms.insert({"under", {self, table}});
  }
  return {atoms.begin(), atoms.end()};
}

// Deterministic assignment of PDDL names to FOON names within one namespace:
// names that are already valid and their own sanitized form keep it; the
// others, in sorted order, get the sanitized form or, when that is taken, the
// first free "<form>_2", "<form>_3", ...
std::map<std::string, std::string> assign_names(
    const std::set<std::string>& raw_names,
    const std::function<std::string(const std::string&)>& base_name) {
  std::map<std::string, std::string> out;
  std::set<std::string> taken;
  for (const auto& raw : raw_names) {
    const std::string base = base_name(raw);
    if (base == raw) {
      out[raw] = base;
      taken.insert(base);
    }
  }
  for (const auto& raw : raw_names) {
    if (out.count(raw)) continue;
    const std::string base = base_name(raw);
    std::string candidate = base;
    for (int n = 2; taken.count(candidate); ++n) candidate = base + "_" + std::to_string(n);
    out[raw] = candidate;
    taken.insert(candidate);
  }
  return out;
}

std::string describe_goal(const ObjectGoal& goal) {
  std::string text = goal.type;
  for (std::size_t i = 0; i < goal.states.size(); ++i)
    text += (i == 0 ? ":" : ",") + goal.states[i];
  return text;
}

/// The PDDL names of a FOON's objects and unary states (assign_names).
struct NameMaps {
  std::map<std::string, std::string> objects, states;
};

NameMaps make_names(const FoonGraph& graph) {
  std::set<std::string> object_names = {kTable, kAir};
  std::set<std::string> state_names;
  for (const auto& node : graph.objects()) {
    object_names.insert(node.type);
    // Blank relative objects or ingredients are not names.
    auto insert_name = [&object_names](const std::string& name) {
      if (!to_lower_trimmed(name).empty()) object_names.insert(name);
    };
    for (const auto& state : node.states) {
      if (state.relative_object) insert_name(*state.relative_object);
      if (state.ingredients)
        for (const auto& ingredient : *state.ingredients) insert_name(ingredient);
      if (classify(state) == StateKind::Unary) state_names.insert(state.name);
    }
  }
  NameMaps names;
  names.objects =
      assign_names(object_names, [](const std::string& n) { return MacroTranslator::sanitize(n); });
  names.states = assign_names(state_names, state_predicate_base);
  return names;
}

/// The domain's constants (every object name) and predicates (in, on, under,
/// and one per unary state).
void declare_vocabulary(pddl::Domain& domain, const NameMaps& names) {
  std::set<std::string> constants;
  for (const auto& entry : names.objects) constants.insert(entry.second);
  for (const auto& c : constants) domain.constants.push_back({c, ""});
  domain.predicates.push_back({"in", {{"?a", ""}, {"?b", ""}}, "?b is inside ?a"});
  domain.predicates.push_back({"on", {{"?a", ""}, {"?b", ""}}, "?b is on top of ?a"});
  domain.predicates.push_back({"under", {{"?a", ""}, {"?b", ""}}, "?a rests on or in ?b"});
  std::map<std::string, std::string> unary;  // predicate -> FOON state name
  for (const auto& entry : names.states) unary.emplace(entry.second, entry.first);
  for (const auto& entry : unary)
    domain.predicates.push_back({entry.first, {{"?x", ""}}, "state `" + entry.second + "`"});
}

/// The atoms an input no longer has after the unit: each input is matched to
/// the output of the same type (k-th to k-th); what it loses is deleted
/// unless the unit adds it.
std::set<pddl::Atom> deleted_atoms(const FoonGraph& graph, const FunctionalUnit& unit,
                                   const std::vector<std::vector<pddl::Atom>>& node_atoms,
                                   const std::set<pddl::Atom>& add) {
  std::set<pddl::Atom> del;
  std::map<std::string, std::size_t> used_of_type;
  for (const auto& input : unit.inputs) {
    const std::string& type = graph.object(input.node).type;
    std::size_t skip = used_of_type[type]++;
    const UnitObject* match = nullptr;
    for (const auto& output : unit.outputs) {
      if (graph.object(output.node).type != type) continue;
      if (skip == 0) {
        match = &output;
        break;
      }
      --skip;
    }
    if (!match) continue;  // not among the outputs: unchanged
    const auto& after = node_atoms[match->node];
    for (const auto& atom : node_atoms[input.node])
      if (std::find(after.begin(), after.end(), atom) == after.end() && !add.count(atom))
        del.insert(atom);
  }
  return del;
}

/// The operator of functional unit `index`.
pddl::Action unit_action(const FoonGraph& graph, std::size_t index,
                         const std::vector<std::vector<pddl::Atom>>& node_atoms,
                         const NameFn& object_name) {
  const FunctionalUnit& unit = graph.units()[index];
  pddl::Action action;
  const UnitObject* focal = nullptr;
  for (const auto& input : unit.inputs)
    if (input.in_motion) {
      focal = &input;
      break;
    }
  if (!focal && !unit.inputs.empty()) focal = &unit.inputs.front();
  if (!focal && !unit.outputs.empty()) focal = &unit.outputs.front();
  const std::string focal_name =
      focal ? object_name(graph.object(focal->node).type) : std::string("nothing");
  action.name =
      MacroTranslator::sanitize(unit.motion.type) + "_" + focal_name + "_" + std::to_string(index);

  std::set<pddl::Atom> pre;
  for (const auto& input : unit.inputs)
    pre.insert(node_atoms[input.node].begin(), node_atoms[input.node].end());
  std::set<pddl::Atom> add;
  for (const auto& output : unit.outputs)
    add.insert(node_atoms[output.node].begin(), node_atoms[output.node].end());
  const std::set<pddl::Atom> del = deleted_atoms(graph, unit, node_atoms, add);

  std::vector<pddl::Condition> conjuncts;
  for (const auto& atom : pre) conjuncts.push_back(pddl::Condition::make_atom(atom));
  action.precondition = pddl::Condition::make_and(std::move(conjuncts));
  action.add.assign(add.begin(), add.end());
  action.del.assign(del.begin(), del.end());

  std::string comment = "FOON unit " + std::to_string(index) + ": " + unit.motion.type + " (";
  for (std::size_t i = 0; i < unit.inputs.size(); ++i)
    comment += (i ? ", " : "") + graph.object(unit.inputs[i].node).type;
  comment += ")";
  action.comment = comment;
  return action;
}

/// The node an ObjectGoal names: made by some unit, then '!'-marked, then
/// made by a later unit, then the lower index. Throws foon::InputError
/// listing the FOON's object types when none matches.
NodeIndex goal_node_of(const FoonGraph& graph, const ObjectGoal& goal) {
  const auto& units = graph.units();
  // The unit that last makes each node (none for start nodes).
  std::vector<long long> made_by(graph.objects().size(), -1);
  for (std::size_t index = 0; index < units.size(); ++index)
    for (const auto& output : units[index].outputs)
      made_by[output.node] = static_cast<long long>(index);
  std::optional<NodeIndex> best;
  auto rank = [&](NodeIndex n) {
    return std::make_tuple(made_by[n] >= 0, graph.object(n).is_goal, made_by[n]);
  };
  for (NodeIndex n = 0; n < graph.objects().size(); ++n) {
    if (!goal.matches(graph.object(n))) continue;
    if (!best || rank(n) > rank(*best)) best = n;
  }
  if (best) return *best;
  std::set<std::string> types;
  for (const auto& node : graph.objects()) types.insert(node.type);
  std::string message =
      "goal '" + describe_goal(goal) + "' matches no object node; object types in the FOON: ";
  std::size_t listed = 0;
  for (const auto& type : types) {
    if (listed == 40) {
      message += ", ... (" + std::to_string(types.size() - listed) + " more)";
      break;
    }
    message += (listed ? ", " : "") + type;
    ++listed;
  }
  throw InputError(message);
}

/// The goal nodes: the one `goal` names, else the '!' nodes, else the
/// outputs of the last unit that has outputs (an empty goal is not a task
/// Fast Downward's searches accept).
std::vector<NodeIndex> goal_nodes_of(const FoonGraph& graph,
                                     const std::optional<ObjectGoal>& goal) {
  if (goal) return {goal_node_of(graph, *goal)};
  std::vector<NodeIndex> goal_nodes = graph.goal_nodes();
  const auto& units = graph.units();
  for (auto it = units.rbegin(); goal_nodes.empty() && it != units.rend(); ++it)
    for (const auto& output : it->outputs) goal_nodes.push_back(output.node);
  return goal_nodes;
}

/// The conjunction of the atoms of `nodes`, each once, sorted.
pddl::Condition conjunction_of(const std::vector<NodeIndex>& nodes,
                               const std::vector<std::vector<pddl::Atom>>& node_atoms) {
  std::set<pddl::Atom> atoms;
  for (const NodeIndex node : nodes) atoms.insert(node_atoms[node].begin(), node_atoms[node].end());
  std::vector<pddl::Condition> conjuncts;
  for (const auto& atom : atoms) conjuncts.push_back(pddl::Condition::make_atom(atom));
  return pddl::Condition::make_and(std::move(conjuncts));
}

}  // namespace

MacroTranslator::MacroTranslator(MacroTranslatorOptions options) : options_(std::move(options)) {}

std::string MacroTranslator::sanitize(const std::string& name) {
  std::string out = sanitize_core(name);
  if (out.empty()) return "unnamed";
  if (!(out[0] >= 'a' && out[0] <= 'z')) out = "o_" + out;
  if (reserved_words().count(out)) out += kReservedSuffix;
  return out;
}

std::vector<pddl::Atom> MacroTranslator::node_predicates(const ObjectNode& node) {
  return predicates_of(
      node, [](const std::string& n) { return sanitize(n); },
      [](const std::string& s) { return state_predicate_base(s); });
}

MacroTranslation MacroTranslator::translate(const FoonGraph& graph) const {
  if (graph.units().empty())
    throw InputError("cannot translate a FOON without functional units (empty graph)");
  const NameMaps names = make_names(graph);
  const NameFn object_name = [&names](const std::string& n) { return names.objects.at(n); };
  const NameFn state_name = [&names](const std::string& s) { return names.states.at(s); };
  std::vector<std::vector<pddl::Atom>> node_atoms;
  node_atoms.reserve(graph.objects().size());
  for (const auto& node : graph.objects())
    node_atoms.push_back(predicates_of(node, object_name, state_name));

  MacroTranslation result;
  pddl::Domain& domain = result.domain;
  domain.name = sanitize(options_.domain_name);
  domain.requirements = {"strips"};
  declare_vocabulary(domain, names);
  for (std::size_t index = 0; index < graph.units().size(); ++index) {
    domain.actions.push_back(unit_action(graph, index, node_atoms, object_name));
    result.operator_units.push_back(index);
  }

  pddl::Problem& problem = result.problem;
  problem.name = sanitize(options_.problem_name);
  problem.domain_name = domain.name;
  std::set<pddl::Atom> init;
  const std::vector<NodeIndex> start_nodes =
      options_.start_nodes ? *options_.start_nodes : graph.start_nodes();
  for (const NodeIndex node : start_nodes) {
    if (node >= node_atoms.size())
      throw Error("MacroTranslator: start node " + std::to_string(node) +
                  " is not a node of the graph");
    init.insert(node_atoms[node].begin(), node_atoms[node].end());
  }
  problem.init.assign(init.begin(), init.end());
  problem.goal = conjunction_of(goal_nodes_of(graph, options_.goal), node_atoms);
  return result;
}

}  // namespace foon
