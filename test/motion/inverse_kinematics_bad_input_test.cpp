// Targets the iiwa 7 cannot reach, given to IkSolver: not reaching is a result
// (converged = false), and the configuration handed back stays usable (finite,
// within the limits), since the executor plays it. Part of the bad-input
// catalogue (test/apps/bad_input_catalogue_test.cpp); a target 2 m away from a
// single attempt is in inverse_kinematics_test.cpp.
#include "foon/motion/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "foon/motion/forward_kinematics.hpp"
#include "foon/motion/kinematic_model.hpp"
#include "motion/robot_paths.hpp"

namespace foon {
namespace {

/// Elbow bent, tool pointing down in front of the robot.
Eigen::VectorXd home() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  return q;
}

TEST(InverseKinematicsBadInput, UnreachableTargetWithRestartsEndsWithTheClosestConfiguration) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkOptions options;
  options.max_restarts = 5;
  IkSolver ik(model, options);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0.0, 1.6, 0.36);  // beside the robot, beyond its reach
  Eigen::VectorXd q = home();
  const IkResult r = ik.solve(far, q);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.restarts, options.max_restarts);
  EXPECT_TRUE(q.allFinite());
  EXPECT_TRUE(model.within_limits(q));
  // The reported error is the error of the configuration handed back, and the
  // arm stretched towards the target leaves at least the distance beyond the reach.
  const Eigen::Isometry3d reached = tip_pose(model, q);
  EXPECT_NEAR(r.position_error_m, (reached.translation() - far.translation()).norm(), 1e-9);
  EXPECT_GT(r.position_error_m, 0.3);
  EXPECT_LT(r.position_error_m, 1.0);
}

TEST(InverseKinematicsBadInput, NonFiniteTargetIsNotReachedAndLeavesAUsableConfiguration) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkSolver ik(model);
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(0.5, bad, 0.4);
    Eigen::VectorXd q = home();
    const IkResult r = ik.solve(target, q);
    EXPECT_FALSE(r.converged) << bad;
    EXPECT_TRUE(q.allFinite()) << bad << ": " << q.transpose();
    EXPECT_TRUE(model.within_limits(q)) << bad;
  }
}

}  // namespace
}  // namespace foon
