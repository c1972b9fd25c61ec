// Plans as sequences of ground actions, and the `sas_plan` text format Fast
// Downward writes: one "(name arg...)" per line, ";" comment lines (the last
// one "; cost = N (unit cost)" or "(general cost)").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foon::pddl {

/// One ground action of a plan.
struct PlanStep {
  std::string action;             ///< lower-case action name
  std::vector<std::string> args;  ///< lower-case object names

  /// "(name a b)"
  std::string text() const;
  bool operator==(const PlanStep& o) const { return action == o.action && args == o.args; }
  bool operator!=(const PlanStep& o) const { return !(*this == o); }
};

struct Plan {
  std::vector<PlanStep> steps;
  std::optional<double> cost;  ///< from the "; cost = " line when present
};

/// Parses `sas_plan` text. Throws foon::ParseError naming `source_name`, line
/// and column on anything that is not a step, a comment or blank, and on a
/// "; cost = " whose number is not finite or below 0 (inf, nan, 1e999, -1).
Plan parse_sas_plan(std::string_view text, const std::string& source_name = "sas_plan");

}  // namespace foon::pddl
