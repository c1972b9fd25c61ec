// Planning time: FOON-based hierarchical planning vs one classical micro
// problem (issue 5, the paper's Figs. 9-10).
//
//   foon_hierarchical_vs_classical_bench [--recipe NAME] [--seed S] [--scenes K]
//       [--timeout SECONDS] [--out FILE.csv] [--raw FILE.csv] [--svg FILE.svg]
//
// Scenes: the recipe's scene randomized with the seeds S..S+K-1 (defaults
// S = 1, K = 10; seed 0 = the scene as written). For every scene the
// hierarchical planner is run once per search configuration (astar(lmcut()),
// astar(ff())). For each n = 1..macro plan length:
// * foon: the macro planning time plus the micro planning times of the first
//   n macro steps (solved when the macro plan and those n micro problems are);
// * classical: one micro problem from the initial state whose goal is every
//   grounded micro goal atom of the first n macro steps that holds after them
//   (so the goals agree), solved in one call.
// --timeout is the limit of every single planner call (default 60 s, must be
// in (0, 1200] s; the paper used 20 min). After the first classical timeout
// of a scene and search the larger n are "skipped" (they only get harder) and
// count as unsolved.
//
// --out (default: stdout): the aggregated CSV, first a '#' comment line, then
//   n,method,heuristic,mean_time_s,solved_fraction
//   mean_time_s is the mean over the solved runs only, empty when no run of
//   that (n, method, heuristic) was solved; solved_fraction = solved / K
//   (skipped, timed-out, failed and missing runs are unsolved).
// --raw: one row per scene and run:
//   recipe,scene_seed,n,method,heuristic,status,planning_s,plan_length
// --svg: a log10-time line plot of the aggregated table (see plot_svg.hpp):
//   filled markers = all K solved, hollow = mean of the solved part, crosses
//   on the limit line = none solved.
// Files are written atomically (temporary file + rename) at the end.
// Times are wall clock of the planner calls (Fast Downward, Sas backend).
// Exit: 0 done, 1 a file could not be written, 2 bad arguments or input.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "foon/exec/symbolic_world.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/scene/scene_loader.hpp"
#include "foon/scene/symbolic_scene.hpp"
#include "plot_svg.hpp"

namespace {

constexpr const char* kUsage =
    "usage: foon_hierarchical_vs_classical_bench [--recipe NAME] [--seed S] [--scenes K]\n"
    "           [--timeout SECONDS] [--out FILE.csv] [--raw FILE.csv] [--svg FILE.svg]\n"
    "  --recipe   recipe / scene name (default bloody_mary)\n"
    "  --seed     first scene seed S (default 1; 0 = the scene as written)\n"
    "  --scenes   number of scenes K, seeds S..S+K-1 (default 10, 1..10000)\n"
    "  --timeout  per planner call limit in seconds, in (0, 1200] (default 60)\n"
    "  --out      aggregated CSV (default: stdout)\n"
    "  --raw      per-scene CSV\n"
    "  --svg      SVG plot of the aggregated table\n";

[[noreturn]] void bad_argument(const std::string& message) {
  std::cerr << "foon_hierarchical_vs_classical_bench: " << message << "\n" << kUsage;
  std::exit(2);
}

std::uint64_t parse_count(const std::string& flag, const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    bad_argument(flag + " wants a non-negative integer, got '" + text + "'");
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) bad_argument(flag + " value out of range: '" + text + "'");
  return value;
}

double parse_seconds(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    bad_argument(flag + " wants a number of seconds, got '" + text + "'");
  return value;
}

void check_writable_target(const std::string& flag, const std::string& path) {
  if (path.empty()) bad_argument(flag + " wants a file name");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!parent.empty() && !std::filesystem::is_directory(parent, error))
    bad_argument(flag + ": directory " + parent.string() + " does not exist");
  if (std::filesystem::is_directory(path, error))
    bad_argument(flag + ": " + path + " is a directory");
}

/// Writes `content` to `path` through a temporary file in the same directory
/// and a rename. False (with a message) on failure.
bool write_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << content;
    file.flush();
    if (!file) {
      std::cerr << "cannot write " << temporary << "\n";
      std::remove(temporary.c_str());
      return false;
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::cerr << "cannot rename " << temporary << " to " << path << ": " << error.message() << "\n";
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

struct Search {
  std::string search;     ///< Fast Downward search string
  std::string heuristic;  ///< CSV name
};

struct RawRow {
  std::uint64_t seed = 0;
  std::size_t n = 0;
  std::string method;
  std::string heuristic;
  std::string status;
  double planning_s = 0.0;
  std::size_t plan_length = 0;
  bool solved() const { return status == "solved"; }
};

}  // namespace

int main(int argc, char** argv) {
  std::string recipe = "bloody_mary";
  std::uint64_t seed = 1;
  std::uint64_t scenes = 10;
  double timeout_s = 60.0;
  std::string out_path, raw_path, svg_path;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (flag != "--recipe" && flag != "--seed" && flag != "--scenes" && flag != "--timeout" &&
        flag != "--out" && flag != "--raw" && flag != "--svg")
      bad_argument("unknown argument '" + flag + "'");
    if (i + 1 >= argc) bad_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--recipe")
      recipe = value;
    else if (flag == "--seed")
      seed = parse_count(flag, value);
    else if (flag == "--scenes")
      scenes = parse_count(flag, value);
    else if (flag == "--timeout")
      timeout_s = parse_seconds(flag, value);
    else if (flag == "--out")
      out_path = value;
    else if (flag == "--raw")
      raw_path = value;
    else
      svg_path = value;
  }
  if (!(timeout_s > 0.0 && timeout_s <= 1200.0)) {
    std::ostringstream message;
    message << "--timeout must be in (0, 1200] seconds, got " << timeout_s;
    bad_argument(message.str());
  }
  if (scenes < 1 || scenes > 10000) bad_argument("--scenes must be in 1..10000");
  if (seed > UINT64_MAX - scenes) bad_argument("--seed + --scenes overflows");
  if (recipe.empty() || recipe.find('/') != std::string::npos)
    bad_argument("--recipe wants a recipe name, got '" + recipe + "'");
  if (!out_path.empty()) check_writable_target("--out", out_path);
  if (!raw_path.empty()) check_writable_target("--raw", raw_path);
  if (!svg_path.empty()) check_writable_target("--svg", svg_path);

  const std::string root = FOON_SOURCE_DIR;
  const std::string scene_file = root + "/data/scenes/" + recipe + ".yaml";
  const std::string recipe_file = root + "/data/recipes/" + recipe + ".txt";
  if (!std::filesystem::is_regular_file(scene_file) ||
      !std::filesystem::is_regular_file(recipe_file))
    bad_argument("unknown recipe '" + recipe + "' (no " + scene_file + " or " + recipe_file + ")");

  const std::vector<Search> searches{{"astar(lmcut())", "lmcut"}, {"astar(ff())", "ff"}};
  std::vector<RawRow> rows;
  std::size_t max_n = 0;
  try {
    const foon::sim::Scene written = foon::sim::load_scene_file(scene_file);
    const foon::pddl::Domain micro =
        foon::pddl::parse_domain_file(root + "/pddl/micro_domain.pddl");
    const std::vector<foon::FoonGraph> recipes{
        foon::read_foon_file(root + "/data/recipes/bloody_mary.txt"),
        foon::read_foon_file(root + "/data/recipes/greek_salad.txt")};
    const foon::FoonGraph goal_recipe = foon::read_foon_file(recipe_file);

    for (std::uint64_t scene_seed = seed; scene_seed < seed + scenes; ++scene_seed) {
      const foon::sim::Scene scene =
          scene_seed == 0 ? written : foon::sim::randomized(written, scene_seed);
      const foon::sim::SymbolicScene symbolic = foon::sim::symbolic_scene(scene);
      const foon::InstanceMap instances(symbolic.world);
      const foon::MacroTranslation macro =
          foon::scene_macro_problem(recipes, goal_recipe, instances);
      const foon::MicroProblemBuilder builder(micro, instances);

      for (const Search& search : searches) {
        const auto add = [&](std::size_t n, const std::string& method, const std::string& status,
                             double planning_s, std::size_t length) {
          rows.push_back({scene_seed, n, method, search.heuristic, status, planning_s, length});
        };
        foon::FastDownwardOptions options;
        options.search = search.search;
        options.timeout_s = timeout_s;
        options.start_search_ahead = true;  // as foon_exec's trials plan (both methods)
        foon::FastDownwardPlanner planner(options);
        foon::HierarchicalPlanner hierarchical(planner, planner, builder);
        foon::SymbolicWorld world(micro, symbolic.world, symbolic.initial_state);
        const foon::HierarchicalResult result = hierarchical.run(macro, world, world);
        const std::size_t length = result.macro_plan.size();
        max_n = std::max(max_n, length);
        // Steps fully planned and executed (on failure the last record is the failing one).
        const std::size_t good_steps = result.success
                                           ? result.steps.size()
                                           : (result.steps.empty() ? 0 : result.steps.size() - 1);
        if (!result.success)
          std::cerr << recipe << " seed " << scene_seed << " " << search.search
                    << ": hierarchical planning failed: " << result.failure_text() << "\n";
        if (length == 0)
          std::cerr << recipe << " seed " << scene_seed << " " << search.search
                    << ": no macro plan; every n counts as unsolved\n";

        foon::SymbolicWorld replay(micro, symbolic.world, symbolic.initial_state);
        double foon_s = result.macro_planning_s;
        std::size_t foon_length = 0;
        std::set<foon::pddl::Atom> goals;
        bool classical_timed_out = false;
        for (std::size_t n = 1; n <= length; ++n) {
          if (n > good_steps) {  // the hierarchical run failed at or before step n
            add(n, "foon", n == good_steps + 1 ? "failed" : "not-reached", 0.0, 0);
            add(n, "classical", "no-goal", 0.0, 0);
            continue;
          }
          const foon::MacroStepRecord& step = result.steps[n - 1];
          foon_s += step.planning_s;
          foon_length += step.micro_plan.size();
          for (const foon::pddl::PlanStep& action : step.micro_plan) replay.execute(action);
          goals.insert(step.micro_goal.begin(), step.micro_goal.end());
          add(n, "foon", "solved", foon_s, foon_length);

          if (classical_timed_out) {  // larger n only take longer
            add(n, "classical", "skipped", 0.0, 0);
            continue;
          }
          foon::pddl::Action combined;
          combined.name = "first-" + std::to_string(n) + "-units";
          foon::pddl::Problem problem =
              builder.build(combined, symbolic.initial_state, combined.name);
          std::vector<foon::pddl::Condition> goal{
              foon::pddl::Condition::make_atom({"in", {"hand", "air"}})};
          for (const foon::pddl::Atom& atom : goals)
            if (replay.state().count(atom)) goal.push_back(foon::pddl::Condition::make_atom(atom));
          problem.goal = foon::pddl::Condition::make_and(std::move(goal));
          const foon::PlanResult classical = planner.solve(micro, problem);
          add(n, "classical", std::string(foon::to_string(classical.status)), classical.wall_time_s,
              classical.steps.size());
          classical_timed_out = classical.status == foon::PlanStatus::Timeout;
        }
        std::cerr << recipe << " seed " << scene_seed << " " << search.heuristic << ": " << length
                  << " macro steps, foon " << (result.success ? "solved" : "failed")
                  << ", classical solved up to n = ";
        std::size_t classical_max = 0;
        for (const RawRow& row : rows)
          if (row.seed == scene_seed && row.heuristic == search.heuristic &&
              row.method == "classical" && row.solved())
            classical_max = std::max(classical_max, row.n);
        std::cerr << classical_max << "\n";
      }
    }
  } catch (const foon::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  // Aggregate: (n, method, heuristic) -> (sum of solved times, solved count).
  struct Cell {
    double sum = 0.0;
    std::size_t solved = 0;
  };
  std::map<std::tuple<std::size_t, std::string, std::string>, Cell> cells;
  for (const RawRow& row : rows) {
    Cell& cell = cells[{row.n, row.method, row.heuristic}];
    if (row.solved()) cell.sum += row.planning_s, ++cell.solved;
  }
  const std::vector<std::string> methods{"foon", "classical"};
  std::ostringstream aggregated;
  aggregated.precision(6);
  aggregated << "# " << recipe << ", " << scenes << " scenes (seeds " << seed << ".."
             << (seed + scenes - 1) << "), limit " << timeout_s
             << " s per planner call; mean_time_s = mean over the solved runs, empty when none "
                "solved; solved_fraction = solved / "
             << scenes << " (timeout, skipped, failed count as unsolved)\n";
  aggregated << "n,method,heuristic,mean_time_s,solved_fraction\n";
  foon::bench::LogPlot plot;
  std::ostringstream title;
  title << "Planning time, " << recipe << ": FOON-based vs classical (" << scenes
        << (scenes == 1 ? " scene" : " scenes") << ", limit " << timeout_s << " s)";
  plot.title = title.str();
  plot.x_title = "n (number of macro units / FOON functional units)";
  plot.y_title = "planning time [s] (log scale)";
  plot.limit = timeout_s;
  std::ostringstream limit_label;
  limit_label << "limit " << timeout_s << " s";
  plot.limit_label = limit_label.str();
  const std::map<std::string, std::string> colors{{"foon/lmcut", "#1f77b4"},
                                                  {"foon/ff", "#2ca02c"},
                                                  {"classical/lmcut", "#d62728"},
                                                  {"classical/ff", "#ff7f0e"}};
  for (const std::string& method : methods)
    for (const Search& search : searches) {
      foon::bench::PlotSeries series;
      series.label = (method == "foon" ? "FOON-based, " : "classical, ") + search.search;
      series.color = colors.at(method + "/" + search.heuristic);
      series.dashed = method == "classical";
      for (std::size_t n = 1; n <= max_n; ++n) {
        const auto found = cells.find({n, method, search.heuristic});
        const Cell cell = found == cells.end() ? Cell{} : found->second;
        const double fraction = static_cast<double>(cell.solved) / static_cast<double>(scenes);
        aggregated << n << "," << method << "," << search.heuristic << ",";
        if (cell.solved > 0) aggregated << cell.sum / static_cast<double>(cell.solved);
        aggregated << "," << fraction << "\n";
        foon::bench::PlotPoint point;
        point.x = static_cast<double>(n);
        if (cell.solved == 0) {
          point.kind = foon::bench::PointKind::Unsolved;
        } else {
          point.y = cell.sum / static_cast<double>(cell.solved);
          point.kind = cell.solved == scenes ? foon::bench::PointKind::Full
                                             : foon::bench::PointKind::Partial;
        }
        series.points.push_back(point);
      }
      plot.series.push_back(std::move(series));
    }

  bool ok = true;
  if (out_path.empty())
    std::cout << aggregated.str();
  else
    ok = write_atomically(out_path, aggregated.str()) && ok;
  if (!raw_path.empty()) {
    std::ostringstream raw;
    raw.precision(6);
    raw << "recipe,scene_seed,n,method,heuristic,status,planning_s,plan_length\n";
    for (const RawRow& row : rows) {
      raw << recipe << "," << row.seed << "," << row.n << "," << row.method << "," << row.heuristic
          << "," << row.status << ",";
      if (row.status != "skipped" && row.status != "no-goal" && row.status != "not-reached" &&
          row.status != "failed")
        raw << row.planning_s;
      raw << "," << row.plan_length << "\n";
    }
    ok = write_atomically(raw_path, raw.str()) && ok;
  }
  if (!svg_path.empty()) ok = write_atomically(svg_path, foon::bench::render_svg(plot)) && ok;
  return ok ? 0 : 1;
}
