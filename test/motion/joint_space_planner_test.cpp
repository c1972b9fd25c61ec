// plan_joint_path: RRT-Connect round obstacles in a plane and in 7 joints.
#include "foon/motion/joint_space_planner.hpp"

#include <gtest/gtest.h>

#include "foon/error.hpp"

namespace foon {
namespace {

/// A wall across the plane x = 0 for |y| < 0.8, with gaps above and below.
bool outside_wall(const Eigen::VectorXd& q) {
  return !(std::abs(q[0]) < 0.1 && std::abs(q[1]) < 0.8);
}

Eigen::VectorXd v2(double x, double y) { return (Eigen::VectorXd(2) << x, y).finished(); }

TEST(JointSpacePlanner, AStraightFreeLineIsTheWholePath) {
  const auto free = [](const Eigen::VectorXd&) { return true; };
  const JointPathResult r = plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0), v2(0.5, 0), free);
  ASSERT_TRUE(r.solved());
  ASSERT_EQ(r.waypoints_rad.size(), 2u);
  EXPECT_TRUE(r.waypoints_rad.back().isApprox(v2(0.5, 0)));
}

TEST(JointSpacePlanner, GoesRoundAWallAndEveryMotionOfThePathIsValid) {
  const JointPathResult r =
      plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0), v2(0.5, 0), outside_wall);
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  ASSERT_GE(r.waypoints_rad.size(), 3u);
  EXPECT_TRUE(r.waypoints_rad.front().isApprox(v2(-0.5, 0)));
  EXPECT_TRUE(r.waypoints_rad.back().isApprox(v2(0.5, 0)));
  for (std::size_t i = 0; i + 1 < r.waypoints_rad.size(); ++i)
    EXPECT_TRUE(
        joint_motion_valid(r.waypoints_rad[i], r.waypoints_rad[i + 1], outside_wall, 0.005));
  bool passes_a_gap = false;
  for (const Eigen::VectorXd& q : r.waypoints_rad) passes_a_gap |= std::abs(q[1]) >= 0.8;
  EXPECT_TRUE(passes_a_gap);
  EXPECT_GT(r.state_checks, 0u);
}

TEST(JointSpacePlanner, TheSameQueryGivesTheSamePath) {
  const auto plan = [] {
    return plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0.3), v2(0.5, -0.2), outside_wall);
  };
  const JointPathResult a = plan();
  plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.9, 0.9), v2(0.6, -0.9), outside_wall);  // between
  const JointPathResult b = plan();
  ASSERT_TRUE(a.solved());
  ASSERT_EQ(a.waypoints_rad.size(), b.waypoints_rad.size());
  for (std::size_t i = 0; i < a.waypoints_rad.size(); ++i)
    EXPECT_TRUE(a.waypoints_rad[i].isApprox(b.waypoints_rad[i]));
}

TEST(JointSpacePlanner, AStartOrGoalInCollisionIsNamedAndNoPathIsGiven) {
  EXPECT_EQ(plan_joint_path(v2(-1, -1), v2(1, 1), v2(0, 0), v2(0.5, 0), outside_wall).status,
            JointPathStatus::StartInvalid);
  EXPECT_EQ(plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0), v2(0.05, 0.1), outside_wall).status,
            JointPathStatus::GoalInvalid);
  EXPECT_EQ(plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0), v2(2, 0), outside_wall).status,
            JointPathStatus::GoalInvalid);  // out of bounds
}

TEST(JointSpacePlanner, AGoalWalledInIsNotFoundWithinTheTimeLimit) {
  // The wall spans the whole plane: no way across.
  const auto wall = [](const Eigen::VectorXd& q) { return std::abs(q[0]) >= 0.1; };
  JointPathPlannerOptions options;
  options.time_limit_s = 0.05;
  const JointPathResult r =
      plan_joint_path(v2(-1, -1), v2(1, 1), v2(-0.5, 0), v2(0.5, 0), wall, options);
  EXPECT_EQ(r.status, JointPathStatus::NoPathInTime);
  EXPECT_TRUE(r.waypoints_rad.empty());
  EXPECT_EQ(to_string(r.status), "no-path-in-time");
}

TEST(JointSpacePlanner, SevenJointsRoundABlockedRegion) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(7, -2.9), hi = -lo;
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(7, -1.0), goal = -start;
  // A ball about the origin of joint space blocks the straight line.
  const auto valid = [](const Eigen::VectorXd& q) { return q.norm() > 1.5; };
  const JointPathResult r = plan_joint_path(lo, hi, start, goal, valid);
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  for (std::size_t i = 0; i + 1 < r.waypoints_rad.size(); ++i)
    EXPECT_TRUE(joint_motion_valid(r.waypoints_rad[i], r.waypoints_rad[i + 1], valid, 0.01));
}

TEST(JointSpacePlanner, ShortcuttingJoinsWaypointsTheChecksAllowAndKeepsTheEnds) {
  // A detour round the wall's top end, with needless corners on either side.
  const std::vector<Eigen::VectorXd> detour{v2(-0.5, 0),  v2(-0.5, 0.5), v2(-0.3, 0.9),
                                            v2(0.3, 0.9), v2(0.5, 0.5),  v2(0.5, 0)};
  const std::vector<Eigen::VectorXd> short_path =
      shortcut_joint_path(detour, outside_wall, 0.005, 3);
  ASSERT_GE(short_path.size(), 3u);  // the wall is still in the way of a straight line
  EXPECT_LT(short_path.size(), detour.size());
  EXPECT_TRUE(short_path.front().isApprox(detour.front()));
  EXPECT_TRUE(short_path.back().isApprox(detour.back()));
  for (std::size_t i = 0; i + 1 < short_path.size(); ++i)
    EXPECT_TRUE(joint_motion_valid(short_path[i], short_path[i + 1], outside_wall, 0.005));
}

TEST(JointSpacePlanner, MismatchedSizesAreMisuse) {
  const auto free = [](const Eigen::VectorXd&) { return true; };
  EXPECT_THROW(plan_joint_path(v2(-1, -1), v2(1, 1), Eigen::VectorXd::Zero(3), v2(0, 0), free),
               InputError);
  EXPECT_THROW(plan_joint_path(v2(1, -1), v2(-1, 1), v2(0, 0), v2(0, 0), free), InputError);
}

}  // namespace
}  // namespace foon
