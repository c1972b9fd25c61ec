// skills::demonstrate_plan(): minimum-jerk paths through a plan's keypoints,
// in the plan's target frame (foon/skills/plan_demonstration.hpp).
#include <gtest/gtest.h>

#include "foon/skills/plan_demonstration.hpp"

namespace foon::skills {
namespace {

TEST(PlanDemonstration,
     ASegmentGoesFromTheStartToItsKeypointInTheTargetFrameStartingAndStoppingAtRest) {
  SkillPlan plan;
  plan.target = "glass";
  plan.T_world_target = Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.0, 0.0));
  SkillKeypoint k;
  k.label = "approach";
  k.T_world_tcp = Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.2, 0.0));
  k.duration_s = 1.0;
  plan.keypoints.push_back(k);
  const Eigen::Isometry3d start(Eigen::Translation3d(1.0, 0.0, 0.0));

  const Demonstration demo = demonstrate_plan(plan, start, 0.01);
  EXPECT_EQ(demo.target, "glass");
  ASSERT_EQ(demo.segments.size(), 1u);
  const CartesianTrajectory& path = demo.segments[0].trajectory;
  ASSERT_EQ(path.size(), 101u);  // every 10 ms over 1 s, both ends
  EXPECT_NEAR((path.position_m.front() - Eigen::Vector3d(0.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.position_m.back() - Eigen::Vector3d(0.0, 0.2, 0.0)).norm(), 0.0, 1e-12);
  // Minimum jerk: the first and last steps are far shorter than the middle one.
  const double first = (path.position_m[1] - path.position_m[0]).norm();
  const double middle = (path.position_m[51] - path.position_m[50]).norm();
  const double last = (path.position_m[100] - path.position_m[99]).norm();
  EXPECT_LT(first, 0.01 * middle);
  EXPECT_LT(last, 0.01 * middle);
  EXPECT_FALSE(demo.rhythm);
}

}  // namespace
}  // namespace foon::skills
