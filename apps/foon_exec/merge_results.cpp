// foon_exec merge-results: see merge_results.hpp.
#include "merge_results.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli_support.hpp"
#include "foon/error.hpp"
#include "foon/pddl/writer.hpp"
#include "report.hpp"

namespace foon_exec {
namespace {

/// Bad input, named by its file.
struct MergeError {
  std::string message;
};

[[noreturn]] void bad(const std::string& file, const std::string& what) {
  throw MergeError{file + ": " + what};
}

const char* const kReportShape =
    "expected a foon_exec --json report: an object with \"recipe\", \"mode\", \"partial\" and "
    "\"trials\"";

void expect(const std::string& file, const nlohmann::json& object, const std::string& where,
            const char* key, bool (nlohmann::json::*is)() const noexcept, const char* what,
            bool required = true) {
  if (!object.contains(key)) {
    if (required) bad(file, where + "\"" + key + "\" is missing (" + what + " expected)");
    return;
  }
  if (!(object[key].*is)())
    bad(file, where + "\"" + key + "\" is " + object[key].type_name() + ", expected " + what);
}

/// Checks that `doc` is a report whose trials the summary can read.
void check_report(const std::string& file, const nlohmann::json& doc) {
  if (!doc.is_object()) bad(file, std::string(kReportShape) + ", not " + doc.type_name());
  for (const char* key : {"recipe", "mode", "partial", "trials"})
    if (!doc.contains(key)) bad(file, std::string("no \"") + key + "\"; " + kReportShape);
  expect(file, doc, "", "recipe", &nlohmann::json::is_string, "a string");
  expect(file, doc, "", "mode", &nlohmann::json::is_string, "a string");
  const std::string mode = doc["mode"].get<std::string>();
  if (mode != "symbolic" && mode != "bullet")
    bad(file, "\"mode\" is \"" + mode + "\", expected \"symbolic\" or \"bullet\"");
  expect(file, doc, "", "partial", &nlohmann::json::is_boolean, "true or false");
  expect(file, doc, "", "trials", &nlohmann::json::is_array, "an array of trials");
  expect(file, doc, "", "seed", &nlohmann::json::is_number_unsigned, "an unsigned integer", false);
  expect(file, doc, "", "trials_requested", &nlohmann::json::is_number_unsigned,
         "an unsigned integer", false);
  const nlohmann::json& trials = doc["trials"];
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const std::string where = "trials[" + std::to_string(i) + "]: ";
    const nlohmann::json& t = trials[i];
    if (!t.is_object()) bad(file, where + "expected an object, not " + t.type_name());
    expect(file, t, where, "seed", &nlohmann::json::is_number_unsigned, "an unsigned integer");
    expect(file, t, where, "success", &nlohmann::json::is_boolean, "true or false");
    expect(file, t, where, "macro_length", &nlohmann::json::is_number_unsigned,
           "an unsigned integer");
    expect(file, t, where, "micro_length", &nlohmann::json::is_number_unsigned,
           "an unsigned integer");
    expect(file, t, where, "planning_s", &nlohmann::json::is_number, "a number");
    for (const char* key : {"wall_s", "sim_s"})
      expect(file, t, where, key, &nlohmann::json::is_number, "a number", false);
    expect(file, t, where, "demonstrations", &nlohmann::json::is_number_unsigned,
           "an unsigned integer", false);
    if (t.contains("sim_s") && (!t.contains("demonstrations") || !t.contains("wall_s")))
      bad(file, where + "\"sim_s\" without \"demonstrations\" and \"wall_s\"");
    if (!t.contains("failure") || !(t["failure"].is_null() || t["failure"].is_string()))
      bad(file, where + "\"failure\" is missing or not a string or null");
    if (t.contains("failed_step") &&
        !(t["failed_step"].is_null() || t["failed_step"].is_number_unsigned()))
      bad(file, where + "\"failed_step\" is " + t["failed_step"].type_name() +
                    ", expected an unsigned integer or null");
    if (t.contains("left_out")) {
      const nlohmann::json& left = t["left_out"];
      if (!left.is_array() || !std::all_of(left.begin(), left.end(),
                                           [](const nlohmann::json& n) { return n.is_string(); }))
        bad(file, where + "\"left_out\" is not an array of strings");
    }
  }
}

std::string read_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw foon::IoError("cannot read " + file);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw foon::IoError("cannot read " + file);
  return text.str();
}

}  // namespace

int run_merge_results(const std::vector<std::string>& files, const std::string& json_out) {
  try {
    if (files.empty()) throw MergeError{"merge-results: give the JSON files to merge"};
    std::string recipe, mode;
    bool partial = false;
    std::optional<std::uint64_t> seed, trials_requested;
    bool seed_agrees = true;
    std::map<std::uint64_t, std::pair<nlohmann::json, std::string>> by_seed;  // seed -> trial, file
    for (std::size_t f = 0; f < files.size(); ++f) {
      const std::string& file = files[f];
      const std::string text = read_file(file);
      nlohmann::json doc;
      try {
        doc = nlohmann::json::parse(text);
      } catch (const nlohmann::json::parse_error& e) {
        bad(file, std::string("not JSON (") + e.what() + "); " + kReportShape);
      } catch (const nlohmann::json::exception& e) {  // a number beyond double, e.g. 1e400
        bad(file, std::string("a value JSON cannot hold (") + e.what() + ")");
      }
      check_report(file, doc);
      const std::string file_recipe = doc["recipe"].get<std::string>();
      const std::string file_mode = doc["mode"].get<std::string>();
      const bool file_partial = doc["partial"].get<bool>();
      const std::optional<std::uint64_t> file_seed =
          doc.contains("seed") ? std::optional<std::uint64_t>(doc["seed"].get<std::uint64_t>())
                               : std::nullopt;
      const std::optional<std::uint64_t> file_requested =
          doc.contains("trials_requested")
              ? std::optional<std::uint64_t>(doc["trials_requested"].get<std::uint64_t>())
              : std::nullopt;
      if (f == 0) {
        recipe = file_recipe;
        mode = file_mode;
        partial = file_partial;
        seed = file_seed;
        trials_requested = file_requested;
      } else {
        const std::string first = files[0];
        if (file_recipe != recipe)
          bad(file, "recipe is \"" + file_recipe + "\", but " + first + "'s is \"" + recipe + "\"");
        if (file_mode != mode)
          bad(file, "mode is \"" + file_mode + "\", but " + first + "'s is \"" + mode + "\"");
        if (file_partial != partial)
          bad(file, std::string("partial is ") + (file_partial ? "true" : "false") + ", but " +
                        first + "'s is " + (partial ? "true" : "false"));
        if (file_seed != seed || file_requested != trials_requested) seed_agrees = false;
      }
      for (const nlohmann::json& t : doc["trials"]) {
        const std::uint64_t s = t["seed"].get<std::uint64_t>();
        const auto [it, inserted] = by_seed.emplace(s, std::make_pair(t, file));
        if (!inserted)
          bad(file, "seed " + std::to_string(s) + " is also in " + it->second.second +
                        " (each trial must come from one file)");
      }
    }
    if (!seed_agrees) {
      seed.reset();
      trials_requested.reset();
    }
    nlohmann::json trials = nlohmann::json::array();
    std::size_t successes = 0;
    for (const auto& [s, entry] : by_seed) {
      trials.push_back(entry.first);
      successes += entry.first["success"].get<bool>() ? 1 : 0;
    }
    if (seed && trials_requested) {
      std::vector<std::uint64_t> missing;
      for (std::uint64_t k = 0; k < *trials_requested; ++k)
        if (!by_seed.count(*seed + k)) missing.push_back(*seed + k);
      if (!missing.empty()) {
        std::cerr << "foon_exec: merge-results: warning: " << by_seed.size() << " trials of the "
                  << *trials_requested << " requested; no file holds seed";
        for (std::size_t i = 0; i < missing.size() && i < 20; ++i) std::cerr << " " << missing[i];
        if (missing.size() > 20) std::cerr << " ...";
        std::cerr << "\n";
      }
    }
    const nlohmann::json report =
        make_report(recipe, mode, partial, seed, trials_requested, "", trials);
    std::ostream& table = json_out.empty() ? std::cerr : std::cout;
    if (json_out.empty()) {
      std::cout << report.dump(2) << "\n";
      std::cout.flush();
    } else {
      foon::pddl::write_text_file_atomically(json_out, report.dump(2) + "\n");
    }
    table << recipe << ": " << successes << "/" << trials.size() << " trials succeeded\n";
    print_summary(table, report);
    return successes == trials.size() ? foon_cli::kExitOk : foon_cli::kExitNotMade;
  } catch (const MergeError& e) {
    std::cerr << "foon_exec: merge-results: " << e.message << "\n";
    return foon_cli::kExitBadInput;
  } catch (const foon::Error& e) {
    std::cerr << "foon_exec: merge-results: " << e.what() << "\n";
    return foon_cli::kExitSystem;
  }
}

}  // namespace foon_exec
