// foon_exec: what a skill's candidate search tried, for people and for the
// run files. Per micro action (HierarchicalPlanner's MacroStepRecord::actions):
// the SkillResult's failure kind, the strategy its motion was played under
// (shown only when it is not the first strategy tried: the first candidate's
// strategy, or the result's own when no candidate was rejected), and the
// candidates rejected before it, each with its strategy and why.
//
//   micro_actions_json(): trial.json's per-step "micro_actions":
//     [{"action": "(pick-from-cell cup cell_0_1)", "success": bool,
//       "failure_kind": "none"|"no-candidate"|..., "reason": str|null,
//       "strategy": str|null (null: the first, or none reported),
//       "rejected": [{"strategy", "candidate", "reason", "blocking_object"}]}]
//   SkillSearchTrace: a HierarchicalObserver for --verbose that prints, on
//   the stream it is given, the rejected candidates and the strategy of each
//   micro action that had any.
//
// Header-only for the same reason as report.hpp.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "foon/planning/hierarchical_planner.hpp"
#include "foon/skill_executor.hpp"

namespace foon_exec {

/// The strategy a skill's motion was played under, when it is not the first
/// one tried; "" otherwise.
inline std::string strategy_if_not_first(const foon::SkillResult& result) {
  if (result.strategy.empty() || result.rejected.empty()) return "";
  return result.rejected.front().strategy == result.strategy ? "" : result.strategy;
}

inline nlohmann::json rejected_json(const foon::SkillResult& result) {
  nlohmann::json out = nlohmann::json::array();
  for (const foon::RejectedCandidate& c : result.rejected)
    out.push_back({{"strategy", c.strategy},
                   {"candidate", c.candidate},
                   {"reason", c.reason},
                   {"blocking_object", c.blocking_object}});
  return out;
}

inline nlohmann::json micro_actions_json(const foon::MacroStepRecord& record) {
  nlohmann::json out = nlohmann::json::array();
  for (const foon::MicroActionRecord& a : record.actions) {
    const std::string strategy = strategy_if_not_first(a.result);
    out.push_back(
        {{"action", a.action.text()},
         {"success", a.result.success},
         {"failure_kind", foon::skill_failure_name(a.result.failure)},
         {"reason", a.result.success ? nlohmann::json(nullptr) : nlohmann::json(a.result.reason)},
         {"strategy", strategy.empty() ? nlohmann::json(nullptr) : nlohmann::json(strategy)},
         {"rejected", rejected_json(a.result)}});
  }
  return out;
}

/// "    rejected [checked] top grasp, yaw +90 deg: link_5 touches bottle" lines
/// and "    played under the strategy more-clearance" for one micro action.
inline void print_skill_search(std::ostream& out, const foon::pddl::PlanStep& action,
                               const foon::SkillResult& result) {
  const std::string strategy = strategy_if_not_first(result);
  if (result.rejected.empty() && strategy.empty()) return;
  out << "  " << action.text() << ": " << result.rejected.size() << " candidate"
      << (result.rejected.size() == 1 ? "" : "s") << " rejected\n";
  for (const foon::RejectedCandidate& c : result.rejected)
    out << "    rejected [" << c.strategy << "] " << c.candidate << ": " << c.reason << "\n";
  if (!strategy.empty()) out << "    played under the strategy " << strategy << "\n";
}

/// --verbose: prints print_skill_search() for each micro action done.
class SkillSearchTrace : public foon::HierarchicalObserver {
 public:
  explicit SkillSearchTrace(std::ostream& out) : out_(out) {}
  void on_micro_action_done(std::size_t, const foon::pddl::PlanStep& action,
                            const foon::SkillResult& result) override {
    print_skill_search(out_, action, result);
  }

 private:
  std::ostream& out_;
};

}  // namespace foon_exec
