// The planner interface: status names and the model-based entry point.
#include "foon/planning/planner.hpp"

#include "foon/pddl/writer.hpp"

namespace foon {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Unsolvable:
      return "unsolvable";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::PlannerMissing:
      return "planner-missing";
    case PlanStatus::InputRejected:
      return "input-rejected";
    case PlanStatus::PlannerError:
      return "planner-error";
    case PlanStatus::TaskTooLarge:
      return "task-too-large";
  }
  return "unknown";
}

PlanResult Planner::solve(const pddl::Domain& domain, const pddl::Problem& problem) {
  return solve_text(pddl::write_domain(domain), pddl::write_problem(problem));
}

PlanResult Planner::solve_within(const pddl::Domain& domain, const pddl::Problem& problem,
                                 double time_limit_s) {
  (void)time_limit_s;
  return solve(domain, problem);
}

}  // namespace foon
