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

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/writer.hpp"
#include "data_root.hpp"
#include "report_svg.hpp"
#include "run_output.hpp"
#include "scene_snapshot.hpp"

namespace foon_exec {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxSnapshotTrials = 3;
constexpr std::size_t kReplayPoseBudget = 60000;  // body poses over all replays

std::string html(const std::string& text) { return escape_xml(text); }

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
      << html(text_or(results, "recipe", "?")) << ", "
      << html(text_or(s, "execution", text_or(results, "mode", ""))) << ": "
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
  out << " per trial</caption>\n<thead><tr><th>seed</th><th>result</th><th>macro "
         "steps</th><th>micro steps</th>"
         "<th>planning (s)</th><th>simulated (s)</th><th>wall "
         "(s)</th><th>demonstrations</th><th>failure</th>"
         "</tr></thead>\n<tbody>\n";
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
        << "</td><td>" << html(text_or(t, "failure", "")) << "</td></tr>\n";
  }
  out << "</tbody></table></section>\n";
  return out.str();
}

std::string foon_graph_section(const std::string& recipe, const fs::path& out_dir) {
  std::ostringstream out;
  out << "<section id=\"foon-graph-section\"><h2>FOON of " << html(recipe)
      << "</h2>\n<div id=\"foon-graph\" class=\"scroll\">";
  const std::optional<fs::path> file = find_recipe_file(recipe, out_dir);
  if (!file) {
    out << "<p class=\"missing\">No recipe file data/recipes/" << html(recipe)
        << ".txt was found (set FOON_DATA_ROOT to the folder holding data/).</p>";
  } else {
    const foon::FoonGraph graph = foon::read_foon_file(*file, foon::ReadOptions{true});
    out << "<p class=\"note\">" << html(file->filename().string()) << ": " << graph.units().size()
        << " functional units, " << graph.objects().size()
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
    if (!b.count(atom)) list << "<li class=\"added\">+ " << html(atom) << "</li>", ++changes;
  for (const auto& atom : b)
    if (!a.count(atom))
      list << "<li class=\"removed\">&minus; " << html(atom) << "</li>", ++changes;
  out << "<details><summary>" << changes << " changed of " << a.size()
      << "</summary><ul class=\"atoms\">" << list.str() << "</ul></details>";
  return out.str();
}

std::string plan_section(const std::vector<TrialInput>& trials) {
  std::ostringstream out;
  out << "<section id=\"macro-plan\"><h2>Macro plan and micro plans</h2>\n";
  for (const auto& trial : trials) {
    out << "<div class=\"trial\" id=\"macro-plan-" << trial.seed << "\"><h3>Trial seed "
        << trial.seed << ": " << (trial.summary["success"].get<bool>() ? "success" : "failure")
        << "</h3>\n";
    if (!trial.record) {
      out << "<p class=\"missing\">No directory " << html(trial.dir.filename().string())
          << " in the run's output.</p></div>\n";
      continue;
    }
    const json& r = *trial.record;
    out << "<p>macro plan: " << (r.contains("macro_plan") ? r["macro_plan"].size() : 0)
        << " steps, planned in " << fixed(member_or_null(r, "macro_planning_s"), 3) << " s";
    if (r.contains("mode") && r["mode"].is_string())
      out << " (" << html(r["mode"].get<std::string>()) << ")";
    out << "</p>\n";
    if (r.contains("failure") && r["failure"].is_string())
      out << "<p class=\"failure\">" << html(r["failure"].get<std::string>()) << "</p>\n";
    if (r.contains("repairs") && r["repairs"].is_array() && !r["repairs"].empty()) {
      out << "<p>repairs:</p><ul class=\"repairs\">";
      for (const auto& repair : r["repairs"]) {
        if (!repair.is_object()) continue;
        out << "<li>" << html(text_or(repair, "level", "?")) << " level, step "
            << (member_or_null(repair, "step").is_number() ? repair["step"].dump() : "?") << ": "
            << html(text_or(repair, "cause", "")) << " &rarr; "
            << (member_or_null(repair, "replanned").is_boolean() && repair["replanned"].get<bool>()
                    ? "replanned"
                    : "not replanned");
        const std::string detail = text_or(repair, "detail", "");
        if (!detail.empty()) out << " (" << html(detail) << ")";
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
           "<th>simulated (s)</th><th>result</th><th>perceived changes</th></tr></thead><tbody>\n";
    for (const auto& step : steps) {
      const std::size_t k = step["index"].get<std::size_t>();
      const bool ok = step.contains("success") && step["success"].is_boolean()
                          ? step["success"].get<bool>()
                          : true;
      out << "<tr class=\"" << (ok ? "ok" : "failed") << "\" id=\"step-" << trial.seed << "-" << k
          << "\"><td>" << k << "</td><td><code>" << html(step["macro_action"].get<std::string>())
          << "</code></td><td>";
      const json micro = step.contains("micro_plan") && step["micro_plan"].is_array()
                             ? step["micro_plan"]
                             : json::array();
      out << "<details" << (micro.size() <= 6 ? " open" : "") << "><summary>" << micro.size()
          << " actions</summary><ol class=\"micro\">";
      for (const auto& action : micro)
        out << "<li><code>" << html(action.is_string() ? action.get<std::string>() : action.dump())
            << "</code></li>";
      out << "</ol></details></td><td>" << fixed(member_or_null(step, "planning_s"), 3)
          << "</td><td>";
      if (member_or_null(step, "sim_s_start").is_number() &&
          member_or_null(step, "sim_s_end").is_number())
        out << fixed(step["sim_s_start"], 1) << "&ndash;" << fixed(step["sim_s_end"], 1);
      else
        out << "-";
      out << "</td><td>"
          << (ok ? "done" : "failed: " + html(text_or(step, "reason", "(no reason recorded)")))
          << "</td><td>" << atom_changes(trial.dir, k) << "</td></tr>\n";
    }
    for (std::size_t i = steps.size(); i < plan.size(); ++i)
      out << "<tr class=\"not-reached\"><td>" << i + 1 << "</td><td><code>"
          << html(plan[i].get<std::string>())
          << "</code></td><td colspan=\"5\">not reached</td></tr>\n";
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
      out << "<div class=\"snapshot-row\"><h4>" << k << ". <code>" << html(action)
          << "</code></h4>";
      for (const std::string side : {"before", "after"}) {
        const fs::path file = scene_file(trial.dir, k, side);
        if (!fs::is_regular_file(file, ec)) {
          out << "<p class=\"missing snapshot-missing\">no " << html(file.filename().string())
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
            << html("step " + std::to_string(k) + " (" + action + ") " + side)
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

/// The replay data of one trial, or nullopt (with `why`) when it has none.
std::optional<json> replay_data(const TrialInput& trial, std::string& why) {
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
  const SnapshotScene scene = parse_snapshot_scene(read_json_file(scene_path), scene_path.string());
  const PoseTrack track = read_poses_csv(poses_file);
  if (track.times_s.empty()) {
    why = "poses.csv has no samples";
    return std::nullopt;
  }
  json objects = json::array();
  std::vector<std::size_t> object_columns;
  for (const auto& o : scene.objects) {
    const auto column = track.body_index(o.name);
    if (!column) continue;  // an object poses.csv does not track is left out of the replay
    objects.push_back({{"name", o.name},
                       {"shape", o.shape == SnapshotShape::Box        ? "box"
                                 : o.shape == SnapshotShape::Cylinder ? "cylinder"
                                                                      : "sphere"},
                       {"size_m", {o.size_m.x(), o.size_m.y(), o.size_m.z()}}});
    object_columns.push_back(*column);
  }
  json links = json::array();
  std::vector<std::size_t> link_columns;
  // Every other body is a robot link.
  for (std::size_t b = 0; b < track.bodies.size(); ++b) {
    if (std::find(object_columns.begin(), object_columns.end(), b) != object_columns.end())
      continue;
    links.push_back(track.bodies[b]);
    link_columns.push_back(b);
  }
  json data{
      {"seed", trial.seed},
      {"table",
       {{"size_m", {scene.table.size_m.x(), scene.table.size_m.y(), scene.table.size_m.z()}},
        {"position_m",
         {scene.table.position_m.x(), scene.table.position_m.y(), scene.table.position_m.z()}},
        {"orientation_wxyz",
         {scene.table.orientation.w(), scene.table.orientation.x(), scene.table.orientation.y(),
          scene.table.orientation.z()}}}},
      {"camera", snapshot_camera(scene.table, 640, 480).to_json()},
      {"upright_min_axis_z", kUprightMinAxisZ},
      {"objects", objects},
      {"links", links}};
  json steps = json::array();
  for (const auto& step : (*trial.record).value("steps", json::array()))
    if (member_or_null(step, "sim_s_start").is_number() &&
        member_or_null(step, "sim_s_end").is_number())
      steps.push_back({{"index", step["index"]},
                       {"action", step["macro_action"]},
                       {"start_s", step["sim_s_start"]},
                       {"end_s", step["sim_s_end"]}});
  data["steps"] = steps;
  data["stride"] = 1;
  // Every frame [t, object poses (x y z qw qx qy qz)..., link origins (x y z)...],
  // rounded to 1 mm and 1e-3; replay_section thins them.
  json frames = json::array();
  for (std::size_t i = 0; i < track.times_s.size(); ++i) {
    json frame = json::array();
    frame.push_back(rounded(track.times_s[i], 0.001));
    for (std::size_t c : object_columns) {
      const BodyPose& p = track.frames[i][c];
      for (int k = 0; k < 3; ++k) frame.push_back(rounded(p.position_m[k], 0.001));
      frame.push_back(rounded(p.orientation.w(), 0.001));
      frame.push_back(rounded(p.orientation.x(), 0.001));
      frame.push_back(rounded(p.orientation.y(), 0.001));
      frame.push_back(rounded(p.orientation.z(), 0.001));
    }
    for (std::size_t c : link_columns)
      for (int k = 0; k < 3; ++k) frame.push_back(rounded(track.frames[i][c].position_m[k], 0.001));
    frames.push_back(std::move(frame));
  }
  data["frames"] = std::move(frames);
  return data;
}

std::string replay_section(const std::vector<TrialInput>& trials) {
  std::vector<json> replays;
  std::vector<std::string> notes;
  for (const auto& trial : trials) {
    std::string why;
    if (auto data = replay_data(trial, why))
      replays.push_back(std::move(*data));
    else if (trial.record)
      notes.push_back("Trial seed " + std::to_string(trial.seed) + ": " + why + ".");
  }
  // Thin every replay by the same stride so that all together stay within the budget.
  std::size_t poses = 0;
  for (const auto& r : replays)
    poses += r["frames"].size() * (r["objects"].size() + r["links"].size());
  const std::size_t stride =
      std::max<std::size_t>(1, (poses + kReplayPoseBudget - 1) / kReplayPoseBudget);
  for (auto& r : replays) {
    if (stride > 1) {
      json thinned = json::array();
      const json& frames = r["frames"];
      for (std::size_t i = 0; i < frames.size(); i += stride) thinned.push_back(frames[i]);
      if ((frames.size() - 1) % stride != 0) thinned.push_back(frames.back());
      r["frames"] = std::move(thinned);
    }
    r["stride"] = stride;
  }
  std::ostringstream out;
  out << "<section id=\"replay\"><h2>Replay</h2>\n";
  for (const auto& n : notes) out << "<p class=\"missing\">" << html(n) << "</p>\n";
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

const char* const kStyle = R"CSS(
body { font-family: sans-serif; margin: 0 auto; max-width: 1200px; padding: 0 16px 40px; color: #222; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 4px; margin-top: 2em; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; margin: 8px 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
caption { text-align: left; padding: 4px 0; }
tr.failed td { background: #fde8e8; } tr.not-reached td { color: #888; font-style: italic; }
.failure { color: #a00; } .missing { color: #777; font-style: italic; } .note { color: #555; font-size: 0.9em; }
.scroll { overflow-x: auto; }
ol.micro, ul.atoms { margin: 2px 0; padding-left: 1.6em; } ul.atoms { list-style: none; padding-left: 0.3em; }
li.added { color: #176317; } li.removed { color: #8c1a1a; }
.snapshot-row { display: flex; flex-wrap: wrap; align-items: flex-start; gap: 8px; margin-bottom: 10px; }
.snapshot-row h4 { width: 100%; margin: 6px 0 0; }
img.snapshot { border: 1px solid #ddd; max-width: 49%; height: auto; }
canvas#replay-canvas { border: 1px solid #ccc; }
.replay-controls { margin: 8px 0; } #replay-slider { width: 360px; vertical-align: middle; }
)CSS";

const char* const kReplayScript = R"JS(
(function () {
  "use strict";
  var root = document.documentElement;
  var replays = JSON.parse(document.getElementById("replay-data").textContent);
  var canvas = document.getElementById("replay-canvas");
  if (!replays.length || !canvas) { root.setAttribute("data-replay", "none"); return; }
  var ctx = canvas.getContext("2d");
  var slider = document.getElementById("replay-slider");
  var button = document.getElementById("replay-play");
  var label = document.getElementById("replay-time");
  var speed = document.getElementById("replay-speed");
  var menu = document.getElementById("replay-trial");

  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function unit(a) { var n = Math.sqrt(dot(a, a)); return [a[0] / n, a[1] / n, a[2] / n]; }
  function rotate(q, v) {  // q = [w, x, y, z]
    var u = [q[1], q[2], q[3]], t = cross(u, v);
    t = [2 * t[0], 2 * t[1], 2 * t[2]];
    var c = cross(u, t);
    return [v[0] + q[0] * t[0] + c[0], v[1] + q[0] * t[1] + c[1], v[2] + q[0] * t[2] + c[2]];
  }
  // The pinhole camera of scene_snapshot.cpp.
  function camera(c) {
    var f = unit(sub(c.target_m, c.eye_m)), r = cross(f, [0, 0, 1]);
    r = Math.sqrt(dot(r, r)) < 1e-9 ? [1, 0, 0] : unit(r);
    var u = cross(r, f);
    return function (p) {
      var d = sub(p, c.eye_m), z = dot(d, f), s = Math.max(z, 1e-6);
      return [c.width_px / 2 + c.focal_px * dot(d, r) / s, c.height_px / 2 - c.focal_px * dot(d, u) / s, z];
    };
  }
  var RIM = 24;
  function points(shape, size, pos, q) {
    var h = [size[0] / 2, size[1] / 2, size[2] / 2], local = [], i, a;
    if (shape === "box") {
      for (i = 0; i < 8; i++) local.push([(i & 1 ? 1 : -1) * h[0], (i & 2 ? 1 : -1) * h[1], (i & 4 ? 1 : -1) * h[2]]);
    } else if (shape === "cylinder") {
      for (var rim = 0; rim < 2; rim++)
        for (i = 0; i < RIM; i++) { a = 2 * Math.PI * i / RIM; local.push([h[0] * Math.cos(a), h[1] * Math.sin(a), rim ? h[2] : -h[2]]); }
    } else {
      for (var k = 0; k < 3; k++)
        for (i = 0; i < RIM; i++) {
          a = 2 * Math.PI * i / RIM;
          var c = Math.cos(a), s = Math.sin(a);
          local.push(k === 0 ? [h[0] * c, h[1] * s, 0] : k === 1 ? [h[0] * c, 0, h[2] * s] : [0, h[1] * c, h[2] * s]);
        }
    }
    return local.map(function (p) { var w = rotate(q, p); return [w[0] + pos[0], w[1] + pos[1], w[2] + pos[2]]; });
  }
  function edges(shape) {
    var out = [], i, a;
    if (shape === "box") {
      for (a = 0; a < 8; a++) [1, 2, 4].forEach(function (bit) { if (!(a & bit)) out.push({ idx: [a, a | bit], closed: false }); });
    } else {
      for (var rim = 0; rim < (shape === "cylinder" ? 2 : 1); rim++) {
        var loop = [];
        for (i = 0; i < RIM; i++) loop.push(rim * RIM + i);
        out.push({ idx: loop, closed: true });
      }
    }
    return out;
  }
  function hull(p) {
    p = p.slice().sort(function (a, b) { return a[0] - b[0] || a[1] - b[1]; });
    if (p.length < 3) return p;
    function cr(o, a, b) { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); }
    var lower = [], upper = [], i;
    for (i = 0; i < p.length; i++) { while (lower.length >= 2 && cr(lower[lower.length - 2], lower[lower.length - 1], p[i]) <= 0) lower.pop(); lower.push(p[i]); }
    for (i = p.length - 1; i >= 0; i--) { while (upper.length >= 2 && cr(upper[upper.length - 2], upper[upper.length - 1], p[i]) <= 0) upper.pop(); upper.push(p[i]); }
    return lower.slice(0, -1).concat(upper.slice(0, -1));
  }
  function nameColour(name) {  // FNV-1a, as name_colour in scene_snapshot.cpp
    var h = 2166136261, bytes = unescape(encodeURIComponent(name));
    for (var i = 0; i < bytes.length; i++) h = Math.imul(h ^ bytes.charCodeAt(i), 16777619) >>> 0;
    var hue = (h % 360) / 60, x = 1 - Math.abs((hue % 2) - 1);
    var b = hue < 1 ? [1, x, 0] : hue < 2 ? [x, 1, 0] : hue < 3 ? [0, 1, x] : hue < 4 ? [0, x, 1] : hue < 5 ? [x, 0, 1] : [1, 0, x];
    return [0.45 + 0.45 * b[0], 0.45 + 0.45 * b[1], 0.45 + 0.45 * b[2]];
  }
  function rgb(c, a) { return "rgba(" + Math.round(255 * c[0]) + "," + Math.round(255 * c[1]) + "," + Math.round(255 * c[2]) + "," + a + ")"; }
  function path(pts, closed) {
    ctx.beginPath();
    pts.forEach(function (p, i) { if (i) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]); });
    if (closed) ctx.closePath();
  }
  function drawBody(project, shape, size, pos, q, fill, name, upright, labels) {
    var world = points(shape, size, pos, q), img = [], top = pos[2];
    for (var i = 0; i < world.length; i++) {
      var p = project(world[i]);
      if (p[2] < 0.05) return;
      img.push(p); top = Math.max(top, world[i][2]);
    }
    var line = upright ? [fill[0] * 0.45, fill[1] * 0.45, fill[2] * 0.45] : [0.85, 0.05, 0.05];
    path(hull(img), true);
    ctx.fillStyle = rgb(fill, 0.9); ctx.fill();
    ctx.strokeStyle = rgb(line, 1); ctx.lineWidth = upright ? 1.2 : 2.5; ctx.stroke();
    ctx.lineWidth = 0.8;
    edges(shape).forEach(function (e) { path(e.idx.map(function (k) { return img[k]; }), e.closed); ctx.stroke(); });
    if (labels) labels.push({ text: name, at: project([pos[0], pos[1], top]), colour: [line[0] * 0.7, line[1] * 0.7, line[2] * 0.7] });
  }
  function drawLabel(l) {  // after every body and the robot, as in scene_snapshot.cpp
    ctx.font = "11px sans-serif";
    var w = ctx.measureText(l.text).width, x = l.at[0] - w / 2, y = l.at[1] - 6;
    ctx.fillStyle = "rgba(255,255,255,0.75)"; ctx.fillRect(x - 2, y - 11, w + 4, 14);
    ctx.fillStyle = rgb(l.colour, 1); ctx.fillText(l.text, x, y);
  }
  function linkNumber(name) { var m = /^link_(\d+)$/.exec(name); return m ? parseInt(m[1], 10) : -1; }
  function isFinger(name) { return name.indexOf("finger") >= 0 || name.indexOf("pad") >= 0; }

  var current = 0, replay = null, project = null, frame = 0, playing = false, simTime = 0, last = null;
  function select(index) {
    replay = replays[index];
    project = camera(replay.camera);
    canvas.width = replay.camera.width_px; canvas.height = replay.camera.height_px;
    slider.max = String(replay.frames.length - 1);
    frame = 0; simTime = replay.frames[0][0];
    draw();
  }
  function stepAt(t) {
    for (var i = 0; i < replay.steps.length; i++)
      if (t >= replay.steps[i].start_s && t <= replay.steps[i].end_s) return replay.steps[i];
    return null;
  }
  function draw() {
    var f = replay.frames[frame], t = f[0];
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    var c = replay.table.position_m, i, k;
    ctx.strokeStyle = "rgb(224,224,224)"; ctx.lineWidth = 1;
    ctx.beginPath();
    for (i = -6; i <= 6; i++) {
      var d = 0.25 * i;
      [[[c[0] + d, c[1] - 1.5, 0], [c[0] + d, c[1] + 1.5, 0]], [[c[0] - 1.5, c[1] + d, 0], [c[0] + 1.5, c[1] + d, 0]]].forEach(function (s) {
        var a = project(s[0]), b = project(s[1]);
        if (a[2] < 0.05 || b[2] < 0.05) return;
        ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
      });
    }
    ctx.stroke();
    drawBody(project, "box", replay.table.size_m, replay.table.position_m, replay.table.orientation_wxyz, [0.87, 0.78, 0.62], null, true, null);
    var bodies = [], labels = [];
    replay.objects.forEach(function (o, n) {
      var b = 1 + 7 * n;
      bodies.push({ o: o, pos: [f[b], f[b + 1], f[b + 2]], q: [f[b + 3], f[b + 4], f[b + 5], f[b + 6]] });
    });
    bodies.sort(function (a, b) { return project(b.pos)[2] - project(a.pos)[2]; });
    bodies.forEach(function (b) {
      var axis = rotate(b.q, [0, 0, 1]);
      drawBody(project, b.o.shape, b.o.size_m, b.pos, b.q, nameColour(b.o.name), b.o.name, axis[2] >= replay.upright_min_axis_z, labels);
    });
    var base = 1 + 7 * replay.objects.length, chain = [], hand = [], fingers = [], gripper = null;
    replay.links.forEach(function (name, n) {
      var p = [f[base + 3 * n], f[base + 3 * n + 1], f[base + 3 * n + 2]], num = linkNumber(name);
      if (num >= 0) chain.push([num, p]); else if (isFinger(name)) fingers.push(p); else hand.push(p);
      if (name === "gripper_base") gripper = p;
    });
    chain.sort(function (a, b) { return a[0] - b[0]; });
    var pts = [];
    chain.map(function (e) { return e[1]; }).concat(hand).forEach(function (p) { var q = project(p); if (q[2] >= 0.05) pts.push(q); });
    if (pts.length) {
      ctx.lineCap = "round"; ctx.lineJoin = "round";
      ctx.strokeStyle = "rgb(245,140,26)"; ctx.lineWidth = 7; path(pts, false); ctx.stroke();
      var wrist = gripper ? project(gripper) : pts[pts.length - 1];
      ctx.strokeStyle = "rgb(64,64,64)"; ctx.lineWidth = 3;
      fingers.forEach(function (p) { var q = project(p); if (q[2] < 0.05) return; ctx.beginPath(); ctx.moveTo(wrist[0], wrist[1]); ctx.lineTo(q[0], q[1]); ctx.stroke(); });
      ctx.fillStyle = "rgb(64,64,64)";
      pts.forEach(function (p) { ctx.beginPath(); ctx.arc(p[0], p[1], 3.5, 0, 2 * Math.PI); ctx.fill(); });
    }
    labels.forEach(drawLabel);
    var step = stepAt(t), end = replay.frames[replay.frames.length - 1][0];
    var caption = "seed " + replay.seed + "  t = " + t.toFixed(1) + " s" + (step ? "  step " + step.index + " " + step.action : "");
    ctx.font = "bold 14px sans-serif"; ctx.fillStyle = "rgb(26,26,26)"; ctx.fillText(caption, 10, 22);
    slider.value = String(frame);
    label.textContent = "t = " + t.toFixed(1) + " s of " + end.toFixed(1) + " s" + (step ? ", step " + step.index + " " + step.action : "");
  }
  function tick(now) {
    if (!playing) return;
    if (last !== null) simTime += (now - last) / 1000 * parseFloat(speed.value);
    last = now;
    var frames = replay.frames;
    while (frame + 1 < frames.length && frames[frame + 1][0] <= simTime) frame++;
    draw();
    if (frame + 1 >= frames.length) { playing = false; button.textContent = "play"; return; }
    window.requestAnimationFrame(tick);
  }
  button.addEventListener("click", function () {
    playing = !playing;
    button.textContent = playing ? "pause" : "play";
    if (playing) {
      if (frame + 1 >= replay.frames.length) frame = 0;
      simTime = replay.frames[frame][0]; last = null;
      window.requestAnimationFrame(tick);
    }
  });
  slider.addEventListener("input", function () {
    frame = parseInt(slider.value, 10); simTime = replay.frames[frame][0]; last = null; draw();
  });
  if (menu) menu.addEventListener("change", function () { playing = false; button.textContent = "play"; select(parseInt(menu.value, 10)); });
  select(current);
  root.setAttribute("data-replay", "ready");
})();
)JS";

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

  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\" data-replay=\"loading\">\n<head>\n<meta "
          "charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>foon_exec: " << html(recipe) << "</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n"
       << "<header><h1>" << html(recipe) << " &mdash; "
       << html(text_or(results["summary"], "execution", text_or(results, "mode", "")))
       << "</h1>\n<p class=\"note\">" << results["trials"].size()
       << (results["trials"].size() == 1 ? " trial" : " trials");
  if (results.contains("seed") && results["seed"].is_number())
    page << " from seed " << results["seed"].dump();
  if (results.contains("shard") && results["shard"].is_string())
    page << ", shard " << html(results["shard"].get<std::string>());
  page << "; written by foon_exec from "
       << html(fs::absolute(out_dir, ec).lexically_normal().string())
       << ".</p>\n<nav><a href=\"#summary\">success</a><a href=\"#foon-graph-section\">FOON</a>"
          "<a href=\"#macro-plan\">plans</a><a href=\"#planning-time-plot\">planning time</a>"
          "<a href=\"#joint-plot\">joints</a><a href=\"#snapshots\">snapshots</a><a "
          "href=\"#replay\">replay</a></nav>"
          "</header>\n<main>\n";
  page << success_table(results) << foon_graph_section(recipe, out_dir) << plan_section(trials)
       << planning_time_section(trials) << joint_section(trials) << snapshot_section(trials)
       << replay_section(trials);
  page << "</main>\n<script>" << kReplayScript << "</script>\n</body>\n</html>\n";
  foon::pddl::write_text_file_atomically(out_dir / "report.html", page.str());
}

}  // namespace foon_exec
