// first_feasible() and the declared strategies (foon/skills/search.hpp, skill_plan.hpp).
#include <gtest/gtest.h>

#include "foon/skills/search.hpp"
#include "foon/skills/skill_plan.hpp"

namespace foon::skills {
namespace {

TEST(SkillSearch, FirstFeasibleRecordsEveryRejectionInOrderAndReturnsTheFirstFeasible) {
  const std::vector<Candidate<int>> candidates = {
      {"yaw 0", 0}, {"yaw +90", 1}, {"yaw -90", 2}, {"yaw 180", 3}};
  std::vector<RejectedCandidate> rejected;
  std::vector<int> evaluated;
  const SearchOutcome outcome = first_feasible(
      candidates, "more-clearance-5cm",
      [&](int value) {
        evaluated.push_back(value);
        if (value == 0) return Verdict::rejected("link_5 touches 'bottle_vodka'", "bottle_vodka");
        if (value == 1) return Verdict::rejected("IK finds no solution for the first pose");
        return Verdict::feasible();
      },
      &rejected);
  ASSERT_TRUE(outcome.chosen.has_value());
  EXPECT_EQ(*outcome.chosen, 2u);
  EXPECT_FALSE(outcome.stopped);
  EXPECT_EQ(evaluated, (std::vector<int>{0, 1, 2}));  // the last is never tried
  ASSERT_EQ(rejected.size(), 2u);
  EXPECT_EQ(rejected[0].strategy, "more-clearance-5cm");
  EXPECT_EQ(rejected[0].candidate, "yaw 0");
  EXPECT_EQ(rejected[0].blocking_object, "bottle_vodka");
  EXPECT_EQ(rejected[1].candidate, "yaw +90");
  EXPECT_EQ(rejected[1].reason, "IK finds no solution for the first pose");
  EXPECT_EQ(rejected[1].blocking_object, "");
}

TEST(SkillSearch, NoFeasibleCandidateRejectsAll) {
  const std::vector<Candidate<int>> candidates = {{"a", 0}, {"b", 1}};
  std::vector<RejectedCandidate> rejected;
  const SearchOutcome outcome = first_feasible(
      candidates, "checked", [](int) { return Verdict::rejected("blocked"); }, &rejected);
  EXPECT_FALSE(outcome.chosen.has_value());
  EXPECT_EQ(outcome.evaluated, 2u);
  EXPECT_EQ(rejected.size(), 2u);
}

TEST(SkillSearch, AStopEndsTheSearchWithoutARejection) {
  const std::vector<Candidate<int>> candidates = {{"a", 0}, {"b", 1}, {"c", 2}};
  std::vector<RejectedCandidate> rejected;
  const SearchOutcome outcome = first_feasible(
      candidates, "checked",
      [](int value) {
        return value == 0 ? Verdict::rejected("blocked")
                          : Verdict::stop("no object cup in the world");
      },
      &rejected);
  EXPECT_FALSE(outcome.chosen.has_value());
  EXPECT_TRUE(outcome.stopped);
  EXPECT_EQ(outcome.evaluated, 2u);
  EXPECT_EQ(outcome.stop_reason, "no object cup in the world");
  EXPECT_EQ(rejected.size(), 1u);
}

TEST(SkillStrategies, AreDeclaredInOrderWithTheUncheckedLastResortLast) {
  const KinematicModel arm =
      KinematicModel::from_file(std::string(FOON_SOURCE_DIR) + "/robots/iiwa7/iiwa7.urdf");
  const RobotDescription iiwa;
  std::vector<std::string> names;
  for (const PlanStrategy& s : plan_strategies(iiwa, arm)) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "checked", "more-clearance-5cm", "more-clearance-10cm", "turn-with-azimuth",
                       "turn-with-azimuth-more-clearance-5cm", "elbow-aside-plus",
                       "elbow-aside-minus", "joint-space", "unchecked"}));
  EXPECT_FALSE(plan_strategies(iiwa, arm).back().check_collisions);
  // Joint-space planning is the last checked strategy.
  const std::vector<PlanStrategy> strategies = plan_strategies(iiwa, arm);
  EXPECT_TRUE(strategies[strategies.size() - 2].joint_space);
  EXPECT_TRUE(strategies[strategies.size() - 2].check_collisions);
  // A robot without an elbow joint has no elbow strategy.
  RobotDescription no_elbow;
  no_elbow.elbow_joint = -1;
  for (const PlanStrategy& s : plan_strategies(no_elbow, arm))
    EXPECT_FALSE(s.elbow_posture_rad.has_value()) << s.name;
}

}  // namespace
}  // namespace foon::skills
