// SVG figures of the HTML report: see report_svg.hpp.
#include "report_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

namespace foon_exec {
namespace {

std::string num(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  std::string s = buffer;
  if (s == "-0" || s == "-0.0" || s == "-0.00") s.erase(0, 1);
  return s;
}

/// Tick spacing of 1, 2 or 5 times a power of ten giving about `count` ticks over `range`.
double tick_step(double range, int count) {
  if (!(range > 0)) return 1.0;
  const double raw = range / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * power) return m * power;
  return 10.0 * power;
}

int tick_digits(double step) {
  return step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

const char* const kSeriesColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                      "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

std::string svg_open(const std::string& id, double width, double height, const std::string& title) {
  std::ostringstream out;
  out << "<svg id=\"" << escape_xml(id) << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << num(width, 0) << "\" height=\"" << num(height, 0) << "\" viewBox=\"0 0 " << num(width, 0)
      << " " << num(height, 0)
      << "\" role=\"img\" font-family=\"sans-serif\" font-size=\"12\"><title>" << escape_xml(title)
      << "</title>\n";
  return out.str();
}

}  // namespace

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svg_bar_chart(const std::string& id, const std::string& title,
                          const std::string& y_label, const std::vector<Bar>& bars) {
  const double left = 64, right = 16, top = 34, bottom = 40;
  const double slot = bars.size() > 40 ? 14.0 : 32.0;
  const double plot_w = std::max(300.0, slot * static_cast<double>(bars.size()));
  const double plot_h = 200;
  const double width = left + plot_w + right, height = top + plot_h + bottom;
  double max_value = 0.0;
  for (const auto& b : bars) max_value = std::max(max_value, b.value);
  const double step = tick_step(max_value > 0 ? max_value : 1.0, 5);
  const double y_max =
      std::max(step, std::ceil((max_value > 0 ? max_value : 1.0) / step - 1e-9) * step);
  auto y_of = [&](double v) { return top + plot_h - plot_h * v / y_max; };

  std::ostringstream out;
  out << svg_open(id, width, height, title);
  out << "<text x=\"" << num(width / 2, 0)
      << "\" y=\"18\" text-anchor=\"middle\" font-weight=\"bold\">" << escape_xml(title)
      << "</text>\n";
  for (double v = 0; v <= y_max + step / 2; v += step) {
    out << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + plot_w) << "\" y1=\""
        << num(y_of(v)) << "\" y2=\"" << num(y_of(v)) << "\" stroke=\"#e0e0e0\"/>"
        << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y_of(v) + 4)
        << "\" text-anchor=\"end\">" << num(v, tick_digits(step)) << "</text>\n";
  }
  out << "<text transform=\"translate(14 " << num(top + plot_h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape_xml(y_label) << "</text>\n";
  const double bar_w = slot * 0.7;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double x = left + slot * static_cast<double>(i) + (slot - bar_w) / 2;
    const double y = y_of(std::max(0.0, bars[i].value));
    out << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(bar_w)
        << "\" height=\"" << num(top + plot_h - y) << "\" fill=\""
        << (bars[i].highlighted ? "#d62728" : "#4c78a8") << "\"><title>"
        << escape_xml(bars[i].tooltip + ": " + num(bars[i].value, 3) + " s") << "</title></rect>"
        << "<text x=\"" << num(x + bar_w / 2) << "\" y=\"" << num(top + plot_h + 14)
        << "\" text-anchor=\"middle\">" << escape_xml(bars[i].label) << "</text>\n";
  }
  out << "<line x1=\"" << num(left) << "\" x2=\"" << num(left) << "\" y1=\"" << num(top)
      << "\" y2=\"" << num(top + plot_h) << "\" stroke=\"#333\"/><line x1=\"" << num(left)
      << "\" x2=\"" << num(left + plot_w) << "\" y1=\"" << num(top + plot_h) << "\" y2=\""
      << num(top + plot_h) << "\" stroke=\"#333\"/>\n";
  out << "<text x=\"" << num(left + plot_w / 2) << "\" y=\"" << num(height - 6)
      << "\" text-anchor=\"middle\">macro step</text>\n";
  out << "</svg>";
  return out.str();
}

std::string svg_line_plot(const std::string& id, const std::string& title,
                          const std::string& x_label, const std::string& y_label,
                          const std::vector<Series>& series, const std::vector<Marker>& markers,
                          std::size_t max_points) {
  const double left = 64, right = 110, top = 34, bottom = 42, plot_w = 760, plot_h = 260;
  const double width = left + plot_w + right, height = top + plot_h + bottom;
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
    }
  if (!(x_min <= x_max)) x_min = 0, x_max = 1;
  if (!(y_min <= y_max)) y_min = -1, y_max = 1;
  if (x_max - x_min < 1e-9) x_max = x_min + 1;
  if (y_max - y_min < 1e-9) y_min -= 0.5, y_max += 0.5;
  const double x_step = tick_step(x_max - x_min, 8), y_step = tick_step(y_max - y_min, 6);
  y_min = std::floor(y_min / y_step) * y_step;
  y_max = std::ceil(y_max / y_step) * y_step;
  auto px = [&](double x) { return left + plot_w * (x - x_min) / (x_max - x_min); };
  auto py = [&](double y) { return top + plot_h - plot_h * (y - y_min) / (y_max - y_min); };

  std::ostringstream out;
  out << svg_open(id, width, height, title);
  out << "<text x=\"" << num(left + plot_w / 2)
      << "\" y=\"18\" text-anchor=\"middle\" font-weight=\"bold\">" << escape_xml(title)
      << "</text>\n";
  for (double v = y_min; v <= y_max + y_step / 2; v += y_step)
    out << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + plot_w) << "\" y1=\""
        << num(py(v)) << "\" y2=\"" << num(py(v)) << "\" stroke=\"#e8e8e8\"/><text x=\""
        << num(left - 6) << "\" y=\"" << num(py(v) + 4) << "\" text-anchor=\"end\">"
        << num(v, tick_digits(y_step)) << "</text>\n";
  for (double v = std::ceil(x_min / x_step) * x_step; v <= x_max + x_step / 100; v += x_step)
    out << "<text x=\"" << num(px(v)) << "\" y=\"" << num(top + plot_h + 16)
        << "\" text-anchor=\"middle\">" << num(v, tick_digits(x_step)) << "</text>\n";
  for (const auto& m : markers) {
    if (m.x < x_min || m.x > x_max) continue;
    out << "<line x1=\"" << num(px(m.x)) << "\" x2=\"" << num(px(m.x)) << "\" y1=\"" << num(top)
        << "\" y2=\"" << num(top + plot_h)
        << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/><text x=\"" << num(px(m.x) + 2)
        << "\" y=\"" << num(top + 10) << "\" font-size=\"10\" fill=\"#666\">" << escape_xml(m.label)
        << "</text>\n";
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const char* colour = kSeriesColours[k % (sizeof kSeriesColours / sizeof kSeriesColours[0])];
    out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
    const std::size_t shown = std::min(n, std::max<std::size_t>(max_points, 2));
    for (std::size_t j = 0; j < shown; ++j) {
      const std::size_t i = shown < 2 ? j : j * (n - 1) / (shown - 1);
      out << (j ? " " : "") << num(px(s.x[i])) << "," << num(py(s.y[i]));
    }
    out << "\"><title>" << escape_xml(s.name) << "</title></polyline>\n";
    const double ly = top + 14 + 18.0 * static_cast<double>(k);
    out << "<line x1=\"" << num(left + plot_w + 12) << "\" x2=\"" << num(left + plot_w + 34)
        << "\" y1=\"" << num(ly) << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour
        << "\" stroke-width=\"3\"/><text x=\"" << num(left + plot_w + 40) << "\" y=\""
        << num(ly + 4) << "\">" << escape_xml(s.name) << "</text>\n";
  }
  out << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(plot_w)
      << "\" height=\"" << num(plot_h) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  out << "<text x=\"" << num(left + plot_w / 2) << "\" y=\"" << num(height - 6)
      << "\" text-anchor=\"middle\">" << escape_xml(x_label) << "</text>\n";
  out << "<text transform=\"translate(14 " << num(top + plot_h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape_xml(y_label) << "</text>\n";
  out << "</svg>";
  return out.str();
}

namespace {

std::string state_text(const foon::ObjectState& state) {
  std::string text = state.name;
  if (state.relative_object) text += " [" + *state.relative_object + "]";
  if (state.ingredients) {
    text += " {";
    for (std::size_t i = 0; i < state.ingredients->size(); ++i)
      text += (i ? ", " : "") + (*state.ingredients)[i];
    text += "}";
  }
  return text;
}

struct GraphNode {
  bool motion = false;
  std::vector<std::string> lines;  ///< first line bold
  std::string fill, stroke;
  bool goal = false;
  int layer = 0;
  double x = 0, y = 0, w = 0, h = 0;
  std::vector<std::size_t> predecessors;
};

double text_width(const std::string& s) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80 ? 1 : 0;
  return 6.6 * static_cast<double>(chars);
}

}  // namespace

std::string svg_foon_graph(const std::string& id, const foon::FoonGraph& graph) {
  const std::size_t n_objects = graph.objects().size();
  const std::size_t n_units = graph.units().size();
  std::vector<GraphNode> nodes(n_objects + n_units);
  std::vector<bool> is_input(n_objects, false), is_output(n_objects, false);
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t u = 0; u < n_units; ++u) {
    const auto& unit = graph.units()[u];
    for (const auto& in : unit.inputs) {
      is_input[in.node] = true;
      edges.emplace_back(in.node, n_objects + u);
    }
    for (const auto& out : unit.outputs) {
      is_output[out.node] = true;
      edges.emplace_back(n_objects + u, out.node);
    }
  }
  for (std::size_t i = 0; i < n_objects; ++i) {
    const auto& object = graph.object(i);
    GraphNode& node = nodes[i];
    node.lines.push_back(object.type);
    std::string states;
    for (const auto& s : object.states) states += (states.empty() ? "" : ", ") + state_text(s);
    // Long state lists wrap at about 34 characters.
    while (!states.empty()) {
      std::size_t cut = states.size();
      if (cut > 34) {
        cut = states.rfind(", ", 34);
        cut = cut == std::string::npos || cut == 0 ? 34 : cut + 1;
      }
      std::string line = states.substr(0, cut);
      while (!line.empty() && line.back() == ' ') line.pop_back();
      node.lines.push_back(line);
      states.erase(0, cut);
      while (!states.empty() && states.front() == ' ') states.erase(states.begin());
    }
    node.goal = object.is_goal;
    node.fill = is_input[i] && is_output[i] ? "#cfe0fa" : is_input[i] ? "#c9efc9" : "#e5d3f7";
    node.stroke = is_input[i] && is_output[i] ? "#3d6bb3" : is_input[i] ? "#3c8c3c" : "#7b4fa8";
    double w = 0;
    for (const auto& l : node.lines) w = std::max(w, text_width(l));
    node.w = w + 34;
    node.h = 16.0 * static_cast<double>(node.lines.size()) + 14;
  }
  for (std::size_t u = 0; u < n_units; ++u) {
    GraphNode& node = nodes[n_objects + u];
    node.motion = true;
    node.lines.push_back(graph.units()[u].motion.type);
    node.fill = "#ffe2b0";
    node.stroke = "#b36b00";
    node.w = text_width(node.lines[0]) + 22;
    node.h = 26;
  }
  // Longest-path layers; an output that is also an input of the same unit (a
  // tool left as it was) does not push itself down. Bounded passes end cycles.
  for (std::size_t pass = 0; pass < nodes.size() + 1; ++pass) {
    bool changed = false;
    for (std::size_t u = 0; u < n_units; ++u) {
      const auto& unit = graph.units()[u];
      int layer = 1;
      for (const auto& in : unit.inputs) layer = std::max(layer, nodes[in.node].layer + 1);
      if (nodes[n_objects + u].layer != layer) nodes[n_objects + u].layer = layer, changed = true;
      for (const auto& out : unit.outputs) {
        const bool also_input =
            std::any_of(unit.inputs.begin(), unit.inputs.end(),
                        [&](const foon::UnitObject& in) { return in.node == out.node; });
        if (!also_input && nodes[out.node].layer < layer + 1)
          nodes[out.node].layer = layer + 1, changed = true;
      }
    }
    if (!changed) break;
  }
  // Nodes no unit makes sit just above their first use instead of all in the top row.
  for (std::size_t i = 0; i < n_objects; ++i) {
    int first_use = -1;
    bool made = false;
    for (std::size_t u = 0; u < n_units; ++u) {
      const auto& unit = graph.units()[u];
      const auto is = [&](const foon::UnitObject& o) { return o.node == i; };
      const bool input = std::any_of(unit.inputs.begin(), unit.inputs.end(), is);
      made = made || (!input && std::any_of(unit.outputs.begin(), unit.outputs.end(), is));
      if (input && (first_use < 0 || nodes[n_objects + u].layer < first_use))
        first_use = nodes[n_objects + u].layer;
    }
    if (!made && first_use > 0) nodes[i].layer = first_use - 1;
  }
  for (const auto& [from, to] : edges) nodes[to].predecessors.push_back(from);

  std::map<int, std::vector<std::size_t>> layers;
  for (std::size_t i = 0; i < nodes.size(); ++i) layers[nodes[i].layer].push_back(i);
  for (auto& [layer, members] : layers) {
    if (layer == 0) {
      double x0 = 0;
      for (std::size_t m : members) nodes[m].x = x0 + nodes[m].w / 2, x0 += nodes[m].w + 18;
      continue;
    }
    std::vector<std::pair<double, std::size_t>> keyed;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const GraphNode& node = nodes[members[k]];
      double sum = 0;
      std::size_t count = 0;
      for (std::size_t p : node.predecessors)
        if (nodes[p].layer < layer) sum += nodes[p].x, ++count;
      keyed.emplace_back(count ? sum / static_cast<double>(count) : 1e9 + static_cast<double>(k),
                         members[k]);
    }
    std::stable_sort(keyed.begin(), keyed.end());
    for (std::size_t k = 0; k < keyed.size(); ++k) members[k] = keyed[k].second;
    // Provisional x (left to right) so the next layer can sort by it.
    double x = 0;
    for (std::size_t m : members) nodes[m].x = x + nodes[m].w / 2, x += nodes[m].w + 18;
  }
  // Final coordinates: rows centred on the widest.
  const double gap = 18, margin = 16, row_gap = 46;
  double widest = 0;
  std::vector<double> row_widths, row_heights;
  for (const auto& [layer, members] : layers) {
    double w = 0, h = 0;
    for (std::size_t m : members) w += nodes[m].w + gap, h = std::max(h, nodes[m].h);
    row_widths.push_back(w - gap);
    row_heights.push_back(h);
    widest = std::max(widest, w - gap);
  }
  double y = margin;
  std::size_t row = 0;
  for (const auto& [layer, members] : layers) {
    double x = margin + (widest - row_widths[row]) / 2;
    for (std::size_t m : members) {
      nodes[m].x = x + nodes[m].w / 2;
      nodes[m].y = y + row_heights[row] / 2;
      x += nodes[m].w + gap;
    }
    y += row_heights[row] + row_gap;
    ++row;
  }
  const double width = widest + 2 * margin, height = std::max(y - row_gap + margin, 2 * margin);

  std::ostringstream out;
  out << svg_open(id, width, height, "FOON: " + std::to_string(n_units) + " functional units");
  out << "<defs><marker id=\"" << escape_xml(id)
      << "-arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" "
         "markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 "
         "L0,10 z\" "
         "fill=\"#555\"/></marker></defs>\n";
  for (const auto& [from, to] : edges) {
    const GraphNode& a = nodes[from];
    const GraphNode& b = nodes[to];
    const double x1 = a.x, y1 = a.y + a.h / 2, x2 = b.x, y2 = b.y - b.h / 2;
    const double bend = std::max(20.0, (y2 - y1) / 2);
    out << "<path d=\"M" << num(x1) << "," << num(y1) << " C" << num(x1) << "," << num(y1 + bend)
        << " " << num(x2) << "," << num(y2 - bend) << " " << num(x2) << "," << num(y2)
        << "\" fill=\"none\" stroke=\"#777\" stroke-width=\"1.2\" marker-end=\"url(#"
        << escape_xml(id) << "-arrow)\"/>\n";
  }
  for (const auto& node : nodes) {
    std::string all;
    for (const auto& l : node.lines) all += (all.empty() ? "" : "\n") + l;
    out << "<g class=\"" << (node.motion ? "motion-node" : "object-node") << "\"><title>"
        << escape_xml(all) << "</title>";
    if (node.motion) {
      out << "<rect x=\"" << num(node.x - node.w / 2) << "\" y=\"" << num(node.y - node.h / 2)
          << "\" width=\"" << num(node.w) << "\" height=\"" << num(node.h) << "\" rx=\"3\" fill=\""
          << node.fill << "\" stroke=\"" << node.stroke << "\"/>";
    } else {
      out << "<ellipse cx=\"" << num(node.x) << "\" cy=\"" << num(node.y) << "\" rx=\""
          << num(node.w / 2) << "\" ry=\"" << num(node.h / 2) << "\" fill=\"" << node.fill
          << "\" stroke=\"" << node.stroke << "\"/>";
      if (node.goal)
        out << "<ellipse cx=\"" << num(node.x) << "\" cy=\"" << num(node.y) << "\" rx=\""
            << num(node.w / 2 - 4) << "\" ry=\"" << num(node.h / 2 - 4)
            << "\" fill=\"none\" stroke=\"" << node.stroke << "\"/>";
    }
    const double first = node.y - 8.0 * static_cast<double>(node.lines.size() - 1) + 4;
    for (std::size_t k = 0; k < node.lines.size(); ++k)
      out << "<text x=\"" << num(node.x) << "\" y=\"" << num(first + 16.0 * static_cast<double>(k))
          << "\" text-anchor=\"middle\"" << (k == 0 ? " font-weight=\"bold\"" : " font-size=\"11\"")
          << ">" << escape_xml(node.lines[k]) << "</text>";
    out << "</g>\n";
  }
  out << "</svg>";
  return out.str();
}

}  // namespace foon_exec
