// Tuning files: YAML overrides of SkillTuning, checked against the table.
#include "foon/skills/tuning_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

namespace foon::skills {
namespace {

std::size_t line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? static_cast<std::size_t>(mark.line) + 1 : 0;
}

const TuningParameter* find_parameter(const std::string& name) {
  for (const TuningParameter& p : skill_tuning_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

/// The number a scalar holds (the whole text, as strtod reads it; no inf or nan).
bool read_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(value);
}

std::string bounds_text(const TuningParameter& p) {
  return "[" + tuning_number_text(p.min) + ", " + tuning_number_text(p.max) + "]";
}

/// One `key: value` entry of the map, checked; the value to apply.
double checked_value(const std::string& source, const YAML::Node& value, const TuningParameter& p) {
  const std::size_t line = line_of(value);
  if (!value.IsScalar())
    throw TuningFileError(source, line, "'" + p.name + "' must be a number (" + p.unit + ")");
  const std::string text = value.Scalar();
  double number = 0.0;
  if (!read_number(text, number))
    throw TuningFileError(source, line,
                          "'" + p.name + "': '" + text + "' is not a number (" + p.unit + ")");
  if (p.unit == "count" && number != std::floor(number))
    throw TuningFileError(source, line,
                          "'" + p.name + "': " + text + " is not a whole number (a count)");
  if (number < p.min || number > p.max)
    throw TuningFileError(
        source, line,
        "'" + p.name + "': " + text + " " + p.unit + " is out of its bounds " + bounds_text(p));
  return number;
}

}  // namespace

TuningFileError::TuningFileError(std::string file, std::size_t line, std::string message)
    : Error(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

std::string tuning_number_text(double value) {
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

SkillTuning parse_tuning_yaml(const std::string& text, const std::string& source_name,
                              const SkillTuning& base) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::size_t line = e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0;
    throw TuningFileError(source_name, line, "not YAML: " + e.msg);
  }
  SkillTuning tuning = base;
  if (!root || root.IsNull()) return tuning;  // empty: nothing changes
  if (!root.IsMap())
    throw TuningFileError(source_name, line_of(root),
                          "a tuning file is a map of parameter names to numbers (foon_exec "
                          "--print-tuning lists them)");
  std::set<std::string> seen;
  for (const auto& entry : root) {
    const YAML::Node& key = entry.first;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string();
    const TuningParameter* p = find_parameter(name);
    if (!p)
      throw TuningFileError(
          source_name, line_of(key),
          "unknown tuning parameter '" + name + "' (foon_exec --print-tuning lists them)");
    if (!seen.insert(name).second)
      throw TuningFileError(source_name, line_of(key), "'" + name + "' is given twice");
    tuning.*(p->field) = checked_value(source_name, entry.second, *p);
  }
  return tuning;
}

SkillTuning load_tuning_file(const std::filesystem::path& file, const SkillTuning& base) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw TuningFileError(file.string(), 0,
                          std::string("cannot read the tuning file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_tuning_yaml(text.str(), file.string(), base);
}

void print_tuning(std::ostream& out, const SkillTuning& current) {
  const std::vector<TuningParameter>& table = skill_tuning_parameters();
  std::size_t width = 0;
  for (const TuningParameter& p : table)
    width = std::max(width, p.name.size() + 2 + tuning_number_text(current.*(p.field)).size());
  out << "# skill tuning parameters: name: current value  # unit; default; bounds (inclusive); "
         "what it tunes\n";
  for (const TuningParameter& p : table) {
    const std::string head = p.name + ": " + tuning_number_text(current.*(p.field));
    out << head << std::string(width - head.size() + 2, ' ') << "# " << p.unit << "; default "
        << tuning_number_text(p.default_value) << "; bounds " << bounds_text(p) << "; " << p.help
        << "\n";
  }
}

}  // namespace foon::skills
