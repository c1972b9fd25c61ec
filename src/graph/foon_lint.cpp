// Linter for FOON files (see foon/graph/foon_lint.hpp).
//
// Decisions beyond the header:
//  * An input is fine when an earlier unit outputs the same object (as the
//    planner sees it), or when it is a start node (output of no unit, so the
//    planner's initial state has it) of a type no earlier unit has made. A start
//    node of a type an earlier unit made is `input-not-produced`; an input that
//    is no start node and no earlier output is `input-made-later` (including an
//    object that first appears passing unchanged through a unit).
//  * `input-not-produced` names the states in which the latest earlier unit that
//    made the type left it.
//  * `duplicate-object-id` is reported once per id and further type, at the first
//    line where the id names that type.
//  * A goal counts as produced when some unit outputs an object equal to it.
//  * `no-goal-marker` points at the last unit (whose outputs become the goal).
//  * `input-not-latest-state` looks only at inputs that match an earlier output
//    (the others are `input-made-later`, `input-not-produced` or start nodes).
//    Every unit consumes its inputs and makes its outputs available; an input
//    is fine when the latest unit that made its type, an available node or a
//    start node of the type has all its states (subset, as for carrying over).
//  * `irregular-line` findings keep the reader's column.
#include "foon/graph/foon_lint.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include "foon/printable.hpp"

namespace foon {
namespace {

/// The node as the planner sees it: without ids, motion identifier or goal mark.
std::string planner_key(const ObjectNode& node) {
  ObjectNode copy = node;
  copy.type_id.clear();
  copy.is_goal = false;
  return copy.identity_key(IdentityLevel::TypeStatesIngredients);
}

/// One state as the planner sees it (name, relative object, ingredient set).
std::string state_key(const ObjectState& state) {
  ObjectNode single;
  single.states.push_back(state);
  single.states.back().id.clear();
  return single.identity_key(IdentityLevel::TypeStatesIngredients);
}

/// The node's state keys, sorted and unique.
std::vector<std::string> state_keys(const ObjectNode& node) {
  std::vector<std::string> keys;
  for (const auto& state : node.states) keys.push_back(state_key(state));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

std::string describe_state(const ObjectState& state) {
  std::string out = state.name;
  if (state.relative_object) out += " [" + *state.relative_object + "]";
  if (state.ingredients) {
    out += " {";
    for (std::size_t i = 0; i < state.ingredients->size(); ++i)
      out += (i ? "," : "") + (*state.ingredients)[i];
    out += "}";
  }
  return out;
}

/// "(on, with [mixing bowl])" or "(no states)".
std::string describe_states(const ObjectNode& node) {
  if (node.states.empty()) return "(no states)";
  std::string out = "(";
  for (std::size_t i = 0; i < node.states.size(); ++i)
    out += (i ? ", " : "") + describe_state(node.states[i]);
  return out + ")";
}

/// "'mixer' (on, with [mixing bowl])".
std::string describe(const ObjectNode& node) {
  return "'" + node.type + "' " + describe_states(node);
}

std::size_t line_at(const std::vector<std::size_t>& lines, std::size_t i) {
  return i < lines.size() ? lines[i] : 0;
}

class Linter {
 public:
  Linter(const FoonGraph& graph, const std::vector<UnitSourceLines>& lines, const std::string& file)
      : graph_(graph), lines_(lines), file_(file) {
    keys_.reserve(graph.objects().size());
    state_keys_.reserve(graph.objects().size());
    for (const auto& node : graph.objects()) {
      keys_.push_back(planner_key(node));
      state_keys_.push_back(state_keys(node));
    }
    for (std::size_t u = 0; u < graph.units().size(); ++u)
      for (const auto& output : graph.units()[u].outputs) {
        auto& makers = made_by_[keys_[output.node]];
        if (makers.empty() || makers.back() != u) makers.push_back(u);
        is_output_node_.insert(output.node);
      }
  }

  void run(const std::vector<ParseError>& skipped, const std::vector<ParseError>& normalized) {
    for (const auto& e : normalized) {
      add(LintSeverity::Warning, e.line(), "irregular-line",
          e.message() + " (the strict reader rejects the line)");
      findings_.back().column = e.column();
    }
    for (const auto& e : skipped)
      add(LintSeverity::Warning, e.line(), "malformed-unit",
          e.message() + "; the unit is left out, the planner does not see it");
    if (graph_.units().empty()) {
      add(LintSeverity::Error, skipped.empty() ? 1 : skipped.front().line(), "no-units",
          skipped.empty() ? std::string("no functional unit: there is nothing to plan")
                          : "no well-formed functional unit: there is nothing to plan");
      return;
    }
    check_inputs();
    check_units_that_change_nothing();
    check_object_ids();
    check_goals();
  }

  std::vector<LintFinding> take() {
    std::stable_sort(findings_.begin(), findings_.end(),
                     [](const LintFinding& a, const LintFinding& b) { return a.line < b.line; });
    return std::move(findings_);
  }

 private:
  const UnitSourceLines* where(std::size_t unit) const {
    return unit < lines_.size() ? &lines_[unit] : nullptr;
  }
  std::size_t first_line(std::size_t unit) const {
    const auto* w = where(unit);
    return w ? w->first : 0;
  }
  std::size_t input_line(std::size_t unit, std::size_t i) const {
    const auto* w = where(unit);
    return w ? line_at(w->inputs, i) : 0;
  }
  std::size_t output_line(std::size_t unit, std::size_t i) const {
    const auto* w = where(unit);
    return w ? line_at(w->outputs, i) : 0;
  }
  /// "the unit at line 12 (pour)".
  std::string unit_name(std::size_t unit) const {
    const std::size_t line = first_line(unit);
    const std::string& motion = graph_.units()[unit].motion.type;
    if (line == 0) return "functional unit " + std::to_string(unit + 1) + " (" + motion + ")";
    return "the unit at line " + std::to_string(line) + " (" + motion + ")";
  }

  void add(LintSeverity severity, std::size_t line, const char* code, std::string message) {
    LintFinding f;
    f.severity = severity;
    f.file = file_;
    f.line = line;
    f.code = code;
    // Types, states and motions are quoted as written: show their control characters.
    f.message = printable(message);
    findings_.push_back(std::move(f));
  }

  // input-made-later, input-not-produced
  void check_inputs() {
    const auto& units = graph_.units();
    std::set<std::string> made_earlier;
    std::map<std::string, std::set<NodeIndex>> made_earlier_of_type;
    // Object type -> the latest unit that output it, and the positions of those outputs.
    std::map<std::string, std::pair<std::size_t, std::vector<std::size_t>>> last_made;
    for (std::size_t u = 0; u < units.size(); ++u) {
      const FunctionalUnit& unit = units[u];
      for (std::size_t i = 0; i < unit.inputs.size(); ++i) {
        const NodeIndex n = unit.inputs[i].node;
        const ObjectNode& node = graph_.object(n);
        if (made_earlier.count(keys_[n]) || carries_over(n, made_earlier_of_type[node.type])) {
          check_latest_state(u, i, last_made);
          continue;
        }
        if (is_output_node_.count(n)) {
          const auto& makers = made_by_.at(keys_[n]);
          const auto later = std::upper_bound(makers.begin(), makers.end(), u);
          std::string message = "input " + describe(node) + " is made by no earlier unit";
          if (later != makers.end())
            message += " but by " + unit_name(*later) + " later";
          else
            message += ", only by this unit itself";
          message += ", so it is no start node either: the planner cannot get it";
          add(LintSeverity::Warning, input_line(u, i), "input-made-later", std::move(message));
          continue;
        }
        const auto last = last_made.find(node.type);
        if (last == last_made.end()) continue;  // a start node: first made here
        std::string message = "input " + describe(node) +
                              " matches no earlier output: " + unit_name(last->second.first) +
                              " left '" + node.type + "' ";
        const auto& outputs = last->second.second;
        for (std::size_t k = 0; k < outputs.size(); ++k)
          message += (k ? " or " : "") +
                     describe_states(graph_.object(unit_output(last->second.first, outputs[k])));
        add(LintSeverity::Warning, input_line(u, i), "input-not-produced", std::move(message));
      }
      for (const auto& input : unit.inputs) {
        if (!made_earlier.count(keys_[input.node]))
          start_nodes_[graph_.object(input.node).type].insert(input.node);
        take_from_available(input.node);
      }
      std::map<std::string, std::vector<std::size_t>> made_here;
      for (std::size_t k = 0; k < unit.outputs.size(); ++k) {
        const NodeIndex out = unit.outputs[k].node;
        made_earlier.insert(keys_[out]);
        made_earlier_of_type[graph_.object(out).type].insert(out);
        made_here[graph_.object(out).type].push_back(k);
        available_[graph_.object(out).type].push_back(out);
      }
      for (auto& entry : made_here) last_made[entry.first] = {u, std::move(entry.second)};
    }
  }

  NodeIndex unit_output(std::size_t unit, std::size_t k) const {
    return graph_.units()[unit].outputs[k].node;
  }

  /// A unit consumes its inputs: one available node equal to `n` is no longer.
  void take_from_available(NodeIndex n) {
    auto& nodes = available_[graph_.object(n).type];
    const auto it =
        std::find_if(nodes.begin(), nodes.end(), [&](NodeIndex a) { return keys_[a] == keys_[n]; });
    if (it != nodes.end()) nodes.erase(it);
  }

  /// True when node `e` has every state of node `n`.
  bool has_states_of(NodeIndex e, NodeIndex n) const {
    const auto& wanted = state_keys_[n];
    const auto& have = state_keys_[e];
    return std::includes(have.begin(), have.end(), wanted.begin(), wanted.end());
  }

  // input-not-latest-state: input `i` of unit `u` matches some earlier output.
  // It is fine when the latest unit that made its type left it so, or when
  // another object of the type is in these states: one made earlier and not
  // consumed since, or a start node (a second instance starts that way too).
  void check_latest_state(
      std::size_t u, std::size_t i,
      const std::map<std::string, std::pair<std::size_t, std::vector<std::size_t>>>& last_made) {
    const NodeIndex n = graph_.units()[u].inputs[i].node;
    const ObjectNode& node = graph_.object(n);
    const auto last = last_made.find(node.type);
    if (last == last_made.end()) return;
    const std::size_t maker = last->second.first;
    const auto& outputs = last->second.second;
    for (const std::size_t k : outputs)
      if (has_states_of(unit_output(maker, k), n)) return;
    for (const NodeIndex a : available_[node.type])
      if (has_states_of(a, n)) return;
    for (const NodeIndex s : start_nodes_[node.type])
      if (has_states_of(s, n)) return;
    std::string message = "input " + describe(node) + " is not the latest state of '" + node.type +
                          "': " + unit_name(maker) + " left it ";
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      message += (k ? " or " : "") + describe_states(graph_.object(unit_output(maker, outputs[k])));
      if (const std::size_t line = output_line(maker, outputs[k]))
        message += " on line " + std::to_string(line);
    }
    message += ", and no earlier '" + node.type +
               "' in these states is left unused: the states do not carry over";
    add(LintSeverity::Warning, input_line(u, i), "input-not-latest-state", std::move(message));
  }

  /// True when one of `earlier` (outputs of the same type) has every state of
  /// node `n`: an input that mentions only some of the states still carries over.
  bool carries_over(NodeIndex n, const std::set<NodeIndex>& earlier) const {
    const auto& wanted = state_keys_[n];
    return std::any_of(earlier.begin(), earlier.end(), [&](NodeIndex e) {
      const auto& have = state_keys_[e];
      return std::includes(have.begin(), have.end(), wanted.begin(), wanted.end());
    });
  }

  // unit-changes-nothing
  void check_units_that_change_nothing() {
    const auto& units = graph_.units();
    for (std::size_t u = 0; u < units.size(); ++u) {
      std::vector<std::string> in, out;
      for (const auto& o : units[u].inputs) in.push_back(keys_[o.node]);
      for (const auto& o : units[u].outputs) out.push_back(keys_[o.node]);
      std::sort(in.begin(), in.end());
      std::sort(out.begin(), out.end());
      if (in != out) continue;
      const auto* w = where(u);
      add(LintSeverity::Warning, w ? w->motion : 0, "unit-changes-nothing",
          "functional unit '" + units[u].motion.type +
              "' outputs exactly its inputs: it changes no object's states");
    }
  }

  // duplicate-object-id
  void check_object_ids() {
    struct FirstUse {
      std::string type;
      std::size_t line = 0;
    };
    std::unordered_map<std::string, FirstUse> first_use;
    std::set<std::pair<std::string, std::string>> reported;  // (id, further type)
    auto visit = [&](const UnitObject& object, std::size_t line) {
      const ObjectNode& node = graph_.object(object.node);
      const auto found = first_use.emplace(node.type_id, FirstUse{node.type, line});
      const FirstUse& first = found.first->second;
      if (found.second || first.type == node.type) return;
      if (!reported.emplace(node.type_id, node.type).second) return;
      std::string message =
          "object id O" + node.type_id + " names '" + node.type + "' here but '" + first.type + "'";
      if (first.line > 0) message += " on line " + std::to_string(first.line);
      add(LintSeverity::Warning, line, "duplicate-object-id", std::move(message));
    };
    const auto& units = graph_.units();
    for (std::size_t u = 0; u < units.size(); ++u) {
      for (std::size_t i = 0; i < units[u].inputs.size(); ++i)
        visit(units[u].inputs[i], input_line(u, i));
      for (std::size_t i = 0; i < units[u].outputs.size(); ++i)
        visit(units[u].outputs[i], output_line(u, i));
    }
  }

  // goal-not-produced, no-goal-marker
  void check_goals() {
    const auto& units = graph_.units();
    const std::vector<NodeIndex> goals = graph_.goal_nodes();
    if (goals.empty()) {
      add(LintSeverity::Warning, first_line(units.size() - 1), "no-goal-marker",
          "no object is marked '!' as goal; the planner takes the outputs of this last unit "
          "instead");
      return;
    }
    for (const NodeIndex g : goals) {
      if (made_by_.count(keys_[g])) continue;
      std::size_t line = 0;
      for (std::size_t u = 0; u < units.size() && line == 0; ++u)
        for (std::size_t i = 0; i < units[u].inputs.size() && line == 0; ++i)
          if (units[u].inputs[i].node == g) line = input_line(u, i);
      add(LintSeverity::Warning, line, "goal-not-produced",
          "goal " + describe(graph_.object(g)) +
              " is made by no unit (it is only an input): it holds from the start");
    }
  }

  const FoonGraph& graph_;
  const std::vector<UnitSourceLines>& lines_;
  const std::string& file_;
  std::vector<std::string> keys_;                                      // by node index
  std::vector<std::vector<std::string>> state_keys_;                   // by node index
  std::unordered_map<std::string, std::vector<std::size_t>> made_by_;  // key -> units, ascending
  std::set<NodeIndex> is_output_node_;
  // check_inputs(), by object type: nodes output and not consumed since, in
  // order of making; inputs that no earlier unit made (start nodes).
  std::map<std::string, std::vector<NodeIndex>> available_;
  std::map<std::string, std::set<NodeIndex>> start_nodes_;
  std::vector<LintFinding> findings_;
};

}  // namespace

const char* to_string(LintSeverity severity) {
  switch (severity) {
    case LintSeverity::Warning:
      return "warning";
    case LintSeverity::Error:
      return "error";
  }
  return "error";
}

std::string format_finding(const LintFinding& finding) {
  std::string out = finding.file.empty() ? std::string("<input>") : finding.file;
  if (finding.line > 0) {
    out += ":" + std::to_string(finding.line);
    if (finding.column > 0) out += ":" + std::to_string(finding.column);
  }
  out += ": ";
  out += to_string(finding.severity);
  out += ": " + printable(finding.message) + " [" + finding.code + "]";
  return out;
}

std::vector<LintFinding> lint_foon(const FoonGraph& graph,
                                   const std::vector<UnitSourceLines>& lines,
                                   const std::string& file, const std::vector<ParseError>& skipped,
                                   const std::vector<ParseError>& normalized) {
  Linter linter(graph, lines, file);
  linter.run(skipped, normalized);
  return linter.take();
}

std::vector<LintFinding> lint_foon_string(std::string_view text, const std::string& source_name) {
  ReadReport report;
  const FoonGraph graph = read_foon_string(text, source_name, lenient_read_options(), report);
  return lint_foon(graph, report.unit_lines, source_name, report.units_left_out, report.normalized);
}

std::vector<LintFinding> lint_foon_file(const std::filesystem::path& path) {
  ReadReport report;
  const FoonGraph graph = read_foon_file(path, lenient_read_options(), report);
  return lint_foon(graph, report.unit_lines, path.string(), report.units_left_out,
                   report.normalized);
}

LintFinding lint_finding_from(const ParseError& error) {
  LintFinding f;
  f.severity = LintSeverity::Error;
  f.file = error.file();
  f.line = error.line();
  f.column = error.column();
  f.code = "syntax-error";
  f.message = printable(error.message());
  return f;
}

}  // namespace foon
