// foon_exec's HTML report: see html_report.hpp.
#include "html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "data_root.hpp"
#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/writer.hpp"
#include "report_css.hpp"
#include "report_html.hpp"
#include "report_js.hpp"
#include "report_svg.hpp"
#include "run_output.hpp"
#include "run_video.hpp"
#include "scene_snapshot.hpp"

namespace foon_exec {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxSnapshotTrials = 3;
constexpr std::size_t kReplayPoseBudget = 60000;  // body poses over all replays
// Moved farther over a step, an object no micro action of it names was knocked
// (BulletExecutionCounts::knocked uses the same distance per action).
constexpr double kKnockedDistance_m = 0.02;

std::string fixed(const json& value, int digits) {
  if (!value.is_number()) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value.get<double>());
  return buffer;
}

std::string text_or(const json& object, const char* key, const std::string& fallback) {
  return object.contains(key) && object[key].is_string() ? object[key].get<std::string>()
                                                         : fallback;
}

const json& member_or_null(const json& object, const char* key) {
  static const json null_value;
  return object.contains(key) ? object[key] : null_value;
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

/// JSON text safe inside a <script> element ("</" cannot end it early).
std::string script_json(const json& value) {
  const std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '!')) {
      out += "\\u003c";
      continue;
    }
    out += text[i];
  }
  return out;
}

double rounded(double value, double unit) { return std::round(value / unit) * unit; }

// ---- inputs ---------------------------------------------------------------

/// data/recipes/<recipe>.txt under the data root (data_root.hpp), else under
/// an ancestor of the run's directory.
std::optional<fs::path> find_recipe_file(const std::string& recipe, const fs::path& out_dir) {
  const fs::path relative = fs::path("data") / "recipes" / (recipe + ".txt");
  std::error_code ec;
  const fs::path root = find_data_root_or_empty();
  if (!root.empty() && fs::is_regular_file(root / relative, ec)) return root / relative;
  for (fs::path dir = fs::absolute(out_dir, ec); !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / relative, ec)) return dir / relative;
    if (fs::is_regular_file(dir / "share" / "foon" / relative, ec))
      return dir / "share" / "foon" / relative;
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

/// Lines of a perceived-atoms file (empty lines dropped), or nullopt when absent.
std::optional<std::vector<std::string>> read_atoms(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::vector<std::string> atoms;
  std::istringstream in(read_text_file(file));
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) atoms.push_back(line);
  }
  return atoms;
}

/// The file trial_dir/step_<k>_*<suffix> (the action part of the name is the
/// writer's choice), if there is exactly one.
std::optional<fs::path> step_file(const fs::path& trial_dir, std::size_t step,
                                  const std::string& suffix) {
  const std::string prefix = "step_" + std::to_string(step) + "_";
  std::error_code ec;
  std::optional<fs::path> found;
  for (fs::directory_iterator it(trial_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size() + suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      if (found) return std::nullopt;
      found = it->path();
    }
  }
  return found;
}

/// One trial: its results.json entry and, when its directory exists, trial.json.
struct TrialInput {
  json summary;
  std::uint64_t seed = 0;
  fs::path dir;
  std::optional<json> record;  ///< trial.json
};

// ---- page parts -------------------------------------------------------------

std::string success_table(const json& results) {
  const json& s = results["summary"];
  std::ostringstream out;
  out << "<section id=\"summary\"><h2>Success</h2>\n<table id=\"success-table\">\n<caption>"
      << escape_xml(text_or(results, "recipe", "?")) << ", "
      << escape_xml(text_or(s, "execution", text_or(results, "mode", ""))) << ": "
      << (s.contains("successes") ? s["successes"].dump() : "?") << " of "
      << (s.contains("trials") ? s["trials"].dump() : std::to_string(results["trials"].size()))
      << " trials succeeded";
  if (s.contains("success_percent") && s["success_percent"].is_number())
    out << " (" << fixed(s["success_percent"], 1) << " %)";
  if (member_or_null(s, "micro_length_mean").is_number())
    out << "; micro-plan length " << fixed(s["micro_length_mean"], 1) << " &plusmn; "
        << fixed(member_or_null(s, "micro_length_std"), 1);
  out << "; mean planning " << fixed(member_or_null(s, "planning_s_mean"), 3) << " s";
  if (member_or_null(s, "sim_s_mean").is_number())
    out << ", simulated " << fixed(s["sim_s_mean"], 1) << " s";
  if (member_or_null(s, "wall_s_mean").is_number())
    out << ", wall " << fixed(s["wall_s_mean"], 2) << " s";
  if (member_or_null(s, "demonstrations_mean").is_number())
    out << ", " << fixed(s["demonstrations_mean"], 1) << " demonstrations";
  out << " per trial";
  if (member_or_null(s, "knocked_per_100_trials").is_number())
    out << "; <span class=\"knocked\" id=\"knocked-summary\">knocked objects: "
        << fixed(s["knocked_per_100_trials"], 1)
        << " per 100 trials</span> (moved &gt; 2 cm by an action not about them)";
  bool knocked_column = false;
  for (const auto& t : results["trials"])
    knocked_column = knocked_column || member_or_null(t, "knocked").is_number();
  out << "</caption>\n<thead><tr><th>seed</th><th>result</th><th>macro "
         "steps</th><th>micro steps</th>"
         "<th>planning (s)</th><th>simulated (s)</th><th>wall "
         "(s)</th><th>demonstrations</th>"
      << (knocked_column ? "<th>knocked</th>" : "") << "<th>failure</th></tr></thead>\n<tbody>\n";
  for (const auto& t : results["trials"]) {
    const bool ok = t["success"].get<bool>();
    out << "<tr class=\"" << (ok ? "ok" : "failed") << "\"><td><a href=\"#macro-plan-"
        << t["seed"].dump() << "\">" << t["seed"].dump() << "</a></td><td>"
        << (ok ? "success" : "failure") << "</td><td>"
        << (member_or_null(t, "macro_length").is_number() ? t["macro_length"].dump() : "-")
        << "</td><td>"
        << (member_or_null(t, "micro_length").is_number() ? t["micro_length"].dump() : "-")
        << "</td><td>" << fixed(member_or_null(t, "planning_s"), 3) << "</td><td>"
        << fixed(member_or_null(t, "sim_s"), 1) << "</td><td>"
        << fixed(member_or_null(t, "wall_s"), 2) << "</td><td>"
        << (member_or_null(t, "demonstrations").is_number() ? t["demonstrations"].dump() : "-")
        << "</td>";
    if (knocked_column)
      out << "<td class=\"knocked\">"
          << (member_or_null(t, "knocked").is_number() ? t["knocked"].dump() : "-") << "</td>";
    out << "<td>" << escape_xml(text_or(t, "failure", "")) << "</td></tr>\n";
  }
  out << "</tbody></table></section>\n";
  return out.str();
}

/// The recipe file the run recorded: results.json's "recipe_file", else the
/// first trial.json's (an absolute path; absent in runs written before it was).
std::optional<fs::path> recorded_recipe_file(const json& results,
                                             const std::vector<TrialInput>& trials) {
  if (results.contains("recipe_file") && results["recipe_file"].is_string())
    return fs::path(results["recipe_file"].get<std::string>());
  for (const auto& trial : trials)
    if (trial.record && trial.record->contains("recipe_file") &&
        (*trial.record)["recipe_file"].is_string())
      return fs::path((*trial.record)["recipe_file"].get<std::string>());
  return std::nullopt;
}

std::string foon_graph_section(const std::string& recipe, const std::optional<fs::path>& recorded,
                               const fs::path& out_dir) {
  std::ostringstream out;
  out << "<section id=\"foon-graph-section\"><h2>FOON of " << escape_xml(recipe)
      << "</h2>\n<div id=\"foon-graph\" class=\"scroll\">";
  std::error_code ec;
  const bool recorded_exists = recorded && fs::is_regular_file(*recorded, ec);
  const std::optional<fs::path> file =
      recorded_exists ? recorded : find_recipe_file(recipe, out_dir);
  if (!file) {
    out << "<p class=\"missing\">";
    if (recorded)
      out << "The run's recipe file " << escape_xml(recorded->string()) << " is gone, and no ";
    else
      out << "No ";
    out << "recipe file data/recipes/" << escape_xml(recipe)
        << ".txt was found (set FOON_DATA_ROOT to the folder holding data/).</p>";
  } else {
    const foon::FoonGraph graph = foon::read_foon_file(*file, foon::ReadOptions{true});
    out << "<p class=\"note\" id=\"foon-graph-file\">" << escape_xml(file->string()) << ": "
        << graph.units().size() << " functional units, " << graph.objects().size()
        << " object nodes. Green: only an input, purple: only an output, blue: both; double "
           "border: goal.</p>"
        << svg_foon_graph("foon-graph-svg", graph);
  }
  out << "</div></section>\n";
  return out.str();
}

std::string atom_changes(const fs::path& dir, std::size_t step) {
  const auto before_file = step_file(dir, step, ".before.txt");
  const auto after_file = step_file(dir, step, ".after.txt");
  if (!before_file || !after_file) return "<span class=\"missing\">not recorded</span>";
  const auto before = read_atoms(*before_file);
  const auto after = read_atoms(*after_file);
  const std::set<std::string> b(before->begin(), before->end()), a(after->begin(), after->end());
  std::ostringstream out;
  std::size_t changes = 0;
  std::ostringstream list;
  for (const auto& atom : a)
    if (!b.count(atom)) list << "<li class=\"added\">+ " << escape_xml(atom) << "</li>", ++changes;
  for (const auto& atom : b)
    if (!a.count(atom))
      list << "<li class=\"removed\">&minus; " << escape_xml(atom) << "</li>", ++changes;
  out << "<details><summary>" << changes << " changed of " << a.size()
      << "</summary><ul class=\"atoms\">" << list.str() << "</ul></details>";
  return out.str();
}

/// The objects macro step `step` knocked: trial.json's per-step "knocked"
/// (names) when recorded, else those that moved more than kKnockedDistance_m
/// between scene_<k>_before.json and scene_<k>_after.json although none of
/// the step's micro actions names them; nullopt when neither is there.
std::optional<std::vector<std::string>> step_knocked(const TrialInput& trial, const json& step) {
  if (step.contains("knocked") && step["knocked"].is_array()) {
    std::vector<std::string> names;
    for (const auto& n : step["knocked"])
      if (n.is_string()) names.push_back(n.get<std::string>());
    return names;
  }
  const std::size_t k = step["index"].get<std::size_t>();
  const fs::path before_file = scene_file(trial.dir, k, "before"),
                 after_file = scene_file(trial.dir, k, "after");
  std::error_code ec;
  if (!fs::is_regular_file(before_file, ec) || !fs::is_regular_file(after_file, ec))
    return std::nullopt;
  const SnapshotScene before =
      parse_snapshot_scene(read_json_file(before_file), before_file.string());
  const SnapshotScene after = parse_snapshot_scene(read_json_file(after_file), after_file.string());
  std::set<std::string> named;
  if (step.contains("micro_plan") && step["micro_plan"].is_array())
    for (const auto& action : step["micro_plan"]) {
      if (!action.is_string()) continue;
      std::string token;
      for (char c : action.get<std::string>() + " ") {
        if (c == '(' || c == ')' || c == ' ' || c == '\t') {
          if (!token.empty()) named.insert(token);
          token.clear();
        } else {
          token += c;
        }
      }
    }
  std::vector<std::string> knocked;
  for (const auto& o : before.objects) {
    if (named.count(o.name)) continue;
    for (const auto& p : after.objects)
      if (p.name == o.name && (p.position_m - o.position_m).norm() > kKnockedDistance_m)
        knocked.push_back(o.name);
  }
  return knocked;
}

/// The skill searches of a step (trial.json's "micro_actions", skill_search.hpp):
/// for each micro action that rejected candidates or was played under a
/// strategy other than the first, the candidates with their strategy and why,
/// and that strategy. "" when there is none.
std::string skill_search_html(const json& step) {
  if (!step.contains("micro_actions") || !step["micro_actions"].is_array()) return "";
  std::ostringstream out;
  for (const auto& action : step["micro_actions"]) {
    if (!action.is_object()) continue;
    const json rejected = action.contains("rejected") && action["rejected"].is_array()
                              ? action["rejected"]
                              : json::array();
    const std::string strategy = text_or(action, "strategy", "");
    if (rejected.empty() && strategy.empty()) continue;
    out << "<li><code>" << escape_xml(text_or(action, "action", "?")) << "</code>";
    if (!strategy.empty())
      out << " played under the strategy <b>" << escape_xml(strategy) << "</b>";
    out << "; " << rejected.size() << " candidate" << (rejected.size() == 1 ? "" : "s")
        << " rejected<ul>";
    for (const auto& c : rejected)
      out << "<li>[" << escape_xml(text_or(c, "strategy", "?")) << "] "
          << escape_xml(text_or(c, "candidate", "?")) << ": "
          << escape_xml(text_or(c, "reason", "")) << "</li>";
    out << "</ul></li>";
  }
  const std::string items = out.str();
  return items.empty() ? "" : "<ul class=\"skill-search\">" + items + "</ul>";
}

std::string plan_section(const std::vector<TrialInput>& trials) {
  std::ostringstream out;
  out << "<section id=\"macro-plan\"><h2>Macro plan and micro plans</h2>\n";
  for (const auto& trial : trials) {
    out << "<div class=\"trial\" id=\"macro-plan-" << trial.seed << "\"><h3>Trial seed "
        << trial.seed << ": " << (trial.summary["success"].get<bool>() ? "success" : "failure")
        << "</h3>\n";
    if (!trial.record) {
      out << "<p class=\"missing\">No directory " << escape_xml(trial.dir.filename().string())
          << " in the run's output.</p></div>\n";
      continue;
    }
    const json& r = *trial.record;
    out << "<p>macro plan: " << (r.contains("macro_plan") ? r["macro_plan"].size() : 0)
        << " steps, planned in " << fixed(member_or_null(r, "macro_planning_s"), 3) << " s";
    if (r.contains("mode") && r["mode"].is_string())
      out << " (" << escape_xml(r["mode"].get<std::string>()) << ")";
    out << "</p>\n";
    if (member_or_null(trial.summary, "knocked").is_number())
      out << "<p class=\"knocked\" id=\"knocked-" << trial.seed
          << "\">knocked objects: " << trial.summary["knocked"].dump()
          << " (objects an action moved by more than 2 cm though it was not about them)</p>\n";
    if (r.contains("failure") && r["failure"].is_string())
      out << "<p class=\"failure\">" << escape_xml(r["failure"].get<std::string>()) << "</p>\n";
    if (r.contains("repairs") && r["repairs"].is_array() && !r["repairs"].empty()) {
      out << "<p>repairs:</p><ul class=\"repairs\">";
      for (const auto& repair : r["repairs"]) {
        if (!repair.is_object()) continue;
        out << "<li>" << escape_xml(text_or(repair, "level", "?")) << " level, step "
            << (member_or_null(repair, "step").is_number() ? repair["step"].dump() : "?") << ": "
            << escape_xml(text_or(repair, "cause", "")) << " &rarr; "
            << (member_or_null(repair, "replanned").is_boolean() && repair["replanned"].get<bool>()
                    ? "replanned"
                    : "not replanned");
        const std::string detail = text_or(repair, "detail", "");
        if (!detail.empty()) out << " (" << escape_xml(detail) << ")";
        out << "</li>";
      }
      out << "</ul>\n";
    }
    const json steps = r.contains("steps") && r["steps"].is_array() ? r["steps"] : json::array();
    const json plan =
        r.contains("macro_plan") && r["macro_plan"].is_array() ? r["macro_plan"] : json::array();
    if (steps.empty() && plan.empty()) {
      out << "<p class=\"missing\">No macro step was planned.</p></div>\n";
      continue;
    }
    out << "<table class=\"steps\"><thead><tr><th>#</th><th>macro action</th><th>micro "
           "plan</th><th>planning (s)</th>"
           "<th>simulated (s)</th><th>result</th><th>perceived changes</th><th title=\"moved more "
           "than "
           "2 cm though no micro action of the step names "
           "them\">knocked</th></tr></thead><tbody>\n";
    for (const auto& step : steps) {
      const std::size_t k = step["index"].get<std::size_t>();
      const bool ok = step.contains("success") && step["success"].is_boolean()
                          ? step["success"].get<bool>()
                          : true;
      out << "<tr class=\"" << (ok ? "ok" : "failed") << "\" id=\"step-" << trial.seed << "-" << k
          << "\"><td>" << k << "</td><td><code>"
          << escape_xml(step["macro_action"].get<std::string>()) << "</code></td><td>";
      const json micro = step.contains("micro_plan") && step["micro_plan"].is_array()
                             ? step["micro_plan"]
                             : json::array();
      out << "<details" << (micro.size() <= 6 ? " open" : "") << "><summary>" << micro.size()
          << " actions</summary><ol class=\"micro\">";
      for (const auto& action : micro)
        out << "<li><code>"
            << escape_xml(action.is_string() ? action.get<std::string>() : action.dump())
            << "</code></li>";
      out << "</ol>" << skill_search_html(step) << "</details></td><td>"
          << fixed(member_or_null(step, "planning_s"), 3) << "</td><td>";
      if (member_or_null(step, "sim_s_start").is_number() &&
          member_or_null(step, "sim_s_end").is_number())
        out << fixed(step["sim_s_start"], 1) << "&ndash;" << fixed(step["sim_s_end"], 1);
      else
        out << "-";
      out << "</td><td>"
          << (ok ? "done"
                 : "failed: " + escape_xml(text_or(step, "reason", "(no reason recorded)")))
          << "</td><td>" << atom_changes(trial.dir, k) << "</td><td class=\"knocked\">";
      if (const auto knocked = step_knocked(trial, step)) {
        if (knocked->empty()) out << "none";
        for (std::size_t i = 0; i < knocked->size(); ++i)
          out << (i ? ", " : "") << escape_xml((*knocked)[i]);
      } else {
        out << "-";
      }
      out << "</td></tr>\n";
    }
    for (std::size_t i = steps.size(); i < plan.size(); ++i)
      out << "<tr class=\"not-reached\"><td>" << i + 1 << "</td><td><code>"
          << escape_xml(plan[i].get<std::string>())
          << "</code></td><td colspan=\"6\">not reached</td></tr>\n";
    out << "</tbody></table></div>\n";
  }
  out << "</section>\n";
  return out.str();
}

std::string planning_time_section(const std::vector<TrialInput>& trials) {
  std::ostringstream out;
  out << "<section id=\"planning-time-plot\"><h2>Planning time per macro step</h2>\n";
  for (const auto& trial : trials) {
    if (!trial.record) continue;
    const json& r = *trial.record;
    std::vector<Bar> bars;
    if (r.contains("steps"))
      for (const auto& step : r["steps"]) {
        Bar bar;
        bar.label = std::to_string(step["index"].get<std::size_t>());
        bar.tooltip = step["macro_action"].get<std::string>();
        bar.value =
            member_or_null(step, "planning_s").is_number() ? step["planning_s"].get<double>() : 0.0;
        bar.highlighted = step.contains("success") && step["success"].is_boolean() &&
                          !step["success"].get<bool>();
        bars.push_back(bar);
      }
    out << "<div class=\"trial scroll\">";
    if (bars.empty())
      out << "<p class=\"missing\">Trial seed " << trial.seed << ": no macro step was planned.</p>";
    else
      out << svg_bar_chart(
          "planning-time-plot-" + std::to_string(trial.seed),
          "Trial seed " + std::to_string(trial.seed) + ": micro planning time per step",
          "planning (s)", bars);
    out << "</div>\n";
  }
  out << "</section>\n";
  return out.str();
}

std::string joint_section(const std::vector<TrialInput>& trials) {
  std::ostringstream out;
  out << "<section id=\"joint-plot\"><h2>Joint trajectories</h2>\n";
  for (const auto& trial : trials) {
    if (!trial.record) continue;
    const fs::path file = trial.dir / "trajectory.csv";
    std::error_code ec;
    out << "<div class=\"trial scroll\">";
    if (!fs::is_regular_file(file, ec)) {
      out << "<p class=\"missing\">Trial seed " << trial.seed
          << ": no trajectory.csv (a symbolic run moves no robot).</p></div>\n";
      continue;
    }
    const std::vector<TrajectorySample> samples = read_trajectory_csv(file);
    if (samples.empty()) {
      out << "<p class=\"missing\">Trial seed " << trial.seed
          << ": trajectory.csv has no samples.</p></div>\n";
      continue;
    }
    std::vector<Series> series(7);
    for (std::size_t j = 0; j < 7; ++j) series[j].name = "a" + std::to_string(j + 1);
    std::vector<Marker> markers;
    int step = -1;
    for (const auto& s : samples) {
      for (std::size_t j = 0; j < 7; ++j) {
        series[j].x.push_back(s.t_s);
        series[j].y.push_back(s.joints_rad[j]);
      }
      if (s.step != step) markers.push_back({s.t_s, std::to_string(s.step)}), step = s.step;
    }
    out << svg_line_plot("joint-plot-" + std::to_string(trial.seed),
                         "Trial seed " + std::to_string(trial.seed) +
                             ": joint angles (dashed: start of macro step)",
                         "simulated time (s)", "angle (rad)", series, markers)
        << "</div>\n";
  }
  out << "</section>\n";
  return out.str();
}

std::string snapshot_section(const std::vector<TrialInput>& trials) {
  std::ostringstream out;
  out << "<section id=\"snapshots\"><h2>Scene before and after each macro step</h2>\n";
  std::size_t shown = 0;
  std::vector<std::uint64_t> left_out;
  for (const auto& trial : trials) {
    if (!trial.record || !trial.record->contains("steps")) continue;
    const json& steps = (*trial.record)["steps"];
    bool any = false;
    std::error_code ec;
    for (const auto& step : steps)
      for (const char* side : {"before", "after"})
        any = any || fs::is_regular_file(
                         scene_file(trial.dir, step["index"].get<std::size_t>(), side), ec);
    if (!any) continue;
    if (shown == kMaxSnapshotTrials) {
      left_out.push_back(trial.seed);
      continue;
    }
    ++shown;
    out << "<div class=\"trial\" id=\"snapshots-" << trial.seed << "\"><h3>Trial seed "
        << trial.seed << "</h3>\n";
    for (const auto& step : steps) {
      const std::size_t k = step["index"].get<std::size_t>();
      const std::string action = step["macro_action"].get<std::string>();
      out << "<div class=\"snapshot-row\"><h4>" << k << ". <code>" << escape_xml(action)
          << "</code></h4>";
      for (const std::string side : {"before", "after"}) {
        const fs::path file = scene_file(trial.dir, k, side);
        if (!fs::is_regular_file(file, ec)) {
          out << "<p class=\"missing snapshot-missing\">no " << escape_xml(file.filename().string())
              << "</p>";
          continue;
        }
        const json scene = read_json_file(file);
        const std::string caption = "step " + std::to_string(k) + " " + side +
                                    (scene.contains("t_s") && scene["t_s"].is_number()
                                         ? ", t = " + fixed(scene["t_s"], 2) + " s"
                                         : std::string());
        const std::vector<unsigned char> png =
            render_snapshot_png(scene, file.string(), caption, 560, 420);
        out << "<img class=\"snapshot\" data-step=\"" << k << "\" data-side=\"" << side
            << "\" width=\"560\" height=\"420\" alt=\""
            << escape_xml("step " + std::to_string(k) + " (" + action + ") " + side)
            << "\" src=\"data:image/png;base64," << base64(png) << "\">";
      }
      out << "</div>\n";
    }
    out << "</div>\n";
  }
  if (shown == 0)
    out << "<p class=\"missing\">No scene_&lt;k&gt;_before.json / _after.json files (a symbolic "
           "run has none).</p>\n";
  if (!left_out.empty()) {
    out << "<p class=\"note\">Left out to keep the page small, trials seed";
    for (auto s : left_out) out << " " << s;
    out << " (their scene files are in the run's directory).</p>\n";
  }
  out << "</section>\n";
  return out.str();
}

/// What a trial's replay is drawn from.
struct ReplayInput {
  const TrialInput* trial = nullptr;
  SnapshotScene shapes;  ///< scene_1_before.json
  PoseTrack track;       ///< poses.csv
};

/// The replay input of one trial, or nullopt (with `why`) when it has none.
std::optional<ReplayInput> replay_input(const TrialInput& trial, std::string& why) {
  std::error_code ec;
  const fs::path poses_file = trial.dir / "poses.csv";
  const fs::path scene_path = scene_file(trial.dir, 1, "before");
  if (!trial.record || !fs::is_regular_file(poses_file, ec)) {
    why = "no poses.csv";
    return std::nullopt;
  }
  if (!fs::is_regular_file(scene_path, ec)) {
    why = "no scene_1_before.json (the shapes of the objects)";
    return std::nullopt;
  }
  ReplayInput input;
  input.trial = &trial;
  input.shapes = parse_snapshot_scene(read_json_file(scene_path), scene_path.string());
  input.track = read_poses_csv(poses_file);
  if (input.track.times_s.empty()) {
    why = "poses.csv has no samples";
    return std::nullopt;
  }
  return input;
}

/// One trial's replay (see report.js): every `stride`-th pose sample (and the
/// last) drawn by draw_scene, its groups of primitives stored once and each
/// frame listing the groups it paints.
json replay_data(const ReplayInput& input, std::size_t stride) {
  const TrialInput& trial = *input.trial;
  const SnapshotCamera camera = snapshot_camera(input.shapes.table, 640, 480);
  json steps = json::array();
  for (const auto& step : (*trial.record).value("steps", json::array()))
    if (member_or_null(step, "sim_s_start").is_number() &&
        member_or_null(step, "sim_s_end").is_number())
      steps.push_back({{"index", step["index"]},
                       {"action", step["macro_action"]},
                       {"start_s", step["sim_s_start"]},
                       {"end_s", step["sim_s_end"]}});
  const std::size_t samples = input.track.times_s.size();
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < samples; i += stride) shown.push_back(i);
  if (shown.back() != samples - 1) shown.push_back(samples - 1);
  json groups = json::array(), frames = json::array();
  std::map<std::string, std::size_t> group_index;
  for (std::size_t i : shown) {
    const SnapshotScene scene = posed_scene(input.shapes, input.track, i);
    const SceneDrawing drawing =
        draw_scene(scene, camera, frame_caption(trial.seed, scene.t_s, *trial.record));
    json frame = json::array({rounded(scene.t_s, 0.001)});
    for (const auto& group : drawing.groups) {
      json items = group_to_json(group);
      const auto [at, added] = group_index.emplace(items.dump(), groups.size());
      if (added) groups.push_back(std::move(items));
      frame.push_back(at->second);
    }
    frames.push_back(std::move(frame));
  }
  return json{{"seed", trial.seed},
              {"width_px", camera.width_px},
              {"height_px", camera.height_px},
              {"stride", stride},
              {"steps", steps},
              {"groups", std::move(groups)},
              {"frames", std::move(frames)}};
}

std::string replay_section(const std::vector<TrialInput>& trials) {
  std::vector<ReplayInput> inputs;
  std::vector<std::string> notes;
  for (const auto& trial : trials) {
    std::string why;
    if (auto input = replay_input(trial, why))
      inputs.push_back(std::move(*input));
    else if (trial.record)
      notes.push_back("Trial seed " + std::to_string(trial.seed) + ": " + why + ".");
  }
  // Thin every replay by the same stride so that all together stay within the budget.
  std::size_t poses = 0;
  for (const auto& r : inputs) poses += r.track.times_s.size() * r.track.bodies.size();
  const std::size_t stride =
      std::max<std::size_t>(1, (poses + kReplayPoseBudget - 1) / kReplayPoseBudget);
  std::vector<json> replays;
  for (const auto& r : inputs) replays.push_back(replay_data(r, stride));
  std::ostringstream out;
  out << "<section id=\"replay\"><h2>Replay</h2>\n";
  for (const auto& n : notes) out << "<p class=\"missing\">" << escape_xml(n) << "</p>\n";
  if (replays.empty()) {
    out << "<p class=\"missing\">Nothing to replay: no trial has poses.csv and scene_1_before.json "
           "(a symbolic run has neither).</p>\n";
    out << "<script type=\"application/json\" id=\"replay-data\">[]</script>\n</section>\n";
    return out.str();
  }
  out << "<div class=\"replay-controls\">";
  if (replays.size() > 1) {
    out << "<label>trial <select id=\"replay-trial\">";
    for (std::size_t i = 0; i < replays.size(); ++i)
      out << "<option value=\"" << i << "\">seed " << replays[i]["seed"].dump() << "</option>";
    out << "</select></label> ";
  }
  out << "<button id=\"replay-play\" type=\"button\">play</button> "
         "<input id=\"replay-slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" step=\"1\"> "
         "<label>speed <select id=\"replay-speed\"><option>1</option><option>2</option><option "
         "selected>5</option>"
         "<option>10</option><option>20</option></select>&times;</label> "
         "<span id=\"replay-time\"></span></div>\n"
         "<canvas id=\"replay-canvas\" width=\"640\" height=\"480\"></canvas>\n";
  if (stride > 1)
    out << "<p class=\"note\">Poses thinned to every " << stride
        << "th sample to keep the page small.</p>\n";
  json all = json::array();
  for (auto& r : replays) all.push_back(std::move(r));
  out << "<script type=\"application/json\" id=\"replay-data\">" << script_json(all)
      << "</script>\n</section>\n";
  return out.str();
}

/// The page template with each marker <!--@NAME@--> replaced by values[NAME]
/// (every marker must have a value and every value a marker: the template and
/// this code change together).
std::string fill_template(const std::string& page,
                          const std::map<std::string, std::string>& values) {
  static const std::string open = "<!--@", close = "@-->";
  std::string out;
  std::set<std::string> used;
  std::size_t at = 0;
  for (std::size_t start = page.find(open); start != std::string::npos;
       start = page.find(open, at)) {
    const std::size_t end = page.find(close, start + open.size());
    if (end == std::string::npos) break;
    const std::string name = page.substr(start + open.size(), end - start - open.size());
    const auto value = values.find(name);
    if (value == values.end()) throw foon::Error("report.html.in: no value for the marker " + name);
    out.append(page, at, start - at);
    out += value->second;
    used.insert(name);
    at = end + close.size();
  }
  out.append(page, at, std::string::npos);
  for (const auto& [name, value] : values)
    if (!used.count(name)) throw foon::Error("report.html.in: no marker for " + name);
  return out;
}

}  // namespace

void write_html_report(const fs::path& out_dir) {
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec))
    throw foon::IoError(out_dir.string() +
                        ": not a directory (the --out directory of a foon_exec run)");
  const json results = read_results_json(out_dir / "results.json");
  const std::string recipe = results["recipe"].get<std::string>();

  std::vector<TrialInput> trials;
  for (const auto& t : results["trials"]) {
    TrialInput trial;
    trial.summary = t;
    trial.seed = t["seed"].get<std::uint64_t>();
    trial.dir = trial_directory(out_dir, trial.seed);
    if (fs::is_directory(trial.dir, ec)) trial.record = read_trial_json(trial.dir / "trial.json");
    trials.push_back(std::move(trial));
  }

  std::ostringstream run;
  run << results["trials"].size() << (results["trials"].size() == 1 ? " trial" : " trials");
  if (results.contains("seed") && results["seed"].is_number())
    run << " from seed " << results["seed"].dump();
  if (results.contains("shard") && results["shard"].is_string())
    run << ", shard " << escape_xml(results["shard"].get<std::string>());
  run << "; written by foon_exec from "
      << escape_xml(fs::absolute(out_dir, ec).lexically_normal().string()) << ".";
  const std::string sections =
      success_table(results) +
      foon_graph_section(recipe, recorded_recipe_file(results, trials), out_dir) +
      plan_section(trials) + planning_time_section(trials) + joint_section(trials) +
      snapshot_section(trials) + replay_section(trials);
  const std::string page = fill_template(
      embedded::kReportHtml, {{"TITLE", escape_xml(recipe)},
                              {"STYLE", embedded::kReportCss},
                              {"HEADING", escape_xml(recipe) + " &mdash; " +
                                              escape_xml(text_or(results["summary"], "execution",
                                                                 text_or(results, "mode", "")))},
                              {"RUN", run.str()},
                              {"SECTIONS", sections},
                              {"SCRIPT", embedded::kReportJs}});
  foon::pddl::write_text_file_atomically(out_dir / "report.html", page);
}

}  // namespace foon_exec
