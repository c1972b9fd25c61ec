// The kitchen reading and the plan explanation as `foon pddl` and `foon plan`
// show them: the options that turn the rules off (--literal,
// --no-second-instance, --no-ignore-cleanliness, --no-later-input-as-start),
// the one-line summary on stderr when a rule was applied, the evidence with
// --explain (FILE:LINE: rule: ...), and why there is no plan (the first unit,
// in file order, whose inputs are not there) as text and as JSON.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/planning/kitchen_reading.hpp"
#include "foon/planning/macro_translator.hpp"

namespace foon_cli {

struct ReadingArgs {
  bool literal = false;
  bool no_second_instance = false;
  bool no_ignore_cleanliness = false;
  bool no_later_input_as_start = false;
  bool explain = false;

  foon::KitchenRuleOptions rules() const;
};

/// Adds the reading options to a subcommand.
void add_reading_options(CLI::App& command, ReadingArgs& args);

/// Where the units of the graph being planned are written: `file` and one
/// entry per unit, or empty when the graph merges several files.
struct UnitLocations {
  std::string file;
  std::vector<foon::UnitSourceLines> lines;
  /// "FILE:LINE" of a unit's M line (or input `input`'s O line), or "unit N".
  std::string where(std::size_t unit, std::optional<std::size_t> input = std::nullopt) const;
};

/// Reads `graph` as a cook with the options; prints the summary (and with
/// --explain the evidence) on stderr.
foon::KitchenReading read_for_planning(const foon::FoonGraph& graph, const ReadingArgs& args,
                                       const UnitLocations& where);

/// Why `translation` (of `reading.graph`) has no plan, on stderr.
void print_plan_explanation(const foon::FoonGraph& original, const foon::KitchenReading& reading,
                            const foon::MacroTranslation& translation, const UnitLocations& where);
/// The same as JSON: {"blocked_unit": {...}, "inputs": [...], "goal_missing": [...]}.
nlohmann::json plan_explanation_json(const foon::FoonGraph& original,
                                     const foon::KitchenReading& reading,
                                     const foon::MacroTranslation& translation,
                                     const UnitLocations& where);

}  // namespace foon_cli
