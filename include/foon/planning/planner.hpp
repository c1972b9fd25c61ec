// foon::Planner: the planner interface. A call returns an outcome as a value
// (PlanResult); only misuse throws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/pddl/plan.hpp"

namespace foon {

/// How a planner call ended.
enum class PlanStatus {
  Solved,          ///< a plan was found
  Unsolvable,      ///< the planner proved that no plan exists
  Timeout,         ///< the wall-clock limit was reached; the planner was killed
  PlannerMissing,  ///< the planner executable was not found
  InputRejected,   ///< the planner rejected the PDDL (its error lines are in `message`)
  PlannerError,    ///< the planner crashed or ran out of memory or failed otherwise
  TaskTooLarge,    ///< the task passes a documented size limit of foon's grounder
                   ///< (pddl::GrounderOptions): bad input, not a planner failure
};

/// "solved", "unsolvable", "timeout", "planner-missing", "input-rejected", "planner-error",
/// "task-too-large".
std::string_view to_string(PlanStatus status);

/// What the planner reported about its search (absent values stay empty).
struct PlannerStatistics {
  std::optional<std::int64_t> expanded_states;
  std::optional<std::int64_t> generated_states;
  std::optional<std::int64_t> evaluated_states;
  std::optional<double> search_time_s;
  std::optional<double> total_time_s;
  std::optional<int> exit_code;  ///< exit code of the planner process, if it exited
  /// Time spent before the search: grounding and writing the task (planners
  /// that translate in-process, e.g. FastDownwardPlanner's sas backend).
  std::optional<double> translate_time_s;
  std::optional<std::int64_t> ground_atoms;    ///< atoms (variables) of the task searched
  std::optional<std::int64_t> ground_actions;  ///< ground actions (operators) of the task searched
};

struct PlanResult {
  PlanStatus status = PlanStatus::PlannerError;
  std::vector<pddl::PlanStep> steps;  ///< the plan when Solved
  double cost = 0.0;                  ///< plan cost when Solved
  double wall_time_s = 0.0;           ///< wall-clock time of the whole call, seconds
  PlannerStatistics statistics;
  std::string message;  ///< human-readable explanation when not Solved
  std::string log;      ///< the planner's stdout and stderr
  std::optional<std::filesystem::path> kept_directory;  ///< set when files were kept

  bool solved() const { return status == PlanStatus::Solved; }
};

class Planner {
 public:
  virtual ~Planner() = default;
  /// Plans for PDDL texts.
  virtual PlanResult solve_text(const std::string& domain_pddl,
                                const std::string& problem_pddl) = 0;
  /// Plans for a model (written with foon::pddl::write_domain / write_problem).
  virtual PlanResult solve(const pddl::Domain& domain, const pddl::Problem& problem);
  /// Plans for a model within at most `time_limit_s` seconds of wall clock
  /// (> 0; the planner's own limit still applies when it is shorter); a call
  /// that reaches it ends as Timeout. A planner that cannot limit one call
  /// runs solve() (this default).
  virtual PlanResult solve_within(const pddl::Domain& domain, const pddl::Problem& problem,
                                  double time_limit_s);
  /// Short name for logs ("fast-downward").
  virtual std::string name() const = 0;
};

}  // namespace foon
