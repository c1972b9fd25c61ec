// Reading a foon_exec --out directory: see run_output.hpp.
#include "run_output.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "foon/error.hpp"

namespace foon_exec {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The text of a nlohmann parse error after its "[json.exception...] parse error at ...: " prefix.
std::string json_error_text(const std::string& what) {
  const std::size_t colon = what.find(": ");
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

[[noreturn]] void shape_error(const fs::path& file, const std::string& message) {
  throw foon::InputError(file.string() + ": " + message);
}

void require(const json& object, const char* key, json::value_t type, const char* type_name,
             const fs::path& file, const std::string& where) {
  const std::string name = where.empty() ? std::string(key) : where + "." + key;
  if (!object.contains(key)) shape_error(file, "missing field \"" + name + "\"");
  const json& v = object[key];
  const bool ok = type == json::value_t::number_unsigned ? v.is_number_unsigned()
                  : type == json::value_t::number_float  ? v.is_number()
                                                         : v.type() == type;
  if (!ok) shape_error(file, "field \"" + name + "\" must be " + type_name);
}

void check_optional(const json& object, const char* key, json::value_t type, const char* type_name,
                    const fs::path& file, const std::string& where) {
  if (object.contains(key) && !object[key].is_null())
    require(object, key, type, type_name, file, where);
}

/// Splits one CSV line at commas (the files foon_exec writes quote nothing).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (auto& f : fields) {
    while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
  }
  return fields;
}

/// A CSV file read line by line with its header's column positions.
class CsvReader {
 public:
  explicit CsvReader(const fs::path& file) : file_(file), in_(file) {
    if (!in_) throw foon::IoError(file.string() + ": cannot open");
    std::string header;
    if (!std::getline(in_, header))
      throw foon::ParseError(file.string(), 1, 0, "empty file (no header)");
    line_ = 1;
    const auto names = split_csv(header);
    for (std::size_t i = 0; i < names.size(); ++i) columns_[names[i]] = i;
  }

  std::size_t column(const std::string& name) const {
    const auto it = columns_.find(name);
    if (it == columns_.end())
      throw foon::ParseError(file_.string(), 1, 0, "header has no column \"" + name + "\"");
    return it->second;
  }

  /// The next non-empty row; false at the end of the file.
  bool next(std::vector<std::string>& fields) {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      if (text.find_first_not_of(" \r") == std::string::npos) continue;
      fields = split_csv(text);
      if (fields.size() < columns_.size())
        fail("expected " + std::to_string(columns_.size()) + " fields but found " +
             std::to_string(fields.size()));
      return true;
    }
    if (in_.bad()) throw foon::IoError(file_.string() + ": read error");
    return false;
  }

  double number(const std::vector<std::string>& fields, std::size_t column,
                const char* name) const {
    const std::string& text = fields[column];
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
        !std::isfinite(value))
      fail(std::string("column ") + name + ": \"" + text + "\" is not a finite number");
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw foon::ParseError(file_.string(), line_, 0, message);
  }

 private:
  fs::path file_;
  std::ifstream in_;
  std::size_t line_ = 0;
  std::unordered_map<std::string, std::size_t> columns_;
};

}  // namespace

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw foon::IoError(file.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw foon::IoError(file.string() + ": read error");
  return text.str();
}

json read_json_file(const fs::path& file) {
  const std::string text = read_text_file(file);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is the 1-based offset of the character the parser stopped at.
    const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw foon::ParseError(file.string(), line, column, json_error_text(e.what()));
  } catch (const json::exception& e) {  // a number beyond double, e.g. 1e400
    throw foon::InputError(file.string() + ": " + json_error_text(e.what()));
  }
}

json read_results_json(const fs::path& file) {
  json results = read_json_file(file);
  if (!results.is_object()) shape_error(file, "expected a JSON object (a foon_exec --json report)");
  require(results, "recipe", json::value_t::string, "a string", file, "");
  require(results, "mode", json::value_t::string, "a string", file, "");
  require(results, "trials", json::value_t::array, "an array", file, "");
  require(results, "summary", json::value_t::object, "an object", file, "");
  for (std::size_t i = 0; i < results["trials"].size(); ++i) {
    const json& trial = results["trials"][i];
    const std::string where = "trials[" + std::to_string(i) + "]";
    if (!trial.is_object()) shape_error(file, where + " must be an object");
    require(trial, "seed", json::value_t::number_unsigned, "an unsigned integer", file, where);
    require(trial, "success", json::value_t::boolean, "true or false", file, where);
  }
  return results;
}

json read_trial_json(const fs::path& file) {
  json trial = read_json_file(file);
  if (!trial.is_object()) shape_error(file, "expected a JSON object (a trial record)");
  require(trial, "seed", json::value_t::number_unsigned, "an unsigned integer", file, "");
  require(trial, "success", json::value_t::boolean, "true or false", file, "");
  check_optional(trial, "failure", json::value_t::string, "a string or null", file, "");
  check_optional(trial, "macro_planning_s", json::value_t::number_float, "a number", file, "");
  check_optional(trial, "macro_plan", json::value_t::array, "an array", file, "");
  if (trial.contains("macro_plan") && trial["macro_plan"].is_array())
    for (const auto& action : trial["macro_plan"])
      if (!action.is_string()) shape_error(file, "\"macro_plan\" must hold strings");
  check_optional(trial, "steps", json::value_t::array, "an array", file, "");
  if (trial.contains("steps") && trial["steps"].is_array()) {
    for (std::size_t i = 0; i < trial["steps"].size(); ++i) {
      const json& step = trial["steps"][i];
      const std::string where = "steps[" + std::to_string(i) + "]";
      if (!step.is_object()) shape_error(file, where + " must be an object");
      require(step, "index", json::value_t::number_unsigned, "an unsigned integer", file, where);
      require(step, "macro_action", json::value_t::string, "a string", file, where);
      check_optional(step, "micro_plan", json::value_t::array, "an array", file, where);
      check_optional(step, "planning_s", json::value_t::number_float, "a number", file, where);
      check_optional(step, "sim_s_start", json::value_t::number_float, "a number", file, where);
      check_optional(step, "sim_s_end", json::value_t::number_float, "a number", file, where);
      check_optional(step, "success", json::value_t::boolean, "true or false", file, where);
      check_optional(step, "reason", json::value_t::string, "a string or null", file, where);
    }
  }
  return trial;
}

std::vector<TrajectorySample> read_trajectory_csv(const fs::path& file) {
  CsvReader csv(file);
  const std::size_t t_col = csv.column("t_s");
  const std::size_t step_col = csv.column("step");
  std::array<std::size_t, 7> joint_cols{};
  std::array<std::string, 7> joint_names;
  for (std::size_t j = 0; j < 7; ++j) {
    joint_names[j] = "a" + std::to_string(j + 1) + "_rad";
    joint_cols[j] = csv.column(joint_names[j]);
  }
  std::vector<TrajectorySample> samples;
  std::vector<std::string> fields;
  while (csv.next(fields)) {
    TrajectorySample s;
    s.t_s = csv.number(fields, t_col, "t_s");
    const double step = csv.number(fields, step_col, "step");
    if (step < 0 || step != std::floor(step) || step > 1e6)
      csv.fail("column step: \"" + fields[step_col] + "\" is not a step number");
    s.step = static_cast<int>(step);
    for (std::size_t j = 0; j < 7; ++j)
      s.joints_rad[j] = csv.number(fields, joint_cols[j], joint_names[j].c_str());
    if (!samples.empty() && s.t_s < samples.back().t_s) csv.fail("t_s goes backwards");
    samples.push_back(s);
  }
  return samples;
}

std::optional<std::size_t> PoseTrack::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i] == name) return i;
  return std::nullopt;
}

PoseTrack read_poses_csv(const fs::path& file) {
  CsvReader csv(file);
  const std::size_t t_col = csv.column("t_s");
  const std::size_t body_col = csv.column("body");
  const char* names[7] = {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"};
  std::size_t cols[7];
  for (std::size_t i = 0; i < 7; ++i) cols[i] = csv.column(names[i]);

  PoseTrack track;
  std::unordered_map<std::string, std::size_t> index;
  // Rows per sample, then filled forward (and backward for bodies that appear late).
  std::vector<std::vector<std::optional<BodyPose>>> rows;
  std::vector<std::string> fields;
  while (csv.next(fields)) {
    const double t = csv.number(fields, t_col, "t_s");
    const std::string& body = fields[body_col];
    if (body.empty()) csv.fail("column body is empty");
    BodyPose pose;
    double v[7];
    for (std::size_t i = 0; i < 7; ++i) v[i] = csv.number(fields, cols[i], names[i]);
    pose.position_m = Eigen::Vector3d(v[0], v[1], v[2]);
    Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (q.norm() < 1e-9) csv.fail("quaternion (qw, qx, qy, qz) is zero");
    pose.orientation = q.normalized();
    if (track.times_s.empty() || t > track.times_s.back()) {
      track.times_s.push_back(t);
      rows.emplace_back();
    } else if (t < track.times_s.back()) {
      csv.fail("t_s goes backwards (rows of one sample must be consecutive)");
    }
    auto [it, added] = index.emplace(body, track.bodies.size());
    if (added) track.bodies.push_back(body);
    auto& row = rows.back();
    if (row.size() <= it->second) row.resize(it->second + 1);
    row[it->second] = pose;
  }
  const std::size_t n = track.bodies.size();
  std::vector<std::optional<BodyPose>> first(n);
  for (const auto& row : rows)
    for (std::size_t b = 0; b < row.size(); ++b)
      if (row[b] && !first[b]) first[b] = row[b];
  std::vector<BodyPose> last(n);
  for (std::size_t b = 0; b < n; ++b) last[b] = *first[b];
  track.frames.reserve(rows.size());
  for (const auto& row : rows) {
    for (std::size_t b = 0; b < row.size(); ++b)
      if (row[b]) last[b] = *row[b];
    track.frames.push_back(last);
  }
  return track;
}

fs::path trial_directory(const fs::path& out_dir, std::uint64_t seed) {
  return out_dir / ("trial_" + std::to_string(seed));
}

fs::path scene_file(const fs::path& trial_dir, std::size_t step, const std::string& side) {
  return trial_dir / ("scene_" + std::to_string(step) + "_" + side + ".json");
}

}  // namespace foon_exec
