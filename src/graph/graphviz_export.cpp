// Graphviz (DOT) export of a FOON.
//
// Object node i is "O<i>" (a circle), the motion node of unit u is "M<u>" (a box);
// edges run input -> motion -> output. Fill colours: objects used only as inputs
// green, only as outputs purple, as both blue (objects in no unit white). Goal
// nodes get peripheries=2 and "(goal)" in the label.
#include "foon/graph/graphviz_export.hpp"

#include "foon/graph/foon_writer.hpp"

namespace foon {
namespace {

/// DOT double-quoted string with quotes, backslashes and line breaks escaped.
std::string dot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string state_text(const ObjectState& state) {
  std::string out = state.name;
  if (state.relative_object) out += " [" + *state.relative_object + "]";
  if (state.ingredients) {
    out += " {";
    for (std::size_t i = 0; i < state.ingredients->size(); ++i) {
      if (i > 0) out += ",";
      out += (*state.ingredients)[i];
    }
    out += "}";
  }
  return out;
}

}  // namespace

std::string to_dot(const FoonGraph& graph) {
  const auto& objects = graph.objects();
  std::vector<bool> as_input(objects.size(), false);
  std::vector<bool> as_output(objects.size(), false);
  for (const auto& unit : graph.units()) {
    for (const auto& o : unit.inputs) as_input.at(o.node) = true;
    for (const auto& o : unit.outputs) as_output.at(o.node) = true;
  }

  std::string out = "digraph foon {\n  rankdir=TB;\n  node [fontname=\"Helvetica\"];\n";
  for (NodeIndex i = 0; i < objects.size(); ++i) {
    const ObjectNode& node = objects[i];
    std::string label = node.type;
    for (const auto& state : node.states) label += "\n" + state_text(state);
    if (node.is_goal) label += "\n(goal)";
    const char* color = as_input[i] && as_output[i] ? "blue"
                        : as_input[i]               ? "green"
                        : as_output[i]              ? "purple"
                                                    : "white";
    out += "  O" + std::to_string(i) + " [shape=circle, style=filled, fillcolor=" + color;
    if (as_output[i]) out += ", fontcolor=white";
    if (node.is_goal) out += ", peripheries=2";
    out += ", label=" + dot_string(label) + "];\n";
  }
  const auto& units = graph.units();
  for (std::size_t u = 0; u < units.size(); ++u) {
    const std::string m = "M" + std::to_string(u);
    out += "  " + m + " [shape=box, label=" + dot_string(units[u].motion.type) + "];\n";
    for (const auto& in : units[u].inputs)
      out += "  O" + std::to_string(in.node) + " -> " + m + ";\n";
    for (const auto& o : units[u].outputs)
      out += "  " + m + " -> O" + std::to_string(o.node) + ";\n";
  }
  out += "}\n";
  return out;
}

void write_dot_file(const FoonGraph& graph, const std::filesystem::path& path) {
  write_file_atomically(path, to_dot(graph));
}

}  // namespace foon
