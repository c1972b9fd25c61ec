// Private helpers shared by FastDownwardPlanner's two backends: reading
// what a Fast Downward run leaves (its log, exit codes, plan files) and
// keeping a call's files. See fast_downward_run.hpp.
#include "planning/fast_downward_run.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "foon/error.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/writer.hpp"

namespace foon::detail {
namespace {

namespace fs = std::filesystem;

constexpr const char* kInstallHint =
    "Install Fast Downward with scripts/setup.sh, or run `pip install up-fast-downward==1.0.0` "
    "(in a virtual environment) and set FOON_FAST_DOWNWARD to the fast-downward.py it installs "
    "(.../site-packages/up_fast_downward/downward/fast-downward.py).";

constexpr std::size_t kMaxMessageLines = 30;

}  // namespace

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(pos, end - pos));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    pos = end + 1;
  }
  return lines;
}

/// A line without Fast Downward's "[t=0.01s, 10156 KB] " prefix.
static std::string_view without_time_prefix(std::string_view line) {
  if (starts_with(line, "[t=")) {
    const std::size_t close = line.find("] ");
    if (close != std::string_view::npos) return line.substr(close + 2);
  }
  return line;
}

std::string signal_text(int sig) {
  std::string out = "signal " + std::to_string(sig);
  const char* name = ::strsignal(sig);
  if (name != nullptr) out += std::string(" (") + name + ")";
  return out;
}

// ---- log interpretation -------------------------------------------------------

static std::optional<std::int64_t> parse_count(std::string_view line, std::string_view word) {
  // "Expanded 3 state(s)." (not "Expanded until last jump: 0 state(s).")
  if (!starts_with(line, word)) return std::nullopt;
  std::string_view rest = line.substr(word.size());
  if (rest.empty() || !std::isdigit(static_cast<unsigned char>(rest.front()))) return std::nullopt;
  std::size_t n = 0;
  while (n < rest.size() && std::isdigit(static_cast<unsigned char>(rest[n]))) ++n;
  if (!starts_with(rest.substr(n), " state")) return std::nullopt;
  try {
    return std::stoll(std::string(rest.substr(0, n)));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

static std::optional<double> parse_seconds(std::string_view line, std::string_view label) {
  // "Search time: 0.000174s"
  if (!starts_with(line, label)) return std::nullopt;
  std::string rest = trim(line.substr(label.size()));
  if (!rest.empty() && rest.back() == 's') rest.pop_back();
  if (rest.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str() || *end != '\0') return std::nullopt;
  return v;
}

void parse_statistics(const std::string& log, PlannerStatistics& stats) {
  for (const std::string& raw : split_lines(log)) {
    const std::string_view line = without_time_prefix(raw);
    if (auto v = parse_count(line, "Expanded ")) stats.expanded_states = v;
    if (auto v = parse_count(line, "Generated ")) stats.generated_states = v;
    if (auto v = parse_count(line, "Evaluated ")) stats.evaluated_states = v;
    if (auto v = parse_seconds(line, "Search time:")) stats.search_time_s = v;
    if (auto v = parse_seconds(line, "Total time:")) stats.total_time_s = v;
  }
}

/// The last "<component> exit code: N" line of the driver, if any.
std::optional<int> component_exit_code(const std::string& log, std::string_view component) {
  const std::string marker = std::string(component) + " exit code: ";
  std::optional<int> code;
  for (const std::string& line : split_lines(log)) {
    if (!starts_with(line, marker)) continue;
    try {
      code = std::stoi(line.substr(marker.size()));
    } catch (const std::exception&) {
    }
  }
  return code;
}

/// Undoes the escapes of a Python bytes/str literal body (\n, \t, \\, \', \xNN).
static std::string unescape_python(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char c = s[++i];
    switch (c) {
      case 'n':
        out += '\n';
        break;
      case 't':
        out += '\t';
        break;
      case 'r':
        break;
      case 'x':
        if (i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
          out += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
          i += 2;
        } else {
          out += "\\x";
        }
        break;
      default:
        out += c;  // \\ \' \"
    }
  }
  return out;
}

/// The driver prints a failing translator's stderr as a bytes literal
/// (b'Traceback ...\n'); such a line becomes the lines it contains.
static std::vector<std::string> expand_bytes_literals(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    std::size_t at = std::string::npos;
    for (const char* open : {"b'", "b\""}) {
      const std::size_t p = line.find(open);
      if (p != std::string::npos && (p == 0 || line[p - 1] == ' ')) at = std::min(at, p);
    }
    const char quote = at == std::string::npos ? '\0' : line[at + 1];
    if (at == std::string::npos || line.size() < at + 3 || line.back() != quote) {
      out.push_back(line);
      continue;
    }
    const std::string before = trim(std::string_view(line).substr(0, at));
    if (!before.empty()) out.push_back(before);
    for (std::string& l : split_lines(
             unescape_python(std::string_view(line).substr(at + 2, line.size() - at - 3)))) {
      out.push_back(std::move(l));
    }
  }
  return out;
}

/// The lines a user needs from one component's part of the log (between
/// `start_marker` and "<component> exit code:", or the whole log when the
/// markers are missing): without progress, timing and driver chatter, and with
/// Python tracebacks reduced to their exception line.
std::vector<std::string> error_lines(const std::string& log, std::string_view start_marker,
                                     std::string_view component) {
  std::vector<std::string> all = split_lines(log);
  std::size_t begin = 0;
  std::size_t end = all.size();
  for (std::size_t i = all.size(); !start_marker.empty() && i-- > 0;) {
    if (all[i].find(start_marker) != std::string::npos) {
      begin = i + 1;
      break;
    }
  }
  const std::string end_marker = std::string(component) + " exit code:";
  for (std::size_t i = begin; !component.empty() && i < all.size(); ++i) {
    if (starts_with(all[i], end_marker)) {
      end = i;
      break;
    }
  }
  std::vector<std::string> section(all.begin() + static_cast<std::ptrdiff_t>(begin),
                                   all.begin() + static_cast<std::ptrdiff_t>(end));
  section = expand_bytes_literals(section);

  std::vector<std::string> out;
  bool in_traceback = false;
  for (const std::string& raw : section) {
    const std::string line = trim(raw);
    if (in_traceback) {
      if (!raw.empty() && (raw[0] == ' ' || raw[0] == '\t')) continue;
      in_traceback = false;
    }
    if (line.empty() || starts_with(line, "INFO ") || starts_with(raw, "[t=")) continue;
    if (starts_with(line, "Traceback (most recent call last)")) {
      in_traceback = true;
      continue;
    }
    if (ends_with(line, "wall-clock]") || ends_with(line, "...") ||
        starts_with(line, "Peak memory:") || starts_with(line, "Remove intermediate file") ||
        starts_with(line, "Driver aborting") || starts_with(line, "Parsing problem") ||
        starts_with(line, "Parsing domain")) {
      continue;
    }
    out.push_back(raw.size() > 0 && raw[0] == '\t' ? "  " + line : line);
  }
  if (out.size() > kMaxMessageLines) {
    out.erase(out.begin() + kMaxMessageLines, out.end());
    out.push_back("... (see the planner log)");
  }
  return out;
}

/// The last lines of the log, for failures without a better explanation.
std::vector<std::string> last_lines(const std::string& log, std::size_t n) {
  std::vector<std::string> lines;
  for (std::string& l : split_lines(log)) {
    if (!trim(l).empty()) lines.push_back(std::move(l));
  }
  if (lines.size() > n) lines.erase(lines.begin(), lines.end() - static_cast<std::ptrdiff_t>(n));
  return lines;
}

std::string with_lines(std::string message, const std::vector<std::string>& lines) {
  if (lines.empty()) return message;
  message += ":";
  for (const std::string& l : lines) message += "\n  " + l;
  return message;
}

const char* exit_code_name(int code) {
  switch (code) {
    case 20:
      return "translator out of memory";
    case 21:
      return "translator out of time";
    case 22:
      return "search out of memory";
    case 23:
      return "search out of time";
    case 24:
      return "search out of memory and time";
    case 30:
      return "translator critical error";
    case 31:
      return "translator input error";
    case 32:
      return "search critical error";
    case 33:
      return "search input error";
    case 34:
      return "search does not support the task";
    case 35:
      return "driver critical error";
    case 36:
      return "driver input error";
    case 37:
      return "driver does not support the request";
    default:
      return nullptr;
  }
}

std::string code_text(int code) {
  std::string out = "exit code " + std::to_string(code);
  if (const char* name = exit_code_name(code)) out += std::string(", ") + name;
  return out;
}

// ---- files --------------------------------------------------------------------

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw IoError("cannot write '" + path.string() + "'");
}

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_plan_file_name(const std::string& name, long& number) {
  if (name == "sas_plan") {
    number = -1;
    return true;
  }
  if (!starts_with(name, "sas_plan.") || name.size() == 9) return false;
  const std::string digits = name.substr(9);
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    return false;
  }
  number = std::stol(digits);
  return true;
}

/// sas_plan, or the highest-numbered sas_plan.N when an anytime search wrote several.
std::optional<fs::path> last_plan_file(const fs::path& dir) {
  std::optional<fs::path> best;
  long best_number = -2;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    long number = 0;
    if (!e.is_regular_file(ec) || !is_plan_file_name(e.path().filename().string(), number))
      continue;
    if (number > best_number) {
      best_number = number;
      best = e.path();
    }
  }
  return best;
}

/// Copies the call's files into `keep`, first removing plan and SAS files of an
/// earlier call there so that what is left belongs to this call.
void keep_files(const fs::path& from, const fs::path& keep) {
  std::error_code ec;
  fs::create_directories(keep, ec);
  if (ec) throw IoError("cannot create '" + keep.string() + "': " + ec.message());
  for (const fs::directory_entry& e : fs::directory_iterator(keep, ec)) {
    long number = 0;
    const std::string name = e.path().filename().string();
    if (is_plan_file_name(name, number) || name == "output.sas") fs::remove(e.path(), ec);
  }
  // Each file whole or not at all (temporary file + rename, as every output
  // of foon): a full disk leaves the previous copy, never a truncated one.
  for (const fs::directory_entry& e : fs::directory_iterator(from)) {
    if (!e.is_regular_file()) continue;
    const std::optional<std::string> text = read_file(e.path());
    if (!text)
      throw IoError("cannot read '" + e.path().string() + "' to keep it in '" + keep.string() +
                    "'");
    pddl::write_text_file_atomically(keep / e.path().filename(), *text);
  }
}

PlanResult planner_missing(std::string message) {
  PlanResult r;
  r.status = PlanStatus::PlannerMissing;
  r.message = std::move(message) + ". " + kInstallHint;
  return r;
}

std::string format_seconds(double s) {
  std::ostringstream ss;
  ss << s;
  return ss.str();
}

PlanFile read_last_plan(const fs::path& dir) {
  PlanFile out;
  const std::optional<fs::path> file = last_plan_file(dir);
  if (!file) return out;
  out.found = true;
  out.name = file->filename().string();
  const std::optional<std::string> text = read_file(*file);
  if (!text) {
    out.error = "Fast Downward wrote " + out.name + " but it cannot be read";
    return out;
  }
  try {
    out.plan = pddl::parse_sas_plan(*text, out.name);
  } catch (const ParseError& e) {
    out.error = std::string("Fast Downward wrote a plan that cannot be read: ") + e.what();
  }
  return out;
}

void validate_plan_result(PlanResult& result, const pddl::Domain& domain,
                          const pddl::Problem& problem) {
  if (!result.solved()) return;
  const pddl::PlanValidation v = pddl::validate_plan(domain, problem, result.steps);
  if (v.valid) return;
  result.status = PlanStatus::PlannerError;
  result.message = "Fast Downward returned a plan that is not valid (" +
                   std::string(pddl::to_string(v.failure)) + "): " + v.message;
  result.steps.clear();
  result.cost = 0.0;
}

void check_plan_steps(PlanResult& result, const pddl::Domain& domain,
                      const pddl::Problem& problem) {
  if (!result.solved()) return;
  std::unordered_map<std::string, std::size_t> arity;
  for (const pddl::Action& a : domain.actions) arity.emplace(a.name, a.parameters.size());
  std::unordered_set<std::string> names;
  for (const pddl::TypedName& c : domain.constants) names.insert(c.name);
  for (const pddl::TypedName& o : problem.objects) names.insert(o.name);
  std::string why;
  for (std::size_t i = 0; i < result.steps.size() && why.empty(); ++i) {
    const pddl::PlanStep& s = result.steps[i];
    const std::string step = "step " + std::to_string(i + 1) + " " + s.text();
    const auto it = arity.find(s.action);
    if (it == arity.end()) {
      why = step + " names no action of the domain";
    } else if (it->second != s.args.size()) {
      why = step + " has " + std::to_string(s.args.size()) + " arguments; action '" + s.action +
            "' takes " + std::to_string(it->second);
    } else {
      for (const std::string& arg : s.args) {
        if (names.count(arg) == 0) {
          why = step + ": '" + arg +
                "' is neither an object of the problem nor a constant of the domain";
          break;
        }
      }
    }
  }
  if (why.empty()) return;
  result.status = PlanStatus::PlannerError;
  result.message = "Fast Downward returned a plan that does not fit the task: " + why;
  result.steps.clear();
  result.cost = 0.0;
}

bool classify_no_plan_exit_code(int code, PlanResult& result) {
  if (code >= 10 && code <= 19) {
    result.status = PlanStatus::Unsolvable;
    switch (code) {
      case 10:
        result.message = "Fast Downward's translator proved the task unsolvable (exit code 10)";
        break;
      case 11:
        result.message = "Fast Downward's search proved the task unsolvable (exit code 11)";
        break;
      case 12:
        result.message =
            "Fast Downward's search ended without a plan, but the search configuration is "
            "incomplete, so no proof of unsolvability (exit code 12)";
        break;
      case 13:
        result.message = "Fast Downward found no plan within the cost bound (exit code 13)";
        break;
      default:
        result.message = "Fast Downward found no plan (exit code " + std::to_string(code) + ")";
    }
    return true;
  }
  if (code >= 20 && code <= 29) {
    result.status = PlanStatus::PlannerError;
    const char* name = exit_code_name(code);
    result.message = std::string("Fast Downward hit a resource limit: ") +
                     (name != nullptr ? name : "out of resources") + " (exit code " +
                     std::to_string(code) + ")";
    return true;
  }
  return false;
}

}  // namespace foon::detail
