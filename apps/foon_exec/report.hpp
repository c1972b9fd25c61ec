// foon_exec's trial reports: the JSON written by --json (one entry per trial),
// the line printed per trial, and the summary table printed at the end of a
// run and by `foon_exec merge-results`.
//
// Header-only: symbolic_mode.cpp is also compiled alone into a test
// executable, so everything it uses lives in headers.
//
// Report (a JSON object):
//   {"recipe": str, "mode": "symbolic"|"bullet", "partial": bool,
//    "seed": int, "trials_requested": int,  (S and --trials of the run)
//    "recipe_file": str (the recipe's FOON file, absolute; written by a run,
//                   not by merge-results),
//    "shard": "I/N" (only in a --shard run),
//    "trials": [TRIAL...] (in trial order = by seed),
//    "success_rate": number|null (null when there are no trials),
//    "summary": {"execution", "trials", "successes", "success_percent",
//                "micro_length_mean", "micro_length_std", "planning_s_mean",
//                "sim_s_mean", "wall_s_mean", "demonstrations_mean",
//                "knocked_per_100_trials" (simulated robot; null otherwise),
//                "faults_injected", "faults_recoverable", "faults_recovered", "repairs",
//                "unchecked_motions", "joint_space_segments",
//                "planner_calls" (sums over the trials),
//                "slowest_planner_call": the trials' slowest, with its "seed"
//                added, null without calls}}
//   TRIAL: {"seed", "success", "macro_length", "micro_length", "planning_s",
//           "wall_s", "failure": str|null, "failure_kind": str|null (the failed
//           skill's SkillFailure name, "no-candidate"...; when no skill failed
//           the HierarchicalStatus name, "micro-unsolvable"...; null on success),
//           "failed_step": int|null (1-based macro step; null on success and when
//           macro planning failed), "failed_macro_action": str|null,
//           "failure_reason": str|null (failure without its macro-step head),
//           "left_out": [str], "repairs": int (re-plans made: micro and macro),
//           "injected", "recoverable", "recovered": int (--inject faults: made,
//           recoverable, got past), "faults": [{"kind", "step" (1-based),
//           "action", "before", "description", "recoverable", "recovered"}],
//           "planner_calls": int (macro and micro planner calls made),
//           "planner_s": number (their wall clock added up; unlike
//           planning_s it keeps the calls of a step attempted again after a
//           macro repair), "slowest_planner_call": {"level": "macro"|"micro",
//           "step": int|null (1-based macro step; null: the first macro plan),
//           "seconds", "outcome": the call's PlanStatus name ("solved",
//           "unsolvable", "timeout", ...)}|null (no call)}
//           and, on the simulated robot, "demonstrations",
//           "exact_matches", "generalized_matches", "sim_s", "knocked"
//           (objects moved > 2 cm by an action not about them:
//           BulletExecutionCounts::knocked), "unchecked_motions" (actions
//           played without a collision check: no candidate passed them) and
//           "joint_space_segments" (segments played along a path planned in
//           joint space).
// Wall-clock fields (planning_s, wall_s, planner_s, the means over them and
// slowest_planner_call: which call is slowest too) differ from run to run;
// everything else is a function of the recipe, scene and seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace foon_exec {

/// "whole, symbolic", "partial, bullet", ...
inline std::string execution_type(bool partial, const std::string& mode) {
  return std::string(partial ? "partial" : "whole") + ", " + mode;
}

/// The line printed for one trial (from its JSON entry).
inline std::string trial_line(const nlohmann::json& trial) {
  std::ostringstream out;
  const bool success = trial.at("success").get<bool>();
  out << "seed " << trial.at("seed").get<std::uint64_t>() << ": "
      << (success ? "success" : "failure") << ", macro "
      << trial.at("macro_length").get<std::uint64_t>() << " steps, micro "
      << trial.at("micro_length").get<std::uint64_t>() << " steps";
  if (trial.contains("left_out") && !trial["left_out"].empty()) {
    out << ", left out:";
    for (const auto& name : trial["left_out"]) out << " " << name.get<std::string>();
  }
  if (trial.contains("sim_s"))
    out << ", " << trial.at("demonstrations").get<std::uint64_t>() << " demonstrations, "
        << trial.at("sim_s").get<double>() << " s simulated in " << trial.at("wall_s").get<double>()
        << " s";
  if (trial.contains("failure") && trial["failure"].is_string())
    out << ": " << trial["failure"].get<std::string>();
  return out.str();
}

/// Mean of `key` over `trials`; nullopt when some trial lacks it or there are none.
inline std::optional<double> mean_of(const nlohmann::json& trials, const char* key) {
  if (trials.empty()) return std::nullopt;
  double sum = 0.0;
  for (const auto& t : trials) {
    if (!t.contains(key) || !t[key].is_number()) return std::nullopt;
    sum += t[key].get<double>();
  }
  return sum / static_cast<double>(trials.size());
}

/// Sum of the count `key` over `trials` (trials without it count 0).
inline std::uint64_t sum_of(const nlohmann::json& trials, const char* key) {
  std::uint64_t sum = 0;
  for (const auto& t : trials)
    if (t.contains(key) && t[key].is_number_unsigned()) sum += t[key].get<std::uint64_t>();
  return sum;
}

inline nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

/// The slowest of the trials' "slowest_planner_call" (the first of equals)
/// with the trial's "seed" added; null when no trial has one.
inline nlohmann::json slowest_planner_call(const nlohmann::json& trials) {
  nlohmann::json slowest = nullptr;
  for (const auto& t : trials) {
    if (!t.contains("slowest_planner_call") || !t["slowest_planner_call"].is_object()) continue;
    const nlohmann::json& call = t["slowest_planner_call"];
    if (!call.contains("seconds") || !call["seconds"].is_number()) continue;
    if (slowest.is_null() || call["seconds"].get<double>() > slowest["seconds"].get<double>()) {
      slowest = call;
      if (t.contains("seed")) slowest["seed"] = t["seed"];
    }
  }
  return slowest;
}

/// The "summary" object of a report. The micro-plan length is averaged over
/// the successful trials (a failed trial's plan is cut short), with the sample
/// standard deviation (0 for one trial); the other means are over all trials.
inline nlohmann::json summarize(const nlohmann::json& trials, bool partial,
                                const std::string& mode) {
  std::vector<double> lengths;
  for (const auto& t : trials)
    if (t.at("success").get<bool>()) lengths.push_back(t.at("micro_length").get<double>());
  std::optional<double> length_mean, length_std;
  if (!lengths.empty()) {
    double sum = 0.0;
    for (double l : lengths) sum += l;
    const double mean = sum / static_cast<double>(lengths.size());
    double squares = 0.0;
    for (double l : lengths) squares += (l - mean) * (l - mean);
    length_mean = mean;
    length_std =
        lengths.size() > 1 ? std::sqrt(squares / static_cast<double>(lengths.size() - 1)) : 0.0;
  }
  const std::size_t n = trials.size();
  const std::size_t successes = lengths.size();
  return nlohmann::json{
      {"execution", execution_type(partial, mode)},
      {"trials", n},
      {"successes", successes},
      {"success_percent",
       n == 0 ? nlohmann::json(nullptr)
              : nlohmann::json(100.0 * static_cast<double>(successes) / static_cast<double>(n))},
      {"micro_length_mean", optional_json(length_mean)},
      {"micro_length_std", optional_json(length_std)},
      {"planning_s_mean", optional_json(mean_of(trials, "planning_s"))},
      {"sim_s_mean", optional_json(mean_of(trials, "sim_s"))},
      {"wall_s_mean", optional_json(mean_of(trials, "wall_s"))},
      {"demonstrations_mean", optional_json(mean_of(trials, "demonstrations"))},
      {"knocked_per_100_trials", optional_json([&]() -> std::optional<double> {
         const std::optional<double> mean = mean_of(trials, "knocked");
         if (!mean) return std::nullopt;
         return 100.0 * *mean;
       }())},
      {"faults_injected", sum_of(trials, "injected")},
      {"faults_recoverable", sum_of(trials, "recoverable")},
      {"faults_recovered", sum_of(trials, "recovered")},
      {"repairs", sum_of(trials, "repairs")},
      {"unchecked_motions", sum_of(trials, "unchecked_motions")},
      {"joint_space_segments", sum_of(trials, "joint_space_segments")},
      {"planner_calls", sum_of(trials, "planner_calls")},
      {"slowest_planner_call", slowest_planner_call(trials)}};
}

/// A whole report (see the top of this file). `trials` must be in seed order.
inline nlohmann::json make_report(const std::string& recipe, const std::string& mode, bool partial,
                                  std::optional<std::uint64_t> seed,
                                  std::optional<std::uint64_t> trials_requested,
                                  const std::string& shard, const nlohmann::json& trials) {
  std::size_t successes = 0;
  for (const auto& t : trials) successes += t.at("success").get<bool>() ? 1 : 0;
  nlohmann::json report{
      {"recipe", recipe},
      {"mode", mode},
      {"partial", partial},
      {"trials", trials},
      {"success_rate", trials.empty() ? nlohmann::json(nullptr)
                                      : nlohmann::json(static_cast<double>(successes) /
                                                       static_cast<double>(trials.size()))},
      {"summary", summarize(trials, partial, mode)}};
  if (seed) report["seed"] = *seed;
  if (trials_requested) report["trials_requested"] = *trials_requested;
  if (!shard.empty()) report["shard"] = shard;
  return report;
}

namespace detail {

inline std::string fixed(const nlohmann::json& v, int digits) {
  if (!v.is_number()) return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v.get<double>();
  return out.str();
}

/// Display width of UTF-8 text (code points).
inline std::size_t width(const std::string& s) {
  std::size_t w = 0;
  for (unsigned char c : s) w += (c & 0xC0) != 0x80 ? 1 : 0;
  return w;
}

inline void print_rows(std::ostream& out, const std::vector<std::vector<std::string>>& rows,
                       const std::string& indent) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], width(row[c]));
    }
  for (const auto& row : rows) {
    std::string line = indent;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - width(row[c]) + 2, ' ');
    }
    out << line << "\n";
  }
}

}  // namespace detail

/// Prints the summary table of a report (one row, like the paper's table) and
/// one line per failed trial: its seed, the macro step it failed at and why.
inline void print_summary(std::ostream& out, const nlohmann::json& report) {
  const nlohmann::json& s = report.at("summary");
  const nlohmann::json& trials = report.at("trials");
  std::string length = "-";
  if (s["micro_length_mean"].is_number())
    length = detail::fixed(s["micro_length_mean"], 1) + " \u00b1 " +
             detail::fixed(s["micro_length_std"], 1);
  detail::print_rows(
      out,
      {{"task", "execution", "micro-plan length", "successful trials", "% success", "planning (s)",
        "simulated (s)", "wall (s)", "demonstrations"},
       {report.at("recipe").get<std::string>(), s.at("execution").get<std::string>(), length,
        std::to_string(s.at("successes").get<std::size_t>()) + "/" +
            std::to_string(s.at("trials").get<std::size_t>()),
        detail::fixed(s["success_percent"], 1), detail::fixed(s["planning_s_mean"], 3),
        detail::fixed(s["sim_s_mean"], 1), detail::fixed(s["wall_s_mean"], 3),
        detail::fixed(s["demonstrations_mean"], 1)}},
      "");
  if (s.contains("faults_injected") && s["faults_injected"].get<std::uint64_t>() > 0)
    out << "faults: " << s["faults_injected"].get<std::uint64_t>() << " injected, "
        << s["faults_recoverable"].get<std::uint64_t>() << " recoverable, "
        << s["faults_recovered"].get<std::uint64_t>() << " of those recovered; "
        << s["repairs"].get<std::uint64_t>() << " repairs\n";
  if (s.contains("knocked_per_100_trials") && s["knocked_per_100_trials"].is_number())
    out << "knocked objects: " << detail::fixed(s["knocked_per_100_trials"], 1)
        << " per 100 trials (moved > 2 cm by an action not about them)\n";
  if (s.contains("unchecked_motions") && s["unchecked_motions"].get<std::uint64_t>() > 0)
    out << "motions played without a collision check (strategy 'unchecked'): "
        << s["unchecked_motions"].get<std::uint64_t>() << "\n";
  std::vector<std::vector<std::string>> failed{{"seed", "macro step", "reason"}};
  for (const auto& t : trials) {
    if (t.at("success").get<bool>()) continue;
    const std::string failure = t.contains("failure") && t["failure"].is_string()
                                    ? t["failure"].get<std::string>()
                                    : std::string("(no reason recorded)");
    std::string step = "-";
    if (t.contains("failed_step") && t["failed_step"].is_number_unsigned()) {
      step = std::to_string(t["failed_step"].get<std::uint64_t>());
      if (t.contains("failed_macro_action") && t["failed_macro_action"].is_string())
        step += " (" + t["failed_macro_action"].get<std::string>() + ")";
    } else if (t.contains("failure") && t["failure"].is_string()) {
      step = "macro planning";  // a failure with no macro step: no macro plan was found
    }
    const std::string reason = t.contains("failure_reason") && t["failure_reason"].is_string()
                                   ? t["failure_reason"].get<std::string>()
                                   : failure;
    failed.push_back({std::to_string(t.at("seed").get<std::uint64_t>()), step, reason});
  }
  if (failed.size() > 1) {
    out << "failed trials:\n";
    detail::print_rows(out, failed, "  ");
  }
}

}  // namespace foon_exec
