// The inline SVG figures of foon_exec's HTML report (html_report.hpp): a bar
// chart (planning time per macro step), a line plot (joint angles over time)
// and a layered drawing of a FOON. Each function returns one complete
// <svg ...>...</svg> element with the given id; text is XML-escaped, numbers
// are written with fixed precision, so the output depends only on the input.
#pragma once

#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"

namespace foon_exec {

/// `text` with &, <, >, " and ' replaced by entities (for XML text and attributes).
std::string escape_xml(const std::string& text);

struct Bar {
  std::string label;         ///< under the bar ("1", "2", ...)
  std::string tooltip;       ///< shown on hover (the macro action)
  double value = 0.0;        ///< >= 0
  bool highlighted = false;  ///< drawn in red (a failed step)
};

/// A vertical bar chart with a labelled y axis from 0 to the largest value.
std::string svg_bar_chart(const std::string& id, const std::string& title,
                          const std::string& y_label, const std::vector<Bar>& bars);

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;  ///< same length as x
};

/// A vertical dashed line at x with a label at its top (a macro step's start).
struct Marker {
  double x = 0.0;
  std::string label;
};

/// Line plot of several series over a shared x range, with a legend and
/// optional vertical markers. Series with more than `max_points` points are
/// thinned to that many (evenly spaced samples, first and last kept).
std::string svg_line_plot(const std::string& id, const std::string& title,
                          const std::string& x_label, const std::string& y_label,
                          const std::vector<Series>& series, const std::vector<Marker>& markers,
                          std::size_t max_points = 800);

/// The FOON drawn in layers from top to bottom: object nodes (ellipses: type
/// and states; green = only an input, purple = only an output, blue = both;
/// goal nodes with a double border) and motion nodes (boxes), one per
/// functional unit, with arrows from inputs to motion to outputs. A node's
/// layer is its longest path from the start nodes; nodes of a layer are
/// ordered by the mean position of their predecessors.
std::string svg_foon_graph(const std::string& id, const foon::FoonGraph& graph);

}  // namespace foon_exec
