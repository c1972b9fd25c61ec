// The kitchen reading and the plan explanation on foon's command line.
#include "plan_reading.hpp"

#include <iostream>
#include <map>

#include "foon/planning/plan_explanation.hpp"

namespace foon_cli {

using nlohmann::json;

foon::KitchenRuleOptions ReadingArgs::rules() const {
  foon::KitchenRuleOptions rules;
  rules.second_instance = !literal && !no_second_instance;
  rules.ignore_cleanliness = !literal && !no_ignore_cleanliness;
  rules.later_input_as_start = !literal && !no_later_input_as_start;
  return rules;
}

void add_reading_options(CLI::App& command, ReadingArgs& args) {
  command.add_flag("--literal", args.literal,
                   "Translate the FOON literally: no kitchen-reading rule (see --explain)");
  command.add_flag("--no-second-instance", args.no_second_instance,
                   "Do not read an input in a state its object no longer has as a second object "
                   "of that type (a second bowl)");
  command.add_flag("--no-ignore-cleanliness", args.no_ignore_cleanliness,
                   "Do not let a tool's cleanliness (clean, dirty, washed) block its reuse");
  command.add_flag("--no-later-input-as-start", args.no_later_input_as_start,
                   "Do not take an input that only a later unit makes as there at the start");
  command.add_flag("--explain", args.explain,
                   "List each kitchen-reading rule applied, with the unit (FILE:LINE) it was "
                   "applied to");
}

std::string UnitLocations::where(std::size_t unit, std::optional<std::size_t> input) const {
  if (file.empty() || unit >= lines.size()) return "unit " + std::to_string(unit + 1);
  const foon::UnitSourceLines& l = lines[unit];
  std::size_t line = l.motion ? l.motion : l.first;
  if (input && *input < l.inputs.size() && l.inputs[*input]) line = l.inputs[*input];
  return file + ":" + std::to_string(line);
}

foon::KitchenReading read_for_planning(const foon::FoonGraph& graph, const ReadingArgs& args,
                                       const UnitLocations& where) {
  foon::KitchenReading reading = foon::read_as_cook(graph, args.rules());
  if (reading.applied.empty()) {
    if (args.explain)
      std::cerr << "foon: the units follow in file order as written: no kitchen-reading rule "
                   "applied\n";
    return reading;
  }
  std::map<std::string, std::size_t> count;
  for (const auto& e : reading.applied) ++count[foon::to_string(e.rule)];
  std::string counts;
  for (const auto& [rule, n] : count)
    counts += (counts.empty() ? "" : ", ") + rule + " " + std::to_string(n);
  std::cerr << "foon: read as a cook: " << reading.applied.size() << " rule application"
            << (reading.applied.size() == 1 ? "" : "s") << " (" << counts << ")"
            << (args.explain ? "" : "; --explain lists them, --literal turns them off") << "\n";
  if (!args.explain) return reading;
  for (const auto& e : reading.applied) {
    const auto& unit = graph.units().at(e.unit);
    std::cerr << where.where(e.unit, e.input) << ": " << foon::to_string(e.rule) << ": unit "
              << e.unit + 1 << " (" << unit.motion.type << "), input '" << e.object << "' read as '"
              << e.instance << "': " << e.detail << "\n";
  }
  return reading;
}

namespace {

std::string unit_text(const foon::FoonGraph& graph, std::size_t unit, const UnitLocations& where) {
  return "unit " + std::to_string(unit + 1) + " (" + where.where(unit) + ", " +
         graph.units().at(unit).motion.type + ")";
}

json atoms_json(const std::vector<foon::pddl::Atom>& atoms) {
  json out = json::array();
  for (const auto& atom : atoms) out.push_back(foon::atoms_text({atom}));
  return out;
}

}  // namespace

void print_plan_explanation(const foon::FoonGraph& original, const foon::KitchenReading& reading,
                            const foon::MacroTranslation& translation, const UnitLocations& where) {
  const foon::PlanExplanation why = foon::explain_plan_failure(reading.graph, translation);
  if (!why.blocked_unit) {
    if (!why.goal_missing.empty())
      std::cerr << "foon: every unit applies in file order, but the goal does not hold at the "
                   "end: "
                << foon::atoms_text(why.goal_missing)
                << " (a later unit undoes it, or the goal names a state no unit makes)\n";
    return;
  }
  const std::size_t u = *why.blocked_unit;
  std::cerr << "foon: with the units done in file order, " << unit_text(original, u, where)
            << " is the first whose inputs are not there:\n";
  for (const auto& input : why.inputs) {
    std::cerr << "  " << where.where(u, input.input) << ": input '" << input.object << "' needs "
              << foon::atoms_text(input.missing) << "; the units before it left "
              << foon::atoms_text(input.instead);
    if (input.left_by)
      std::cerr << " (last changed by " << unit_text(original, *input.left_by, where) << ")";
    std::cerr << "\n";
  }
  if (!why.other_missing.empty())
    std::cerr << "  also missing: " << foon::atoms_text(why.other_missing) << "\n";
  std::cerr << "  ("
            << (reading.literal ? "translated literally"
                                : "read as a cook; --explain lists the rules applied")
            << ")\n";
}

json plan_explanation_json(const foon::FoonGraph& original, const foon::KitchenReading& reading,
                           const foon::MacroTranslation& translation, const UnitLocations& where) {
  const foon::PlanExplanation why = foon::explain_plan_failure(reading.graph, translation);
  json out{{"goal_missing", atoms_json(why.goal_missing)}};
  if (!why.blocked_unit) return out;
  const std::size_t u = *why.blocked_unit;
  json inputs = json::array();
  for (const auto& input : why.inputs) {
    json entry{{"object", input.object},
               {"where", where.where(u, input.input)},
               {"missing", atoms_json(input.missing)},
               {"instead", atoms_json(input.instead)}};
    if (input.left_by) entry["left_by_unit"] = *input.left_by + 1;
    inputs.push_back(entry);
  }
  out["blocked_unit"] = json{{"unit", u + 1},
                             {"where", where.where(u)},
                             {"motion", original.units().at(u).motion.type},
                             {"inputs", inputs},
                             {"other_missing", atoms_json(why.other_missing)}};
  return out;
}

}  // namespace foon_cli
