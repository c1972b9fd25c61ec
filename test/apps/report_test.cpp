// foon_exec's report summary (apps/foon_exec/report.hpp): the planner calls
// summed over the trials and the slowest call of all, with its trial's seed.
#include "report.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace {

nlohmann::json trial(int seed, std::size_t calls, const nlohmann::json& slowest) {
  return {{"seed", seed},           {"success", true},
          {"macro_length", 1},      {"micro_length", 2},
          {"planning_s", 0.1},      {"wall_s", 0.2},
          {"planner_calls", calls}, {"slowest_planner_call", slowest}};
}

nlohmann::json call(const char* level, const nlohmann::json& step, double seconds,
                    const char* outcome) {
  return {{"level", level}, {"step", step}, {"seconds", seconds}, {"outcome", outcome}};
}

TEST(Report, SummaryNamesTheSlowestPlannerCallOfAllTrialsWithItsSeed) {
  const nlohmann::json trials =
      nlohmann::json::array({trial(3, 10, call("macro", nullptr, 0.25, "solved")),
                             trial(4, 12, call("micro", 5, 4.0, "timeout")), trial(5, 0, nullptr),
                             trial(6, 11, call("micro", 2, 4.0, "solved"))});
  const nlohmann::json summary = foon_exec::summarize(trials, false, "symbolic");
  EXPECT_EQ(summary["planner_calls"], 33);
  nlohmann::json expected = call("micro", 5, 4.0, "timeout");
  expected["seed"] = 4;  // the first of equals
  EXPECT_EQ(summary["slowest_planner_call"], expected);
}

TEST(Report, SummaryWithoutPlannerCallsHasNoSlowestCall) {
  EXPECT_TRUE(foon_exec::slowest_planner_call(nlohmann::json::array()).is_null());
  const nlohmann::json summary =
      foon_exec::summarize(nlohmann::json::array({trial(1, 0, nullptr)}), false, "symbolic");
  EXPECT_EQ(summary["planner_calls"], 0);
  EXPECT_TRUE(summary["slowest_planner_call"].is_null());
  // Reports written before the keys existed: no calls counted, none slowest.
  nlohmann::json old = trial(2, 0, nullptr);
  old.erase("planner_calls");
  old.erase("slowest_planner_call");
  const nlohmann::json merged = foon_exec::summarize(nlohmann::json::array({old}), false, "bullet");
  EXPECT_EQ(merged["planner_calls"], 0);
  EXPECT_TRUE(merged["slowest_planner_call"].is_null());
}

}  // namespace
