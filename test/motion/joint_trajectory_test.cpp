// JointTrajectory: trapezoidal timing within velocity and acceleration limits.
#include "foon/motion/joint_trajectory.hpp"

#include <gtest/gtest.h>

#include "foon/error.hpp"

namespace foon {
namespace {

Eigen::VectorXd v2(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }

TEST(JointTrajectory, ALongMoveRampsCruisesAndStopsAtTheSpeedOfItsSlowestJoint) {
  // Joint 0 moves 2 rad at 1 rad/s, 2 rad/s^2: 0.5 s ramps, 1.5 s cruise -> 2.5 s.
  const JointTrajectory t({v2(0, 0), v2(2, 0.5)}, v2(1, 1), v2(2, 2));
  EXPECT_NEAR(t.duration_s(), 2.5, 1e-9);
  EXPECT_TRUE(t.at(0).q_rad.isApprox(v2(0, 0)));
  EXPECT_NEAR(t.at(1.25).q_rad[0], 1.0, 1e-9);
  EXPECT_NEAR(t.at(1.25).qd_rad_s[0], 1.0, 1e-9);
  EXPECT_NEAR(t.at(1.25).qd_rad_s[1], 0.25, 1e-9);  // the joints move together
  EXPECT_TRUE(t.at(10).q_rad.isApprox(v2(2, 0.5)));
  EXPECT_NEAR(t.at(10).qd_rad_s.norm(), 0.0, 1e-12);
}

TEST(JointTrajectory, NoSampleExceedsTheLimits) {
  const Eigen::VectorXd vmax = v2(1.5, 0.7), amax = v2(3.0, 1.0);
  const JointTrajectory t({v2(0, 0), v2(0.3, -0.1), v2(-1.0, 1.2), v2(-1.0, 1.25)}, vmax, amax);
  const double dt = 1e-3;
  JointSample before = t.at(0);
  for (double s = dt; s <= t.duration_s() + dt; s += dt) {
    const JointSample now = t.at(s);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(std::abs(now.qd_rad_s[j]), vmax[j] + 1e-9);
      EXPECT_LE(std::abs(now.qd_rad_s[j] - before.qd_rad_s[j]) / dt, amax[j] * 1.01 + 1e-6);
    }
    before = now;
  }
  EXPECT_TRUE(t.at(t.duration_s()).q_rad.isApprox(v2(-1.0, 1.25)));
}

TEST(JointTrajectory, AShortMoveIsTriangularAndAMinimumDurationSlowsIt) {
  // 0.5 rad at 2 rad/s^2 never reaches 10 rad/s: 2 * sqrt(0.5 / 2) = 1 s.
  const JointTrajectory fast({v2(0, 0), v2(0.5, 0)}, v2(10, 10), v2(2, 2));
  EXPECT_NEAR(fast.duration_s(), 1.0, 1e-9);
  EXPECT_NEAR(fast.at(0.5).qd_rad_s[0], 1.0, 1e-9);
  const JointTrajectory slow({v2(0, 0), v2(0.5, 0)}, v2(10, 10), v2(2, 2), 4.0);
  EXPECT_NEAR(slow.duration_s(), 4.0, 1e-9);
  EXPECT_NEAR(slow.at(2.0).q_rad[0], 0.25, 1e-9);
}

TEST(JointTrajectory, WaypointsAlongACurveArePassedWithoutStoppingWhereNoRestIsAsked) {
  // A quarter circle of radius 1 rad in 20 straight pieces: with no rest
  // asked between its ends, one profile runs through them all.
  std::vector<Eigen::VectorXd> arc;
  for (int k = 0; k <= 20; ++k) {
    const double a = 0.5 * 3.14159265358979 * k / 20;
    arc.push_back(v2(std::cos(a), std::sin(a)));
  }
  const Eigen::VectorXd vmax = v2(1, 1), amax = v2(4, 4);
  const JointTrajectory stopping(arc, vmax, amax);
  std::vector<bool> rest(arc.size(), false);
  rest.front() = rest.back() = true;
  const JointTrajectory passing(arc, vmax, amax, 0.0, rest);
  EXPECT_LT(passing.duration_s(), 0.5 * stopping.duration_s());
  // Half way along, the passing trajectory still moves: at waypoint 10.
  double slowest_inside = 1e9;
  for (double t = 0.3; t < passing.duration_s() - 0.3; t += 1e-3)
    slowest_inside = std::min(slowest_inside, passing.at(t).qd_rad_s.norm());
  EXPECT_GT(slowest_inside, 0.5);
  // Within the speed limits (the velocity turns at a waypoint by its corner).
  const double dt = 1e-3;
  for (double t = dt; t <= passing.duration_s() + dt; t += dt) {
    const JointSample now = passing.at(t);
    for (int j = 0; j < 2; ++j) EXPECT_LE(std::abs(now.qd_rad_s[j]), vmax[j] + 1e-9);
  }
  EXPECT_TRUE(passing.at(passing.duration_s()).q_rad.isApprox(arc.back()));
  EXPECT_NEAR(passing.at(passing.duration_s()).qd_rad_s.norm(), 0.0, 1e-12);
}

TEST(JointTrajectory, ARestAskedAtAWaypointStopsThere) {
  // Out along joint 0 and on along joint 1, at rest at the corner.
  const JointTrajectory t({v2(0, 0), v2(1, 0), v2(1, 1), v2(1, 1.5)}, v2(1, 1), v2(2, 2), 0.0,
                          {true, true, false, true});
  // 1 rad at 1 rad/s, 2 rad/s^2: 1.5 s; then 1.5 rad passing waypoint 2: 2 s.
  EXPECT_NEAR(t.duration_s(), 3.5, 1e-9);
  EXPECT_NEAR(t.at(1.5).qd_rad_s.norm(), 0.0, 1e-9);
  EXPECT_TRUE(t.at(1.5).q_rad.isApprox(v2(1, 0)));
}

TEST(JointTrajectory, OneWaypointIsAtRestThere) {
  const JointTrajectory t({v2(0.1, 0.2)}, v2(1, 1), v2(1, 1));
  EXPECT_EQ(t.duration_s(), 0.0);
  EXPECT_TRUE(t.at(0.3).q_rad.isApprox(v2(0.1, 0.2)));
}

TEST(JointTrajectory, BadInputIsMisuse) {
  EXPECT_THROW(JointTrajectory({}, v2(1, 1), v2(1, 1)), InputError);
  EXPECT_THROW(JointTrajectory({v2(0, 0)}, v2(1, 0), v2(1, 1)), InputError);
  EXPECT_THROW(JointTrajectory({v2(0, 0), Eigen::VectorXd::Zero(3)}, v2(1, 1), v2(1, 1)),
               InputError);
  EXPECT_THROW(JointTrajectory({v2(0, 0), v2(1, 1)}, v2(1, 1), v2(1, 1), 0.0, {true}), InputError);
}

}  // namespace
}  // namespace foon
