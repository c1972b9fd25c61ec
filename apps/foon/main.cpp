// foon: command-line front end of libfoon's graph, PDDL and macro-planning layers.
//
// Exit codes: 0 success, 1 no plan / goal cannot be made / plan not valid,
// 2 bad input, 3 planner or system error; 130/143 after SIGINT/SIGTERM (the
// planner's process group is killed and its temporary folder removed,
// foon/planning/termination_cleanup.hpp).
//
// stdout carries results only (the FOON, DOT, plan, tables, JSON when
// asked); progress, "wrote FILE" notes and warnings go to stderr. '-' is
// stdout for every option that takes an output file; every output path is
// checked before any work (cli_support.hpp).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "coverage_command.hpp"
#include "foon/error.hpp"
#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_lint.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "foon/graph/graphviz_export.hpp"
#include "foon/graph/task_tree.hpp"
#include "foon/graph/universal_merge.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/pddl/plan_validator.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/termination_cleanup.hpp"
#include "plan_reading.hpp"
#include "scene_command.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using foon_cli::kExitBadInput;
using foon_cli::kExitOk;
using foon_cli::kExitSystem;
constexpr int kExitNoPlan = foon_cli::kExitNotMade;

/// An error the CLI reports with a chosen exit code.
struct CliFailure {
  int exit_code;
  std::string message;
};

/// Reading mode: by default a functional unit that is malformed as a whole (no
/// motion line, no inputs or outputs: the public dataset has two) is left out
/// with a warning on stderr; with --strict it is an error (exit 2).
bool g_strict = false;

foon::FoonGraph read_graph_normalizing(const std::string& path,
                                       std::vector<foon::UnitSourceLines>* lines = nullptr);

/// Every command reads as `info` and `merge` do (read_graph_normalizing).
foon::FoonGraph read_graph(const std::string& path,
                           std::vector<foon::UnitSourceLines>* lines = nullptr) {
  return read_graph_normalizing(path, lines);
}

/// One file read as is, several merged into a universal FOON.
foon::FoonGraph read_graphs(const std::vector<std::string>& paths) {
  if (paths.size() == 1) return read_graph(paths.front());
  std::vector<foon::FoonGraph> graphs;
  graphs.reserve(paths.size());
  for (const auto& p : paths) graphs.push_back(read_graph(p));
  return foon::merge_universal(graphs);
}

/// The graph to plan from `paths`: bad input (exit 2) naming the files when no
/// functional unit is left to plan (an empty file, only comments, or every unit
/// malformed and left out).
foon::FoonGraph read_plannable_graphs(const std::vector<std::string>& paths,
                                      foon_cli::UnitLocations* where = nullptr) {
  foon::FoonGraph graph;
  if (paths.size() == 1 && where) {
    where->file = paths.front();
    graph = read_graph(paths.front(), &where->lines);
  } else {
    graph = read_graphs(paths);
  }
  if (!graph.units().empty()) return graph;
  std::string names;
  for (const auto& p : paths) names += (names.empty() ? "" : ", ") + p;
  throw CliFailure{kExitBadInput,
                   names +
                       ": no functional unit to plan (the file is empty, holds only comments, or "
                       "every unit was left out as malformed)"};
}

json counts_json(const foon::FoonGraph& g) {
  return json{{"functional_units", g.units().size()},
              {"object_nodes", g.objects().size()},
              {"motion_nodes", g.motion_node_count()},
              {"goal_nodes", g.goal_node_count()}};
}

/// `foon info` and `merge`: as read_graph, and (not --strict) a line the strict
/// reader rejects is read normalized or leaves its unit out, with a warning.
foon::FoonGraph read_graph_normalizing(const std::string& path,
                                       std::vector<foon::UnitSourceLines>* lines) {
  foon::ReadReport report;
  if (g_strict) {
    foon::FoonGraph graph = foon::read_foon_file(path, foon::ReadOptions{}, report);
    if (lines) *lines = std::move(report.unit_lines);
    return graph;
  }
  foon::FoonGraph graph = foon::read_foon_file(path, foon::lenient_read_options(), report);
  if (lines) *lines = report.unit_lines;
  std::vector<std::pair<const foon::ParseError*, const char*>> warnings;
  for (const auto& e : report.normalized) warnings.emplace_back(&e, " (use --strict to fail)");
  for (const auto& e : report.units_left_out)
    warnings.emplace_back(&e, "; unit left out (use --strict to fail)");
  std::stable_sort(warnings.begin(), warnings.end(),
                   [](const auto& a, const auto& b) { return a.first->line() < b.first->line(); });
  for (const auto& [e, note] : warnings)
    std::cerr << "foon: warning: " << e->what() << note << "\n";
  return graph;
}

/// The universal FOON of `graphs` (read from `files`); a unit the FOON format
/// cannot write is left out with a warning naming its file (--strict: an error).
foon::FoonGraph merge_leaving_out_unwritable_units(const std::vector<foon::FoonGraph>& graphs,
                                                   const std::vector<std::string>& files) {
  if (g_strict) return foon::merge_universal(graphs);
  std::vector<foon::MergeUnitLeftOut> left_out;
  foon::FoonGraph merged = foon::merge_universal(graphs, &left_out);
  for (const auto& u : left_out)
    std::cerr << "foon: warning: " << files.at(u.graph) << ": functional unit " << u.unit + 1
              << ": " << u.reason << "; unit left out of the merge (use --strict to fail)\n";
  return merged;
}

int run_info(const std::vector<std::string>& files, bool as_json) {
  std::vector<foon::FoonGraph> graphs;
  json per_file = json::array();
  for (const auto& f : files) {
    graphs.push_back(read_graph_normalizing(f));
    json entry = counts_json(graphs.back());
    entry["file"] = f;
    per_file.push_back(entry);
  }
  const foon::FoonGraph total = merge_leaving_out_unwritable_units(graphs, files);
  json out = counts_json(total);
  out["files"] = per_file;
  if (as_json) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  int width = 24;
  for (const auto& f : files) width = std::max(width, static_cast<int>(f.size()) + 2);
  auto row = [width](const std::string& name, const json& j) {
    std::cout << std::left << std::setw(width) << name << std::right << std::setw(8)
              << j["functional_units"].get<std::size_t>() << std::setw(10)
              << j["object_nodes"].get<std::size_t>() << std::setw(10)
              << j["motion_nodes"].get<std::size_t>() << std::setw(8)
              << j["goal_nodes"].get<std::size_t>() << "\n";
  };
  std::cout << std::left << std::setw(width) << "file" << std::right << std::setw(8) << "units"
            << std::setw(10) << "objects" << std::setw(10) << "motions" << std::setw(8) << "goals"
            << "\n";
  for (const auto& entry : per_file) row(entry["file"].get<std::string>(), entry);
  if (files.size() > 1) row("total (universal FOON)", out);
  return kExitOk;
}

std::optional<foon::ObjectGoal> parse_goal(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    return foon::ObjectGoal::parse(text);
  } catch (const foon::Error& e) {
    throw CliFailure{kExitBadInput, std::string("bad --goal '") + text + "': " + e.what()};
  }
}

/// A FOON to plan: the graph as read, where its units are written, its
/// kitchen reading and the macro translation of that reading.
struct PlannedFoon {
  foon::FoonGraph graph;
  foon_cli::UnitLocations where;
  foon::KitchenReading reading;
  foon::MacroTranslation translation;
};

PlannedFoon translate(const std::vector<std::string>& files, const std::string& goal_text,
                      const foon_cli::ReadingArgs& reading_args) {
  PlannedFoon planned;
  planned.graph = read_plannable_graphs(files, &planned.where);
  // Several files merge into a universal FOON whose unit order is no cook's
  // order: it is translated literally.
  foon_cli::ReadingArgs args = reading_args;
  args.literal = args.literal || files.size() > 1;
  planned.reading = foon_cli::read_for_planning(planned.graph, args, planned.where);
  foon::MacroTranslatorOptions options;
  options.goal = parse_goal(goal_text);
  options.start_nodes = planned.reading.start_nodes;
  planned.translation = foon::MacroTranslator(options).translate(planned.reading.graph);
  return planned;
}

void ensure_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw CliFailure{kExitSystem,
                     "cannot create directory '" + dir.string() + "': " + ec.message()};
}

int run_pddl(const std::vector<std::string>& files, const std::string& out_dir,
             const std::string& goal_text, const foon_cli::ReadingArgs& reading_args) {
  foon_cli::check_output_directory("-o", out_dir);
  const auto translation = translate(files, goal_text, reading_args).translation;
  const std::string domain = foon::pddl::write_domain(translation.domain);
  const std::string problem = foon::pddl::write_problem(translation.problem);
  ensure_directory(out_dir);
  foon::pddl::write_text_file_atomically(fs::path(out_dir) / "domain.pddl", domain);
  foon::pddl::write_text_file_atomically(fs::path(out_dir) / "problem.pddl", problem);
  std::cerr << "wrote " << (fs::path(out_dir) / "domain.pddl").string() << " ("
            << translation.domain.actions.size() << " operators) and "
            << (fs::path(out_dir) / "problem.pddl").string() << "\n";
  return kExitOk;
}

struct PlanArgs {
  std::vector<std::string> files;
  std::string search;
  std::string alias;
  std::string timeout = foon_cli::seconds_text(foon::FastDownwardOptions{}.timeout_s);
  bool as_json = false;
  std::string fast_downward;
  std::string goal;
  std::string keep;
  std::string backend = "sas";
  bool validate = foon::kValidatePlansByDefault;
  foon_cli::ReadingArgs reading;
};

int run_plan(const PlanArgs& args) {
  if (!args.search.empty() && !args.alias.empty())
    throw CliFailure{kExitBadInput, "--search and --alias are mutually exclusive"};
  const double timeout_s = foon_cli::parse_seconds("--timeout", args.timeout);
  if (!args.keep.empty()) foon_cli::check_output_directory("--keep", args.keep);
  const PlannedFoon planned = translate(args.files, args.goal, args.reading);
  const foon::MacroTranslation& translation = planned.translation;

  const auto backend = foon::parse_backend(args.backend);
  if (!backend)
    throw CliFailure{kExitBadInput,
                     "--backend must be 'sas' or 'pddl', got '" + args.backend + "'"};

  foon::FastDownwardOptions options;
  options.backend = *backend;
  options.validate_plans = args.validate;
  if (!args.search.empty()) options.search = args.search;
  options.alias = args.alias;
  options.timeout_s = timeout_s;
  if (!args.fast_downward.empty()) options.driver = args.fast_downward;
  if (!args.keep.empty()) options.keep_directory = fs::path(args.keep);
  foon::FastDownwardPlanner planner(options);
  const foon::PlanResult result = planner.solve(translation.domain, translation.problem);

  if (args.as_json) {
    json steps = json::array();
    for (const auto& s : result.steps) steps.push_back(s.action);
    json out{{"found", result.solved()},
             {"length", result.steps.size()},
             {"cost", result.solved() ? result.cost : 0.0},
             {"steps", steps},
             {"planner_s", result.wall_time_s},
             {"status", std::string(foon::to_string(result.status))}};
    if (!result.solved()) out["message"] = result.message;
    json rules = json::array();
    for (const auto& e : planned.reading.applied)
      rules.push_back(json{{"rule", foon::to_string(e.rule)},
                           {"unit", e.unit + 1},
                           {"where", planned.where.where(e.unit, e.input)},
                           {"object", e.object},
                           {"instance", e.instance},
                           {"detail", e.detail}});
    out["kitchen_rules"] = rules;
    if (result.status == foon::PlanStatus::Unsolvable)
      out["explanation"] = foon_cli::plan_explanation_json(planned.graph, planned.reading,
                                                           translation, planned.where);
    std::cout << out.dump(2) << "\n";
  } else if (result.solved()) {
    std::cout << "plan found: " << result.steps.size() << " steps, cost " << result.cost << ", "
              << std::fixed << std::setprecision(3) << result.wall_time_s << " s\n";
    std::size_t i = 1;
    for (const auto& s : result.steps) std::cout << std::setw(4) << i++ << "  " << s.text() << "\n";
  } else {
    std::cerr << "foon: no plan (" << foon::to_string(result.status) << "): " << result.message
              << "\n";
    if (result.status == foon::PlanStatus::Unsolvable)
      foon_cli::print_plan_explanation(planned.graph, planned.reading, translation, planned.where);
  }
  if (result.kept_directory && !args.as_json)
    std::cerr << "foon: planner files kept in " << result.kept_directory->string() << "\n";
  return foon_cli::exit_code_for(result.status);
}

int run_tree(const std::vector<std::string>& files, const std::string& goal_text,
             const std::string& kitchen_file, bool as_json) {
  const foon::FoonGraph graph = read_plannable_graphs(files);
  const auto goal = parse_goal(goal_text);
  if (!goal) throw CliFailure{kExitBadInput, "--goal is required"};
  const std::vector<foon::ObjectNode> kitchen = kitchen_file.empty()
                                                    ? foon::default_kitchen(graph)
                                                    : foon::read_object_list_file(kitchen_file);
  const auto tree = foon::retrieve_task_tree(graph, *goal, kitchen);
  if (!tree) {
    if (as_json) std::cout << json{{"found", false}, {"units", json::array()}}.dump(2) << "\n";
    std::cerr << "foon: goal '" << goal_text << "' cannot be made from the kitchen\n";
    return kExitNoPlan;
  }
  if (as_json) {
    json units = json::array();
    for (std::size_t u : tree->units) {
      const auto& unit = graph.units()[u];
      json inputs = json::array(), outputs = json::array();
      for (const auto& o : unit.inputs) inputs.push_back(graph.object(o.node).type);
      for (const auto& o : unit.outputs) outputs.push_back(graph.object(o.node).type);
      units.push_back(json{
          {"index", u}, {"motion", unit.motion.type}, {"inputs", inputs}, {"outputs", outputs}});
    }
    std::cout << json{{"found", true}, {"length", tree->units.size()}, {"units", units}}.dump(2)
              << "\n";
    return kExitOk;
  }
  foon::FoonGraph subgraph;
  for (const auto& s : graph.sources()) subgraph.add_source(s);
  for (std::size_t u : tree->units) {
    foon::FunctionalUnit unit = graph.units()[u];
    for (auto* side : {&unit.inputs, &unit.outputs})
      for (auto& o : *side) o.node = subgraph.add_object(graph.object(o.node));
    subgraph.add_unit(std::move(unit));
  }
  std::cout << "# task tree for " << goal_text << ": " << tree->units.size() << " units\n"
            << foon::write_foon_string(subgraph);
  return kExitOk;
}

// ---- foon validate DOMAIN PROBLEM PLAN -----------------------------------------

int run_validate(const std::string& domain_file, const std::string& problem_file,
                 const std::string& plan_file, bool as_json) {
  const foon::pddl::Domain domain = foon::pddl::parse_domain_file(domain_file);
  const foon::pddl::Problem problem = foon::pddl::parse_problem_file(problem_file, domain);
  std::ifstream in(plan_file, std::ios::binary);
  if (!in) throw CliFailure{kExitBadInput, "cannot read plan file '" + plan_file + "'"};
  std::stringstream text;
  text << in.rdbuf();
  const foon::pddl::Plan plan = foon::pddl::parse_sas_plan(text.str(), plan_file);
  const foon::pddl::PlanValidation v = foon::pddl::validate_plan(domain, problem, plan);
  if (as_json) {
    json steps = json::array();
    for (const auto& s : plan.steps) steps.push_back(s.text());
    // "steps" is the list of steps and "length" their count, as in `foon plan --json`.
    json out{{"valid", v.valid},
             {"length", plan.steps.size()},
             {"steps", steps},
             {"failure", std::string(foon::pddl::to_string(v.failure))},
             {"message", v.message}};
    if (!v.valid) {
      out["step"] = v.step + 1;  // 1-based, as in the message
      out["step_text"] = v.step_text;
      out["failed_condition"] = v.failed_condition;
    }
    std::cout << out.dump(2) << "\n";
  } else if (v.valid) {
    std::cout << "plan valid: " << plan.steps.size() << " steps reach the goal\n";
  } else {
    std::cout << "plan not valid: " << v.message << "\n";
  }
  return v.valid ? kExitOk : kExitNoPlan;
}

// ---- foon ground DOMAIN PROBLEM -------------------------------------------------

json ground_stats_json(const foon::pddl::Domain& domain, const foon::pddl::GroundTask& g) {
  json per_schema = json::object();
  for (std::size_t i = 0; i < domain.actions.size(); ++i) {
    per_schema[domain.actions[i].name] = g.statistics.actions_per_schema.at(i);
  }
  return json{{"atoms", g.atoms.size()},
              {"actions", g.actions.size()},
              {"time_ms", g.statistics.time_s * 1e3},
              {"schemas", g.statistics.schemas},
              {"actions_per_schema", per_schema},
              {"goal_actions", g.statistics.goal_actions},
              {"static_predicates", g.statistics.static_predicates},
              {"reachable_atoms", g.statistics.reachable_atoms},
              {"constant_atoms", g.statistics.constant_atoms},
              {"relaxed_layers", g.statistics.relaxed_layers},
              {"solvable", g.solvable}};
}

json atom_list(const foon::pddl::GroundTask& g, const std::vector<foon::pddl::AtomId>& ids) {
  json out = json::array();
  for (foon::pddl::AtomId id : ids) out.push_back(g.atom_text(id));
  return out;
}

int run_ground(const std::string& domain_file, const std::string& problem_file, bool stats_only,
               bool as_json, const std::string& sas_file) {
  foon_cli::OutputFile sas_to;
  if (!sas_file.empty()) sas_to = foon_cli::check_output_file("--sas", sas_file);
  if (sas_to.to_stdout && as_json)
    throw CliFailure{kExitBadInput, "--sas - and --json both want stdout: give --sas a file"};
  const foon::pddl::Domain domain = foon::pddl::parse_domain_file(domain_file);
  const foon::pddl::Problem problem = foon::pddl::parse_problem_file(problem_file, domain);
  const foon::pddl::GroundTask g = foon::pddl::ground(domain, problem);
  if (sas_to.to_stdout) {  // the SAS task alone on stdout
    std::cout << foon::pddl::write_sas(g);
    return kExitOk;
  }
  if (!sas_file.empty())
    foon::pddl::write_text_file_atomically(sas_to.path, foon::pddl::write_sas(g));
  if (as_json) {
    json out = ground_stats_json(domain, g);
    if (!g.solvable) out["unsolvable_reason"] = g.unsolvable_reason;
    if (!stats_only) {
      json atoms = json::array();
      for (foon::pddl::AtomId i = 0; i < g.atoms.size(); ++i) atoms.push_back(g.atom_text(i));
      json actions = json::array();
      for (const auto& a : g.actions) {
        actions.push_back(json{{"name", a.text()},
                               {"pre", atom_list(g, a.pre)},
                               {"pre_negative", atom_list(g, a.pre_negative)},
                               {"add", atom_list(g, a.add)},
                               {"del", atom_list(g, a.del)}});
      }
      out["atom_list"] = atoms;
      out["action_list"] = actions;
      out["init"] = atom_list(g, g.init);
      out["goal"] = atom_list(g, g.goal);
      out["goal_negative"] = atom_list(g, g.goal_negative);
    }
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "atoms    " << g.atoms.size() << "\n"
            << "actions  " << g.actions.size() << "\n"
            << "time     " << std::fixed << std::setprecision(3) << g.statistics.time_s * 1e3
            << " ms\n"
            << std::defaultfloat;
  for (std::size_t i = 0; i < domain.actions.size(); ++i) {
    std::cout << "  " << std::left << std::setw(24) << domain.actions[i].name << std::right << " "
              << g.statistics.actions_per_schema.at(i) << " ground actions\n";
  }
  if (g.statistics.goal_actions > 0) {
    std::cout << "  " << std::left << std::setw(24) << "(goal)" << std::right << " "
              << g.statistics.goal_actions << " goal actions\n";
  }
  std::cout << "static predicates " << g.statistics.static_predicates << ", constant atoms "
            << g.statistics.constant_atoms << " of " << g.statistics.reachable_atoms
            << " reachable, " << g.statistics.relaxed_layers << " relaxed layers\n";
  if (!g.solvable) std::cout << "unsolvable: " << g.unsolvable_reason << "\n";
  if (stats_only) return kExitOk;
  std::cout << "\n;; atoms (initially true marked *)\n";
  std::vector<char> init(g.atoms.size(), 0);
  for (foon::pddl::AtomId id : g.init) init[id] = 1;
  for (foon::pddl::AtomId i = 0; i < g.atoms.size(); ++i) {
    std::cout << (init[i] ? "* " : "  ") << g.atom_text(i) << "\n";
  }
  std::cout << "\n;; goal\n";
  for (foon::pddl::AtomId id : g.goal) std::cout << "  " << g.atom_text(id) << "\n";
  for (foon::pddl::AtomId id : g.goal_negative) std::cout << "  (not " << g.atom_text(id) << ")\n";
  std::cout << "\n;; actions\n";
  auto list = [&](const char* label, const std::vector<foon::pddl::AtomId>& ids, const char* neg) {
    if (ids.empty()) return;
    std::cout << "    " << label;
    for (foon::pddl::AtomId id : ids)
      std::cout << " " << (neg ? "(not " : "") << g.atom_text(id) << (neg ? ")" : "");
    std::cout << "\n";
  };
  for (const auto& a : g.actions) {
    std::cout << a.text() << "\n";
    list("pre", a.pre, nullptr);
    list("pre", a.pre_negative, "not");
    list("add", a.add, nullptr);
    list("del", a.del, nullptr);
  }
  return kExitOk;
}

// ---- foon lint FILE... ------------------------------------------------------------

/// One line per finding on stdout, a summary on stderr. Exit 2 when a file cannot
/// be read or parsed (its syntax error is printed as an error finding), else 1
/// when there is an error finding, else 0 (warnings allowed).
int run_lint(const std::vector<std::string>& files) {
  std::size_t errors = 0;
  std::size_t warnings = 0;
  bool unreadable = false;
  for (const auto& file : files) {
    std::vector<foon::LintFinding> findings;
    try {
      findings = foon::lint_foon_file(file);
    } catch (const foon::ParseError& e) {
      findings.push_back(foon::lint_finding_from(e));
      unreadable = true;
    } catch (const foon::IoError& e) {
      std::cerr << "foon: error: " << e.what() << "\n";
      ++errors;
      unreadable = true;
      continue;
    }
    for (const auto& f : findings) {
      std::cout << foon::format_finding(f) << "\n";
      ++(f.severity == foon::LintSeverity::Error ? errors : warnings);
    }
  }
  std::cout.flush();
  std::cerr << errors << (errors == 1 ? " error, " : " errors, ") << warnings
            << (warnings == 1 ? " warning in " : " warnings in ") << files.size()
            << (files.size() == 1 ? " file\n" : " files\n");
  if (unreadable) return kExitBadInput;
  return errors > 0 ? kExitNoPlan : kExitOk;
}

bool has_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

int run_dot(const std::string& file, const std::string& out) {
  const foon_cli::OutputFile target = foon_cli::check_output_file("-o", out);
  if (!target.to_stdout && target.path.extension() == ".svg")
    foon_cli::check_output_file("-o", fs::path(target.path).replace_extension(".dot").string());
  const foon::FoonGraph graph = read_graph(file);
  if (target.to_stdout) {
    std::cout << foon::to_dot(graph);
    return kExitOk;
  }
  const fs::path out_path(target.path);
  if (out_path.extension() != ".svg") {
    foon::write_dot_file(graph, out_path);
    std::cerr << "wrote " << out_path.string() << "\n";
    return kExitOk;
  }
  if (!has_program("dot"))
    throw CliFailure{kExitSystem,
                     "writing SVG needs Graphviz 'dot' (apt-get install graphviz); "
                     "write a .dot file instead"};
  const fs::path dot_path = fs::path(out_path).replace_extension(".dot");
  foon::write_dot_file(graph, dot_path);
  const fs::path tmp_svg = fs::path(out_path.string() + ".tmp");
  const pid_t pid = fork();
  if (pid < 0) throw CliFailure{kExitSystem, "cannot start Graphviz 'dot'"};
  if (pid == 0) {
    execlp("dot", "dot", "-Tsvg", dot_path.c_str(), "-o", tmp_svg.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    fs::remove(tmp_svg, ec);
    throw CliFailure{kExitSystem, "Graphviz 'dot' failed on " + dot_path.string()};
  }
  fs::rename(tmp_svg, out_path);
  std::cerr << "wrote " << dot_path.string() << " and " << out_path.string() << "\n";
  return kExitOk;
}

/// Writes a FOON graph to the checked output `out` ('-': stdout); a note on stderr.
void write_graph_output(const foon::FoonGraph& graph, const foon_cli::OutputFile& out,
                        const std::string& note) {
  if (out.to_stdout) {
    std::cout << foon::write_foon_string(graph);
    return;
  }
  foon::write_foon_file(graph, out.path);
  std::cerr << "wrote " << out.path.string() << note << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  foon::install_termination_cleanup();
  CLI::App app{"foon: read, merge, translate and plan FOON recipes (libfoon)"};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version",
      [] {
        std::string text = foon_cli::version_text("foon", foon::FastDownwardOptions{});
        if (!text.empty() && text.back() == '\n') text.pop_back();
        return text;
      },
      "Print the version, the git commit and the Fast Downward it will call, and exit");
  app.footer(
      "Exit codes: 0 success, 1 no plan / goal cannot be made / plan not valid, 2 bad input, "
      "3 planner or system error, 130/143 after SIGINT/SIGTERM. '-' as an output file is "
      "stdout.\nEnvironment: FOON_FAST_DOWNWARD overrides the Fast Downward "
      "driver (fast-downward.py); FOON_DOWNWARD its search binary (downward, for --backend sas).");

  std::vector<std::string> files;
  bool as_json = false;
  std::string out;
  std::string goal;

  auto* info = app.add_subcommand(
      "info", "Count units, object, motion and goal nodes per file and in total");
  info->add_option("files", files, "FOON files")->required()->check(CLI::ExistingFile);
  info->add_flag("--json", as_json, "Print one JSON object");

  auto* merge = app.add_subcommand("merge", "Write the universal FOON of several files");
  merge->add_option("files", files, "FOON files")->required()->check(CLI::ExistingFile);
  merge->add_option("-o,--output", out, "Output FOON file ('-': stdout)")->required();

  auto* convert = app.add_subcommand("convert", "Read a FOON file and write it back normalized");
  convert->add_option("file", files, "FOON file")
      ->required()
      ->expected(1)
      ->check(CLI::ExistingFile);
  convert->add_option("-o,--output", out, "Output FOON file ('-': stdout)")->required();

  auto* pddl = app.add_subcommand("pddl", "Write the macro PDDL domain.pddl and problem.pddl");
  pddl->add_option("files", files, "FOON file(s); several are merged")
      ->required()
      ->check(CLI::ExistingFile);
  pddl->add_option("-o,--output", out, "Output directory")->required();
  pddl->add_option("--goal", goal,
                   "Goal object TYPE[:STATE,...] (default: '!' nodes, else last unit's outputs)");
  foon_cli::ReadingArgs pddl_reading;
  foon_cli::add_reading_options(*pddl, pddl_reading);

  PlanArgs plan_args;
  auto* plan = app.add_subcommand("plan", "Plan the macro level with Fast Downward");
  plan->add_option("files", plan_args.files, "FOON file(s); several are merged")
      ->required()
      ->check(CLI::ExistingFile);
  auto* search_opt = plan->add_option("--search", plan_args.search,
                                      "Fast Downward search (default astar(lmcut()))");
  plan->add_option("--alias", plan_args.alias, "Fast Downward alias, e.g. lama-first")
      ->excludes(search_opt);
  plan->add_option("--timeout", plan_args.timeout, "Wall-clock limit in seconds")
      ->capture_default_str();
  plan->add_flag("--json", plan_args.as_json, "Print the result as JSON");
  plan->add_option("--fast-downward", plan_args.fast_downward,
                   "Path of fast-downward.py (overrides FOON_FAST_DOWNWARD)");
  plan->add_option("--goal", plan_args.goal, "Goal object TYPE[:STATE,...]");
  plan->add_option("--keep", plan_args.keep,
                   "Keep domain.pddl, problem.pddl, sas_plan and the log in this directory");
  plan->add_option("--backend", plan_args.backend,
                   "sas: foon grounds the task and runs Fast Downward's search directly; pddl: "
                   "Fast Downward's "
                   "driver and translator")
      ->check(CLI::IsMember({"sas", "pddl"}))
      ->capture_default_str();
  foon_cli::add_reading_options(*plan, plan_args.reading);
  plan->add_flag("--validate,!--no-validate", plan_args.validate,
                 "Check the plan with foon's plan validator (default: on)");

  auto* validate = app.add_subcommand(
      "validate", "Check a plan (sas_plan format) against a PDDL domain and problem");
  std::string validate_domain, validate_problem, validate_plan;
  validate->add_option("domain", validate_domain, "PDDL domain file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("problem", validate_problem, "PDDL problem file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("plan", validate_plan, "Plan file: one (action arg...) per line")
      ->required()
      ->check(CLI::ExistingFile);
  bool validate_json = false;
  validate->add_flag("--json", validate_json, "Print the outcome as JSON");

  auto* ground =
      app.add_subcommand("ground", "Ground a PDDL domain and problem into a propositional task");
  std::string ground_domain, ground_problem, ground_sas;
  ground->add_option("domain", ground_domain, "PDDL domain file")
      ->required()
      ->check(CLI::ExistingFile);
  ground->add_option("problem", ground_problem, "PDDL problem file")
      ->required()
      ->check(CLI::ExistingFile);
  bool ground_stats = false;
  bool ground_json = false;
  ground->add_flag("--stats", ground_stats,
                   "Print the counts (atoms, actions per schema) and the time only");
  ground->add_flag("--json", ground_json, "Print the result as JSON");
  ground->add_option(
      "--sas", ground_sas,
      "Also write the task in Fast Downward's SAS format to this file ('-': only the SAS task, "
      "on stdout)");

  std::string kitchen;
  auto* tree = app.add_subcommand("tree", "Retrieve the task tree that makes a goal object");
  tree->add_option("files", files, "FOON file(s); several are merged")
      ->required()
      ->check(CLI::ExistingFile);
  tree->add_option("--goal", goal, "Goal object TYPE[:STATE,...]")->required();
  tree->add_option("--kitchen", kitchen,
                   "Objects available (O/S lines); default: the graph's start nodes")
      ->check(CLI::ExistingFile);
  tree->add_flag("--json", as_json, "Print the tree as JSON");

  auto* dot = app.add_subcommand("dot", "Export Graphviz DOT (or SVG when OUT ends in .svg)");
  dot->add_option("file", files, "FOON file")->required()->expected(1)->check(CLI::ExistingFile);
  dot->add_option("-o,--output", out, "Output .dot or .svg ('-': DOT on stdout)")->required();

  auto* lint = app.add_subcommand(
      "lint",
      "Check FOON files: states that do not carry over between units, inputs in a state a later "
      "unit changed, irregular lines, duplicate ids, units that change nothing, goals; prints "
      "FILE:LINE: warning|error: MESSAGE [code]. Exit 0 with "
      "warnings only, 1 with errors, 2 when a file cannot be read or parsed");
  lint->add_option("files", files, "FOON files")->required()->check(CLI::ExistingFile);

  const foon_cli::SceneCommand scene(app);
  const foon_cli::CoverageCommand coverage(app);

  for (CLI::App* sub : {info, merge, convert, pddl, plan, tree, dot})
    sub->add_flag("--strict", g_strict,
                  "Fail on a malformed functional unit instead of leaving it out with a warning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*info) return run_info(files, as_json);
    if (*merge) {
      const foon_cli::OutputFile target = foon_cli::check_output_file("-o", out);
      std::vector<foon::FoonGraph> graphs;
      for (const auto& f : files) graphs.push_back(read_graph_normalizing(f));
      const foon::FoonGraph merged = merge_leaving_out_unwritable_units(graphs, files);
      write_graph_output(merged, target,
                         ": " + std::to_string(merged.units().size()) + " functional units, " +
                             std::to_string(merged.objects().size()) + " object nodes");
      return kExitOk;
    }
    if (*convert) {
      const foon_cli::OutputFile target = foon_cli::check_output_file("-o", out);
      write_graph_output(read_graph(files.front()), target, "");
      return kExitOk;
    }
    if (*pddl) return run_pddl(files, out, goal, pddl_reading);
    if (*plan) return run_plan(plan_args);
    if (*tree) return run_tree(files, goal, kitchen, as_json);
    if (*dot) return run_dot(files.front(), out);
    if (*lint) return run_lint(files);
    if (scene.parsed()) return scene.run();
    if (coverage.parsed()) return coverage.run();
    if (*validate)
      return run_validate(validate_domain, validate_problem, validate_plan, validate_json);
    if (*ground)
      return run_ground(ground_domain, ground_problem, ground_stats, ground_json, ground_sas);
  } catch (const CliFailure& f) {
    std::cerr << "foon: error: " << f.message << "\n";
    return f.exit_code;
  } catch (const foon::ParseError& e) {
    std::cerr << "foon: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const foon::InputError& e) {
    std::cerr << "foon: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const foon::IoError& e) {
    std::cerr << "foon: error: " << e.what() << "\n";
    return kExitSystem;
  } catch (const foon::Error& e) {
    std::cerr << "foon: error: " << e.what() << "\n";
    return kExitSystem;
  } catch (const fs::filesystem_error& e) {  // a symbolic link loop is bad input naming the path
    return foon_cli::report_filesystem_error(e, "foon: error: ");
  } catch (const std::exception& e) {
    std::cerr << "foon: internal error: " << e.what() << "\n";
    return kExitSystem;
  }
  return kExitBadInput;
}
