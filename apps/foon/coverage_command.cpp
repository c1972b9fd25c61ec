// foon coverage: vocabulary, catalogue, macro planning and symbolic execution per FOON file.
#include "coverage_command.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "data_root.hpp"
#include "foon/error.hpp"
#include "foon/exec/symbolic_trial.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/kitchen_reading.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/motion_vocabulary.hpp"
#include "foon/planning/plan_explanation.hpp"
#include "foon/scene/object_catalogue.hpp"
#include "foon/scene/scene_maker.hpp"
#include "plan_reading.hpp"
#include "recipe_scene.hpp"

namespace foon_cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// What libfoon's data folder gives the report.
struct CoverageData {
  fs::path root;
  foon::MotionVocabulary vocabulary;
  foon::sim::ObjectCatalogue catalogue;
};

struct CoverageRun {
  foon::KitchenRuleOptions rules;
  std::uint64_t seed = 1;
  int seeds = 10;
  bool exec = true;
  double timeout_s = 30.0;
};

json vocabulary_part(const foon::FoonGraph& graph, const UnitLocations& where,
                     const foon::MotionVocabulary& vocabulary) {
  std::size_t known = 0;
  std::map<std::string, json> missing;  // motion -> {units, first}
  for (std::size_t u = 0; u < graph.units().size(); ++u) {
    const std::string& motion = graph.units()[u].motion.type;
    if (vocabulary.find(motion)) {
      ++known;
      continue;
    }
    json& entry = missing[motion];
    if (entry.is_null()) entry = json{{"motion", motion}, {"units", 0}, {"first", where.where(u)}};
    entry["units"] = entry["units"].get<int>() + 1;
  }
  json list = json::array();
  for (auto& [motion, entry] : missing) list.push_back(entry);
  return json{{"units", known}, {"missing", list}};
}

json catalogue_part(const foon::sim::MadeScene& made) {
  std::map<std::string, int> by_match;
  json missing = json::array();
  for (const auto& t : made.types) {
    ++by_match[foon::sim::to_string(t.classification.match)];
    if (t.classification.match == foon::sim::CatalogueMatch::None) missing.push_back(t.type);
  }
  return json{{"types", made.types.size()},
              {"by_match", by_match},
              {"missing", missing},
              {"items", made.scene.objects.size()},
              {"left_out", made.left_out}};
}

json macro_part(const foon::FoonGraph& graph, const UnitLocations& where,
                const foon::KitchenReading& reading, const CoverageRun& run) {
  foon::MacroTranslatorOptions options;
  options.start_nodes = reading.start_nodes;
  const foon::MacroTranslation translation =
      foon::MacroTranslator(options).translate(reading.graph);
  foon::FastDownwardOptions planner_options;
  planner_options.timeout_s = run.timeout_s;
  const foon::PlanResult result =
      foon::FastDownwardPlanner(planner_options).solve(translation.domain, translation.problem);
  if (result.status == foon::PlanStatus::PlannerMissing) throw foon::IoError(result.message);
  json out{{"status", std::string(foon::to_string(result.status))},
           {"solvable", result.solved()},
           {"length", result.steps.size()},
           {"kitchen_rules", reading.applied.size()}};
  if (result.status == foon::PlanStatus::Unsolvable)
    out["explanation"] = plan_explanation_json(graph, reading, translation, where);
  return out;
}

json symbolic_part(const fs::path& file, const CoverageData& data, const CoverageRun& run) {
  json out{{"seeds", run.seeds}, {"succeeded", 0}};
  foon::sim::SymbolicTrialOptions options;
  options.recipe_files = {file};
  options.goal_recipe = file;
  options.micro_domain = data.root / "pddl" / "micro_domain.pddl";
  options.planner.timeout_s = run.timeout_s;
  int succeeded = 0;
  try {
    const foon::sim::Scene scene = foon_exec::recipe_scene(file, data.root, run.seed).scene;
    for (int k = 0; k < run.seeds; ++k) {
      const foon::sim::SymbolicTrial trial =
          foon::sim::run_symbolic_trial(scene, options, run.seed + static_cast<std::uint64_t>(k));
      if (trial.success) {
        ++succeeded;
      } else if (!out.contains("first_failure")) {
        out["first_failure"] = json{{"seed", trial.seed},
                                    {"kind", trial.failure_kind},
                                    {"failure", trial.failure.value_or("")}};
      }
    }
  } catch (const foon::InputError& e) {
    out["first_failure"] = json{{"kind", "scene-does-not-fit"}, {"failure", e.what()}};
  }
  out["succeeded"] = succeeded;
  return out;
}

json file_report(const std::string& path, const CoverageData& data, const CoverageRun& run) {
  foon::ReadReport report;
  const foon::FoonGraph graph = foon::read_foon_file(path, foon::lenient_read_options(), report);
  UnitLocations where{path, report.unit_lines};
  json out{{"file", path},
           {"units", graph.units().size()},
           {"units_left_out", report.units_left_out.size()},
           {"lines_normalized", report.normalized.size()}};
  if (graph.units().empty()) {
    out["macro"] = json{{"status", "no-units"}, {"solvable", false}};
    return out;
  }
  out["vocabulary"] = vocabulary_part(graph, where, data.vocabulary);
  const foon::KitchenReading reading = foon::read_as_cook(graph, run.rules);
  foon::sim::SceneMakerOptions scene_options;
  scene_options.seed = run.seed;
  out["catalogue"] =
      catalogue_part(foon::sim::make_recipe_scene(graph, data.catalogue, scene_options));
  out["macro"] = macro_part(graph, where, reading, run);
  const bool all_known = out["vocabulary"]["missing"].empty();
  if (!run.exec) {
    out["symbolic"] = json{{"run", false}, {"why", "--no-exec"}};
  } else if (!all_known) {
    out["symbolic"] = json{{"run", false}, {"why", "motions not in the vocabulary"}};
  } else if (!out["macro"]["solvable"].get<bool>()) {
    out["symbolic"] = json{{"run", false}, {"why", "no macro plan"}};
  } else {
    out["symbolic"] = symbolic_part(path, data, run);
    out["symbolic"]["run"] = true;
  }
  return out;
}

std::string symbolic_text(const json& s) {
  if (!s.value("run", false)) return "not run (" + s.value("why", std::string()) + ")";
  std::string text =
      std::to_string(s["succeeded"].get<int>()) + "/" + std::to_string(s["seeds"].get<int>());
  if (s.contains("first_failure"))
    text += " (" + s["first_failure"]["kind"].get<std::string>() + ": " +
            s["first_failure"]["failure"].get<std::string>() + ")";
  return text;
}

std::string macro_text(const json& m) {
  if (m.value("solvable", false))
    return "plans (" + std::to_string(m["length"].get<std::size_t>()) + " steps, " +
           std::to_string(m["kitchen_rules"].get<std::size_t>()) + " kitchen rules)";
  std::string text = m.value("status", std::string("no plan"));
  if (m.contains("explanation") && m["explanation"].contains("blocked_unit"))
    text += ": first unit without its inputs at " +
            m["explanation"]["blocked_unit"]["where"].get<std::string>();
  else if (m.contains("explanation") && !m["explanation"]["goal_missing"].empty())
    text += ": the goal does not hold at the end";
  return text;
}

void print_text(const json& report) {
  std::cout << "file\tunits\tin vocabulary\ttypes in catalogue\tleft out\tmacro\tsymbolic\n";
  for (const json& f : report["files"]) {
    std::cout << f["file"].get<std::string>() << "\t" << f["units"].get<std::size_t>();
    if (!f.contains("vocabulary")) {
      std::cout << "\t-\t-\t-\t" << macro_text(f["macro"]) << "\t-\n";
      continue;
    }
    const json& c = f["catalogue"];
    const std::size_t types = c["types"].get<std::size_t>();
    std::cout << "\t" << f["vocabulary"]["units"].get<std::size_t>() << "\t"
              << types - c["missing"].size() << "/" << types << "\t" << c["left_out"].size() << "\t"
              << macro_text(f["macro"]) << "\t" << symbolic_text(f["symbolic"]) << "\n";
  }
  const json& t = report["totals"];
  std::cout << "total: " << t["files"] << " files, " << t["units"] << " units, "
            << t["units_in_vocabulary"] << " in the vocabulary (" << t["files_all_in_vocabulary"]
            << " files wholly), " << t["macro_solvable"] << " files macro-solvable, "
            << t["symbolic_run"] << " run symbolically, " << t["symbolic_all_succeeded"]
            << " of them in every trial\n";
}

json totals_of(const json& files) {
  std::size_t units = 0, in_vocabulary = 0, whole = 0, solvable = 0, run = 0, all_ok = 0;
  for (const json& f : files) {
    units += f["units"].get<std::size_t>();
    if (f.contains("vocabulary")) {
      in_vocabulary += f["vocabulary"]["units"].get<std::size_t>();
      if (f["vocabulary"]["missing"].empty()) ++whole;
    }
    if (f["macro"].value("solvable", false)) ++solvable;
    if (f.contains("symbolic") && f["symbolic"].value("run", false)) {
      ++run;
      if (f["symbolic"]["succeeded"] == f["symbolic"]["seeds"]) ++all_ok;
    }
  }
  return json{{"files", files.size()},
              {"units", units},
              {"units_in_vocabulary", in_vocabulary},
              {"files_all_in_vocabulary", whole},
              {"macro_solvable", solvable},
              {"symbolic_run", run},
              {"symbolic_all_succeeded", all_ok}};
}

}  // namespace

CoverageCommand::CoverageCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "coverage",
      "Per FOON file: units, motions in the vocabulary, objects in the catalogue, macro-solvable "
      "or not (and why), run in the symbolic world with a made scene (and the first failure)");
  command_->add_option("files", files_, "FOON files")->required()->check(CLI::ExistingFile);
  command_->add_flag("--json", as_json_, "Print the report as JSON");
  command_->add_option("--seeds", seeds_, "Symbolic trials per file")->capture_default_str();
  command_->add_option("--seed", seed_, "First trial seed (and the made scene's)")
      ->capture_default_str();
  command_->add_flag("--no-exec", no_exec_, "Leave out the symbolic trials");
  command_->add_option("--timeout", timeout_, "Planner limit per call, seconds")
      ->capture_default_str();
  command_->add_option("--data-root", data_root_,
                       "Folder holding data/ and pddl/ (default: found as foon_exec finds it)");
  add_reading_options(*command_, reading_);
}

int CoverageCommand::run() const {
  CoverageRun run;
  run.seed = parse_whole_number("--seed", seed_, 0, UINT64_MAX / 2);
  run.seeds = static_cast<int>(parse_whole_number("--seeds", seeds_, 1, 100000));
  run.timeout_s = parse_seconds("--timeout", timeout_);
  run.exec = !no_exec_;
  run.rules = reading_.rules();
  const fs::path root = foon_exec::find_data_root(data_root_);
  const CoverageData data{
      root, foon::MotionVocabulary::load(root / "data" / "vocabulary" / "motions.yaml"),
      foon::sim::load_object_catalogue_file((root / "data" / "objects.yaml").string())};
  json files = json::array();
  for (const std::string& file : files_) {
    files.push_back(file_report(file, data, run));
    if (!as_json_) std::cerr << "foon: coverage: " << file << " done\n";
  }
  const json report{{"files", files}, {"totals", totals_of(files)}};
  if (as_json_)
    std::cout << report.dump(2) << "\n";
  else
    print_text(report);
  return 0;
}

}  // namespace foon_cli
