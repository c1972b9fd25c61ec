// Private helpers of FastDownwardPlanner's backends (the driver with its
// translator, and the search binary on foon's SAS task): what a Fast Downward
// run leaves behind (its log, its exit code, its plan files) read into a
// PlanResult, and a call's files kept for the user.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/planning/planner.hpp"

namespace foon::detail {

bool starts_with(std::string_view s, std::string_view prefix);
bool ends_with(std::string_view s, std::string_view suffix);
std::string trim(std::string_view s);
/// Lines without their '\n' (and '\r').
std::vector<std::string> split_lines(std::string_view text);
/// "signal 11 (Segmentation fault)"
std::string signal_text(int sig);

/// Expanded / generated / evaluated states and search / total time from the log.
void parse_statistics(const std::string& log, PlannerStatistics& stats);
/// The last "<component> exit code: N" line of the driver, if any.
std::optional<int> component_exit_code(const std::string& log, std::string_view component);
/// The lines a user needs from one component's part of the log: after the last
/// line containing `start_marker` (empty: from the start) up to "<component>
/// exit code:" (empty component: to the end), without progress, timing and
/// driver chatter, Python tracebacks reduced to their exception line, at most
/// 30 lines.
std::vector<std::string> error_lines(const std::string& log, std::string_view start_marker,
                                     std::string_view component);
/// The last `n` non-blank lines of the log.
std::vector<std::string> last_lines(const std::string& log, std::size_t n);
/// "message:\n  line\n  line" (just the message when there are no lines).
std::string with_lines(std::string message, const std::vector<std::string>& lines);
/// Fast Downward's name of an exit code in 20-37 ("search out of memory"), else nullptr.
const char* exit_code_name(int code);
/// "exit code 22, search out of memory"
std::string code_text(int code);

/// Fills result.status and result.message for Fast Downward's "no plan" band
/// (10-19: Unsolvable) and resource band (20-29: PlannerError) and returns
/// true; returns false for any other code (left to the caller).
bool classify_no_plan_exit_code(int code, PlanResult& result);

/// Throws foon::IoError when the file cannot be written.
void write_file(const std::filesystem::path& path, const std::string& text);
std::optional<std::string> read_file(const std::filesystem::path& path);
/// "sas_plan" (number -1) or "sas_plan.N" (number N).
bool is_plan_file_name(const std::string& name, long& number);
/// sas_plan, or the highest-numbered sas_plan.N when an anytime search wrote several.
std::optional<std::filesystem::path> last_plan_file(const std::filesystem::path& dir);

/// The plan file of a run: none, or read (plan) or not readable (error).
struct PlanFile {
  bool found = false;
  std::string name;  ///< file name ("sas_plan.3")
  std::optional<pddl::Plan> plan;
  std::string error;
};
PlanFile read_last_plan(const std::filesystem::path& dir);

/// Copies the call's files into `keep` (created if needed), first removing plan
/// and SAS files of an earlier call there. Each file is written atomically
/// (foon::pddl::write_text_file_atomically): when writing fails (a full disk),
/// `keep` holds the earlier copy of that file or none, never a truncated one.
/// Throws foon::IoError.
void keep_files(const std::filesystem::path& from, const std::filesystem::path& keep);

/// Replays a Solved result's plan with foon::pddl::PlanValidator; a plan that
/// is not valid turns the result into a PlannerError with the validator's message.
void validate_plan_result(PlanResult& result, const pddl::Domain& domain,
                          const pddl::Problem& problem);

/// The check without validation: every step of a Solved result names an
/// action of the domain, with as many arguments as it has parameters, each an
/// object of the problem or a constant of the domain; otherwise the result
/// becomes a PlannerError saying which step does not fit.
void check_plan_steps(PlanResult& result, const pddl::Domain& domain, const pddl::Problem& problem);

/// PlannerMissing with `message` and how to install Fast Downward.
PlanResult planner_missing(std::string message);
std::string format_seconds(double s);

}  // namespace foon::detail
